#include "ReportRequestFactory.h"

#include "PatrolError.h"
#include "ReportJob.h"
#include "eval/ComparisonTable.h"
#include "learn/Trainer.h"

namespace patrol::studio {

ReportRequest ReportRequestFactory::fromProject(const StudioProject &project, std::shared_ptr<const GridBuildResult> result,
                                                const TrainerSettings &training, const ComparisonTable &table,
                                                const QString &currentRunDir, const ReportOptions &options)
{
    if (!result || result->cells.zoneNodeCount() == 0)
        throw PatrolError(tr("Report: there is no grid with zone cells yet; build the grid first"));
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
    request.result = std::move(result);
    request.scenario = training.scenario;
    request.seed = training.seed;
    request.table = table;
    request.shiftStart = options.shiftStart;

    // The chosen run: its scenario and seed (and, in curves(), its training curves).
    QString runDir = options.runDir;
    if (runDir.isEmpty() && options.useRun)
        runDir = currentRunDir;
    if (options.useRun && !runDir.isEmpty() && !ReportJob::applyRun(runDir, request) && !options.runDir.isEmpty())
        throw PatrolError(tr("Report: the run folder %1 has no readable config.json").arg(runDir));
    // (The Training dock's run folder before its first record is no run yet: the report has none.)
    if (options.agents)
        request.scenario.agents = *options.agents;
    if (options.start)
        request.scenario.start = *options.start;
    if (options.seed)
        request.seed = *options.seed;
    return request;
}

ReportCurves ReportRequestFactory::curves(const ReportRequest &request)
{
    return request.runDir.isEmpty() ? ReportCurves{} : ReportJob::runCurves(request.runDir);
}

} // namespace patrol::studio
