// The Audit dock of the studio on the Mesa grid: the greedy from the best start audited off the GUI
// thread gives the numbers AuditMetrics gives on the same episodes, its one shift visits the 8
// cells counted by hand in docs/audit.md, a runs file of the same episodes gives the same column,
// the plots hold one Lorenz curve per policy and two drift curves (without and with the correction)
// of R + 1 rounds, and a long audit can be cancelled.

#include "MesaSample.h"
#include "SafeWrite.h"
#include "audit/AuditMetrics.h"
#include "audit/FeedbackLoop.h"
#include "plan/FeedbackPolicy.h"
#include "env/EvaluationRunner.h"
#include "env/PatrolGraph.h"
#include "eval/PolicyChoice.h"
#include "grid/GridBuilder.h"
#include "MapRenderer.h"
#include "MapView.h"
#include "ReportWriter.h"
#include "report/ReportBuilder.h"
#include "studio/AuditDock.h"
#include "studio/LayersDock.h"
#include "studio/MainWindow.h"
#include "studio/StudioMain.h"
#include "studio/StudioSession.h"
#include "TestStudioFixtures.h"
#include "TestPaths.h"

#include <QComboBox>
#include <QListWidget>
#include <QFile>
#include <QJsonDocument>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTranslator>

#include <set>

#include "studio/QCustomPlotSupport.h"

using namespace patrol;
using namespace patrol::studio;

class TestStudioAudit : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void initTestCase();
    void greedyMatchesCore_data();
    void greedyMatchesCore();
    void greedyVisitsCountedByHand();
    void runsFileGivesSameColumn();
    void cancel();
    void mapLayersShowDosageAndExposure();
    void layersDockTogglesAuditLayers_data();
    void layersDockTogglesAuditLayers();
    void reportHasAuditSection();
    void screenshots_data();
    void screenshots();

private:
    // The greedy of N = 5 from the best start, as EvaluationRunner records it.
    EvaluationResult greedyBest() const;
    // Audits in `dock`; false when it did not finish.
    static bool runDock(AuditDock &dock);

    std::shared_ptr<const GridBuildResult> m_result;
    std::shared_ptr<const CellTable> m_mesa;
    std::shared_ptr<const PatrolGraph> m_graph;
};

void TestStudioAudit::initTestCase()
{
    if (!QFile::exists(TestPaths::sampleData(u"/mesa/streets.shp")))
        QFAIL("sample data missing: run scripts/setup.sh");
    m_result = std::make_shared<const GridBuildResult>(GridBuilder::build(patrol::test::mesaSampleRequest()));
    m_mesa = std::make_shared<const CellTable>(m_result->cells);
    QCOMPARE(m_mesa->zoneNodeCount(), 308);
    m_graph = std::make_shared<const PatrolGraph>(*m_mesa);
}

EvaluationResult TestStudioAudit::greedyBest() const
{
    ScenarioConfig scenario;
    scenario.agents = 5;
    scenario.start = StartMode::Best;
    const PolicyChoice choice = PolicyChoice::greedy(scenario);
    return EvaluationRunner::run(*m_graph, choice.evaluationRequest(1, 100), *choice.policy);
}

bool TestStudioAudit::runDock(AuditDock &dock)
{
    QSignalSpy finished(&dock, &AuditDock::auditFinished);
    QSignalSpy failed(&dock, &AuditDock::auditFailed);
    dock.auditButton()->click();
    if (!dock.isRunning())
        return false;
    return finished.wait(120000) && failed.isEmpty();
}

void TestStudioAudit::greedyMatchesCore_data()
{
    QTest::addColumn<int>("rounds");
    QTest::addColumn<QString>("replanner");
    QTest::newRow("no feedback loop") << 0 << "greedy";
    QTest::newRow("three rounds") << 3 << "greedy";
    QTest::newRow("three rounds, re-planned by the planner") << 3 << "planner";
}

void TestStudioAudit::greedyMatchesCore()
{
    QFETCH(int, rounds);
    QFETCH(QString, replanner);
    AuditDock dock;
    dock.setCells(m_mesa, m_graph);
    dock.agentsSpin()->setValue(5);
    dock.roundsSpin()->setValue(rounds);
    QCOMPARE(dock.feedbackPolicyCombo()->isEnabled(), rounds > 0);
    dock.feedbackPolicyCombo()->setCurrentIndex(dock.feedbackPolicyCombo()->findData(replanner));
    QVERIFY(runDock(dock));
    QCOMPARE(dock.audits().size(), size_t(1));
    const PolicyAudit &a = dock.audits().front();

    // The wiring: the same episodes through AuditMetrics directly.
    const EvaluationResult result = greedyBest();
    const PolicyAudit core = AuditMetrics::compute(*m_graph, result.runs, result.scenario, result.routes, result.deterministicSingleRun, a.name);
    QCOMPARE(a.episodes, 1);
    QCOMPARE(a.gini, core.gini);
    QCOMPARE(a.dissimilarity, core.dissimilarity);
    QCOMPARE(a.exposureNode, core.exposureNode);
    QCOMPARE(a.exposureMax, core.exposureMax);
    QCOMPARE(a.positionalPredictability, 1.0); // a fixed plan
    QCOMPARE(a.patrolShare, core.patrolShare);

    // The table shows them, to three decimals, with a one-sentence tooltip per row.
    QTableWidget *table = dock.table();
    QCOMPARE(table->columnCount(), 2); // the labels, then the policy
    QCOMPARE(table->rowCount(), rounds > 0 ? 20 : 18);
    QCOMPARE(table->item(1, 1)->text(), QString::number(core.gini, 'f', 3));
    QCOMPARE(table->item(3, 1)->text(), QString::number(core.dissimilarity, 'f', 3));
    for (int r = 0; r < table->rowCount(); ++r)
        QVERIFY(!table->item(r, 0)->toolTip().isEmpty());

    // One Lorenz curve from (0, 0) to (1, 1) beside the line of equality.
    QCOMPARE(dock.lorenzPlot()->graphCount(), 2);
    QCOMPARE(dock.lorenzPlot()->graph(1)->dataCount(), 308 + 1);
    if (rounds > 0) {
        QVERIFY(a.feedback.has_value());
        QCOMPARE(dock.driftPlot()->graphCount(), 2);
        QCOMPARE(dock.driftPlot()->graph(0)->dataCount(), rounds + 1);
        QCOMPARE(dock.driftPlot()->graph(1)->dataCount(), rounds + 1);
        QCOMPARE(table->item(18, 1)->text(), QString::number(a.feedback->finalDrift(), 'f', 3));
        // The loop itself, run directly from the same first shift and settings.
        FeedbackSettings settings;
        settings.rounds = rounds;
        settings.policy = replanner;
        const PlannedShift first{{result.runs.front()}, result.routes};
        const FeedbackResult loop = FeedbackLoop::run(*m_mesa, result.scenario.skipEdgesTowardNodeZero,
                                                      FeedbackPolicy::planner(replanner, result.scenario, result.routes), settings, &first);
        QCOMPARE(a.feedback->settings.policy, replanner);
        QCOMPARE(a.feedback->drift, loop.drift);
        QCOMPARE(a.feedback->driftCorrected, loop.driftCorrected);
    } else {
        QCOMPARE(dock.driftPlot()->graphCount(), 0);
    }
}

void TestStudioAudit::greedyVisitsCountedByHand()
{
    // docs/audit.md: the greedy's one shift visits 8 of the 308 cells. The distinct nodes of its
    // routes (start entries included, as the greedy records them) are the cells with patrol time.
    AuditDock dock;
    dock.setCells(m_mesa, m_graph);
    dock.roundsSpin()->setValue(0);
    QVERIFY(runDock(dock));
    const PolicyAudit &a = dock.audits().front();
    std::set<int> routeCells;
    const EvaluationResult greedy = greedyBest();
    for (const std::vector<int> &route : greedy.runs.front().routes)
        routeCells.insert(route.begin(), route.end());
    QCOMPARE(routeCells.size(), size_t(8));
    int withTime = 0;
    for (double p : a.patrolShare)
        withTime += p > 0.0 ? 1 : 0;
    QCOMPARE(withTime, 8);
    for (int node : routeCells)
        QVERIFY(a.patrolShare[static_cast<size_t>(node)] > 0.0);
}

void TestStudioAudit::runsFileGivesSameColumn()
{
    // The greedy's runs written as `patrol evaluate --runs` writes them: a second, equal column.
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("greedy-runs.json"));
    writeFileAtomically(path, QJsonDocument(greedyBest().runsJson()).toJson(), QStringLiteral("test runs"));
    AuditDock dock;
    dock.setCells(m_mesa, m_graph);
    dock.roundsSpin()->setValue(0);
    dock.addRunsFile(path);
    QVERIFY(runDock(dock));
    QCOMPARE(dock.audits().size(), size_t(2));
    const PolicyAudit &greedy = dock.audits()[0];
    const PolicyAudit &file = dock.audits()[1];
    QVERIFY(file.name.contains(QStringLiteral("greedy-runs")));
    QCOMPARE(file.gini, greedy.gini);
    QCOMPARE(file.exposureNode, greedy.exposureNode);
    QCOMPARE(file.entropyRate, greedy.entropyRate);
    QCOMPARE(dock.table()->columnCount(), 3);
    for (int r = 0; r < dock.table()->rowCount(); ++r)
        QCOMPARE(dock.table()->item(r, 2)->text(), dock.table()->item(r, 1)->text());
    QCOMPARE(dock.lorenzPlot()->graphCount(), 3);
}

void TestStudioAudit::cancel()
{
    AuditDock dock;
    dock.setCells(m_mesa, m_graph);
    dock.startCombo()->setCurrentIndex(dock.startCombo()->findData(int(StartMode::Random)));
    dock.episodesSpin()->setValue(100000);
    QSignalSpy canceled(&dock, &AuditDock::auditCanceled);
    QSignalSpy finished(&dock, &AuditDock::auditFinished);
    dock.audit();
    QVERIFY(dock.isRunning());
    QVERIFY(dock.cancelButton()->isEnabled());
    QVERIFY(!dock.auditButton()->isEnabled());
    dock.cancelButton()->click();
    QVERIFY(canceled.wait(60000));
    QVERIFY(finished.isEmpty());
    QVERIFY(!dock.isRunning());
    QVERIFY(dock.audits().empty());
    QVERIFY(dock.auditButton()->isEnabled());
}

void TestStudioAudit::mapLayersShowDosageAndExposure()
{
    AuditDock dock;
    dock.setCells(m_mesa, m_graph);
    dock.roundsSpin()->setValue(0);
    QSignalSpy mapAudit(&dock, &AuditDock::mapAuditChanged);
    QVERIFY(runDock(dock));
    QVERIFY(!mapAudit.isEmpty());
    QVERIFY(dock.mapAudit());
    const PolicyAudit &a = *dock.mapAudit();

    MapRenderer renderer;
    renderer.setResult(m_result);
    renderer.setAudit(dock.mapAudit());
    MapStyle style;
    QCOMPARE(renderer.legendLayer(), MapLayer::HeatMap); // the audit layers are off by default
    style.layer(MapLayer::Dosage).visible = true;
    renderer.setStyle(style);
    QCOMPARE(renderer.legendLayer(), MapLayer::Dosage);

    // By hand from the shares: the most patrolled node's p / q, and the bar's reach, the farthest
    // positive ratio from 1 either way.
    size_t busiest = 0;
    for (size_t v = 0; v < a.patrolShare.size(); ++v)
        if (a.patrolShare[v] > a.patrolShare[busiest])
            busiest = v;
    QVERIFY(a.crimeShare[busiest] > 0.0);
    QCOMPARE(*renderer.auditValue(MapLayer::Dosage, static_cast<int>(busiest)), a.patrolShare[busiest] / a.crimeShare[busiest]);
    double reach = 2.0;
    for (size_t v = 0; v < a.patrolShare.size(); ++v)
        if (a.crimeShare[v] > 0.0 && a.patrolShare[v] > 0.0)
            reach = std::max({reach, a.patrolShare[v] / a.crimeShare[v], a.crimeShare[v] / a.patrolShare[v]});
    const MapRenderer::ColourBar dosage = renderer.colourBar();
    QCOMPARE(dosage.maxValue, reach);
    QCOMPARE(dosage.minValue, 1.0 / reach);
    QCOMPARE(dosage.position(1.0), 0.5); // centred on 1
    QVERIFY(dosage.title.contains(a.name));

    // Exposure over dosage: the legend's top is q·(1 − cov) of the exposed node, by hand.
    style.layer(MapLayer::Exposure).visible = true;
    renderer.setStyle(style);
    QCOMPARE(renderer.legendLayer(), MapLayer::Exposure);
    const size_t node = static_cast<size_t>(a.exposureNode);
    const double exposed = a.crimeShare[node] * (1.0 - a.coverage[node]);
    QCOMPARE(renderer.colourBar().maxValue, exposed);
    QCOMPARE(*renderer.auditValue(MapLayer::Exposure, a.exposureNode), exposed);
    // The greedy never visits the exposed cell: its exposure is its whole crime share.
    QCOMPARE(a.coverage[node], 0.0);

    // Both layers paint without an audit of this grid (nothing drawn, no crash).
    renderer.setAudit(nullptr);
    QCOMPARE(renderer.legendLayer(), MapLayer::HeatMap);
    QVERIFY(!renderer.auditValue(MapLayer::Exposure, a.exposureNode));
}

void TestStudioAudit::layersDockTogglesAuditLayers_data()
{
    QTest::addColumn<int>("layer");
    QTest::newRow("dosage") << int(MapLayer::Dosage);
    QTest::newRow("exposure") << int(MapLayer::Exposure);
}

void TestStudioAudit::layersDockTogglesAuditLayers()
{
    QFETCH(int, layer);
    LayersDock dock;
    dock.setMapStyle(MapStyle{});
    std::vector<MapStyle> changed;
    connect(&dock, &LayersDock::mapStyleChanged, this, [&changed](const MapStyle &style) { changed.push_back(style); });
    QListWidgetItem *item = dock.findChild<QListWidget *>()->item(LayersDock::rowOf(static_cast<MapLayer>(layer)));
    QCOMPARE(item->checkState(), Qt::Unchecked);
    item->setCheckState(Qt::Checked);
    QCOMPARE(changed.size(), size_t(1));
    QVERIFY(changed.back().layer(static_cast<MapLayer>(layer)).visible);
    item->setCheckState(Qt::Unchecked);
    QCOMPARE(changed.size(), size_t(2));
    QVERIFY(!changed.back().layer(static_cast<MapLayer>(layer)).visible);
    // Saved with the project under their own keys.
    MapStyle on;
    on.layer(static_cast<MapLayer>(layer)).visible = true;
    QVERIFY(MapStyle::fromJson(on.toJson()).layer(static_cast<MapLayer>(layer)).visible);
}

void TestStudioAudit::reportHasAuditSection()
{
    AuditDock dock;
    dock.setCells(m_mesa, m_graph);
    dock.roundsSpin()->setValue(2);
    QVERIFY(runDock(dock));
    ReportContent content;
    content.title = QStringLiteral("Audit report");
    content.audits = dock.audits();
    // A report always has its route sheets: the greedy's, one per patrol.
    const EvaluationResult greedy = greedyBest();
    content.routeSheets = ReportBuilder::routeSheets(greedy.runs.front(), greedy.routes, *m_mesa, 50.0, nullptr, QTime(8, 0));
    QCOMPARE(content.routeSheets.size(), size_t(5));
    MapRenderer renderer;
    renderer.setResult(m_result);
    const ReportWriter writer(content, renderer);
    const QString html = writer.html(QStringLiteral("files"));
    QVERIFY(html.contains(QStringLiteral("<h2 id=\"audit\">Audit</h2>")));
    QVERIFY(html.contains(QStringLiteral("<td class=\"num\">%1</td>").arg(QString::number(content.audits.front().gini, 'f', 3))));
    QVERIFY(html.contains(QStringLiteral("audit-lorenz.svg")));
    QVERIFY(html.contains(QStringLiteral("audit-drift.svg")));
    QVERIFY(!ReportWriter::auditLorenzSvg(content.audits).isEmpty());
    // The Audit page is one page more.
    ReportContent without = content;
    without.audits.clear();
    QCOMPARE(ReportWriter::pageCount(content, false), ReportWriter::pageCount(without, false) + 1);
    QVERIFY(!ReportWriter(without, renderer).html(QStringLiteral("files")).contains(QStringLiteral("id=\"audit\"")));
    QTemporaryDir dir;
    writer.writePdf(dir.filePath(QStringLiteral("report.pdf"))); // throws on a page count that does not match
    writer.writeHtml(dir.filePath(QStringLiteral("report.html")));
    QVERIFY(QFile::exists(dir.filePath(QStringLiteral("report_files/audit-drift.svg"))));
}

void TestStudioAudit::screenshots_data()
{
    QTest::addColumn<QString>("language");
    QTest::addColumn<QSize>("size");
    QTest::newRow("en 1366") << QStringLiteral("en") << QSize(1366, 768);
    QTest::newRow("en 1920") << QStringLiteral("en") << QSize(1920, 1080);
    QTest::newRow("es 1366") << QStringLiteral("es") << QSize(1366, 768);
    QTest::newRow("es 1920") << QStringLiteral("es") << QSize(1920, 1080);
}

void TestStudioAudit::screenshots()
{
    // docs/screenshot-audit.png: PATROL_SCREENSHOTS=<folder> to write audit-<language>-<width>.png.
    if (!qEnvironmentVariableIsSet("PATROL_SCREENSHOTS"))
        QSKIP("PATROL_SCREENSHOTS not set");
    QFETCH(QString, language);
    QFETCH(QSize, size);
    QTranslator translator;
    if (language != QLatin1String("en"))
        QVERIFY(installStudioTranslation(translator, language));
    QTemporaryDir dir;
    const QString path = patrol::studio::testing::writeProject(dir);
    const std::shared_ptr<const GridBuildResult> mesa = m_result;
    std::unique_ptr<MainWindow> window(patrol::studio::testing::newTestWindow([mesa](const GridRequest &, Feedback *) { return *mesa; }));
    window->resize(size);
    QVERIFY(QTest::qWaitForWindowExposed(window.get()));
    QSignalSpy shown(window.get(), &MainWindow::gridShown);
    QVERIFY(window->session()->openProject(path));
    QVERIFY(shown.wait(60000));
    AuditDock *dock = window->auditDock();
    dock->raise();
    dock->startCombo()->setCurrentIndex(dock->startCombo()->findData(int(StartMode::Random)));
    dock->episodesSpin()->setValue(50);
    QVERIFY(runDock(*dock));
    MapStyle style = window->mapView()->mapStyle();
    style.layer(MapLayer::Dosage).visible = true;
    window->layersDock()->setMapStyle(style);
    window->mapView()->setMapStyle(style);
    window->mapView()->zoomToLayer(MapLayer::HeatMap);
    QTest::qWait(1000);
    QVERIFY(window->grab().save(QStringLiteral("%1/audit-%2-%3.png").arg(qEnvironmentVariable("PATROL_SCREENSHOTS"), language).arg(size.width())));
    QCoreApplication::removeTranslator(&translator);
}

QTEST_MAIN(TestStudioAudit)
#include "TestStudioAudit.moc"
