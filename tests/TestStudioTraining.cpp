// The training panel: a real (tiny) VDPPO run on the worker thread feeds the curves, the plots
// follow on their timer, Cancel stops within a second and leaves a loadable checkpoint, and the
// plots export to PNG, SVG and PDF. Grid: the 40-node hotspot grid of TestLearnFixtures.h, with
// the tiny lean configuration (32 episodes of 50 steps = 1,600 env steps per iteration).

#include "TestLearnFixtures.h"
#include "TestTiming.h"
#include "learn/Checkpoint.h"
#include "TrainingCurves.h"
#include "studio/RunController.h"
#include "studio/TrainingDock.h"
#include "studio/TrainingTask.h"

#include "studio/QCustomPlotSupport.h"

#include <QComboBox>
#include <QElapsedTimer>
#include <QFile>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QTest>

using namespace patrol;
using namespace patrol::studio;

class TestStudioTraining : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void runFeedsTheCurves();
    void cancelStopsWithinASecond();
    void plotsExport_data();
    void plotsExport();

private:
    static void configure(TrainingDock &dock, const QString &runs, int iterations)
    {
        dock.setShowDialogs(false);
        dock.runs()->setCells(std::make_shared<CellTable>(testing::hotspotGrid()));
        dock.runs()->setRunsFolder(runs);
        dock.agentsBox()->setValue(3);
        dock.losBox()->setValue(1);
        dock.startBox()->setCurrentIndex(dock.startBox()->findData(int(StartMode::Random)));
        dock.seedBox()->setValue(7);
        dock.setLearnOverride([iterations](LearnConfig &c) {
            const LearnConfig tiny = testing::tinyLearnConfig(iterations);
            c = tiny;
        });
    }
};

void TestStudioTraining::runFeedsTheCurves()
{
    QTemporaryDir runs;
    RunController controller;
    TrainingDock dock(&controller);
    configure(dock, runs.path(), 5);
    QVERIFY(dock.startButton()->isEnabled());
    QSignalSpy records(dock.curves(), &TrainingCurves::recordAdded);
    QSignalSpy finished(dock.task(), &TrainingTask::finished);
    QSignalSpy errors(dock.runs(), &RunController::errorReported);
    QElapsedTimer clock;
    clock.start();
    QVERIFY(dock.startTraining());
    QVERIFY(!dock.startButton()->isEnabled());
    QVERIFY(dock.cancelButton()->isEnabled());
    QVERIFY(QFile::exists(dock.runs()->currentRunDir() + QStringLiteral("/cells.jsonl")));
    QVERIFY2(finished.wait(patrol::testing::scaledMs(120000)), qPrintable(errors.isEmpty() ? QString() : errors.last().at(0).toString()));
    const qint64 elapsed = clock.elapsed();
    const TrainResult result = finished.at(0).at(0).value<TrainResult>();
    QVERIFY(!result.canceled);
    QCOMPARE(result.iterations, 5);
    // 5 iterations and their timing records, evaluations every 2 iterations and at the end
    // (iterations 2, 4, 5), and the greedy baseline once.
    const TrainingCurves &c = *dock.curves();
    QCOMPARE(c.steps, (QVector<double>{1600, 3200, 4800, 6400, 8000}));
    QCOMPARE(c.evalSteps, (QVector<double>{3200, 6400, 8000}));
    QCOMPARE(records.size(), 5 + 5 + 3 + 1);
    QCOMPARE(c.w3.last(), result.lastEvaluation.w3);
    QCOMPARE(c.baselineW[0], result.baseline.w3);
    QVERIFY(c.envStepsPerSecond > 0.0);
    // The plots follow a 500 ms timer (plus one redraw at the end), not every record.
    QVERIFY2(dock.redraws() <= 2 + elapsed / 500, qPrintable(QStringLiteral("%1 redraws in %2 ms").arg(dock.redraws()).arg(elapsed)));
    QCOMPARE(dock.plot(0)->graph(2)->dataCount(), 5); // reward mean
    QCOMPARE(dock.plot(1)->graph(0)->dataCount(), 5); // policy loss
    QCOMPARE(dock.plot(2)->graph(0)->dataCount(), 3); // W3
    QCOMPARE(dock.plot(2)->graph(4)->dataCount(), 2); // greedy W3, dashed
    QCOMPARE(dock.plot(2)->graph(4)->pen().style(), Qt::DashLine);
    // The run folder reads back into the same curves (reopening a run).
    TrainingCurves reread;
    QCOMPARE(reread.load(dock.runs()->currentRunDir()), records.size());
    QCOMPARE(reread.steps, c.steps);
    QCOMPARE(reread.w10, c.w10);
    QVERIFY(dock.startButton()->isEnabled());
}

void TestStudioTraining::cancelStopsWithinASecond()
{
    QTemporaryDir runs;
    RunController controller;
    TrainingDock dock(&controller);
    configure(dock, runs.path(), 400);
    QSignalSpy records(dock.curves(), &TrainingCurves::recordAdded);
    QSignalSpy finished(dock.task(), &TrainingTask::finished);
    QVERIFY(dock.startTraining());
    while (dock.curves()->steps.size() < 2)
        QVERIFY(records.wait(60000));
    QElapsedTimer clock;
    clock.start();
    dock.cancelButton()->click();
    QVERIFY(finished.wait(patrol::testing::scaledMs(5000)));
    QVERIFY2(clock.elapsed() < patrol::testing::scaledMs(1000), qPrintable(QStringLiteral("cancel took %1 ms").arg(clock.elapsed())));
    const TrainResult result = finished.at(0).at(0).value<TrainResult>();
    QVERIFY(result.canceled);
    QVERIFY(result.iterations < 400);
    // The checkpoint of the last complete iteration is there and loads as tensors and JSON.
    const CheckpointState state = Checkpoint::readState(Trainer::checkpointPath(dock.runs()->currentRunDir()));
    QCOMPARE(state.iteration, result.iterations);
    QCOMPARE(state.envSteps, result.envSteps);
    QCOMPARE(state.scenario.agents, 3);
    QVERIFY(dock.progressLabel()->text().contains(QStringLiteral("Canceled")));
}

void TestStudioTraining::plotsExport_data()
{
    QTest::addColumn<QString>("file");
    QTest::addColumn<QByteArray>("magic");
    QTest::newRow("png") << "reward.png" << QByteArray("\x89PNG");
    QTest::newRow("svg") << "reward.svg" << QByteArray("<?xml");
    QTest::newRow("pdf") << "reward.pdf" << QByteArray("%PDF");
}

void TestStudioTraining::plotsExport()
{
    QFETCH(QString, file);
    QFETCH(QByteArray, magic);
    QTemporaryDir dir;
    RunController controller;
    TrainingDock dock(&controller);
    dock.setShowDialogs(false);
    QJsonObject record{{QStringLiteral("type"), QStringLiteral("iteration")}, {QStringLiteral("env_steps"), 1000.0},
                       {QStringLiteral("reward_mean"), 10.0}, {QStringLiteral("reward_min"), 5.0}, {QStringLiteral("reward_max"), 15.0}};
    QVERIFY(dock.curves()->add(record));
    QVERIFY(!dock.curves()->add(QJsonObject{{QStringLiteral("type"), QStringLiteral("unknown")}}));
    const QString path = dir.filePath(file);
    QVERIFY(dock.exportPlot(path));
    QFile f(path);
    QVERIFY(f.open(QIODevice::ReadOnly));
    QVERIFY(f.read(magic.size()) == magic);
    QVERIFY(f.size() > 1000);
    QVERIFY(!QFile::exists(path + QStringLiteral(".part")));
    QSignalSpy errors(&dock, &TrainingDock::errorReported);
    QVERIFY(!dock.exportPlot(dir.filePath(QStringLiteral("missing/folder/plot.svg"))));
    QCOMPARE(errors.size(), 1);
}

QTEST_MAIN(TestStudioTraining)
#include "TestStudioTraining.moc"
