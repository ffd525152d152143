#pragma once

#include "CliCommand.h"

namespace patrol::cli {

// `patrol report`: the studio's report (File > Report…) from a project file, without the studio:
// builds the grid of the project's zone, evaluates the greedy baseline (or one episode of a
// trained run) and writes OUT.pdf, OUT.html and OUT_files/ with the same ReportBuilder and
// ReportWriter. It paints (fonts, PDF, SVG, plots), so the CLI runs it in a QApplication,
// offscreen when there is no display.
class ReportCommand : public CliCommand
{
public:
    QString name() const override { return QStringLiteral("report"); }
    QString summary() const override { return QStringLiteral("Report of a project as PDF and HTML (scenario, maps, coverage, route sheets)"); }
    int run(const QStringList &arguments) override;

    static QString usage();
};

} // namespace patrol::cli
