#include "ReportRequestFactory.h"

#include "PatrolError.h"
#include "ReportJob.h"
#include "eval/ComparisonTable.h"
#include "learn/Trainer.h"

#include <QFileInfo>

namespace patrol::studio {

ReportRequest ReportRequestFactory::fromProject(const StudioProject &project, std::shared_ptr<const GridBuildResult> result,
                                                const TrainerSettings &training, const ComparisonTable &table,
                                                const QString &currentRunDir, const ReportOptions &options)
{
    if (!result || result->cells.zoneNodeCount() == 0)
        throw PatrolError(tr("Report: there is no grid with zone cells yet; build the grid first"));
    ReportRequest request = ReportJob::projectRequest(project, project.selectedZone);
    if (request.projectName.isEmpty())
        request.projectName = options.projectPath.isEmpty() ? tr("Untitled") : QFileInfo(options.projectPath).completeBaseName();
    if (request.zoneName.isEmpty())
        request.zoneName = result->zone.name;
    request.result = std::move(result);
    request.scenario = training.scenario;
    request.seed = training.seed;
    request.table = table;
    request.shiftStart = options.shiftStart;

    // The chosen run: its scenario and seed (ReportJob::runCurves draws its curves).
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

} // namespace patrol::studio
