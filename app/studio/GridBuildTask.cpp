#include "GridBuildTask.h"

#include "Feedback.h"
#include "PatrolError.h"
#include "grid/GridBuilder.h"

#include <QtConcurrent/QtConcurrentRun>

namespace patrol::studio {

GridBuildTask::GridBuildTask(Function function, QObject *parent)
    : QObject(parent), m_function(function ? std::move(function) : Function(&GridBuilder::build)), m_previewFunction(&GridBuilder::loadData)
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

GridBuildTask::~GridBuildTask()
{
    // A build still running (the current one or a superseded one) must not outlive the Feedback it
    // reports to: cancel them all and wait.
    for (Feedback *feedback : findChildren<Feedback *>())
        feedback->cancel();
    for (auto *watcher : findChildren<QFutureWatcher<Outcome> *>()) {
        watcher->disconnect(this);
        watcher->waitForFinished();
    }
}

void GridBuildTask::run(const GridRequest &request, const Function &function)
{
    cancel();
    m_request = request;
    auto *feedback = new Feedback(this);
    m_feedback = feedback;
    connect(feedback, &Feedback::progressChanged, this, &GridBuildTask::progressChanged);
    auto *watcher = new QFutureWatcher<Outcome>(this);
    m_watcher = watcher;
    connect(watcher, &QFutureWatcher<Outcome>::finished, this, [this, watcher, feedback] { onFinished(watcher, feedback); });
    watcher->setFuture(QtConcurrent::run([function, request, feedback]() -> Outcome {
        Outcome outcome;
        try {
            outcome.result = std::make_shared<const GridBuildResult>(function(request, feedback));
        } catch (const PatrolError &e) {
            outcome.error = e.message();
        } catch (const std::exception &e) {
            outcome.error = QString::fromUtf8(e.what());
        }
        outcome.canceled = feedback->isCanceled();
        return outcome;
    }));
    m_running = true;
    Q_EMIT started();
}

void GridBuildTask::cancel()
{
    if (m_running && m_feedback)
        m_feedback->cancel();
}

void GridBuildTask::onFinished(QFutureWatcher<Outcome> *watcher, Feedback *feedback)
{
    const Outcome outcome = watcher->result();
    watcher->deleteLater();
    feedback->deleteLater();
    if (watcher != m_watcher)
        return; // a build superseded by a newer one
    m_watcher = nullptr;
    m_running = false;
    if (outcome.canceled)
        Q_EMIT canceled();
    else if (!outcome.error.isEmpty())
        Q_EMIT failed(outcome.error);
    else
        Q_EMIT finished(outcome.result);
}

} // namespace patrol::studio
