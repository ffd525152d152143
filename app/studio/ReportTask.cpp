#include "ReportTask.h"

#include "Feedback.h"
#include "ReportJob.h"

namespace patrol::studio {

ReportTask::ReportTask(QObject *parent)
    : StudioTask(parent)
{
    // A canceled report is reported like a failed one: nothing was written.
    connect(this, &StudioTaskBase::canceled, this, [this] { Q_EMIT failed(tr("Report: canceled")); });
}

bool ReportTask::start(const QString &path, ReportRequest request, const MapRenderer &renderer, const ReportCurves &curves)
{
    if (isRunning()) {
        Q_EMIT failed(tr("Report: a report is being written; wait for it to finish"));
        return false;
    }
    const QString pdf = ReportJob::pdfPath(path), html = ReportJob::htmlPath(path);
    startJob([request = std::move(request), renderer, curves, pdf, html](Feedback *feedback) {
        return ReportJob::write(request, renderer, curves, pdf, html, feedback);
    },
             [this, pdf, html](int pages) { Q_EMIT finished(pdf, html, pages); });
    return true;
}

} // namespace patrol::studio
