#pragma once

#include "MapRenderer.h"
#include "ReportWriter.h"
#include "StudioTask.h"
#include "report/ReportBuilder.h"

#include <QObject>
#include <QString>

namespace patrol::studio {

// Writes a report off the GUI thread: ReportBuilder + ReportWriter (ReportJob) write
// "<path>.pdf", "<path>.html" and the "<path>_files" folder beside them from a request, a copy of
// the map renderer and the run's curves, all values gathered on the GUI thread beforehand
// (ReportRequestFactory). The episode of the replay map and the route sheets is one episode of
// the request's run policy when the run has a checkpoint, else the greedy baseline's.
class ReportTask : public StudioTask<int>
{
    Q_OBJECT
public:
    explicit ReportTask(QObject *parent = nullptr);

    // False (and failed) while a report is being written.
    bool start(const QString &path, ReportRequest request, const MapRenderer &renderer, const ReportCurves &curves);

Q_SIGNALS:
    void finished(const QString &pdfPath, const QString &htmlPath, int pages);
};

} // namespace patrol::studio
