#include "GridBuildTask.h"

#include "env/PatrolGraph.h"
#include "grid/GridBuilder.h"

namespace patrol::studio {

GridBuildTask::GridBuildTask(Function function, QObject *parent)
    : StudioTask(parent), m_function(function ? std::move(function) : Function(&GridBuilder::build)),
      m_previewFunction(&GridBuilder::loadData)
{
}

void GridBuildTask::setPreviewFunction(Function function)
{
    m_previewFunction = function ? std::move(function) : Function(&GridBuilder::loadData);
}

void GridBuildTask::start(const GridRequest &request)
{
    run(request, m_function);
}

void GridBuildTask::startPreview(const GridRequest &request)
{
    run(request, m_previewFunction);
}

void GridBuildTask::run(const GridRequest &request, const Function &function)
{
    m_request = request;
    startJob(
        [function, request](Feedback *feedback) {
            auto result = std::make_shared<const GridBuildResult>(function(request, feedback));
            auto graph = result->cells.size() > 0 ? std::make_shared<const PatrolGraph>(result->cells) : nullptr;
            return std::make_pair(std::shared_ptr<const GridBuildResult>(std::move(result)), std::shared_ptr<const PatrolGraph>(std::move(graph)));
        },
        [this](auto built) { Q_EMIT finished(std::move(built.first), std::move(built.second)); });
}

} // namespace patrol::studio
