// The README's walkthrough as a test: from an empty studio to a saved project with a drawn zone and
// a built grid, on the analyst's own data (here the classroom synthetic city, written as a
// GeoPackage with layers streets, crimes and zone), with the keyboard and the mouse: Ctrl+N, open
// the streets and the crimes (the data shows at once, without a zone), Ctrl+D and clicks to draw a
// zone, Enter, Ctrl+B, save. With PATROL_SCREENSHOT_DIR set it also saves the screenshots of the
// README there (walkthrough-data.png, walkthrough-draw.png, walkthrough-grid.png).

#include "MapView.h"
#include "TestStudioFixtures.h"
#include "TestTiming.h"
#include "ZoneDrawTool.h"
#include "grid/GridBuilder.h"
#include "StudioProject.h"
#include "TrainingCurves.h"
#include "studio/RunController.h"
#include "studio/TrainingDock.h"
#include "studio/TrainingTask.h"

#include "studio/QCustomPlotSupport.h"
#include "studio/ZoneListModel.h"
#include "synth/SyntheticCity.h"

#include <QSignalSpy>
#include <QStandardPaths>
#include <QTabWidget>
#include <QTest>

using namespace patrol;
using namespace patrol::studio;

class TestStudioWalkthrough : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void emptyStudioToSavedProject();

private:
    // Paints the map until a paint starts no background render: the cache is then current.
    static void waitForMap(MapView *map)
    {
        QSignalSpy rendered(map, &MapView::renderFinished);
        for (int i = 0; i < 10; ++i) {
            map->repaint();
            if (!map->isRendering())
                return;
            QVERIFY(rendered.wait(10000));
        }
        QFAIL("the map kept rendering");
    }
    static void shoot(QWidget *window, const char *name)
    {
        const QString dir = qEnvironmentVariable("PATROL_SCREENSHOT_DIR");
        if (!dir.isEmpty())
            QVERIFY(window->grab().save(dir + QLatin1Char('/') + QLatin1String(name)));
    }
};

void TestStudioWalkthrough::emptyStudioToSavedProject()
{
    QStandardPaths::setTestModeEnabled(true);
    QTemporaryDir dir;
    const SyntheticCityResult city = SyntheticCity::generate(SyntheticCityConfig::classroom(), dir.filePath(QStringLiteral("city.gpkg")));

    StudioOptions options;
    options.showDialogs = false;
    options.restoreWindowState = false;
    MainWindow window(options); // the real GridBuilder, no project
    window.resize(1400, 860);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QSignalSpy shown(&window, &MainWindow::gridShown);
    QSignalSpy errors(&window, &MainWindow::errorReported);

    // File > New Project (Ctrl+N), then File > Open Streets / Open Crimes.
    QTest::keyClick(&window, Qt::Key_N, Qt::ControlModifier);
    QVERIFY(window.session()->project() == StudioProject());
    QVERIFY(window.importer()->openStreets(city.path, QStringLiteral("streets")));
    CrimeSource crimes;
    crimes.path = city.path;
    crimes.layer = QStringLiteral("crimes");
    QVERIFY(window.importer()->openCrimes(crimes));
    while (window.session()->buildTask()->isRunning() || shown.isEmpty())
        QVERIFY2(shown.wait(20000), qPrintable(errors.isEmpty() ? QString() : errors.last().at(0).toString()));
    // Without a zone the data is shown (no cells yet), in the UTM zone of the streets: EPSG:32612.
    QCOMPARE(window.session()->result()->epsg, 32612);
    QCOMPARE(int(window.session()->result()->streets.size()), city.streetFeatures);
    QCOMPARE(int(window.session()->result()->crimes.size()), city.crimes);
    QCOMPARE(window.session()->result()->cells.size(), 0);
    waitForMap(window.mapView());
    shoot(&window, "walkthrough-data.png");

    // Zone > Draw Zone (Ctrl+D): click five vertices inside the city's zone, then Enter.
    MapView *map = window.mapView();
    QTest::keyClick(&window, Qt::Key_D, Qt::ControlModifier);
    QCOMPARE(map->tool(), window.zoneDrawTool());
    const QRectF z = city.zoneRect;
    const std::vector<QPointF> corners{{z.left() + 0.10 * z.width(), z.top() + 0.15 * z.height()},
                                       {z.left() + 0.70 * z.width(), z.top() + 0.05 * z.height()},
                                       {z.left() + 0.90 * z.width(), z.top() + 0.55 * z.height()},
                                       {z.left() + 0.55 * z.width(), z.top() + 0.90 * z.height()},
                                       {z.left() + 0.15 * z.width(), z.top() + 0.70 * z.height()}};
    std::vector<QPointF> clicked;
    for (const QPointF &w : corners) {
        const QPoint pixel = map->viewport().worldToScreen(w).toPoint();
        QTest::mouseClick(map, Qt::LeftButton, {}, pixel);
        clicked.push_back(map->viewport().screenToWorld(pixel));
    }
    QTest::mouseMove(map, map->viewport().worldToScreen(corners[0]).toPoint() + QPoint(30, 10));
    shoot(&window, "walkthrough-draw.png");
    QTest::keyClick(map, Qt::Key_Return);
    QCOMPARE(window.session()->zoneModel()->rowCount(), 1);
    QCOMPARE(window.session()->project().zones.size(), size_t(1));
    QVERIFY(window.session()->project().zones[0].source.wkt.startsWith(QStringLiteral("POLYGON")));
    const std::vector<QPointF> &ring = window.session()->zoneModel()->entry(0).ring;
    QCOMPARE(ring.size(), clicked.size());
    for (size_t i = 0; i < ring.size(); ++i)
        QVERIFY(QLineF(ring[i], clicked[i]).length() < 1e-6);

    // Grid > Build Grid (Ctrl+B).
    shown.clear();
    QTest::keyClick(&window, Qt::Key_B, Qt::ControlModifier);
    while (window.session()->buildTask()->isRunning() || shown.isEmpty())
        QVERIFY2(shown.wait(20000), qPrintable(errors.isEmpty() ? QString() : errors.last().at(0).toString()));
    const GridBuildResult direct = GridBuilder::build(window.session()->project().gridRequest());
    QVERIFY(direct.cells.size() > 50);
    QCOMPARE(window.session()->result()->cells.size(), direct.cells.size());
    QCOMPARE(window.session()->result()->statistics.zoneNodes, direct.statistics.zoneNodes);
    QCOMPARE(window.session()->result()->statistics.crimesKept, direct.statistics.crimesKept);
    map->setTool(nullptr);
    waitForMap(map);
    shoot(&window, "walkthrough-grid.png");

    // File > Save Project: everything needed to reopen it is in the file.
    const QString projectPath = dir.filePath(QStringLiteral("my-city.patrolproj"));
    QVERIFY(window.session()->saveProject(projectPath));
    QVERIFY(!window.session()->isModified());
    const StudioProject saved = StudioProject::load(projectPath);
    QVERIFY(saved == window.session()->project());
    QCOMPARE(saved.streets.path, city.path);
    QCOMPARE(saved.crimes.layer, QStringLiteral("crimes"));
    QCOMPARE(saved.zones.size(), size_t(1));
    QCOMPARE(GridBuilder::build(saved.gridRequest()).cells.size(), direct.cells.size());

    // A short training run from the Training dock (lean networks, 8 iterations of 40 episodes),
    // into "<project>-runs/" next to the project.
    TrainingDock *training = window.trainingDock();
    training->show();
    training->raise();
    training->setLearnOverride([](LearnConfig &c) {
        c.episodesPerIteration = 40;
        c.totalEnvSteps = 8 * 40 * 50;
        c.evaluationEvery = 2;
        c.evaluationEpisodes = 20;
    });
    QSignalSpy finished(training->task(), &TrainingTask::finished);
    QVERIFY(training->startTraining());
    QVERIFY(training->runs()->currentRunDir().startsWith(dir.filePath(QStringLiteral("my-city-runs/"))));
    QVERIFY(finished.wait(patrol::testing::scaledMs(120000)));
    QCOMPARE(training->curves()->steps.size(), 8);
    QCOMPARE(window.session()->project().runs.size(), 1);
    QVERIFY(window.session()->isModified()); // the project now refers to the run
    waitForMap(map);
    training->tabs()->setCurrentIndex(2); // coverage, with the greedy dashed
    training->plot(2)->replot();
    shoot(&window, "walkthrough-training.png");
    QVERIFY(errors.isEmpty());
}

QTEST_MAIN(TestStudioWalkthrough)
#include "TestStudioWalkthrough.moc"
