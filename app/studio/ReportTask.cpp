#include "ReportTask.h"

#include "EvaluationDock.h"
#include "ComparisonTableModel.h"
#include "Feedback.h"
#include "MainWindow.h"
#include "MapView.h"
#include "PatrolError.h"
#include "ReportWriter.h"
#include "TrainingDock.h"
#include "report/ReportBuilder.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>

namespace patrol::studio {

ReportTask::ReportTask(MainWindow *window)
    : StudioTask(window)
    , m_window(window)
{
    // A cancelled report is reported like a failed one: nothing was written.
    connect(this, &StudioTaskBase::canceled, this, [this] { Q_EMIT failed(tr("Report: cancelled")); });
}

bool ReportTask::start(const QString &path, const ReportOptions &options)
{
    if (isRunning()) {
        Q_EMIT failed(tr("Report: a report is being written; wait for it to finish"));
        return false;
    }
    const std::shared_ptr<const GridBuildResult> result = m_window->result();
    if (!result || result->cells.zoneNodeCount() == 0) {
        Q_EMIT failed(tr("Report: there is no grid with zone cells yet; build the grid first"));
        return false;
    }
    const StudioProject &project = m_window->project();
    ReportRequest request;
    request.projectName = project.name;
    request.zoneName = result->zone.name;
    if (project.selectedZone >= 0 && project.selectedZone < static_cast<int>(project.zones.size())) {
        const ProjectZone &zone = project.zones[static_cast<size_t>(project.selectedZone)];
        if (!zone.name.isEmpty())
            request.zoneName = zone.name;
        request.zone = zone.source;
    }
    request.streets = project.streets;
    request.crimes = project.crimes;
    request.grid = project.scenario;
    request.filter = project.filter;
    request.result = result;
    const TrainerSettings settings = m_window->trainingDock()->settings();
    request.scenario = settings.scenario;
    request.seed = settings.seed;
    request.table = m_window->evaluationDock()->model()->table();
    request.shiftStart = options.shiftStart;

    // The chosen run: its scenario, seed and curves.
    QString runDir = options.runDir;
    if (runDir.isEmpty() && options.useRun)
        runDir = m_window->trainingDock()->currentRunDir();
    ReportCurves curves;
    if (options.useRun && !runDir.isEmpty()) {
        if (!ReportJob::applyRun(runDir, request)) {
            if (!options.runDir.isEmpty()) {
                Q_EMIT failed(tr("Report: the run folder %1 has no readable config.json").arg(runDir));
                return false;
            }
            // The Training dock's run folder before its first record: no run yet.
        } else {
            curves = ReportJob::runCurves(runDir);
        }
    }
    if (options.agents)
        request.scenario.agents = *options.agents;
    if (options.start)
        request.scenario.start = *options.start;
    if (options.seed)
        request.seed = *options.seed;

    const QString pdf = ReportJob::pdfPath(path), html = ReportJob::htmlPath(path);
    const MapRenderer renderer = m_window->mapView()->renderer();
    startJob([request, renderer, curves, pdf, html](Feedback *feedback) { return ReportJob::write(request, renderer, curves, pdf, html, feedback); },
             [this, pdf, html](int pages) { Q_EMIT finished(pdf, html, pages); });
    return true;
}

} // namespace patrol::studio
