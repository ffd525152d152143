#pragma once

#include "StudioTask.h"
#include "grid/GridBuildResult.h"
#include "grid/GridRequest.h"

#include <functional>
#include <memory>
#include <utility>

namespace patrol {
class PatrolGraph;
}

namespace patrol::studio {

// Runs a grid build on a worker thread and reports back on the GUI thread (StudioTask). Starting
// a new build cancels the running one; its result is then discarded. The worker also builds the
// PatrolGraph of the cells (a large grid's graph takes tens of milliseconds, too long for the GUI
// thread), the one graph the docks share.
class GridBuildTask : public StudioTask<std::pair<std::shared_ptr<const GridBuildResult>, std::shared_ptr<const PatrolGraph>>>
{
    Q_OBJECT
public:
    // The work itself; GridBuilder::build by default, replaceable for tests.
    using Function = std::function<GridBuildResult(const GridRequest &, Feedback *)>;

    explicit GridBuildTask(Function function = {}, QObject *parent = nullptr);

    const GridRequest &request() const { return m_request; }

    // The work of startPreview(); GridBuilder::loadData by default.
    void setPreviewFunction(Function function);

public Q_SLOTS:
    void start(const patrol::GridRequest &request);
    // Reads the data for the map without a zone (no cells): same signals as start().
    void startPreview(const patrol::GridRequest &request);

Q_SIGNALS:
    // graph: null for a preview (no cells).
    void finished(std::shared_ptr<const patrol::GridBuildResult> result, std::shared_ptr<const patrol::PatrolGraph> graph);

private:
    void run(const GridRequest &request, const Function &function);

    Function m_function;
    Function m_previewFunction;
    GridRequest m_request;
};

} // namespace patrol::studio
