// The Replay dock offscreen on the Mesa grid: it replays the greedy episode that an
// independent EvaluationRunner records; the slider and the step buttons move the markers to the
// recorded nodes; stepping forward, back and seeking reach the same state; the observation box,
// action mask and reward labels show the replay's values (checked against the graph and the
// environment's terms); a click on a marker selects its patrol; play advances on a timer; frames
// export as PNG/SVG (and the whole episode as PNG frames), routes as GPX; and the main window
// holds the dock as a tab with a View › Panels toggle.

#include "PatrolPalette.h"
#include "MesaSample.h"
#include "MapView.h"
#include "PatrolError.h"
#include "ReplayOverlay.h"
#include "ReplayTool.h"
#include "TestEnvFixtures.h"
#include "TestStudioFixtures.h"
#include "env/EvaluationRunner.h"
#include "env/GreedyPolicy.h"
#include "env/PatrolGraph.h"
#include "eval/EpisodeReplay.h"
#include "eval/RouteExport.h"
#include "eval/StreetPath.h"
#include "grid/GridBuilder.h"
#include "studio/ObservationBoxWidget.h"
#include "studio/ReplayDock.h"
#include "studio/StatisticsDock.h"
#include "TestPaths.h"

#include <QComboBox>
#include <QDir>
#include <QLabel>
#include <QListWidget>
#include <QMenuBar>
#include <QSignalSpy>
#include <QSlider>
#include <QSpinBox>
#include <QDateEdit>
#include <QTimeEdit>
#include <QTest>
#include <QToolButton>

#include <gdal_priv.h>
#include <ogrsf_frmts.h>

#include <cmath>

using namespace patrol;
using namespace patrol::studio;

class TestStudioReplay : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void initTestCase();
    void init();
    void cleanup();
    void replaysTheRecordedEpisode();
    void sliderAndButtonsMoveMarkers();
    void forwardBackAndSeekAgree();
    void patrolPanelShowsReplayValues_data();
    void patrolPanelShowsReplayValues();
    void rewardBreakdownShownForSpecExample_data();
    void rewardBreakdownShownForSpecExample();
    void clickOnMarkerSelectsPatrol();
    void secondRequestWhileLoading();
    void playAdvances();
    void exports();
    void mainWindowHasReplayDock();

private:
    struct State
    {
        QString clock, top, title;
        QStringList patrols, rewards;
        std::vector<float> crimes, visits;
        QList<bool> mask;
        QImage frame;
        bool operator==(const State &) const = default;
    };
    State state();
    // A patrol standing alone on its cell at t (its marker is at the cell centre).
    int lonePatrol(int t) const;
    QPointF cellCentre(int node) const;

    std::shared_ptr<const GridBuildResult> m_result;
    std::shared_ptr<const PatrolGraph> m_graph;
    EvaluationResult m_reference;
    std::unique_ptr<MapView> m_view;
    std::unique_ptr<ReplayDock> m_dock;
    static constexpr uint64_t kSeed = 11;
};

void TestStudioReplay::initTestCase()
{
    GDALAllRegister();
    if (!QFile::exists(TestPaths::sampleData(u"/mesa/streets.shp")))
        QFAIL("sample data missing: run scripts/setup.sh");
    GridRequest request = patrol::test::mesaSampleRequest();
    m_result = std::make_shared<const GridBuildResult>(GridBuilder::build(request));
    QCOMPARE(m_result->cells.size(), 311);
    m_graph = std::make_shared<const PatrolGraph>(m_result->cells);
    // Episodes 0..2 of seed 11 as `patrol evaluate --seed 11 --episodes 3` records them.
    EvaluationRequest eval;
    eval.scenario.agents = 5;
    eval.scenario.lineOfSight = GreedyPolicy::kGreedyLineOfSight;
    eval.scenario.start = StartMode::Random;
    eval.episodes = 3;
    eval.seed = kSeed;
    eval.routes = RouteKind::StartAndPostStep;
    GreedyPolicy greedy;
    m_reference = EvaluationRunner::run(*m_graph, eval, greedy);
}

void TestStudioReplay::init()
{
    m_view = std::make_unique<MapView>();
    m_view->resize(700, 560);
    m_view->setResult(m_result);
    m_view->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_view.get()));
    m_view->zoomToLayer(MapLayer::HeatMap);
    m_dock = std::make_unique<ReplayDock>();
    m_dock->resize(420, 900);
    m_dock->show();
    m_dock->setMapView(m_view.get());
    m_dock->setResult(m_result);
    QSignalSpy shown(m_dock.get(), &ReplayDock::episodeShown);
    m_dock->showEpisode(ReplaySource{QString(), 2, kSeed, StartMode::Random, 5});
    QVERIFY(m_dock->isLoading());
    QVERIFY(shown.wait(10000));
    QVERIFY(m_dock->replay());
    QCOMPARE(m_view->tool(), m_dock->tool());
}

void TestStudioReplay::cleanup()
{
    m_dock.reset();
    m_view.reset();
}

QPointF TestStudioReplay::cellCentre(int node) const
{
    const double s = m_result->cellSize;
    return {(m_graph->col(node) + 0.5) * s, (m_graph->row(node) + 0.5) * s};
}

int TestStudioReplay::lonePatrol(int t) const
{
    const EpisodeReplay &r = *m_dock->replay();
    for (int i = 0; i < r.agents(); ++i) {
        int same = 0;
        for (int j = 0; j < r.agents(); ++j)
            same += r.node(t, j) == r.node(t, i) ? 1 : 0;
        if (same == 1)
            return i;
    }
    return -1;
}

TestStudioReplay::State TestStudioReplay::state()
{
    State s;
    s.clock = m_dock->clockLabel()->text();
    s.top = m_dock->topLabel()->text();
    for (int i = 0; i < m_dock->patrolList()->count(); ++i)
        s.patrols << m_dock->patrolList()->item(i)->text();
    for (int k = 0; k < 6; ++k)
        s.rewards << m_dock->rewardLabel(k)->text();
    s.crimes = m_dock->observationBox()->crimes();
    s.visits = m_dock->observationBox()->visits();
    for (int d = 0; d < 9; ++d)
        s.mask << m_dock->directionLabel(d)->isEnabled();
    s.frame = m_view->grab().toImage();
    return s;
}

void TestStudioReplay::replaysTheRecordedEpisode()
{
    const EpisodeReplay &r = *m_dock->replay();
    const EpisodeRun &run = m_reference.runs[2];
    QCOMPARE(r.agents(), 5);
    QCOMPARE(r.frameCount(), 51);
    QCOMPARE(m_dock->slider()->maximum(), 50);
    for (int i = 0; i < 5; ++i)
        for (int t = 0; t <= 50; ++t)
            QCOMPARE(r.node(t, i), run.routes[static_cast<size_t>(i)][static_cast<size_t>(t)]);
    QCOMPARE(m_dock->patrolList()->count(), 5);
    // Numbered from 1, as in the report and on the map's markers.
    QVERIFY2(m_dock->patrolList()->item(0)->text().startsWith(QStringLiteral("Patrol 1 — node ")), qPrintable(m_dock->patrolList()->item(0)->text()));
    QVERIFY2(m_dock->patrolList()->item(4)->text().startsWith(QStringLiteral("Patrol 5 — node ")), qPrintable(m_dock->patrolList()->item(4)->text()));
    QCOMPARE(m_dock->clockLabel()->text(), m_dock->clockText(0));
    QVERIFY(m_dock->clockText(12).startsWith(QStringLiteral("t = 12 · 2 h 00 min into the shift (10:00)")));
}

void TestStudioReplay::sliderAndButtonsMoveMarkers()
{
    const EpisodeReplay &r = *m_dock->replay();
    const ReplayOverlay &overlay = m_dock->tool()->overlay();
    m_dock->slider()->setValue(10);
    QCOMPARE(m_dock->step(), 10);
    QCOMPARE(overlay.step(), 10);
    QCOMPARE(m_dock->clockLabel()->text(), QStringLiteral("t = 10 · 1 h 40 min into the shift (09:40)"));
    // Find a step where a patrol alone on its cell moves to a cell of its own (the greedy on
    // Mesa mostly settles on its best cell), then press the forward button.
    const auto alone = [&](int p, int k) {
        for (int j = 0; j < r.agents(); ++j)
            if (j != p && r.node(k, j) == r.node(k, p))
                return false;
        return true;
    };
    int t = 0, i = -1;
    for (; t < 50 && i < 0; ++t)
        for (int p = 0; p < r.agents() && i < 0; ++p)
            if (alone(p, t) && alone(p, t + 1) && r.node(t, p) != r.node(t + 1, p))
                i = p;
    --t;
    QVERIFY(i >= 0);
    m_dock->setStep(t);
    QCOMPARE(overlay.markerWorldPosition(i, overlay.step()), cellCentre(r.node(t, i)));
    const QPointF before = m_view->viewport().worldToScreen(cellCentre(r.node(t, i)));
    const QPointF after = m_view->viewport().worldToScreen(cellCentre(r.node(t + 1, i)));
    QTest::mouseClick(m_dock->forwardButton(), Qt::LeftButton);
    QCOMPARE(m_dock->step(), t + 1);
    QCOMPARE(m_dock->slider()->value(), t + 1);
    QCOMPARE(overlay.markerWorldPosition(i, overlay.step()), cellCentre(r.node(t + 1, i)));
    // On screen: the patrol's colour is now at its new cell's centre.
    // (beside the centre, where the marker's number is written)
    const QImage image = m_view->grab().toImage();
    const qreal dpr = image.devicePixelRatio();
    const QPointF sample = after + QPointF(0.6 * overlay.markerRadius(m_view->viewport()), 0.0);
    const QColor seen = image.pixelColor((sample * dpr).toPoint());
    const QColor colour = PatrolPalette::colour(i);
    QVERIFY2(std::abs(seen.red() - colour.red()) < 40 && std::abs(seen.green() - colour.green()) < 40 && std::abs(seen.blue() - colour.blue()) < 40,
             qPrintable(seen.name() + QStringLiteral(" vs ") + colour.name()));
    Q_UNUSED(before);
    QTest::mouseClick(m_dock->backButton(), Qt::LeftButton);
    QCOMPARE(m_dock->step(), t);
    QCOMPARE(overlay.markerWorldPosition(i, overlay.step()), cellCentre(r.node(t, i)));
    // The ends clamp.
    m_dock->setStep(0);
    m_dock->stepBack();
    QCOMPARE(m_dock->step(), 0);
    m_dock->setStep(99);
    QCOMPARE(m_dock->step(), 50);
    m_dock->stepForward();
    QCOMPARE(m_dock->step(), 50);
}

void TestStudioReplay::forwardBackAndSeekAgree()
{
    m_dock->selectPatrol(1);
    m_dock->slider()->setValue(20);
    const State seek = state();
    m_dock->setStep(0);
    QVERIFY(state() != seek);
    for (int k = 0; k < 20; ++k)
        QTest::mouseClick(m_dock->forwardButton(), Qt::LeftButton);
    QCOMPARE(m_dock->step(), 20);
    QVERIFY(state() == seek);
    m_dock->setStep(40);
    for (int k = 0; k < 20; ++k)
        m_dock->stepBack();
    QCOMPARE(m_dock->step(), 20);
    QVERIFY(state() == seek);
    // The Top ψ counter follows the replay.
    const EpisodeReplay &r = *m_dock->replay();
    m_dock->setPsi(10);
    QCOMPARE(m_dock->topLabel()->text(), QStringLiteral("Top 10 %: %1 / 30 visited").arg(r.frame(20).topVisited[2]));
}

void TestStudioReplay::patrolPanelShowsReplayValues_data()
{
    QTest::addColumn<int>("patrol");
    QTest::addColumn<int>("t");
    QTest::newRow("patrol 0 at t = 1") << 0 << 1;
    QTest::newRow("patrol 2 at t = 17") << 2 << 17;
    QTest::newRow("patrol 4 at t = 50") << 4 << 50;
}

void TestStudioReplay::patrolPanelShowsReplayValues()
{
    QFETCH(int, patrol);
    QFETCH(int, t);
    QSignalSpy selected(m_dock.get(), &ReplayDock::patrolSelected);
    m_dock->patrolList()->setCurrentRow(patrol);
    QCOMPARE(selected.count(), 1);
    QCOMPARE(m_dock->selectedPatrol(), patrol);
    m_dock->setStep(t);
    const EpisodeReplay &r = *m_dock->replay();
    const ReplayPatrol &p = r.frame(t).patrols[static_cast<size_t>(patrol)];
    ObservationBoxWidget *box = m_dock->observationBox();
    QCOMPARE(box->rows(), 13); // the greedy sees L = 6
    QCOMPARE(box->cols(), 13);
    QCOMPARE(box->crimes(), p.crimes);
    QCOMPARE(box->visits(), p.visits);
    // The centre, recomputed from the graph: round_half_even(est / vis) over vis.
    const int node = p.node;
    const int vis = r.frame(t).visits[static_cast<size_t>(node)];
    const double value = std::nearbyint(m_graph->est(node) / std::max(vis, 1));
    QCOMPARE(box->cellText(6, 6), QStringLiteral("%1\n%2").arg(static_cast<int>(value)).arg(vis));
    // Top-left entry: the cell L rows north and L columns west.
    const int32_t code = m_graph->codeAt(m_graph->row(node) + 6, m_graph->col(node) - 6);
    if (code == PatrolGraph::kNoNodeCode)
        QCOMPARE(box->cellText(0, 0), QStringLiteral("—"));
    else if (code == PatrolGraph::kAuxiliaryCode)
        QCOMPARE(box->cellText(0, 0), QStringLiteral("aux"));
    // The mask of its node.
    for (int d = 0; d < 9; ++d)
        QCOMPARE(m_dock->directionLabel(d)->isEnabled(), m_graph->actionMask(node)[d] != 0.0f);
    // The reward terms of the step that led to t, and R = R' + ΣR'.
    const double terms[6] = {p.reward.ratio, p.reward.explorationBonus, p.reward.lowInterestPenalty, p.reward.individual, p.reward.cooperativeSum, p.reward.total};
    for (int k = 0; k < 6; ++k)
        QCOMPARE(m_dock->rewardLabel(k)->text(), ReplayDock::formatReward(terms[k]));
    QCOMPARE(m_dock->rewardLabel(5)->text(), ReplayDock::formatReward(p.reward.individual + p.reward.cooperativeSum));
    double sum = 0.0;
    for (const ReplayPatrol &q : r.frame(t).patrols)
        sum += q.reward.individual;
    QVERIFY(std::abs(sum - p.reward.cooperativeSum) < 1e-9);
    QCOMPARE(ReplayDock::formatReward(53.75), QStringLiteral("53.75"));
    QCOMPARE(ReplayDock::formatReward(-12.1), QStringLiteral("−12.1"));
    QCOMPARE(ReplayDock::formatReward(0.4), QStringLiteral("0.4"));
}

void TestStudioReplay::rewardBreakdownShownForSpecExample_data()
{
    QTest::addColumn<int>("patrol");
    QTest::addColumn<QStringList>("labels"); // ratio, bonus, penalty, R', ΣR', R as shown
    // model-spec §4.4 (ν = −25, η = 10, α = 5, N = 3), printed by the dock.
    QTest::newRow("agent 0 enters est 37.5") << 0 << QStringList{"3.75", "50", "0", "53.75", "16.65", "70.4"};
    QTest::newRow("agent 1 stays, vis 3") << 1 << QStringList{"0.4", "0", "−12.5", "−12.1", "16.65", "4.55"};
    QTest::newRow("agent 2 auxiliary") << 2 << QStringList{"0", "0", "−25", "−25", "16.65", "−8.35"};
}

void TestStudioReplay::rewardBreakdownShownForSpecExample()
{
    QFETCH(int, patrol);
    QFETCH(QStringList, labels);
    // The fixture of TestEnvWorkedExamples::rewardExample: starts 0, 2, 3; everyone waits once,
    // then agent 0 enters node 1 (est 37.5), agent 1 stays on node 2 (est 12), agent 2 steps onto
    // the auxiliary node 4.
    auto graph = std::make_shared<const PatrolGraph>(patrol::testing::makeTable(
        {{5, 0, true, 0.0}, {5, 1, true, 37.5}, {5, 5, true, 12.0}, {5, 8, true, 1.0}, {5, 9, false, 3.0}}, {{{5, 0}, {5, 1}}, {{5, 8}, {5, 9}}}));
    ScenarioConfig config;
    config.agents = 3;
    config.lineOfSight = 1;
    config.steps = 2;
    EpisodeRun run;
    run.starts = {0, 2, 3};
    run.routes = {{0, 1}, {2, 2}, {3, 4}};
    m_dock->showReplay(std::make_shared<const EpisodeReplay>(graph, config, run, RouteKind::PostStep));
    QCOMPARE(m_dock->slider()->maximum(), 2);
    m_dock->selectPatrol(patrol);
    m_dock->setStep(2);
    QStringList shown;
    for (int k = 0; k < 6; ++k)
        shown << m_dock->rewardLabel(k)->text();
    QCOMPARE(shown, labels);
    // The patrol's mask: agent 0 on node 1 may go west (to node 0) or stay.
    if (patrol == 0) {
        for (int d = 0; d < 9; ++d)
            QCOMPARE(m_dock->directionLabel(d)->isEnabled(), d == 3 || d == 4);
    }
}

void TestStudioReplay::clickOnMarkerSelectsPatrol()
{
    m_dock->setStep(5);
    const int i = lonePatrol(5);
    QVERIFY(i >= 0);
    const QPointF screen = m_view->viewport().worldToScreen(cellCentre(m_dock->replay()->node(5, i)));
    QSignalSpy selected(m_dock.get(), &ReplayDock::patrolSelected);
    QTest::mouseClick(m_view.get(), Qt::LeftButton, {}, screen.toPoint());
    QCOMPARE(selected.count(), 1);
    QCOMPARE(m_dock->selectedPatrol(), i);
    QCOMPARE(m_dock->patrolList()->currentRow(), i);
    QCOMPARE(m_dock->tool()->overlay().selectedPatrol(), i);
    // The observation box outline on the map: 13 × 13 cells around the patrol.
    const QRectF box = m_dock->tool()->overlay().observationBoxWorld(i);
    QCOMPARE(box.width(), 13 * m_result->cellSize);
    QCOMPARE(box.center(), cellCentre(m_dock->replay()->node(5, i)));
}

void TestStudioReplay::secondRequestWhileLoading()
{
    // Two requests in a row: the second is shown (once), the first is not lost in between.
    QSignalSpy shown(m_dock.get(), &ReplayDock::episodeShown);
    m_dock->showEpisode(ReplaySource{QString(), 0, kSeed, StartMode::Random, 5});
    m_dock->showEpisode(ReplaySource{QString(), 1, kSeed, StartMode::Random, 5});
    QVERIFY(shown.wait(10000));
    QTest::qWait(100);
    QCOMPARE(shown.count(), 1);
    QCOMPARE(m_dock->replay()->run().episode, 1);
    QCOMPARE(m_dock->episodeSpin()->value(), 1);
    for (int i = 0; i < 5; ++i)
        QCOMPARE(m_dock->replay()->node(50, i), m_reference.runs[1].routes[static_cast<size_t>(i)][50]);
}

void TestStudioReplay::playAdvances()
{
    m_dock->setSpeed(16);
    QSignalSpy steps(m_dock.get(), &ReplayDock::stepChanged);
    m_dock->play();
    QVERIFY(m_dock->isPlaying());
    QVERIFY(m_dock->playButton()->isChecked());
    QVERIFY(steps.wait(2000));
    QVERIFY(steps.wait(2000));
    m_dock->pause();
    QVERIFY(!m_dock->isPlaying());
    const int at = m_dock->step();
    QVERIFY(at >= 2);
    QTest::qWait(200);
    QCOMPARE(m_dock->step(), at);
}

void TestStudioReplay::exports()
{
    QTemporaryDir dir;
    m_dock->selectPatrol(0);
    m_dock->setStep(25);
    const QString png = dir.filePath(QStringLiteral("frame.png"));
    QVERIFY2(m_dock->exportFrame(png), qPrintable(m_dock->lastError()));
    const QImage image(png);
    QCOMPARE(image.size(), m_view->size());
    // The exported frame shows the selected patrol at its node.
    const ReplayOverlay &overlay = m_dock->tool()->overlay();
    const QPointF at = m_view->viewport().worldToScreen(overlay.markerWorldPosition(0, 25)) + QPointF(0.6 * overlay.markerRadius(m_view->viewport()), 0.0);
    const QColor seen = image.pixelColor(at.toPoint()), colour = PatrolPalette::colour(0);
    QVERIFY2(std::abs(seen.red() - colour.red()) < 30 && std::abs(seen.green() - colour.green()) < 30 && std::abs(seen.blue() - colour.blue()) < 30,
             qPrintable(seen.name() + QStringLiteral(" vs ") + colour.name()));
    const QString svg = dir.filePath(QStringLiteral("frame.svg"));
    QVERIFY2(m_dock->exportFrame(svg), qPrintable(m_dock->lastError()));
    QFile svgFile(svg);
    QVERIFY(svgFile.open(QIODevice::ReadOnly));
    const QByteArray svgText = svgFile.readAll();
    QVERIFY(svgText.contains("<svg"));
    QVERIFY(svgText.contains(PatrolPalette::colour(0).name().toLatin1()));
    QVERIFY(!m_dock->exportFrame(dir.filePath(QStringLiteral("frame.bmp"))));
    QVERIFY(m_dock->lastError().contains(QStringLiteral(".png or .svg")));

    const QString folder = dir.filePath(QStringLiteral("frames"));
    QSignalSpy written(m_dock.get(), &ReplayDock::framesExported);
    QVERIFY2(m_dock->exportFrames(folder), qPrintable(m_dock->lastError()));
    QVERIFY(m_dock->isExporting());
    m_dock->setStep(30); // the GUI goes on while the frames are written
    QVERIFY(written.wait(20000));
    QCOMPARE(written.first().at(1).toInt(), 51);
    QVERIFY(!m_dock->isExporting());
    const QStringList frames = QDir(folder).entryList(QStringList() << QStringLiteral("*.png"), QDir::Files, QDir::Name);
    QCOMPARE(frames.size(), 51);
    QCOMPARE(frames.first(), QStringLiteral("frame_000.png"));
    QCOMPARE(frames.last(), QStringLiteral("frame_050.png"));
    QVERIFY(QImage(QDir(folder).filePath(QStringLiteral("frame_000.png"))) != QImage(QDir(folder).filePath(QStringLiteral("frame_050.png"))));
    // Frame 25 of the sequence is the frame exported at t = 25 (same view, same overlay).
    QCOMPARE(QImage(QDir(folder).filePath(QStringLiteral("frame_025.png"))).convertToFormat(QImage::Format_ARGB32), image.convertToFormat(QImage::Format_ARGB32));

    // The routes carry the wall-clock times of the shift's date and start, with the local UTC offset.
    const QByteArray savedZone = qgetenv("TZ");
    qputenv("TZ", "Europe/Stockholm");
    auto *date = m_dock->findChild<QDateEdit *>(QStringLiteral("replayShiftDate"));
    auto *start = m_dock->findChild<QTimeEdit *>(QStringLiteral("replayShiftStart"));
    QVERIFY(date && start);
    QCOMPARE(date->date(), QDate::currentDate());
    date->setDate(QDate(2026, 12, 17));
    start->setTime(QTime(8, 0));
    const QString gpx = dir.filePath(QStringLiteral("routes.gpx"));
    const bool exported = m_dock->exportRoutes(gpx);
    savedZone.isNull() ? qunsetenv("TZ") : qputenv("TZ", savedZone);
    QVERIFY2(exported, qPrintable(m_dock->lastError()));
    QFile gpxFile(gpx);
    QVERIFY(gpxFile.open(QIODevice::ReadOnly));
    const QByteArray gpxText = gpxFile.readAll();
    QCOMPARE(gpxText.count("<trkpt "), 5 * 51);
    QVERIFY(gpxText.contains("<time>2026-12-17T08:00:00+01:00</time>"));
    QVERIFY(gpxText.contains("<time>2026-12-17T16:20:00+01:00</time>"));

    // Along the streets (off by default): the same steps, their positions the points StreetPath
    // gives, so the first vertex of each line is on a street rather than at a cell centre.
    QVERIFY(!m_dock->followStreetsBox()->isChecked());
    m_dock->followStreetsBox()->setChecked(true);
    const QString along = dir.filePath(QStringLiteral("along.geojson"));
    QVERIFY2(m_dock->exportRoutes(along), qPrintable(m_dock->lastError()));
    RouteExportSettings settings;
    settings.epsg = m_result->epsg;
    settings.cellSize = m_result->cellSize;
    settings.shiftStart = QDateTime(QDate(2026, 12, 17), QTime(8, 0));
    const StreetPath streets(m_result->streets, m_result->cellSize);
    settings.streets = &streets;
    const std::vector<RouteLine> expected = RouteExport::routeLines(*m_dock->replay(), settings);
    GDALAllRegister();
    GDALDatasetUniquePtr ds(GDALDataset::Open(along.toUtf8().constData(), GDAL_OF_VECTOR));
    QVERIFY(ds);
    int patrol = 0;
    for (auto &f : *ds->GetLayer(0)) {
        const OGRLineString *line = f->GetGeometryRef()->toLineString();
        QCOMPARE(line->getNumPoints(), int(expected[size_t(patrol)].lonLat.size()));
        QVERIFY(std::abs(line->getX(0) - expected[size_t(patrol)].lonLat[0].x()) < 1e-7);
        QVERIFY(std::abs(line->getY(0) - expected[size_t(patrol)].lonLat[0].y()) < 1e-7);
        ++patrol;
    }
    QCOMPARE(patrol, 5);
    m_dock->followStreetsBox()->setChecked(false);
}

void TestStudioReplay::mainWindowHasReplayDock()
{
    studio::testing::BuildLog log;
    std::unique_ptr<MainWindow> window(studio::testing::newTestWindow(studio::testing::fakeBuilder(&log, QThread::currentThread())));
    QVERIFY(QTest::qWaitForWindowExposed(window.get()));
    ReplayDock *dock = window->replayDock();
    QVERIFY(dock);
    QVERIFY(window->tabifiedDockWidgets(window->statisticsDock()).contains(dock));
    bool toggle = false;
    for (QAction *menu : window->menuBar()->actions())
        if (menu->menu())
            for (QAction *a : menu->menu()->actions())
                if (a->menu())
                    toggle = toggle || a->menu()->actions().contains(dock->toggleViewAction());
    QVERIFY(toggle);
}

QTEST_MAIN(TestStudioReplay)
#include "TestStudioReplay.moc"
