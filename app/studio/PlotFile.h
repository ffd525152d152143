#pragma once

#include <QString>

class QCustomPlot;

namespace patrol::studio {

// Saves a plot by its file suffix: .png, .svg or .pdf, at least 800 × 500 px. Written to a
// temporary file and renamed, so a failed save leaves nothing behind. False when the suffix is
// not one of those or the file cannot be written.
class PlotFile
{
public:
    static bool save(QCustomPlot *plot, const QString &path);
    // What a failed save tells the user.
    static QString errorText(const QString &path);
};

} // namespace patrol::studio
