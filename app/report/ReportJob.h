#pragma once

#include "ReportWriter.h"
#include "StudioProject.h"
#include "report/ReportBuilder.h"

#include <QString>

namespace patrol {
class Feedback;
class MapRenderer;
}

namespace patrol::studio {

// The report of a ReportRequest, on any thread, for File > Report… and `patrol report` alike:
// the run's episode when the request names a run with a checkpoint, then ReportBuilder and
// ReportWriter write "<path>.pdf", "<path>.html" and the "<path>_files" folder beside them.
class ReportJob
{
public:
    // The PDF and HTML paths for a path the user chose (with or without a suffix).
    static QString pdfPath(const QString &path);
    static QString htmlPath(const QString &path);

    // The run's scenario, seed, method and folder into the request (false: no readable config.json).
    static bool applyRun(const QString &runDir, ReportRequest &request);
    // The run's training curves as the report draws them (empty without a run or records).
    static ReportCurves runCurves(const QString &runDir);
    // The project's part of a request: its name, sources, grid parameters and crime filter, and
    // zone `zone` (its name and source; an index out of range leaves both empty).
    static ReportRequest projectRequest(const StudioProject &project, int zone);
    // Writes pdf, html and html's files folder (with cells.jsonl). Returns the PDF's page count;
    // throws PatrolError naming the file.
    static int write(ReportRequest request, const MapRenderer &renderer, const ReportCurves &curves, const QString &pdf,
                     const QString &html, Feedback *feedback = nullptr);
};

} // namespace patrol::studio
