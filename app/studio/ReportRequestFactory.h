#pragma once

#include "ReportWriter.h"
#include "StudioProject.h"
#include "env/ScenarioConfig.h"
#include "report/ReportBuilder.h"

#include <QCoreApplication>
#include <QString>
#include <QTime>

#include <memory>
#include <optional>

namespace patrol {
class ComparisonTable;
struct TrainerSettings;
}

namespace patrol::studio {

// What File > Report… writes besides the studio's state (tests and the CLI set them).
struct ReportOptions
{
    // The training run whose curves are shown and whose scenario and seed the report uses. Empty:
    // the Training dock's current run when it has one, else none (useRun = false: never).
    QString runDir;
    bool useRun = true;
    std::optional<int> agents;        // N of the episode; unset: the run's, else the Training dock's
    std::optional<StartMode> start;   // start of the episode; unset: likewise
    std::optional<uint64_t> seed;
    QTime shiftStart{8, 0};           // clock time of step 0 on the route sheets
    // The project file: a project without a name of its own is called after it in the report,
    // as in the window title ("Untitled" when it has not been saved).
    QString projectPath;
};

// The ReportRequest of the studio's state, read on the GUI thread: the project's selected zone,
// its sources and grid parameters, the built grid, the Training dock's scenario and seed, the
// Evaluation dock's table, and the chosen run. The request is a plain value, so ReportTask writes
// it on a worker thread without touching any widget.
class ReportRequestFactory
{
    Q_DECLARE_TR_FUNCTIONS(patrol::studio::ReportRequestFactory)
public:
    // `currentRunDir` is the Training dock's run, used when options name none. Throws PatrolError
    // (a message for the user) when there is no grid with zone cells or options.runDir is no run.
    static ReportRequest fromProject(const StudioProject &project, std::shared_ptr<const GridBuildResult> result,
                                     const TrainerSettings &training, const ComparisonTable &table, const QString &currentRunDir,
                                     const ReportOptions &options);
};

} // namespace patrol::studio
