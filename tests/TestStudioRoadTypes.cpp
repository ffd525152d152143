// The road-type filter in the studio: the dialog's boxes against the names they stand for, and on
// the real West Oakland OpenStreetMap extract the whole way: leaving footways out rebuilds the
// grid without them (the same streets as the core builder given the same request), the
// Statistics dock says so, and the project file keeps the choice.
#include "TestPaths.h"

#include "StudioProject.h"
#include "grid/GridBuilder.h"
#include "studio/DataImporter.h"
#include "studio/MainWindow.h"
#include "studio/RoadTypesDialog.h"
#include "studio/StatisticsDock.h"
#include "studio/StudioSession.h"

#include <QCheckBox>
#include <QFile>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

using namespace patrol;
using namespace patrol::studio;

class TestStudioRoadTypes : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }
    void dialogBoxesAreTheNames_data();
    void dialogBoxesAreTheNames();
    void footwaysLeftOutOfTheGrid();
};

void TestStudioRoadTypes::dialogBoxesAreTheNames_data()
{
    QTest::addColumn<QStringList>("excluded");
    QTest::addColumn<QList<bool>>("checked"); // footway, platform, steps, cycleway, service
    QTest::newRow("none") << QStringList{} << QList<bool>{true, true, true, true, true};
    QTest::newRow("service and footways") << QStringList{QStringLiteral("service"), QStringLiteral("footway")}
                                          << QList<bool>{false, true, true, true, false};
    QTest::newRow("all") << QStringList{"footway", "platform", "steps", "cycleway", "service"} << QList<bool>{false, false, false, false, false};
}

void TestStudioRoadTypes::dialogBoxesAreTheNames()
{
    QFETCH(QStringList, excluded);
    QFETCH(QList<bool>, checked);
    RoadTypesDialog dialog;
    dialog.setExcluded(excluded);
    for (int k = 0; k < 5; ++k)
        QCOMPARE(dialog.box(k)->isChecked(), checked[k]);
    QCOMPARE(dialog.box(0)->text(), QStringLiteral("Footways (footway, path, pedestrian)"));
    // Unchecking steps adds it, in the fixed order footway, platform, steps, cycleway, service.
    dialog.box(2)->setChecked(false);
    QStringList expected;
    const QStringList order{"footway", "platform", "steps", "cycleway", "service"};
    for (int k = 0; k < 5; ++k)
        if (!checked[k] || k == 2)
            expected << order[k];
    QCOMPARE(dialog.excluded(), expected);
}

void TestStudioRoadTypes::footwaysLeftOutOfTheGrid()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    // A zone over West Oakland (EPSG:4326), and the Mesa crimes (far away: all dropped; the
    // extract has none of its own).
    const QString zone = dir.filePath(QStringLiteral("west-oakland.geojson"));
    {
        QFile f(zone);
        QVERIFY(f.open(QIODevice::WriteOnly));
        QVERIFY(f.write(R"({"type": "FeatureCollection", "features": [{"type": "Feature", "properties": {"name": "West Oakland"},
            "geometry": {"type": "Polygon", "coordinates": [[[-122.31, 37.80], [-122.27, 37.80], [-122.27, 37.83], [-122.31, 37.83], [-122.31, 37.80]]]}}]})")
                > 0);
    }
    StudioOptions options;
    options.showDialogs = false;
    options.restoreWindowState = false;
    MainWindow window(options);
    window.resize(1200, 800);
    StudioSession *session = window.session();
    DataImporter *importer = window.importer();
    QSignalSpy grids(session, &StudioSession::gridChanged);
    QSignalSpy errors(&window, &MainWindow::errorReported);
    QVERIFY(importer->openStreets(TestPaths::sampleData(u"/oakland/West-Oakland.osm.bz2")));
    QVERIFY(importer->openCrimes(CrimeSource{TestPaths::sampleData(u"/mesa/crimes.shp"), {}, {}, {}, {}, {}, {}}));
    importer->importZonesFrom(zone);
    QVERIFY2(grids.wait(60000), qPrintable(errors.isEmpty() ? QString() : errors.last().first().toString()));
    while (session->buildTask()->isRunning())
        QVERIFY(grids.wait(60000));
    const int allStreets = session->result()->statistics.streetFeatures;
    QCOMPARE(session->result()->statistics.streetFeaturesExcludedByRoadType, 0);

    // Footways out: the grid is built again, as the core builder builds the same request.
    grids.clear();
    QSignalSpy shownInDocks(&window, &MainWindow::gridShown);
    QVERIFY(importer->setExcludedRoadTypes({QStringLiteral("footway")}));
    QCOMPARE(session->project().streets.excludedRoadTypes, QStringList{QStringLiteral("footway")});
    QVERIFY(grids.wait(60000));
    QVERIFY(shownInDocks.wait(10000)); // the docks follow in an event of their own
    const GridStatistics &s = session->result()->statistics;
    const GridBuildResult core = GridBuilder::build(session->project().gridRequest());
    QCOMPARE(s.streetFeatures, core.statistics.streetFeatures);
    QCOMPARE(s.streetFeaturesExcludedByRoadType, core.statistics.streetFeaturesExcludedByRoadType);
    QVERIFY(s.streetFeaturesExcludedByRoadType > 0);
    QCOMPARE(s.streetFeatures + s.streetFeaturesExcludedByRoadType, allStreets);
    bool shown = false;
    for (const auto &row : window.statisticsDock()->rows())
        if (row.first == QLatin1String("Road types left out")) {
            QCOMPARE(row.second, QStringLiteral("footway (%1 streets)").arg(s.streetFeaturesExcludedByRoadType));
            shown = true;
        }
    QVERIFY(shown);

    // Saved and read back with the project.
    const QString project = dir.filePath(QStringLiteral("oakland.patrolproj"));
    QVERIFY(session->saveProject(project));
    QCOMPARE(StudioProject::load(project).streets.excludedRoadTypes, QStringList{QStringLiteral("footway")});
    // A name that is no road type is refused, and the project keeps its choice.
    QVERIFY(!importer->setExcludedRoadTypes({QStringLiteral("tram")}));
    QVERIFY(errors.last().first().toString().contains(QStringLiteral("unknown road type \"tram\"")));
    QCOMPARE(session->project().streets.excludedRoadTypes, QStringList{QStringLiteral("footway")});
}

QTEST_MAIN(TestStudioRoadTypes)
#include "TestStudioRoadTypes.moc"
