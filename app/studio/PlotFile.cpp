#include "PlotFile.h"

#include "QCustomPlotSupport.h"

#include <QCoreApplication>
#include <QFile>
#include <QFileInfo>
#include <QSvgGenerator>

#include <algorithm>

namespace patrol::studio {

bool PlotFile::save(QCustomPlot *p, const QString &path)
{
    const QString suffix = QFileInfo(path).suffix().toLower();
    const int w = std::max(p->width(), 800), h = std::max(p->height(), 500);
    const QString temp = path + QStringLiteral(".part");
    bool ok = false;
    if (suffix == QLatin1String("png")) {
        ok = p->savePng(temp, w, h);
    } else if (suffix == QLatin1String("pdf")) {
        ok = p->savePdf(temp, w, h);
    } else if (suffix == QLatin1String("svg")) {
        // QCustomPlot has no SVG writer of its own: paint it through QSvgGenerator.
        QSvgGenerator svg;
        svg.setFileName(temp);
        svg.setSize(QSize(w, h));
        svg.setViewBox(QRect(0, 0, w, h));
        QCPPainter painter(&svg);
        ok = painter.isActive();
        if (ok) {
            p->toPainter(&painter, w, h);
            ok = painter.end();
        }
    }
    if (ok) {
        QFile::remove(path);
        ok = QFile::rename(temp, path);
    }
    if (!ok)
        QFile::remove(temp);
    return ok;
}

QString PlotFile::errorText(const QString &path)
{
    // The Training panel's message, which was here first: its translations stay in use.
    return QCoreApplication::translate("patrol::studio::TrainingDock", "Save plot: cannot write %1 (expected a .png, .svg or .pdf file in a writable folder)")
        .arg(path);
}

} // namespace patrol::studio
