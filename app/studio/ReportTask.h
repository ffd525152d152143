#pragma once

#include "MapRenderer.h"
#include "ReportJob.h"
#include "StudioTask.h"
#include "env/ScenarioConfig.h"
#include "report/ReportBuilder.h"

#include <QObject>
#include <QPointer>
#include <QString>
#include <QTime>

#include <optional>

namespace patrol {
class Feedback;
}

namespace patrol::studio {

class MainWindow;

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
};

// Writes the report of the studio's current state off the GUI thread: gathers what it needs on the
// GUI thread (the grid, the map renderer, the comparison table, the run's curves as SVG), then
// ReportBuilder + ReportWriter on a worker thread write "<path>.pdf", "<path>.html" and the
// "<path>_files" folder beside them. The episode of the replay map and the route sheets is one
// episode of the chosen run's policy (its scenario and seed) when the run has a checkpoint, else
// the greedy baseline's from the scenario's start.
class ReportTask : public StudioTask<int>
{
    Q_OBJECT
public:
    explicit ReportTask(MainWindow *window);

    // False (and failed) when there is no grid or a report is being written.
    bool start(const QString &path, const ReportOptions &options = {});


Q_SIGNALS:
    void finished(const QString &pdfPath, const QString &htmlPath, int pages);

private:
    MainWindow *m_window;
};

} // namespace patrol::studio
