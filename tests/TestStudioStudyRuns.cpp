// The Patrol Count dock with the project's trained runs: beside the greedy, one curve per
// run trained on the grid shown, with markers at the N it can be evaluated at (the N it was
// trained for: D = N + 2·(2L+1)² fixes the network's input). The plotted values must equal
// TrainedPolicy + EvaluationRunner computed here for the same seed and episodes; a run trained on
// another grid, or without a checkpoint, is left out. Tiny VDPPO runs on the 40-node hotspot grid
// of TestLearnFixtures.h (N = 3, L = 1, random start, seed 7).

#include "TestLearnFixtures.h"
#include "env/CoverageMetrics.h"
#include "env/EvaluationRunner.h"
#include "env/PatrolGraph.h"
#include "learn/TrainedPolicy.h"
#include "learn/Trainer.h"
#include "studio/QCustomPlotSupport.h"
#include "studio/StudyDock.h"

#include <QComboBox>
#include <QDir>
#include <QFile>
#include <QLabel>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QTest>

using namespace patrol;
using namespace patrol::studio;

class TestStudioStudyRuns : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void trainedRunBesideTheGreedy();
};

namespace {

// A finished tiny run of `iterations` on `cells`, in `runDir`.
void train(const CellTable &cells, const QString &runDir, int iterations)
{
    QVERIFY(QDir().mkpath(runDir));
    const QString cellsPath = runDir + QStringLiteral("/cells.jsonl");
    cells.writeJsonl(cellsPath);
    Trainer trainer(testing::tinySettings(cellsPath, runDir, iterations));
    const TrainResult r = trainer.run();
    QVERIFY(!r.canceled);
}

} // namespace

void TestStudioStudyRuns::trainedRunBesideTheGreedy()
{
    QTemporaryDir dir;
    const auto cells = std::make_shared<const CellTable>(testing::hotspotGrid());
    const QString run = dir.filePath(QStringLiteral("20261217-090000"));
    train(*cells, run, 2);
    // A run on another grid (the hotspot grid without its last cell's crimes) is left out.
    std::vector<GridCell> otherCells = cells->cells();
    otherCells.back().est = 0.0;
    otherCells.back().crimes = 0;
    const QString other = dir.filePath(QStringLiteral("20261217-091500"));
    train(CellTable(otherCells), other, 1);
    // ... and so is a folder without a checkpoint.
    const QString empty = dir.filePath(QStringLiteral("20261217-093000"));
    QVERIFY(QDir().mkpath(empty));
    QVERIFY(QFile::copy(run + QStringLiteral("/config.json"), empty + QStringLiteral("/config.json")));

    StudyDock dock;
    dock.setCells(cells);
    dock.setTrainedRuns({run, other, empty});
    dock.minBox()->setValue(1);
    dock.maxBox()->setValue(5);
    dock.startBox()->setCurrentIndex(dock.startBox()->findData(int(StartMode::Random)));
    dock.episodesBox()->setValue(20);
    QSignalSpy finished(&dock, &StudyDock::studyFinished);
    QSignalSpy failed(&dock, &StudyDock::studyFailed);
    QVERIFY(dock.runStudy());
    QVERIFY2(finished.wait(60000), qPrintable(failed.isEmpty() ? QString() : failed.last().at(0).toString()));

    const PatrolCountStudyResult &result = dock.result();
    QCOMPARE(result.curves.size(), size_t{2}); // greedy, the run of this grid
    QCOMPARE(result.curves[0].method, QStringLiteral("Greedy"));
    QCOMPARE(result.curves[0].points.size(), size_t{5});
    const StudyCurve &trained = result.curves[1];
    QCOMPARE(trained.method, QStringLiteral("VDPPO L=1 N=3 (20261217-090000)"));
    QCOMPARE(trained.points.size(), size_t{1});
    QCOMPARE(trained.points[0].agents, 3);
    for (int i = 0; i < 4; ++i)
        QVERIFY(!trained.knee[i].has_value()); // one point: no knee

    // The same evaluation, done here: the trained policy at N = 3 from random starts, seed 1
    // (the dock's), 20 episodes, post-step routes.
    const PatrolGraph graph(*cells);
    EvaluationRequest request;
    request.scenario = testing::tinySettings(QString(), QString(), 1).scenario;
    request.scenario.start = StartMode::Random;
    request.episodes = 20;
    request.seed = 1;
    request.routes = RouteKind::PostStep;
    auto policy = TrainedPolicy::load(run, QString(), request.scenario, graph.observationSize(request.scenario), false);
    const EvaluationResult expected = EvaluationRunner::run(graph, request, *policy);
    QCOMPARE(trained.points[0].episodes, 20);
    for (size_t k = 0; k < CoverageMetrics::kPsi.size(); ++k) {
        const PsiCoverage *p = expected.coverage.find(CoverageMetrics::kPsi[k]);
        QVERIFY(p);
        QCOMPARE(trained.points[0].w[k], std::optional<double>(p->w));
        QCOMPARE(trained.points[0].wRaw[k], std::optional<double>(p->wRaw));
        // Plotted: one marker at N = 3 with that value, in the dock's graph of curve 1.
        QCPGraph *g = dock.curveGraph(1, static_cast<int>(k));
        QVERIFY(g);
        QCOMPARE(g->dataCount(), 1);
        QCOMPARE(g->data()->at(0)->key, 3.0);
        QCOMPARE(g->data()->at(0)->value, p->w);
        QCOMPARE(dock.kneeGraph(1, static_cast<int>(k))->dataCount(), 0);
    }
    // The greedy keeps its five points and the legend names the trained run.
    QCOMPARE(dock.curveGraph(0, 0)->dataCount(), 5);
    QVERIFY(dock.curveGraph(2, 0) == nullptr);
    QCOMPARE(dock.curveGraph(1, 0)->name(), QStringLiteral("VDPPO L=1 N=3 (20261217-090000) (W3…W20)"));
    QVERIFY(dock.kneeLabel()->text().contains(QStringLiteral("20261217-091500")));
    QVERIFY(dock.kneeLabel()->text().contains(QStringLiteral("20261217-093000")));

    // Without the run's N in the range, its curve is empty.
    dock.minBox()->setValue(4);
    dock.maxBox()->setValue(6);
    QVERIFY(dock.runStudy());
    QVERIFY(finished.wait(60000));
    QCOMPARE(dock.result().curves.size(), size_t{2});
    QVERIFY(dock.result().curves[1].points.empty());
    QCOMPARE(dock.curveGraph(1, 0)->dataCount(), 0);
    QCOMPARE(dock.curveGraph(0, 0)->dataCount(), 3);
}

QTEST_MAIN(TestStudioStudyRuns)
#include "TestStudioStudyRuns.moc"
