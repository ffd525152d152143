// The Replay dock on a trained run: a tiny VDPPO run (TestLearnFixtures.h) replayed as
// episode k of seed S is the episode k that TrainedPolicy + EvaluationRunner record for seed S
// with all episodes in one batch (its post-step route, start node first), with the run's own N
// and L (the observation window is (2L+1)²); a folder that is not a run is refused.

#include "MapView.h"
#include "TestLearnFixtures.h"
#include "env/EvaluationRunner.h"
#include "env/PatrolGraph.h"
#include "eval/EpisodeReplay.h"
#include "learn/TrainedPolicy.h"
#include "learn/Trainer.h"
#include "studio/ObservationBoxWidget.h"
#include "studio/ReplayDock.h"

#include <QCheckBox>
#include <QComboBox>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

using namespace patrol;
using namespace patrol::studio;

class TestStudioReplayTrained : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void initTestCase();
    void replaysTrainedEpisode_data();
    void replaysTrainedEpisode();
    void refusesNonRun();
    void startModeFollowsTheRun();
    void replaysBestCheckpoint();

private:
    QTemporaryDir m_dir;
    QString m_runDir;
    CellTable m_cells;
    std::shared_ptr<const GridBuildResult> m_result;
};

void TestStudioReplayTrained::initTestCase()
{
    m_cells = testing::hotspotGrid();
    const QString cellsPath = m_dir.filePath(QStringLiteral("cells.jsonl"));
    m_cells.writeJsonl(cellsPath);
    m_runDir = m_dir.filePath(QStringLiteral("run"));
    Trainer(testing::tinySettings(cellsPath, m_runDir, 1)).run(nullptr);
    QVERIFY(QFile::exists(Trainer::checkpointPath(m_runDir)));
    auto result = std::make_shared<GridBuildResult>();
    result->epsg = 32631;
    result->cellSize = 50.0;
    result->cells = m_cells;
    m_result = result;
}

void TestStudioReplayTrained::replaysTrainedEpisode_data()
{
    QTest::addColumn<int>("episode");
    QTest::addColumn<int>("start");
    QTest::newRow("random start, episode 3") << 3 << int(StartMode::Random);
    QTest::newRow("random start, episode 0") << 0 << int(StartMode::Random);
    QTest::newRow("best start, episode 2") << 2 << int(StartMode::Best);
}

void TestStudioReplayTrained::replaysTrainedEpisode()
{
    QFETCH(int, episode);
    QFETCH(int, start);
    MapView view;
    view.resize(400, 300);
    view.setResult(m_result);
    ReplayDock dock;
    dock.setMapView(&view);
    dock.setResult(m_result);
    dock.setRuns({m_runDir});
    QCOMPARE(dock.sourceCombo()->count(), 2);
    QSignalSpy shown(&dock, &ReplayDock::episodeShown);
    dock.showEpisode(ReplaySource{m_runDir, episode, 5, StartMode(start), 5});
    QVERIFY(shown.wait(30000));
    const EpisodeReplay &r = *dock.replay();
    // The run's N = 3 and L = 1, whatever the greedy's N says.
    QCOMPARE(r.agents(), 3);
    QCOMPARE(r.scenario().lineOfSight, 1);
    QCOMPARE(r.routeKind(), RouteKind::PostStep);
    QCOMPARE(dock.sourceCombo()->currentData().toString(), m_runDir);

    // Episodes 0..3 of seed 5 in one batch, straight from the trained policy.
    const EvaluationResult direct = testing::evaluateTinyRun(m_cells, m_runDir, QString(), StartMode(start), 4, 5);
    const EpisodeRun &run = direct.runs[static_cast<size_t>(episode)];
    for (int i = 0; i < 3; ++i) {
        QCOMPARE(r.node(0, i), run.starts[static_cast<size_t>(i)]);
        for (int t = 1; t <= 50; ++t)
            QCOMPARE(r.node(t, i), run.routes[static_cast<size_t>(i)][static_cast<size_t>(t - 1)]);
    }
    dock.selectPatrol(2);
    dock.setStep(30);
    QCOMPARE(dock.observationBox()->rows(), 3);
    QCOMPARE(dock.observationBox()->crimes(), r.frame(30).patrols[2].crimes);
}

void TestStudioReplayTrained::startModeFollowsTheRun()
{
    // A run trained from the best start is replayed from the best start unless the user says otherwise.
    const QString bestRun = m_dir.filePath(QStringLiteral("best-start"));
    TrainerSettings settings = testing::tinySettings(m_dir.filePath(QStringLiteral("cells.jsonl")), bestRun, 1);
    settings.scenario.start = StartMode::Best;
    Trainer(settings).run(nullptr);
    ReplayDock dock;
    dock.setResult(m_result);
    dock.setRuns({m_runDir, bestRun});
    QCOMPARE(dock.startCombo()->currentData().toString(), QStringLiteral("random")); // the greedy's default
    dock.sourceCombo()->setCurrentIndex(dock.sourceCombo()->findData(bestRun));
    QCOMPARE(dock.startCombo()->currentData().toString(), QStringLiteral("best"));
    QCOMPARE(dock.source().start, StartMode::Best);
    dock.sourceCombo()->setCurrentIndex(dock.sourceCombo()->findData(m_runDir));
    QCOMPARE(dock.source().start, StartMode::Random);
    // The greedy keeps whatever the user chose last.
    dock.startCombo()->setCurrentIndex(dock.startCombo()->findData(QStringLiteral("best")));
    dock.sourceCombo()->setCurrentIndex(0);
    QCOMPARE(dock.source().start, StartMode::Best);
}

void TestStudioReplayTrained::refusesNonRun()
{
    ReplayDock dock;
    dock.setResult(m_result);
    QSignalSpy failed(&dock, &ReplayDock::episodeFailed);
    dock.showEpisode(ReplaySource{m_dir.path(), 0, 1, StartMode::Random, 3});
    QVERIFY(failed.wait(30000));
    QVERIFY2(failed.first().first().toString().contains(m_dir.path()), qPrintable(failed.first().first().toString()));
    QVERIFY(!dock.replay());
}

void TestStudioReplayTrained::replaysBestCheckpoint()
{
    // "Best evaluation" replays best.pt. To see which file is read, a second run's best.pt is
    // replaced by the first run's checkpoint: the replay must follow the first run's policy.
    const QString other = m_dir.filePath(QStringLiteral("other"));
    Trainer(testing::tinySettings(m_dir.filePath(QStringLiteral("cells.jsonl")), other, 3)).run(nullptr);
    QVERIFY(QFile::remove(Trainer::bestCheckpointPath(other)));
    QVERIFY(QFile::copy(Trainer::checkpointPath(m_runDir), Trainer::bestCheckpointPath(other)));

    ReplayDock dock;
    dock.setResult(m_result);
    dock.setRuns({other});
    QVERIFY(!dock.bestCheckBox()->isEnabled()); // the greedy is selected
    QSignalSpy shown(&dock, &ReplayDock::episodeShown);
    ReplaySource source{other, 1, 5, StartMode::Random, 3};
    source.bestCheckpoint = true;
    dock.showEpisode(source);
    QVERIFY(shown.wait(30000));
    QVERIFY(dock.bestCheckBox()->isChecked() && dock.bestCheckBox()->isEnabled());
    QVERIFY(dock.source().bestCheckpoint);

    auto routesOf = [&](const QString &checkpoint) {
        return testing::evaluateTinyRun(m_cells, other, checkpoint, StartMode::Random, 2, 5).runs[1].routes;
    };
    const auto best = routesOf(Trainer::bestCheckpointPath(other));
    QVERIFY2(best != routesOf(QString()), "the two checkpoints play alike: the test shows nothing");
    for (int i = 0; i < 3; ++i)
        for (int t = 1; t <= 50; ++t)
            QCOMPARE(dock.replay()->node(t, i), best[static_cast<size_t>(i)][static_cast<size_t>(t - 1)]);

    // Without best.pt the replay is refused, naming the folder.
    QVERIFY(QFile::remove(Trainer::bestCheckpointPath(other)));
    QSignalSpy failed(&dock, &ReplayDock::episodeFailed);
    dock.showEpisode(source);
    QVERIFY(failed.wait(30000));
    QVERIFY2(failed.first().first().toString().contains(QStringLiteral("no best.pt")), qPrintable(failed.first().first().toString()));
}

QTEST_MAIN(TestStudioReplayTrained)
#include "TestStudioReplayTrained.moc"
