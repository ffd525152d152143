#pragma once

#include "grid/GridBuildResult.h"
#include "grid/GridRequest.h"

#include <QFutureWatcher>
#include <QObject>
#include <QPointer>

#include <functional>
#include <memory>

namespace patrol {
class Feedback;
}

namespace patrol::studio {

// Runs a grid build on a worker thread (QtConcurrent) and reports back on the GUI thread, after
// QGIS's QgsTask: run() happens elsewhere, finished() here. Progress and cancellation go through a
// patrol::Feedback. Starting a new build cancels the running one; its result is then discarded.
class GridBuildTask : public QObject
{
    Q_OBJECT
public:
    // The work itself; GridBuilder::build by default, replaceable for tests.
    using Function = std::function<GridBuildResult(const GridRequest &, Feedback *)>;

    explicit GridBuildTask(Function function = {}, QObject *parent = nullptr);
    ~GridBuildTask() override;

    bool isRunning() const { return m_running; }
    const GridRequest &request() const { return m_request; }

    // The work of startPreview(); GridBuilder::loadData by default.
    void setPreviewFunction(Function function);

public Q_SLOTS:
    void start(const patrol::GridRequest &request);
    // Reads the data for the map without a zone (no cells): same signals as start().
    void startPreview(const patrol::GridRequest &request);
    void cancel();

Q_SIGNALS:
    void started();
    void progressChanged(double percent);
    void finished(std::shared_ptr<const patrol::GridBuildResult> result);
    void failed(const QString &message);
    void canceled();

private:
    struct Outcome
    {
        std::shared_ptr<const GridBuildResult> result;
        QString error;
        bool canceled = false;
    };
    void onFinished(QFutureWatcher<Outcome> *watcher, Feedback *feedback);
    void run(const GridRequest &request, const Function &function);

    Function m_function;
    Function m_previewFunction;
    GridRequest m_request;
    QPointer<Feedback> m_feedback;
    QFutureWatcher<Outcome> *m_watcher = nullptr;
    bool m_running = false;
};

} // namespace patrol::studio
