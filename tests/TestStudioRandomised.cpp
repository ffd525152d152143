// The randomised planner in the studio, on the snapped Mesa grid with N = 5 from the best start:
// the Evaluation dock's row "Randomised planner (95 %)" equals the comparison row of an
// independent RandomisedPlanner::plan on the same request and keeps W ≥ target × bound; a start
// the planner cannot mix says why in the status without losing the other rows; the Replay dock
// replays the drawn episodes as recorded; the Audit dock audits the drawn shifts beside the greedy
// and its Trade-off tab plots each policy's (predictability, W_ψ) and the mix's curve at targets
// 0.8 to 1 as TradeOffPoint and RandomisedPlanner::tradeOff give them; at 1366×768 the docks
// still fit after both.

#include "MesaSample.h"
#include "TestStudioFixtures.h"
#include "audit/AuditMetrics.h"
#include "env/EvaluationRunner.h"
#include "env/PatrolGraph.h"
#include "eval/PolicyChoice.h"
#include "eval/EpisodeReplay.h"
#include "grid/GridBuilder.h"
#include "MapView.h"
#include "PatrolError.h"
#include "PdfReadBack.h"
#include "ReportWriter.h"
#include "plan/RandomisedPlanner.h"
#include "studio/AuditDock.h"
#include "studio/ComparisonTableModel.h"
#include "studio/StudioMain.h"
#include "studio/StudyDock.h"
#include "studio/EvaluationDock.h"
#include "studio/ReplayDock.h"
#include "TestPaths.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QScrollBar>
#include <QSignalSpy>
#include <QSpinBox>
#include <QScrollArea>
#include <QTabWidget>
#include <QTest>
#include <QTranslator>

#include "studio/QCustomPlotSupport.h"

#include <gdal_priv.h>

#include <cmath>

using namespace patrol;
using namespace patrol::studio;
using patrol::test::pdfLayoutText;
using patrol::test::pdfPages;

namespace {

// A small pool, stopped by its counts and never by the clock: the same pool on every call.
RandomisedPlanConfig testRandomisedConfig()
{
    RandomisedPlanConfig config;
    config.pool = 24;
    config.searchIterations = 60;
    config.poolSeconds = 600.0;
    return config;
}

constexpr int kEpisodes = 20;

// What the dock runs for N = 5, the best start, S = 20, seed 1 at the spin box's target.
RandomisedPlanRequest testRequest(double target)
{
    RandomisedPlanRequest request;
    request.scenario.agents = 5;
    request.scenario.start = StartMode::Best;
    request.scenario.lineOfSight = 3; // the dock's L (the planner does not look)
    request.config = testRandomisedConfig();
    request.config.target = target;
    request.episodes = kEpisodes;
    request.seed = 1;
    return request;
}

} // namespace

class TestStudioRandomised : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void initTestCase();
    void dockRowMatchesPlanner_data();
    void dockRowMatchesPlanner();
    void rowKeepsTheTarget();
    void randomStartGivesARowOrSaysWhy();
    void cancelStopsThePlanner();
    void replayShowsDrawnEpisodes();
    void auditTradeOffPoints_data();
    void auditTradeOffPoints();
    void reportHasTradeOff();
    void studyHasRandomisedCurve_data();
    void studyHasRandomisedCurve();
    void windowAtLaptopSize_data();
    void windowAtLaptopSize();

private:
    // The Audit dock after one press with the randomised planner (N = 5, best start, S = 20, no feedback).
    // studioPool: the dock's own pool (500 plans, 20 s) instead of the small test pool.
    static void setUpAudit(AuditDock &dock, int agents = 5, bool studioPool = false);
    std::unique_ptr<AuditDock> m_audit;
    // Greedy, mix (TradeOffPoint::of), deterministic plan and the mix at 0.8, 0.9, 0.95, 1.
    std::vector<TradeOffPoint> independentTradeOff() const;
    std::shared_ptr<const GridBuildResult> m_result;
    std::shared_ptr<const PatrolGraph> m_graph;
    std::unique_ptr<EvaluationDock> m_dock; // after one press: greedy and randomised planner
    std::shared_ptr<const RandomisedPlanReport> m_ready; // what randomisedReady carried
    RandomisedPlanReport m_direct;          // RandomisedPlanner::plan on the same request
};

void TestStudioRandomised::initTestCase()
{
    GDALAllRegister();
    if (!QFile::exists(TestPaths::sampleData(u"/mesa/streets.shp")))
        QFAIL("sample data missing: run scripts/setup.sh");
    m_result = std::make_shared<const GridBuildResult>(GridBuilder::build(patrol::test::mesaSampleRequest()));
    QCOMPARE(m_result->cells.zoneNodeCount(), 308);
    m_graph = std::make_shared<const PatrolGraph>(m_result->cells);

    m_dock = std::make_unique<EvaluationDock>();
    m_dock->setCells(std::make_shared<const CellTable>(m_result->cells), m_graph);
    m_dock->setRandomisedConfig(testRandomisedConfig());
    m_dock->startCombo()->setCurrentIndex(m_dock->startCombo()->findData(QStringLiteral("best")));
    m_dock->agentsSpin()->setValue(5);
    m_dock->episodesSpin()->setValue(kEpisodes);
    m_dock->runEdit()->clear();
    QCOMPARE(m_dock->targetSpin()->value(), 0.95);
    QVERIFY(!m_dock->targetSpin()->isEnabled()); // until the planner is chosen
    m_dock->randomisedCheckBox()->setChecked(true);
    QVERIFY(m_dock->targetSpin()->isEnabled());
    QSignalSpy finished(m_dock.get(), &EvaluationDock::evaluationFinished);
    QSignalSpy ready(m_dock.get(), &EvaluationDock::randomisedReady);
    QSignalSpy progress(m_dock.get(), &EvaluationDock::progressChanged);
    m_dock->evaluateButton()->click();
    QVERIFY(m_dock->isRunning());
    QVERIFY(!m_dock->randomisedCheckBox()->isEnabled());
    QVERIFY(finished.wait(300000));
    QCOMPARE(ready.count(), 1);
    m_ready = ready.front().front().value<std::shared_ptr<const RandomisedPlanReport>>();
    QVERIFY(m_ready);
    QCOMPARE(m_ready, m_dock->randomisedReport());
    QVERIFY(!progress.isEmpty());
    QCOMPARE(progress.last().first().toDouble(), 100.0);

    m_direct = RandomisedPlanner::plan(*m_graph, testRequest(0.95));
    QVERIFY(!m_direct.poolTimeLimited());
}

void TestStudioRandomised::dockRowMatchesPlanner_data()
{
    QTest::addColumn<int>("column"); // the table's 0..4: W3, W5, W10, W20, Entropy
    for (int c = 0; c < ComparisonTable::kColumns; ++c)
        QTest::newRow(qPrintable(ComparisonTable::columnName(c))) << c;
}

void TestStudioRandomised::dockRowMatchesPlanner()
{
    QFETCH(int, column);
    // The greedy (its one run from the best start) and the mix.
    const ComparisonTableModel *model = m_dock->model();
    QCOMPARE(model->rowCount(), 2);
    int row = -1;
    for (int r = 0; r < model->rowCount(); ++r)
        if (model->data(model->index(r, ComparisonTableModel::MethodColumn)).toString() == QLatin1String("Randomised planner (95 %)"))
            row = r;
    QVERIFY(row >= 0);
    const ComparisonRow &shown = model->table().rows()[static_cast<size_t>(row)];
    QCOMPARE(shown.episodes, kEpisodes);
    QCOMPARE(shown.agents, 5);
    QCOMPARE(shown.init, QStringLiteral("best"));
    // The independent plan's drawn episodes, counted as the comparison table counts any policy.
    const ComparisonRow expected = ComparisonRow::fromEvaluation(QStringLiteral("any"), QStringLiteral("Mix"), m_direct.evaluation);
    QCOMPARE(ComparisonTable::printedValue(shown, column), ComparisonTable::printedValue(expected, column));
    if (column < 4)
        QCOMPARE(shown.w[static_cast<size_t>(column)], expected.w[static_cast<size_t>(column)]);
    else
        QCOMPARE(shown.entropy, expected.entropy);
    const auto printed = ComparisonTable::printedValue(expected, column);
    QVERIFY(printed);
    QCOMPARE(model->data(model->index(row, ComparisonTableModel::W3Column + column)).toString(),
             QString::number(*printed, 'f', column == 4 ? 2 : 3));
    // The same episodes: every drawn route alike.
    QCOMPARE(m_ready->evaluation.runs.size(), m_direct.evaluation.runs.size());
    for (size_t k = 0; k < m_direct.evaluation.runs.size(); ++k)
        QCOMPARE(m_ready->evaluation.runs[k].routes, m_direct.evaluation.runs[k].routes);
}

void TestStudioRandomised::rowKeepsTheTarget()
{
    // Every ψ's W of the row (over its 20 drawn episodes) is at least 0.95 × the deterministic
    // planner's bound, as the mix promises in expectation.
    const auto &rows = m_dock->model()->table().rows();
    const auto it = std::find_if(rows.begin(), rows.end(), [](const ComparisonRow &r) { return r.losLabel == QLatin1String("Mix"); });
    QVERIFY(it != rows.end());
    const std::vector<int> &psi = m_direct.request.config.psi;
    QCOMPARE(m_direct.boundW.size(), psi.size());
    for (size_t j = 0; j < psi.size(); ++j) {
        const auto k = std::find(CoverageMetrics::kPsi.begin(), CoverageMetrics::kPsi.end(), psi[j]) - CoverageMetrics::kPsi.begin();
        QVERIFY(it->w[static_cast<size_t>(k)]);
        const PsiCoverage *raw = m_ready->evaluation.coverage.find(psi[j]);
        QVERIFY(raw && raw->wRaw);
        QVERIFY2(*raw->wRaw >= 0.95 * m_direct.boundW[j] - 1e-12,
                 qPrintable(QStringLiteral("psi %1: W %2, bound %3").arg(psi[j]).arg(*raw->wRaw).arg(m_direct.boundW[j])));
        QVERIFY(*it->w[static_cast<size_t>(k)] >= CoverageMetrics::roundTo(0.95 * m_direct.boundW[j], 3) - 1e-12);
    }
}

void TestStudioRandomised::randomStartGivesARowOrSaysWhy()
{
    EvaluationDock dock;
    dock.setCells(std::make_shared<const CellTable>(m_result->cells), m_graph);
    dock.setRandomisedConfig(testRandomisedConfig());
    dock.startCombo()->setCurrentIndex(dock.startCombo()->findData(QStringLiteral("random")));
    dock.agentsSpin()->setValue(5);
    dock.episodesSpin()->setValue(3);
    dock.randomisedCheckBox()->setChecked(true);
    QSignalSpy finished(&dock, &EvaluationDock::evaluationFinished);
    QSignalSpy ready(&dock, &EvaluationDock::randomisedReady);
    dock.evaluate();
    QVERIFY(finished.wait(300000));
    RandomisedPlanRequest request = testRequest(0.95);
    request.scenario.start = StartMode::Random;
    request.episodes = 3;
    QString why;
    try {
        RandomisedPlanner::plan(*m_graph, request);
    } catch (const PatrolError &e) {
        why = e.message();
    }
    if (why.isEmpty()) { // the planner mixes random starts: a row like any other
        QCOMPARE(ready.count(), 1);
        QCOMPARE(dock.model()->rowCount(), 2);
        return;
    }
    // The greedy's row still counts; the status says why the mix is missing.
    QCOMPARE(ready.count(), 0);
    QCOMPARE(dock.model()->rowCount(), 1);
    QCOMPARE(dock.model()->table().rows().front().method, QStringLiteral("Greedy"));
    QVERIFY2(dock.statusLabel()->text().contains(why), qPrintable(dock.statusLabel()->text()));
}

void TestStudioRandomised::cancelStopsThePlanner()
{
    // A pool that would take minutes: Cancel reaches the planner through its Feedback.
    EvaluationDock dock;
    dock.setCells(std::make_shared<const CellTable>(m_result->cells), m_graph);
    RandomisedPlanConfig config = testRandomisedConfig();
    config.pool = 100000;
    dock.setRandomisedConfig(config);
    dock.startCombo()->setCurrentIndex(dock.startCombo()->findData(QStringLiteral("best")));
    dock.agentsSpin()->setValue(5);
    dock.episodesSpin()->setValue(kEpisodes);
    dock.randomisedCheckBox()->setChecked(true);
    QSignalSpy canceled(&dock, &EvaluationDock::evaluationCanceled);
    QSignalSpy finished(&dock, &EvaluationDock::evaluationFinished);
    QSignalSpy progress(&dock, &EvaluationDock::progressChanged);
    dock.evaluate();
    QVERIFY(dock.isRunning());
    // Past the greedy's half of the progress: into the pool.
    while (progress.isEmpty() || progress.last().first().toDouble() <= 50.0)
        QVERIFY(progress.wait(120000));
    dock.cancelButton()->click();
    QVERIFY(canceled.wait(30000));
    QVERIFY(finished.isEmpty());
    QCOMPARE(dock.model()->rowCount(), 0);
    QVERIFY(!dock.randomisedReport());
}

void TestStudioRandomised::replayShowsDrawnEpisodes()
{
    MapView view;
    view.resize(700, 560);
    view.setResult(m_result);
    ReplayDock dock;
    dock.setMapView(&view);
    dock.setResult(m_result, m_graph);
    QVERIFY(!dock.hasRandomised());
    connect(m_dock.get(), &EvaluationDock::randomisedReady, &dock, &ReplayDock::setRandomised);
    dock.setRandomised(m_ready);
    QVERIFY(dock.hasRandomised());
    const int index = dock.sourceCombo()->findText(QStringLiteral("Randomised planner (95 %)"));
    QVERIFY(index > 0);
    dock.sourceCombo()->setCurrentIndex(index);
    QVERIFY(dock.source().randomised);
    QCOMPARE(dock.episodeSpin()->maximum(), kEpisodes - 1);

    // Two episodes that drew different plans: the first whose routes differ from episode 0's.
    const std::vector<EpisodeRun> &runs = m_direct.evaluation.runs;
    size_t other = 1;
    while (other < runs.size() && runs[other].routes == runs[0].routes)
        ++other;
    QVERIFY2(other < runs.size(), "every episode drew the same plan");
    for (const size_t k : {size_t{0}, other}) {
        dock.episodeSpin()->setValue(static_cast<int>(k));
        QSignalSpy shown(&dock, &ReplayDock::episodeShown);
        dock.showButton()->click();
        QVERIFY(shown.count() == 1 || shown.wait(10000));
        QVERIFY(dock.replay());
        const EpisodeReplay &r = *dock.replay();
        const EpisodeRun &run = runs[k];
        QCOMPARE(r.agents(), 5);
        const int steps = m_direct.request.scenario.steps;
        const bool startFirst = static_cast<int>(run.routes.front().size()) == steps + 1;
        for (int i = 0; i < 5; ++i) {
            const std::vector<int> &route = run.routes[static_cast<size_t>(i)];
            QCOMPARE(r.node(0, i), run.starts[static_cast<size_t>(i)]);
            for (int t = 1; t <= steps; ++t)
                QCOMPARE(r.node(t, i), route[static_cast<size_t>(startFirst ? t : t - 1)]);
        }
    }
    // Past the drawn episodes: the spin box stops at S − 1.
    dock.episodeSpin()->setValue(kEpisodes + 5);
    QCOMPARE(dock.episodeSpin()->value(), kEpisodes - 1);
}

void TestStudioRandomised::setUpAudit(AuditDock &dock, int agents, bool studioPool)
{
    if (!studioPool)
        dock.setRandomisedConfig(testRandomisedConfig());
    dock.startCombo()->setCurrentIndex(dock.startCombo()->findData(int(StartMode::Best)));
    dock.agentsSpin()->setValue(agents);
    dock.episodesSpin()->setValue(kEpisodes);
    dock.roundsSpin()->setValue(0);
    QVERIFY(!dock.targetSpin()->isEnabled());
    dock.randomisedCheckBox()->setChecked(true);
    QVERIFY(dock.targetSpin()->isEnabled());
    QCOMPARE(dock.targetSpin()->value(), 0.95);
    QSignalSpy finished(&dock, &AuditDock::auditFinished);
    QSignalSpy failed(&dock, &AuditDock::auditFailed);
    dock.auditButton()->click();
    QVERIFY(dock.isRunning());
    QVERIFY(finished.wait(300000));
    QVERIFY(failed.isEmpty());
}

std::vector<TradeOffPoint> TestStudioRandomised::independentTradeOff() const
{
    // The greedy's one run from the best start and the drawn shifts of the dock's request (m_direct),
    // then RandomisedPlanner::tradeOff on m_direct's pool.
    ScenarioConfig scenario;
    scenario.agents = 5;
    scenario.start = StartMode::Best;
    const PolicyChoice greedy = PolicyChoice::greedy(scenario);
    const EvaluationResult greedyRuns = EvaluationRunner::run(*m_graph, greedy.evaluationRequest(1, kEpisodes), *greedy.policy);
    const EvaluationResult &drawn = m_direct.evaluation;
    std::vector<TradeOffPoint> points{
        TradeOffPoint::of(*m_graph, greedyRuns.runs, greedyRuns.scenario, greedyRuns.routes, greedyRuns.deterministicSingleRun, QStringLiteral("greedy")),
        TradeOffPoint::of(*m_graph, drawn.runs, drawn.scenario, drawn.routes, drawn.deterministicSingleRun, QStringLiteral("mix")),
    };
    const std::vector<TradeOffPoint> curve = RandomisedPlanner::tradeOff(*m_graph, m_direct, {0.8, 0.9, 0.95, 1.0});
    if (curve.size() != 5) // the deterministic plan, then one mix per target
        return {};
    points.insert(points.end(), curve.begin(), curve.end());
    return points;
}

void TestStudioRandomised::auditTradeOffPoints_data()
{
    QTest::addColumn<int>("psiIndex");
    for (size_t k = 0; k < CoverageMetrics::kPsi.size(); ++k)
        QTest::newRow(qPrintable(QStringLiteral("W%1").arg(CoverageMetrics::kPsi[k]))) << static_cast<int>(k);
}

void TestStudioRandomised::auditTradeOffPoints()
{
    QFETCH(int, psiIndex);
    if (!m_audit) {
        m_audit = std::make_unique<AuditDock>();
        m_audit->setCells(std::make_shared<const CellTable>(m_result->cells), m_graph);
        setUpAudit(*m_audit);
        if (QTest::currentTestFailed())
            return;
    }
    AuditDock &dock = *m_audit;
    // The greedy and the mix, one column each.
    QCOMPARE(dock.audits().size(), size_t{2});
    QCOMPARE(dock.audits()[1].name, QStringLiteral("Randomised planner (95 %)"));
    QVERIFY(dock.skipped().isEmpty());

    const EvaluationResult &drawn = m_direct.evaluation;
    const PolicyAudit mixAudit = AuditMetrics::compute(*m_graph, drawn.runs, drawn.scenario, drawn.routes, drawn.deterministicSingleRun, QStringLiteral("mix"));
    QCOMPARE(dock.audits()[1].positionalPredictability, mixAudit.positionalPredictability);
    QCOMPARE(dock.audits()[1].episodes, kEpisodes);
    QCOMPARE(dock.audits()[1].gini, mixAudit.gini);
    const std::vector<TradeOffPoint> all = independentTradeOff();
    const std::vector<TradeOffPoint> policies(all.begin(), all.begin() + 2);
    const std::vector<TradeOffPoint> curve(all.begin() + 2, all.end());
    const std::vector<double> targets{0.8, 0.9, 0.95, 1.0};
    QCOMPARE(policies[0].predictability, 1.0); // the greedy from the best start: one fixed plan

    dock.tradeOffPsiCombo()->setCurrentIndex(psiIndex);
    QCustomPlot *plot = dock.tradeOffPlot();
    QCOMPARE(plot->yAxis->label(), QStringLiteral("Coverage W%1").arg(CoverageMetrics::kPsi[static_cast<size_t>(psiIndex)]));
    QCOMPARE(plot->xAxis->label(), QStringLiteral("Positional predictability (1 = fully predictable)"));
    // Graphs: the greedy, the mix audited, the deterministic plan, the curve of the targets.
    QCOMPARE(plot->graphCount(), 4);
    const auto point = [plot](int graph, int index) {
        const auto it = plot->graph(graph)->data()->at(index);
        return std::pair{it->key, it->value};
    };
    const size_t k = static_cast<size_t>(psiIndex);
    for (int g = 0; g < 2; ++g) {
        const TradeOffPoint &p = policies[static_cast<size_t>(g)];
        QVERIFY(p.w[k]);
        QCOMPARE(plot->graph(g)->dataCount(), 1);
        QCOMPARE(point(g, 0), std::pair(p.predictability, *p.w[k]));
        QCOMPARE(plot->graph(g)->lineStyle(), QCPGraph::lsNone);
    }
    QCOMPARE(plot->graph(0)->name(), QStringLiteral("Greedy, best start"));
    QCOMPARE(plot->graph(2)->dataCount(), 1);
    QCOMPARE(point(2, 0), std::pair(curve[0].predictability, *curve[0].w[k]));
    QCOMPARE(plot->graph(3)->dataCount(), 4);
    QCOMPARE(plot->graph(3)->lineStyle(), QCPGraph::lsLine);
    for (int t = 0; t < 4; ++t) {
        const TradeOffPoint &p = curve[static_cast<size_t>(t + 1)];
        QCOMPARE(p.target, std::optional<double>(targets[static_cast<size_t>(t)]));
        QCOMPARE(point(3, t), std::pair(p.predictability, *p.w[k]));
    }
    // The legend sits below the axes, never over a point.
    QVERIFY(plot->legend->visible());
    QVERIFY(plot->legend->layout() == plot->plotLayout());
}

void TestStudioRandomised::reportHasTradeOff()
{
    QVERIFY(m_audit); // auditTradeOffPoints ran
    const std::vector<TradeOffPoint> expected = independentTradeOff();
    QCOMPARE(expected.size(), size_t{7});
    const std::vector<TradeOffPoint> points = m_audit->reportTradeOff();
    QCOMPARE(points.size(), expected.size());
    ReportContent content;
    content.title = QStringLiteral("Trade-off report");
    content.table.addRow(ComparisonRow{});
    content.audits = m_audit->audits();
    content.tradeOff = points;
    const QString html = ReportWriter(content, MapRenderer()).html(QStringLiteral("files"));
    QVERIFY(html.contains(QStringLiteral("<h2 id=\"trade-off\">Trade-off: coverage against predictability</h2>")));
    const qsizetype table = html.indexOf(QStringLiteral("<table id=\"trade-off-table\">"));
    QVERIFY(table > 0);
    const QString section = html.mid(table, html.indexOf(QStringLiteral("</table>"), table) - table);
    QVERIFY(html.contains(QStringLiteral("files/trade-off.svg")));
    // Each row's numbers, printed from the independent points: W to 3 decimals, the target to 2.
    const QStringList names{QStringLiteral("Greedy, best start"), QStringLiteral("Randomised planner (95 %)"), QStringLiteral("Deterministic plan"),
                            QStringLiteral("Randomised planner"), QStringLiteral("Randomised planner"), QStringLiteral("Randomised planner"),
                            QStringLiteral("Randomised planner")};
    QStringList pdfLines;
    for (size_t r = 0; r < expected.size(); ++r) {
        const TradeOffPoint &p = expected[r];
        const QString target = p.target ? QString::number(*p.target, 'f', 2) : QStringLiteral("–");
        QString row = QStringLiteral("<tr><td>%1</td><td class=\"num\">%2</td>").arg(names[static_cast<int>(r)], target);
        QString line = names[static_cast<int>(r)] + QLatin1Char(' ') + target;
        for (const auto &w : p.w) {
            QVERIFY(w);
            row += QStringLiteral("<td class=\"num\">%1</td>").arg(QString::number(*w, 'f', 3));
            line += QLatin1Char(' ') + QString::number(*w, 'f', 3);
        }
        row += QStringLiteral("<td class=\"num\">%1</td></tr>").arg(QString::number(p.predictability, 'f', 3));
        line += QLatin1Char(' ') + QString::number(p.predictability, 'f', 3);
        QVERIFY2(section.contains(row), qPrintable(row + QStringLiteral("\nin\n") + section));
        pdfLines << line;
    }
    QVERIFY(!ReportWriter::tradeOffSvg(points).isEmpty());
    // The PDF paints the same table (its own painter code): read back with pdftotext -layout.
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString pdf = dir.filePath(QStringLiteral("trade-off.pdf"));
    const ReportWriter writer(content, MapRenderer());
    writer.writePdf(pdf);
    const QString text = pdfLayoutText(pdf);
    QVERIFY(text.contains(QStringLiteral("Trade-off: coverage against predictability")));
    for (const QString &line : pdfLines)
        QVERIFY2(text.contains(line), qPrintable(line + QStringLiteral("\nin\n") + text.mid(text.indexOf(QStringLiteral("Trade-off")), 1500)));
    // One page more than the audit alone, and none of it without the randomised planner.
    QCOMPARE(pdfPages(pdf), writer.pageCount());
    ReportContent without = content;
    without.tradeOff.clear();
    QCOMPARE(ReportWriter::pageCount(content, false), ReportWriter::pageCount(without, false) + 1);
    QVERIFY(!ReportWriter(without, MapRenderer()).html(QStringLiteral("files")).contains(QStringLiteral("trade-off")));
    writer.writeHtml(dir.filePath(QStringLiteral("report.html")));
    QVERIFY(QFile::exists(dir.filePath(QStringLiteral("report_files/trade-off.svg"))));
}

void TestStudioRandomised::studyHasRandomisedCurve_data()
{
    QTest::addColumn<int>("start");
    QTest::addColumn<int>("maxAgents");
    QTest::addColumn<int>("episodes");
    // From random starts every episode has a pool of its own: fewer points and episodes.
    QTest::newRow("best start") << int(StartMode::Best) << 6 << 5;
    QTest::newRow("random start") << int(StartMode::Random) << 5 << 2;
}

void TestStudioRandomised::studyHasRandomisedCurve()
{
    QFETCH(int, start);
    QFETCH(int, maxAgents);
    QFETCH(int, episodes);
    // N = 4..maxAgents: the Patrol Count dock's curve of the randomised planner is, at each N,
    // the W of RandomisedPlanner::plan on the same request.
    StudyDock dock;
    dock.setCells(std::make_shared<const CellTable>(m_result->cells), m_graph);
    dock.setRandomisedConfig(testRandomisedConfig());
    dock.minBox()->setValue(4);
    dock.maxBox()->setValue(maxAgents);
    dock.startBox()->setCurrentIndex(dock.startBox()->findData(start));
    dock.episodesBox()->setValue(episodes);
    QVERIFY(!dock.targetSpin()->isEnabled());
    dock.randomisedCheckBox()->setChecked(true);
    QVERIFY(dock.targetSpin()->isEnabled());
    dock.targetSpin()->setValue(0.9);
    QSignalSpy finished(&dock, &StudyDock::studyFinished);
    QVERIFY(dock.runStudy());
    QVERIFY(finished.wait(300000));
    const PatrolCountStudyResult &result = dock.result();
    QCOMPARE(result.curves.size(), size_t{2}); // the greedy, then the mix
    const StudyCurve &curve = result.curves[1];
    QCOMPARE(curve.method, QStringLiteral("Randomised planner (90 %)"));

    RandomisedPlanRequest request = testRequest(0.9);
    request.scenario.start = static_cast<StartMode>(start);
    request.scenario.lineOfSight = ScenarioConfig().lineOfSight; // the study's scenario keeps the default L
    request.episodes = episodes;
    QString why;
    std::vector<RandomisedPlanReport> direct;
    for (int n = 4; n <= maxAgents; ++n) {
        request.scenario.agents = n;
        try {
            direct.push_back(RandomisedPlanner::plan(*m_graph, request));
        } catch (const PatrolError &e) {
            why = e.message();
        }
    }
    if (!why.isEmpty()) {
        // A start the planner cannot mix: no curve points, and the dock says why.
        QVERIFY(curve.points.empty());
        QVERIFY2(dock.kneeLabel()->text().contains(why), qPrintable(dock.kneeLabel()->text()));
        return;
    }
    const size_t points = static_cast<size_t>(maxAgents - 3);
    QCOMPARE(curve.points.size(), points);
    for (size_t i = 0; i < points; ++i) {
        const StudyPoint &p = curve.points[i];
        QCOMPARE(p.agents, static_cast<int>(i) + 4);
        QCOMPARE(p.episodes, episodes);
        for (size_t k = 0; k < CoverageMetrics::kPsi.size(); ++k) {
            const PsiCoverage *c = direct[i].evaluation.coverage.find(CoverageMetrics::kPsi[k]);
            QVERIFY(c);
            QCOMPARE(p.wRaw[k], c->wRaw);
            // The plotted curve: the rounded W at x = N.
            QCPGraph *graph = dock.curveGraph(1, static_cast<int>(k));
            QVERIFY(graph);
            QCOMPARE(graph->dataCount(), static_cast<int>(points));
            QCOMPARE(graph->data()->at(static_cast<int>(i))->key, double(p.agents));
            QCOMPARE(graph->data()->at(static_cast<int>(i))->value, *c->w);
        }
        QCOMPARE(p.entropy, direct[i].evaluation.coverage.entropyPaper);
    }
    QVERIFY(dock.kneeLabel()->text().contains(QStringLiteral("Randomised planner (90 %): N = 4: W3 ")));
}

void TestStudioRandomised::windowAtLaptopSize_data()
{
    QTest::addColumn<QString>("language");
    QTest::newRow("en") << QStringLiteral("en");
    QTest::newRow("es") << QStringLiteral("es"); // the longer labels
}

void TestStudioRandomised::windowAtLaptopSize()
{
    // The window at 1366×768: after an evaluation and an audit with the randomised planner the
    // Evaluation and Audit docks' contents still fit their width (no horizontal scroll bar), and
    // the mix reaches the Replay dock. With PATROL_SCREENSHOT_DIR set it saves there
    // screenshot-randomised[-es].png (the Evaluation dock's row) and screenshot-tradeoff[-es].png.
    QFETCH(QString, language);
    QTranslator translator;
    if (language != QLatin1String("en"))
        QVERIFY(installStudioTranslation(translator, language));
    QTemporaryDir project;
    const QString path = patrol::studio::testing::writeProject(project);
    const std::shared_ptr<const GridBuildResult> mesa = m_result;
    std::unique_ptr<MainWindow> window(patrol::studio::testing::newTestWindow([mesa](const GridRequest &, Feedback *) { return *mesa; }));
    window->resize(1366, 768);
    QVERIFY(QTest::qWaitForWindowExposed(window.get()));
    QSignalSpy shown(window.get(), &MainWindow::gridShown);
    QVERIFY(window->session()->openProject(path));
    QVERIFY(shown.wait(60000));
    const QString dir = qEnvironmentVariable("PATROL_SCREENSHOT_DIR");
    const QString suffix = language == QLatin1String("en") ? QString() : QStringLiteral("-") + language;
    const auto fits = [](QDockWidget *dock) {
        QTest::qWait(50); // the layout's deferred relayout
        auto *scroll = qobject_cast<QScrollArea *>(dock->widget());
        if (!scroll || !scroll->widget())
            return QStringLiteral("%1: no scroll area").arg(dock->objectName());
        const int needed = scroll->widget()->minimumSizeHint().width();
        const int room = scroll->viewport()->width() - (scroll->verticalScrollBar()->isVisible() ? 0 : scroll->verticalScrollBar()->sizeHint().width());
        return needed > room ? QStringLiteral("%1 needs %2 px, has %3").arg(dock->objectName()).arg(needed).arg(room) : QString();
    };

    EvaluationDock *evaluation = window->evaluationDock();
    evaluation->raise();
    evaluation->setRandomisedConfig(testRandomisedConfig());
    evaluation->startCombo()->setCurrentIndex(evaluation->startCombo()->findData(QStringLiteral("best")));
    evaluation->agentsSpin()->setValue(5);
    evaluation->episodesSpin()->setValue(kEpisodes);
    evaluation->randomisedCheckBox()->setChecked(true);
    QSignalSpy finished(evaluation, &EvaluationDock::evaluationFinished);
    evaluation->evaluate();
    QVERIFY(finished.wait(300000));
    QVERIFY(window->replayDock()->hasRandomised());
    QCOMPARE(evaluation->model()->rowCount(), 2);
    QString tooWide = fits(evaluation);
    QVERIFY2(tooWide.isEmpty(), qPrintable(tooWide));
    if (!dir.isEmpty()) {
        // Wide enough for every column of the table, as a user drags the dock open.
        window->resizeDocks({evaluation}, {700}, Qt::Horizontal);
        QTest::qWait(300); // the queued replot of the chart
        QVERIFY(window->grab().save(QStringLiteral("%1/screenshot-randomised%2.png").arg(dir, suffix)));
    }

    AuditDock *audit = window->auditDock();
    audit->raise();
    // The screenshot with the studio's own pool: slower, but the curve of docs/randomised-planner.md.
    setUpAudit(*audit, 2, !dir.isEmpty()); // two patrols cannot cover every hot spot: the mix trades coverage for unpredictability
    if (QTest::currentTestFailed())
        return;
    audit->tabs()->setCurrentIndex(3);
    QCOMPARE(audit->tabs()->tabText(3), language == QLatin1String("en") ? QStringLiteral("Trade-off") : audit->tabs()->tabText(3));
    tooWide = fits(audit);
    QVERIFY2(tooWide.isEmpty(), qPrintable(tooWide));
    if (!dir.isEmpty()) {
        // The picture on a larger screen: at 768 px the tab gets only its minimum height.
        window->resize(1920, 1080);
        QTest::qWait(300);
        QVERIFY(window->grab().save(QStringLiteral("%1/screenshot-tradeoff%2.png").arg(dir, suffix)));
    }
    QCoreApplication::removeTranslator(&translator);
}

QTEST_MAIN(TestStudioRandomised)
#include "TestStudioRandomised.moc"
