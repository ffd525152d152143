// The planner in the studio, on the snapped Mesa grid: the Evaluation dock's Planner and Upper
// bound rows equal PatrolPlanner::plan on the same request, each policy's share is its W over the
// bound's W (from the best start with N = 5 every Top_ψ cell can be reached, so the bound is 1 and
// the greedy's share is its own W of tests/data/mesa-reference/expected.md), the planning can be
// cancelled, the Replay dock replays the plan's walks node by node and the report has the
// "How close to the best possible" section.

#include "MesaSample.h"
#include "env/EvaluationRunner.h"
#include "env/PatrolGraph.h"
#include "eval/EpisodeReplay.h"
#include "grid/GridBuilder.h"
#include "MapRenderer.h"
#include "MapView.h"
#include "plan/PatrolPlanner.h"
#include "ReportWriter.h"
#include "studio/BoundTableModel.h"
#include "studio/ComparisonTableModel.h"
#include "studio/EvaluationDock.h"
#include "studio/ReplayDock.h"
#include "PdfReadBack.h"
#include "TestPaths.h"
#include "TestStudioFixtures.h"

#include <QAbstractItemModelTester>
#include <QCheckBox>
#include <QComboBox>
#include <QFile>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTableView>
#include <QTemporaryDir>
#include <QTest>

#include <gdal_priv.h>

#include <cmath>

using namespace patrol;
using namespace patrol::studio;

namespace {

double round3(double v)
{
    return std::round(v * 1000.0) / 1000.0;
}

// Fast and deterministic: stopped by its iteration counts, never by the clock.
PlanConfig testPlanConfig()
{
    PlanConfig config;
    config.seconds = 600.0;
    config.searchIterations = 200;
    config.boundIterations = 50;
    return config;
}

using patrol::test::pdfLayoutText;
using patrol::test::pdfPages;

} // namespace

class TestStudioPlanner : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void initTestCase();
    void dockRowsMatchPlanner();
    void shareIsPolicyOverBound_data();
    void shareIsPolicyOverBound();
    void dockCancel();
    void replayShowsPlanWalks();
    void reportHasBestPossibleSection();
    void windowOffersThePlanToTheReplay();

private:
    std::shared_ptr<const GridBuildResult> m_result;
    std::shared_ptr<const PatrolGraph> m_graph;
    // The dock after one press (greedy and planner, N = 5, best start).
    std::unique_ptr<EvaluationDock> m_dock;
};

void TestStudioPlanner::initTestCase()
{
    GDALAllRegister();
    if (!QFile::exists(TestPaths::sampleData(u"/mesa/streets.shp")))
        QFAIL("sample data missing: run scripts/setup.sh");
    GridRequest request = patrol::test::mesaSampleRequest();
    m_result = std::make_shared<const GridBuildResult>(GridBuilder::build(request));
    QCOMPARE(m_result->cells.zoneNodeCount(), 308);
    m_graph = std::make_shared<const PatrolGraph>(m_result->cells);

    m_dock = std::make_unique<EvaluationDock>();
    m_dock->setCells(std::make_shared<const CellTable>(m_result->cells), m_graph);
    m_dock->setPlanConfig(testPlanConfig());
    m_dock->startCombo()->setCurrentIndex(m_dock->startCombo()->findData(QStringLiteral("best")));
    m_dock->agentsSpin()->setValue(5);
    m_dock->plannerCheckBox()->setChecked(true);
    QAbstractItemModelTester tester(m_dock->boundModel(), QAbstractItemModelTester::FailureReportingMode::QtTest);
    QSignalSpy finished(m_dock.get(), &EvaluationDock::evaluationFinished);
    QSignalSpy plansReady(m_dock.get(), &EvaluationDock::plansReady);
    QSignalSpy progress(m_dock.get(), &EvaluationDock::progressChanged);
    m_dock->evaluateButton()->click();
    QVERIFY(m_dock->isRunning());
    QVERIFY(finished.wait(300000));
    QCOMPARE(plansReady.count(), 1);
    // One plan per ψ: the greedy counts with its starts, from the best start only.
    QCOMPARE(plansReady.front().front().value<std::vector<PlanReport>>().size(), size_t{4});
    QVERIFY(!progress.isEmpty());
    QVERIFY(m_dock->boundView()->isVisibleTo(m_dock.get()));
}

void TestStudioPlanner::dockRowsMatchPlanner()
{
    // Greedy only: the plan counts as the greedy counts (with its starts); rows Planner, Upper
    // bound, then the greedy's share.
    const auto &rows = m_dock->boundModel()->rows();
    QCOMPARE(rows.size(), size_t{3});
    QCOMPARE(rows[0].kind, BoundRow::Kind::Planner);
    QCOMPARE(rows[1].kind, BoundRow::Kind::Bound);
    QCOMPARE(rows[2].kind, BoundRow::Kind::Share);
    QCOMPARE(rows[2].method, QStringLiteral("Greedy"));
    for (const BoundRow &row : rows) {
        QCOMPARE(row.convention, QStringLiteral("with-starts"));
        QCOMPARE(row.init, QStringLiteral("best"));
        QCOMPARE(row.agents, 5);
    }
    const BoundTableModel *model = m_dock->boundModel();
    QCOMPARE(model->data(model->index(0, BoundTableModel::RowColumn)).toString(), QStringLiteral("Planner"));
    QCOMPARE(model->data(model->index(1, BoundTableModel::RowColumn)).toString(), QStringLiteral("Upper bound"));
    QCOMPARE(model->data(model->index(2, BoundTableModel::RowColumn)).toString(), QStringLiteral("Greedy: share of achievable"));

    PlanRequest request;
    request.scenario.agents = 5;
    request.scenario.start = StartMode::Best;
    request.episodes = 1;
    request.seed = 1;
    for (size_t k = 0; k < CoverageMetrics::kPsi.size(); ++k) {
        request.plan = testPlanConfig();
        request.plan.psi = CoverageMetrics::kPsi[k];
        request.plan.convention = PlanConvention::WithStarts;
        const PlanReport direct = PatrolPlanner::plan(*m_graph, request);
        QCOMPARE(rows[0].w[k], std::optional<double>(direct.meanW()));
        QCOMPARE(rows[1].w[k], std::optional<double>(direct.meanBoundW()));
        const PlanReport &kept = m_dock->planReports()[k];
        QCOMPARE(kept.request.plan.psi, CoverageMetrics::kPsi[k]);
        QCOMPARE(kept.plans.front().walks, direct.plans.front().walks);
        QCOMPARE(model->data(model->index(1, BoundTableModel::W3Column + static_cast<int>(k))).toString(),
                 QString::number(direct.meanBoundW(), 'f', 3));
    }
}

void TestStudioPlanner::shareIsPolicyOverBound_data()
{
    QTest::addColumn<int>("column");
    QTest::addColumn<double>("greedyW");
    // expected.md, greedy from the best start, N = 5: 6/9, 6/15, 6/30, 7/61.
    QTest::newRow("W3") << 0 << 6.0 / 9.0;
    QTest::newRow("W5") << 1 << 6.0 / 15.0;
    QTest::newRow("W10") << 2 << 6.0 / 30.0;
    QTest::newRow("W20") << 3 << 7.0 / 61.0;
}

void TestStudioPlanner::shareIsPolicyOverBound()
{
    QFETCH(int, column);
    QFETCH(double, greedyW);
    const auto &rows = m_dock->boundModel()->rows();
    QCOMPARE(rows.size(), size_t{3});
    const size_t k = static_cast<size_t>(column);
    // Five patrols of 51 positions can reach every Top_ψ cell from the best start: bound W = 1,
    // and the plan reaches it.
    QCOMPARE(*rows[1].w[k], 1.0);
    QCOMPARE(*rows[0].w[k], 1.0);
    QVERIFY(std::abs(*rows[2].w[k] - greedyW) < 1e-12);
    QCOMPARE(m_dock->boundModel()->data(m_dock->boundModel()->index(2, BoundTableModel::W3Column + column)).toString(),
             QString::number(round3(greedyW), 'f', 3));
}

void TestStudioPlanner::dockCancel()
{
    EvaluationDock dock;
    dock.setCells(std::make_shared<const CellTable>(m_result->cells), m_graph);
    dock.startCombo()->setCurrentIndex(dock.startCombo()->findData(QStringLiteral("random")));
    dock.episodesSpin()->setValue(300);
    dock.plannerCheckBox()->setChecked(true);
    QSignalSpy canceled(&dock, &EvaluationDock::evaluationCanceled);
    QSignalSpy finished(&dock, &EvaluationDock::evaluationFinished);
    QSignalSpy progress(&dock, &EvaluationDock::progressChanged);
    dock.evaluate();
    QVERIFY(dock.isRunning());
    QVERIFY(!dock.plannerCheckBox()->isEnabled());
    // Into the planning (past the greedy's stage of the progress) before cancelling.
    while (progress.isEmpty() || progress.last().first().toDouble() < 20.0)
        QVERIFY(progress.wait(120000));
    dock.cancelButton()->click();
    QVERIFY(canceled.wait(60000));
    QVERIFY(finished.isEmpty());
    QVERIFY(!dock.isRunning());
    QCOMPARE(dock.boundModel()->rowCount(), 0);
    QCOMPARE(dock.model()->rowCount(), 0);
    QVERIFY(dock.planReports().empty());
}

void TestStudioPlanner::replayShowsPlanWalks()
{
    MapView view;
    view.resize(700, 560);
    view.setResult(m_result);
    ReplayDock dock;
    dock.setMapView(&view);
    dock.setResult(m_result, m_graph);
    QVERIFY(!dock.hasPlan());
    connect(m_dock.get(), &EvaluationDock::plansReady, &dock, &ReplayDock::setPlans);
    const std::vector<PlanReport> &reports = m_dock->planReports();
    QCOMPARE(reports.size(), size_t{4}); // ψ = 3, 5, 10, 20
    dock.setPlans(reports);
    QCOMPARE(dock.planCount(), 4);
    // Greedy first, then one source per plan, labelled with its ψ.
    QCOMPARE(dock.sourceCombo()->count(), 5);
    QCOMPARE(dock.sourceCombo()->itemText(4), QStringLiteral("Planner: ψ 20 %, with starts, best start"));
    for (int k = 0; k < 4; ++k) {
        const PlanReport &report = reports[static_cast<size_t>(k)];
        QCOMPARE(report.request.plan.psi, CoverageMetrics::kPsi[static_cast<size_t>(k)]);
        dock.sourceCombo()->setCurrentIndex(k + 1);
        const ReplaySource source = dock.source();
        QCOMPARE(source.plan, k);
        QSignalSpy shown(&dock, &ReplayDock::episodeShown);
        dock.showEpisode(source);
        QVERIFY(shown.count() == 1 || shown.wait(10000));
        QVERIFY(dock.replay());
        const EpisodeReplay &r = *dock.replay();
        const PlanResult &plan = report.plans.front();
        QCOMPARE(r.agents(), 5);
        const std::vector<std::vector<int>> starts = PatrolPlanner::episodeStarts(*m_graph, report.request.scenario, 1, 1);
        for (int i = 0; i < 5; ++i) {
            QCOMPARE(r.node(0, i), starts[0][static_cast<size_t>(i)]);
            const std::vector<int> &walk = plan.walks[static_cast<size_t>(i)];
            QCOMPARE(static_cast<int>(walk.size()), report.request.scenario.steps);
            for (int t = 1; t <= report.request.scenario.steps; ++t)
                QCOMPARE(r.node(t, i), walk[static_cast<size_t>(t - 1)]);
        }
        // The replay's Top_ψ counter at the end is the plan's own covered count: all of Mesa's
        // Top_ψ cells, floor(308 ψ / 100) = 9 / 15 / 30 / 61 (the bound 1 above).
        QCOMPARE(r.frame(report.request.scenario.steps).topVisited[static_cast<size_t>(k)], plan.covered);
        const std::array<int, 4> topSizes{9, 15, 30, 61};
        QCOMPARE(plan.covered, topSizes[static_cast<size_t>(k)]);
    }
}

void TestStudioPlanner::reportHasBestPossibleSection()
{
    ReportContent content;
    content.title = QStringLiteral("Patrol report: Mesa");
    content.table.addRow(ComparisonRow{});
    content.bounds = m_dock->boundModel()->rows();
    const QString html = ReportWriter(content, MapRenderer()).html(QStringLiteral("files"));
    QVERIFY(html.contains(QStringLiteral("<h2 id=\"best-possible\">How close to the best possible</h2>")));
    QVERIFY(html.contains(QStringLiteral("no patrol routes of this length from the same starts can cover more")));
    const qsizetype table = html.indexOf(QStringLiteral("<table id=\"bound-table\">"));
    QVERIFY(table > 0);
    const QString section = html.mid(table, html.indexOf(QStringLiteral("</table>"), table) - table);
    // Planner and bound 1.000 everywhere, gap 0.000, the greedy's share = its W (expected.md).
    QVERIFY(section.contains(QStringLiteral("<td>Planner</td>")));
    QVERIFY(section.contains(QStringLiteral("<td>Upper bound</td>")));
    QVERIFY(section.contains(QStringLiteral("<td>Gap (1 − planner / bound)</td><td>with starts</td><td>best (highest-σ cells)</td><td class=\"num\">5</td>"
                                            "<td class=\"num\">0.000</td><td class=\"num\">0.000</td><td class=\"num\">0.000</td><td class=\"num\">0.000</td>")));
    QVERIFY(section.contains(QStringLiteral("<td>Greedy: share of the bound</td><td>with starts</td><td>best (highest-σ cells)</td><td class=\"num\">5</td>"
                                            "<td class=\"num\">0.667</td><td class=\"num\">0.400</td><td class=\"num\">0.200</td><td class=\"num\">0.115</td>")));
    // The PDF paints the same section (its own painter code): read back with pdftotext -layout.
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString pdf = dir.filePath(QStringLiteral("bound.pdf"));
    ReportWriter(content, MapRenderer()).writePdf(pdf);
    const QString text = pdfLayoutText(pdf);
    QVERIFY(text.contains(QStringLiteral("How close to the best possible")));
    QVERIFY2(text.contains(QStringLiteral("Greedy: share of the bound with starts best (highest-σ cells) 5 0.667 0.400 0.200 0.115")), qPrintable(text.mid(text.indexOf(QStringLiteral("How close")), 900)));
    QVERIFY(text.contains(QStringLiteral("Upper bound with starts best (highest-σ cells) 5 1.000 1.000 1.000 1.000")));
    // Title and zone pages, then the short table, the section and the replay map on one page.
    QCOMPARE(pdfPages(pdf), 3);
    // Both starts and both conventions give many more lines (here 9 groups of 4 = 36): the
    // section takes a page of its own before the replay map, and still reads back whole.
    const std::vector<BoundRow> group = content.bounds;
    for (int k = 1; k < 9; ++k)
        content.bounds.insert(content.bounds.end(), group.begin(), group.end());
    ReportWriter(content, MapRenderer()).writePdf(pdf);
    QCOMPARE(pdfPages(pdf), 4);
    QCOMPARE(pdfLayoutText(pdf).count(QStringLiteral("Greedy: share of the bound with starts best (highest-σ cells) 5 0.667 0.400 0.200 0.115")), 9);
    // Without planner rows: no such section.
    content.bounds.clear();
    QVERIFY(!ReportWriter(content, MapRenderer()).html(QStringLiteral("files")).contains(QStringLiteral("best-possible")));
}

void TestStudioPlanner::windowOffersThePlanToTheReplay()
{
    // The window at 1366×768: the Evaluation dock's plan reaches the Replay dock's policy list.
    // With PATROL_SCREENSHOT_DIR set it saves docs/screenshot-bound.png there.
    std::unique_ptr<MainWindow> window(studio::testing::newTestWindow({}));
    window->resize(1366, 768);
    QVERIFY(QTest::qWaitForWindowExposed(window.get()));
    QSignalSpy shown(window.get(), &MainWindow::gridShown);
    QVERIFY(window->session()->openProject(TestPaths::resources(u"/samples/mesa/mesa.patrolproj")));
    QVERIFY(shown.wait(60000));
    EvaluationDock *dock = window->evaluationDock();
    dock->raise();
    dock->setPlanConfig(testPlanConfig());
    dock->startCombo()->setCurrentIndex(dock->startCombo()->findData(QStringLiteral("best")));
    dock->agentsSpin()->setValue(5);
    dock->plannerCheckBox()->setChecked(true);
    QVERIFY(!window->replayDock()->hasPlan());
    QSignalSpy finished(dock, &EvaluationDock::evaluationFinished);
    dock->evaluate();
    QVERIFY(finished.wait(300000));
    QVERIFY(window->replayDock()->hasPlan());
    QCOMPARE(dock->boundModel()->rowCount(), 3);
    const QString dir = qEnvironmentVariable("PATROL_SCREENSHOT_DIR");
    if (!dir.isEmpty()) {
        // Wide enough for every column of both tables, as a user drags the dock open.
        window->resizeDocks({dock}, {760}, Qt::Horizontal);
        QTest::qWait(200); // the queued replot of the chart
        QVERIFY(window->grab().save(dir + QStringLiteral("/screenshot-bound.png")));
    }
}

QTEST_MAIN(TestStudioPlanner)
#include "TestStudioPlanner.moc"
