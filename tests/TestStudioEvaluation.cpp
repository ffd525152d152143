// The Evaluation dock of the studio: the comparison table model on a hand-made table
// (printed values, bold best cells, spread tooltips), and the dock on the snapped Mesa grid: the
// greedy from the best start with N = 2, 5, 10 gives the rows of
// tests/data/mesa-reference/expected.md, runs off the GUI thread, can be canceled, evaluates a
// tiny trained run as TrainedPolicy + EvaluationRunner do, and exports exactly the
// ComparisonTable's own CSV, Markdown and LaTeX.

#include "MesaSample.h"
#include "env/EvaluationRunner.h"
#include "env/GreedyPolicy.h"
#include "env/PatrolGraph.h"
#include "grid/GridBuilder.h"
#include "learn/TrainedPolicy.h"
#include "learn/Trainer.h"
#include "GridCli.h"
#include "TestLearnFixtures.h"
#include "studio/ComparisonTableModel.h"
#include "studio/EvaluationDock.h"
#include "TestPaths.h"

#include <QAbstractItemModelTester>
#include <QCheckBox>
#include <QComboBox>
#include <QFile>
#include <QFont>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTableView>
#include <QTemporaryDir>
#include <QTest>

#include "studio/QCustomPlotSupport.h"

using namespace patrol;
using namespace patrol::studio;

namespace {

Spread spread(double mean, double sd, double min, double max)
{
    Spread s;
    s.mean = mean;
    s.sd = sd;
    s.min = min;
    s.max = max;
    return s;
}

ComparisonRow row(const QString &method, const QString &los, const QString &init, int agents, int episodes,
                  std::array<std::optional<double>, 4> w, double entropy)
{
    ComparisonRow r;
    r.method = method;
    r.losLabel = los;
    r.init = init;
    r.agents = agents;
    r.episodes = episodes;
    r.w = w;
    for (size_t k = 0; k < 4; ++k)
        if (w[k])
            r.spread[k] = spread(*w[k], 0.0, *w[k], *w[k]);
    r.entropy = entropy;
    return r;
}

// Three rows added out of the paper's order: VDPPO random, Greedy best, VDPPO best. In the paper's
// order (Greedy first, then random before best) the rows are Greedy, VDPPO random, VDPPO best.
ComparisonTable handMadeTable()
{
    ComparisonTable t;
    ComparisonRow random = row(QStringLiteral("VDPPO"), QStringLiteral("3"), QStringLiteral("random"), 5, 100, {0.812, 0.533, 0.300, 0.164}, 4.21);
    random.spread[0] = spread(0.812, 0.105, 0.6, 1.0);
    t.addRow(random);
    t.addRow(row(QStringLiteral("Greedy"), QStringLiteral("Greedy"), QStringLiteral("best"), 5, 1, {0.667, 0.4, 0.2, 0.115}, 0.0));
    ComparisonRow best = row(QStringLiteral("VDPPO"), QStringLiteral("3"), QStringLiteral("best"), 5, 100, {0.889, 0.6, std::nullopt, 0.164}, 3.5);
    t.addRow(best);
    return t;
}

bool isBold(const QAbstractItemModel &model, int r, int c)
{
    const QVariant v = model.data(model.index(r, c), Qt::FontRole);
    return v.isValid() && v.value<QFont>().bold();
}

} // namespace

class TestStudioEvaluation : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void initTestCase();
    void modelValues_data();
    void modelValues();
    void modelBoldAndTooltips();
    void modelAddRowsKeepsPaperOrder();
    void dockGreedyBestMatchesExpected();
    void dockBothStarts();
    void dockCancel();
    void dockBadRunFails();
    void dockTrainedRun();
    void dockProjectRuns();
    void dockBestCheckpoint();
    void dockExport_data();
    void dockExport();

private:
    std::shared_ptr<const CellTable> m_mesa;
    // The dock after dockGreedyBestMatchesExpected (three greedy rows), for the export tests.
    std::unique_ptr<EvaluationDock> m_dock;
    static bool runDock(EvaluationDock &dock, int agents);
    // The tiny trained runs' evaluation (N = 3, L = 1, random start, 5 episodes, seed 1) in the dock
    // and directly with TrainedPolicy + EvaluationRunner on `checkpoint` (empty: checkpoint.pt).
    static void setUpTrainedDock(EvaluationDock &dock, const CellTable &cells, const QString &runDir);
    static EvaluationResult evaluateTrained(const CellTable &cells, const QString &runDir, const QString &checkpoint);
};

void TestStudioEvaluation::initTestCase()
{
    if (!QFile::exists(TestPaths::sampleData(u"/mesa/streets.shp")))
        QFAIL("sample data missing: run scripts/setup.sh");
    GridRequest request = patrol::test::mesaSampleRequest();
    m_mesa = std::make_shared<const CellTable>(GridBuilder::build(request).cells);
    QCOMPARE(m_mesa->size(), 311);
    QCOMPARE(m_mesa->zoneNodeCount(), 308);
}

void TestStudioEvaluation::modelValues_data()
{
    // The paper's order and the printed texts: W to 3 decimals, entropy to 2, n/a for an empty Top_ψ.
    QTest::addColumn<int>("row");
    QTest::addColumn<QStringList>("texts"); // Method, LoS, Start, N, W3, W5, W10, W20, Entropy
    QTest::newRow("greedy first") << 0 << QStringList{"Greedy", "Greedy", "best", "5", "0.667", "0.400", "0.200", "0.115", "0.00"};
    QTest::newRow("random before best") << 1 << QStringList{"VDPPO", "3", "random", "5", "0.812", "0.533", "0.300", "0.164", "4.21"};
    QTest::newRow("n/a") << 2 << QStringList{"VDPPO", "3", "best", "5", "0.889", "0.600", "n/a", "0.164", "3.50"};
}

void TestStudioEvaluation::modelValues()
{
    QFETCH(int, row);
    QFETCH(QStringList, texts);
    ComparisonTableModel model;
    QAbstractItemModelTester tester(&model, QAbstractItemModelTester::FailureReportingMode::QtTest);
    model.setTable(handMadeTable());
    QCOMPARE(model.rowCount(), 3);
    QCOMPARE(model.columnCount(), 9);
    QStringList actual;
    for (int c = 0; c < model.columnCount(); ++c)
        actual << model.data(model.index(row, c)).toString();
    QCOMPARE(actual, texts);
    QCOMPARE(model.headerData(ComparisonTableModel::W10Column, Qt::Horizontal).toString(), QStringLiteral("W10"));
    QCOMPARE(model.headerData(ComparisonTableModel::EntropyColumn, Qt::Horizontal).toString(), QStringLiteral("Entropy"));
}

void TestStudioEvaluation::modelBoldAndTooltips()
{
    ComparisonTableModel model;
    QAbstractItemModelTester tester(&model, QAbstractItemModelTester::FailureReportingMode::QtTest);
    model.setTable(handMadeTable());
    // Best per column, worked by hand on the rows above (higher is better):
    // W3 0.667 / 0.812 / 0.889 -> row 2; W5 0.400 / 0.533 / 0.600 -> row 2; W10 0.200 / 0.300 / n/a
    // -> row 1; W20 0.115 / 0.164 / 0.164 -> rows 1 and 2 (a tie); entropy 0.00 / 4.21 / 3.50 -> row 1.
    const QList<QList<int>> bold{{2}, {2}, {1}, {1, 2}, {1}};
    for (int c = 0; c < 5; ++c)
        for (int r = 0; r < 3; ++r)
            QVERIFY2(isBold(model, r, ComparisonTableModel::W3Column + c) == bold[c].contains(r), qPrintable(QStringLiteral("row %1 column %2").arg(r).arg(c)));
    for (int c = ComparisonTableModel::MethodColumn; c <= ComparisonTableModel::AgentsColumn; ++c)
        QVERIFY(!isBold(model, 1, c));

    // Tooltips: the spread of the per-episode coverage.
    QCOMPARE(model.data(model.index(1, ComparisonTableModel::W3Column), Qt::ToolTipRole).toString(),
             QStringLiteral("mean 0.812, sd 0.105, min 0.600, max 1.000 over 100 episode(s)"));
    QCOMPARE(model.data(model.index(0, ComparisonTableModel::W20Column), Qt::ToolTipRole).toString(),
             QStringLiteral("mean 0.115, sd 0.000, min 0.115, max 0.115 over 1 episode(s)"));
    QCOMPARE(model.data(model.index(2, ComparisonTableModel::W10Column), Qt::ToolTipRole).toString(), QStringLiteral("n/a: Top_10 is empty"));
    QCOMPARE(model.data(model.index(2, ComparisonTableModel::W5Column), ComparisonTableModel::ValueRole).toDouble(), 0.6);
    QVERIFY(!model.data(model.index(2, ComparisonTableModel::W10Column), ComparisonTableModel::ValueRole).isValid());
}

void TestStudioEvaluation::modelAddRowsKeepsPaperOrder()
{
    ComparisonTableModel model;
    QAbstractItemModelTester tester(&model, QAbstractItemModelTester::FailureReportingMode::QtTest);
    model.addRows({row(QStringLiteral("VDPPO"), QStringLiteral("3"), QStringLiteral("best"), 5, 100, {0.5, 0.5, 0.5, 0.5}, 1.0)});
    QVERIFY(!isBold(model, 0, ComparisonTableModel::W3Column)); // one row: nothing stands out
    // A greedy row added later goes first, beside the learned row, and takes the W3 bold.
    model.addRows({row(QStringLiteral("Greedy"), QStringLiteral("Greedy"), QStringLiteral("best"), 5, 1, {0.9, 0.4, 0.2, 0.1}, 0.0)});
    QCOMPARE(model.rowCount(), 2);
    QCOMPARE(model.data(model.index(0, ComparisonTableModel::MethodColumn)).toString(), QStringLiteral("Greedy"));
    QVERIFY(isBold(model, 0, ComparisonTableModel::W3Column));
    QVERIFY(!isBold(model, 1, ComparisonTableModel::W3Column));
    QVERIFY(isBold(model, 1, ComparisonTableModel::W5Column));
    model.clear();
    QCOMPARE(model.rowCount(), 0);
}

bool TestStudioEvaluation::runDock(EvaluationDock &dock, int agents)
{
    dock.agentsSpin()->setValue(agents);
    QSignalSpy finished(&dock, &EvaluationDock::evaluationFinished);
    QSignalSpy failed(&dock, &EvaluationDock::evaluationFailed);
    dock.evaluateButton()->click();
    if (!dock.isRunning())
        return false;
    return finished.wait(60000) && failed.isEmpty();
}

void TestStudioEvaluation::setUpTrainedDock(EvaluationDock &dock, const CellTable &cells, const QString &runDir)
{
    dock.setCells(std::make_shared<const CellTable>(cells));
    dock.startCombo()->setCurrentIndex(dock.startCombo()->findData(QStringLiteral("random")));
    dock.episodesSpin()->setValue(5);
    dock.losSpin()->setValue(1);
    dock.agentsSpin()->setValue(3);
    dock.runEdit()->setText(runDir);
}

EvaluationResult TestStudioEvaluation::evaluateTrained(const CellTable &cells, const QString &runDir, const QString &checkpoint)
{
    return testing::evaluateTinyRun(cells, runDir, checkpoint, StartMode::Random, 5, 1);
}

void TestStudioEvaluation::dockGreedyBestMatchesExpected()
{
    m_dock = std::make_unique<EvaluationDock>();
    EvaluationDock &dock = *m_dock;
    QCOMPARE(dock.objectName(), QStringLiteral("EvaluationDock"));
    QCOMPARE(dock.episodesSpin()->value(), 100);
    QVERIFY(!dock.evaluateButton()->isEnabled()); // no cells yet
    dock.setCells(m_mesa);
    QVERIFY(dock.evaluateButton()->isEnabled());
    QVERIFY(!dock.cancelButton()->isEnabled());
    dock.startCombo()->setCurrentIndex(dock.startCombo()->findData(QStringLiteral("best")));
    dock.runEdit()->clear(); // greedy only
    QAbstractItemModelTester tester(dock.model(), QAbstractItemModelTester::FailureReportingMode::QtTest);
    for (int n : {2, 5, 10})
        QVERIFY2(runDock(dock, n), qPrintable(dock.lastError()));
    QCOMPARE(dock.progressBar()->value(), 100);

    // tests/data/mesa-reference/expected.md, "Greedy baseline from the best start".
    const QList<QStringList> expected{
        {"Greedy", "Greedy", "best", "2", "0.222", "0.133", "0.067", "0.049", "0.00"},
        {"Greedy", "Greedy", "best", "5", "0.667", "0.400", "0.200", "0.115", "0.00"},
        {"Greedy", "Greedy", "best", "10", "1.000", "0.667", "0.367", "0.213", "0.00"},
    };
    const ComparisonTableModel *model = dock.model();
    QCOMPARE(model->rowCount(), 3);
    for (int r = 0; r < 3; ++r) {
        QStringList actual;
        for (int c = 0; c < model->columnCount(); ++c)
            actual << model->data(model->index(r, c)).toString();
        QCOMPARE(actual, expected[r]);
    }
    // N = 10 covers most: its W cells are bold; the entropy (0.00 everywhere) stands out nowhere.
    for (int c = ComparisonTableModel::W3Column; c <= ComparisonTableModel::W20Column; ++c) {
        QVERIFY(isBold(*model, 2, c));
        QVERIFY(!isBold(*model, 0, c));
    }
    QVERIFY(!isBold(*model, 2, ComparisonTableModel::EntropyColumn));
    // One deterministic episode each.
    for (const ComparisonRow &r : model->table().rows())
        QCOMPARE(r.episodes, 1);
    QCOMPARE(model->data(model->index(0, ComparisonTableModel::W3Column), Qt::ToolTipRole).toString(),
             QStringLiteral("mean 0.222, sd 0.000, min 0.222, max 0.222 over 1 episode(s)"));
    // The chart: one bar series per row, one bar per ψ.
    QCOMPARE(dock.plot()->plottableCount(), 3);
    auto *bars = qobject_cast<QCPBars *>(dock.plot()->plottable(2));
    QVERIFY(bars);
    QCOMPARE(bars->data()->size(), 4);
    QCOMPARE(bars->data()->at(0)->value, 1.0);
    QCOMPARE(bars->data()->at(3)->value, 0.213);
}

void TestStudioEvaluation::dockBothStarts()
{
    // "both": a random-start row (S episodes) before the best-start row (one deterministic
    // episode), the random one as patrol evaluate --policy greedy --init random --episodes 10 --seed 1.
    EvaluationDock dock;
    dock.setCells(m_mesa);
    dock.startCombo()->setCurrentIndex(dock.startCombo()->findData(QStringLiteral("both")));
    dock.episodesSpin()->setValue(10);
    QVERIFY(runDock(dock, 5));
    const auto &rows = dock.model()->table().rows();
    QCOMPARE(rows.size(), size_t{2});
    QCOMPARE(rows[0].init, QStringLiteral("random"));
    QCOMPARE(rows[0].episodes, 10);
    QCOMPARE(rows[1].init, QStringLiteral("best"));
    QCOMPARE(rows[1].episodes, 1);
    QCOMPARE(*rows[1].w[0], 0.667); // expected.md, N = 5

    const PatrolGraph graph(*m_mesa);
    EvaluationRequest request;
    request.scenario.agents = 5;
    request.scenario.lineOfSight = GreedyPolicy::kGreedyLineOfSight;
    request.scenario.start = StartMode::Random;
    request.episodes = 10;
    request.seed = 1;
    request.routes = RouteKind::StartAndPostStep;
    GreedyPolicy greedy;
    const EvaluationResult direct = EvaluationRunner::run(graph, request, greedy);
    for (size_t k = 0; k < 4; ++k) {
        QCOMPARE(rows[0].w[k], direct.coverage.psi[k].w);
        QCOMPARE(rows[0].spread[k]->sd, direct.coverage.psi[k].perEpisode->sd);
    }
    QCOMPARE(rows[0].entropy, direct.coverage.entropyPaper);
    // The tooltip of a random row shows a real spread (10 episodes).
    QVERIFY(dock.model()->data(dock.model()->index(0, ComparisonTableModel::W3Column), Qt::ToolTipRole).toString().endsWith(QStringLiteral("over 10 episode(s)")));
}

void TestStudioEvaluation::dockCancel()
{
    EvaluationDock dock;
    dock.setCells(m_mesa);
    // Random starts with many episodes: long enough to cancel while it runs.
    dock.startCombo()->setCurrentIndex(dock.startCombo()->findData(QStringLiteral("random")));
    dock.episodesSpin()->setValue(100000);
    QSignalSpy canceled(&dock, &EvaluationDock::evaluationCanceled);
    QSignalSpy finished(&dock, &EvaluationDock::evaluationFinished);
    dock.evaluate();
    QVERIFY(dock.isRunning());
    QVERIFY(dock.cancelButton()->isEnabled());
    QVERIFY(!dock.evaluateButton()->isEnabled());
    dock.cancelButton()->click();
    QVERIFY(canceled.wait(30000));
    QVERIFY(finished.isEmpty());
    QVERIFY(!dock.isRunning());
    QCOMPARE(dock.model()->rowCount(), 0);
    QVERIFY(dock.evaluateButton()->isEnabled());
    QVERIFY(!dock.exportTo(QDir::temp().filePath(QStringLiteral("never.csv")))); // nothing to export
}

void TestStudioEvaluation::dockBadRunFails()
{
    // A trained run folder without checkpoint.pt: the greedy row is not added, the error names the folder.
    QTemporaryDir dir;
    EvaluationDock dock;
    dock.setCells(m_mesa);
    dock.runEdit()->setText(dir.path());
    QSignalSpy failed(&dock, &EvaluationDock::evaluationFailed);
    dock.evaluate();
    QVERIFY(failed.wait(30000));
    QVERIFY2(failed.first().first().toString().contains(dir.path()), qPrintable(failed.first().first().toString()));
    QCOMPARE(dock.model()->rowCount(), 0);
}

void TestStudioEvaluation::dockProjectRuns()
{
    // The project's runs are listed; choosing one fills the run folder and takes the run's own
    // start mode, N and L (the tiny run: random start, N = 3, L = 1, as its config.json says).
    QTemporaryDir dir;
    const CellTable cells = testing::hotspotGrid();
    const QString cellsPath = dir.filePath(QStringLiteral("cells.jsonl"));
    cells.writeJsonl(cellsPath);
    const QString runDir = dir.filePath(QStringLiteral("run"));
    Trainer(testing::tinySettings(cellsPath, runDir, 1)).run(nullptr);
    const QString missing = dir.filePath(QStringLiteral("gone"));

    EvaluationDock dock;
    dock.setCells(std::make_shared<const CellTable>(cells));
    dock.agentsSpin()->setValue(5);
    dock.losSpin()->setValue(3);
    dock.startCombo()->setCurrentIndex(dock.startCombo()->findData(QStringLiteral("best")));
    dock.setRuns({runDir, missing});
    QComboBox *runs = dock.projectRunsCombo();
    QCOMPARE(runs->count(), 3);
    QCOMPARE(runs->itemText(1), QStringLiteral("run · VDPPO N 3 L 1"));
    QCOMPARE(runs->itemText(2), QStringLiteral("gone")); // unreadable: listed by its name
    QCOMPARE(runs->currentIndex(), 0);
    Q_EMIT runs->activated(1);
    QCOMPARE(dock.runEdit()->text(), runDir);
    QCOMPARE(dock.agentsSpin()->value(), 3);
    QCOMPARE(dock.losSpin()->value(), 1);
    QCOMPARE(dock.startCombo()->currentData().toString(), QStringLiteral("random"));
    QCOMPARE(dock.settings().runDir, runDir);
    // Back to none: the greedy only. The list set again keeps the choice.
    runs->setCurrentIndex(1);
    dock.setRuns({runDir});
    QCOMPARE(runs->currentIndex(), 1);
    Q_EMIT runs->activated(0);
    QVERIFY(dock.runEdit()->text().isEmpty());
}

void TestStudioEvaluation::dockTrainedRun()
{
    // A tiny trained VDPPO run (N = 3, L = 1, TestLearnFixtures.h) beside the greedy: its row is
    // what TrainedPolicy + EvaluationRunner give directly (sampling, seed 1, 5 episodes).
    QTemporaryDir dir;
    const CellTable cells = testing::hotspotGrid();
    const QString cellsPath = dir.filePath(QStringLiteral("cells.jsonl"));
    cells.writeJsonl(cellsPath);
    const QString runDir = dir.filePath(QStringLiteral("run"));
    Trainer(testing::tinySettings(cellsPath, runDir, 1)).run(nullptr);
    QVERIFY(QFile::exists(Trainer::checkpointPath(runDir)));

    EvaluationDock dock;
    setUpTrainedDock(dock, cells, runDir);
    QVERIFY(runDock(dock, 3));
    const auto &rows = dock.model()->table().rows();
    QCOMPARE(rows.size(), size_t{2});
    QCOMPARE(rows[0].method, QStringLiteral("Greedy")); // greedy first, beside the learned row
    QCOMPARE(rows[1].method, QStringLiteral("VDPPO"));
    QCOMPARE(rows[1].losLabel, QStringLiteral("1"));
    QCOMPARE(rows[1].episodes, 5);

    const EvaluationResult direct = evaluateTrained(cells, runDir, QString());
    for (size_t k = 0; k < 4; ++k)
        QCOMPARE(rows[1].w[k], direct.coverage.psi[k].w);
    QCOMPARE(rows[1].entropy, direct.coverage.entropyPaper);

    // The table's values equal the JSON of `patrol evaluate` for the same seed (W and entropy as
    // printed: three and two decimals), for the greedy row and the trained one.
    auto cliJson = [&](const QString &policy, const QString &name) {
        const QString out = dir.filePath(name);
        const auto run = patrol::test::runPatrol({QStringLiteral("evaluate"), QStringLiteral("--cells"), cellsPath,
                                                  QStringLiteral("--policy"), policy, QStringLiteral("--agents"), QStringLiteral("3"),
                                                  QStringLiteral("--los"), QStringLiteral("1"), QStringLiteral("--init"), QStringLiteral("random"),
                                                  QStringLiteral("--episodes"), QStringLiteral("5"), QStringLiteral("--seed"), QStringLiteral("1"),
                                                  QStringLiteral("--json"), out});
        if (run.exitCode != 0)
            qWarning("%s", qPrintable(run.err));
        QFile f(out);
        return f.open(QIODevice::ReadOnly) ? QJsonDocument::fromJson(f.readAll()).object() : QJsonObject();
    };
    const QStringList psi{QStringLiteral("3"), QStringLiteral("5"), QStringLiteral("10"), QStringLiteral("20")};
    const QJsonObject cliGreedy = cliJson(QStringLiteral("greedy"), QStringLiteral("greedy.json"));
    const QJsonObject cliTrained = cliJson(runDir, QStringLiteral("trained.json"));
    QVERIFY(!cliGreedy.isEmpty() && !cliTrained.isEmpty());
    for (int k = 0; k < 4; ++k) {
        QCOMPARE(*rows[0].w[size_t(k)], cliGreedy.value(QStringLiteral("W")).toObject().value(psi[k]).toDouble());
        QCOMPARE(*rows[1].w[size_t(k)], cliTrained.value(QStringLiteral("W")).toObject().value(psi[k]).toDouble());
    }
    QCOMPARE(rows[0].entropy, cliGreedy.value(QStringLiteral("entropy")).toDouble());
    QCOMPARE(rows[1].entropy, cliTrained.value(QStringLiteral("entropy")).toDouble());

    // Another N than the run was trained with: refused, nothing added.
    QSignalSpy failed(&dock, &EvaluationDock::evaluationFailed);
    dock.agentsSpin()->setValue(4);
    dock.evaluate();
    QVERIFY(failed.wait(30000));
    QCOMPARE(dock.model()->rowCount(), 2);
}

void TestStudioEvaluation::dockBestCheckpoint()
{
    // "Best evaluation" reads the run's best.pt, not checkpoint.pt. To see which file was read,
    // best.pt is replaced here by the checkpoint of another, shorter run of the same scenario.
    QTemporaryDir dir;
    const CellTable cells = testing::hotspotGrid();
    const QString cellsPath = dir.filePath(QStringLiteral("cells.jsonl"));
    cells.writeJsonl(cellsPath);
    const QString shortRun = dir.filePath(QStringLiteral("short"));
    const QString runDir = dir.filePath(QStringLiteral("run"));
    Trainer(testing::tinySettings(cellsPath, shortRun, 1)).run(nullptr);
    Trainer(testing::tinySettings(cellsPath, runDir, 3)).run(nullptr);
    QVERIFY(QFile::remove(Trainer::bestCheckpointPath(runDir)));

    EvaluationDock dock;
    setUpTrainedDock(dock, cells, runDir);
    dock.bestCheckBox()->setChecked(true);
    QCOMPARE(dock.settings().bestCheckpoint, true);

    // No best.pt: refused, naming the folder.
    QSignalSpy failed(&dock, &EvaluationDock::evaluationFailed);
    dock.evaluate();
    QVERIFY(failed.wait(30000));
    QVERIFY2(failed.first().first().toString().contains(QStringLiteral("no best.pt")), qPrintable(failed.first().first().toString()));
    QCOMPARE(dock.model()->rowCount(), 0);

    QVERIFY(QFile::copy(Trainer::checkpointPath(shortRun), Trainer::bestCheckpointPath(runDir)));
    QVERIFY2(runDock(dock, 3), qPrintable(dock.lastError()));
    const auto &rows = dock.model()->table().rows();
    QCOMPARE(rows.size(), size_t{2});
    QCOMPARE(rows[1].method, QStringLiteral("VDPPO (best)"));

    const EvaluationResult best = evaluateTrained(cells, runDir, Trainer::bestCheckpointPath(runDir));
    const EvaluationResult latest = evaluateTrained(cells, runDir, QString());
    bool differs = false;
    for (size_t k = 0; k < 4; ++k) {
        QCOMPARE(rows[1].w[k], best.coverage.psi[k].w);
        differs = differs || best.coverage.psi[k].wRaw != latest.coverage.psi[k].wRaw;
    }
    QCOMPARE(rows[1].entropy, best.coverage.entropyPaper);
    QVERIFY2(differs || best.coverage.entropyPaper != latest.coverage.entropyPaper, "the two checkpoints play alike: the test shows nothing");
}

void TestStudioEvaluation::dockExport_data()
{
    QTest::addColumn<QString>("name");
    QTest::addColumn<int>("format");
    QTest::newRow("csv") << "table.csv" << int(ComparisonTable::Format::Csv);
    QTest::newRow("markdown") << "table.md" << int(ComparisonTable::Format::Markdown);
    QTest::newRow("latex") << "table.tex" << int(ComparisonTable::Format::Latex);
}

void TestStudioEvaluation::dockExport()
{
    QFETCH(QString, name);
    QFETCH(int, format);
    QVERIFY(m_dock && m_dock->model()->rowCount() == 3);
    QTemporaryDir dir;
    const QString path = dir.filePath(name);
    QVERIFY2(m_dock->exportTo(path), qPrintable(m_dock->lastError()));
    QFile file(path);
    QVERIFY(file.open(QIODevice::ReadOnly));
    const QString text = QString::fromUtf8(file.readAll());
    QCOMPARE(text, m_dock->model()->table().text(static_cast<ComparisonTable::Format>(format)));
    // The rows of expected.md in the file itself (the Markdown has the N = 10 W values in bold).
    if (format == int(ComparisonTable::Format::Markdown))
        QVERIFY2(text.contains(QStringLiteral("| Greedy | best | 5 | 0.667 | 0.400 | 0.200 | 0.115 | 0.00 |")), qPrintable(text));
    if (format == int(ComparisonTable::Format::Csv))
        QVERIFY2(text.contains(QStringLiteral("Greedy,Greedy,best,2,1,0.222,0.133,0.067,0.049,0.00")), qPrintable(text));
    // Another suffix is refused and writes nothing.
    const QString other = dir.filePath(QStringLiteral("table.txt"));
    QVERIFY(!m_dock->exportTo(other));
    QVERIFY(!m_dock->lastError().isEmpty());
    QVERIFY(!QFile::exists(other));
}

QTEST_MAIN(TestStudioEvaluation)
#include "TestStudioEvaluation.moc"
