// File › New Synthetic City… (teaching mode): the dialog's presets and parameters give
// the SyntheticCityConfig they show; the studio generates exactly what SyntheticCity::generate
// writes for that config (every feature compared, read back with OGR), opens a project on it
// with streets, crimes and the zone, and ends with the grid GridBuilder builds from the same file
// (cells and statistics). The same workflow as with data files, without any.

#include "TestStudioFixtures.h"
#include "grid/GridBuilder.h"
#include "studio/MainWindow.h"
#include "studio/SyntheticCityDialog.h"
#include "studio/SyntheticCityPreview.h"
#include "synth/SyntheticCity.h"

#include <QAction>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QTest>

#include <gdal_priv.h>
#include <ogrsf_frmts.h>

using namespace patrol;
using namespace patrol::studio;

namespace {

// Every feature of every layer as "layer|field=value;...|WKT", in file order.
QStringList features(const QString &path)
{
    GDALAllRegister();
    QStringList out;
    GDALDatasetUniquePtr ds(GDALDataset::Open(path.toUtf8().constData(), GDAL_OF_VECTOR | GDAL_OF_READONLY));
    if (!ds)
        return out;
    for (const char *name : {"streets", "crimes", "zone"}) {
        OGRLayer *layer = ds->GetLayerByName(name);
        if (!layer) {
            out << QStringLiteral("%1 missing").arg(QLatin1String(name));
            continue;
        }
        for (auto &f : *layer) {
            QStringList fields;
            for (int k = 0; k < f->GetFieldCount(); ++k)
                fields << QStringLiteral("%1=%2").arg(QString::fromUtf8(f->GetFieldDefnRef(k)->GetNameRef()), QString::fromUtf8(f->GetFieldAsString(k)));
            char *wkt = nullptr;
            if (const OGRGeometry *g = f->GetGeometryRef())
                g->exportToWkt(&wkt);
            out << QStringLiteral("%1|%2|%3").arg(QLatin1String(name), fields.join(QLatin1Char(';')), QString::fromUtf8(wkt ? wkt : ""));
            CPLFree(wkt);
        }
    }
    return out;
}

} // namespace

class TestStudioSyntheticCity : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void presets_data();
    void presets();
    void parametersAndPreview();
    void generatesAndBuildsTheGrid();
    void badFolderIsReported();
};

void TestStudioSyntheticCity::presets_data()
{
    QTest::addColumn<QString>("preset");
    QTest::newRow("classroom") << "classroom";
    QTest::newRow("large") << "large";
}

void TestStudioSyntheticCity::presets()
{
    QFETCH(QString, preset);
    SyntheticCityDialog dialog;
    dialog.setPreset(preset);
    const SyntheticCityConfig expected = preset == QLatin1String("large") ? SyntheticCityConfig::large() : SyntheticCityConfig::classroom();
    QCOMPARE(dialog.preset(), preset);
    QVERIFY(dialog.config() == expected);
    QCOMPARE(dialog.blocksXBox()->value(), expected.blocksX);
    QCOMPARE(dialog.crimesBox()->value(), expected.crimes);
    QCOMPARE(dialog.hotspotsBox()->value(), expected.hotspots);
    QCOMPARE(dialog.spreadBox()->value(), expected.hotspotSpread);
}

void TestStudioSyntheticCity::parametersAndPreview()
{
    SyntheticCityDialog dialog;
    dialog.resize(900, 520);
    dialog.show();
    QVERIFY(QTest::qWaitForWindowExposed(&dialog));
    QSignalSpy previewed(&dialog, &SyntheticCityDialog::previewUpdated);
    // Editing a parameter leaves the preset: custom, with the other values kept.
    dialog.blocksXBox()->setValue(6);
    QCOMPARE(dialog.preset(), QStringLiteral("custom"));
    dialog.blocksYBox()->setValue(5);
    dialog.spacingBox()->setValue(120);
    dialog.removedBox()->setValue(10);
    dialog.hotspotsBox()->setValue(2);
    dialog.spreadBox()->setValue(60);
    dialog.crimesBox()->setValue(300);
    dialog.seedBox()->setValue(42);
    SyntheticCityConfig expected = SyntheticCityConfig::classroom();
    expected.blocksX = 6;
    expected.blocksY = 5;
    expected.blockSpacing = 120;
    expected.removedFraction = 0.1;
    expected.hotspots = 2;
    expected.hotspotSpread = 60;
    expected.crimes = 300;
    expected.seed = 42;
    QVERIFY(dialog.config() == expected);
    // The preview shows that city (once the edits have settled).
    while (!dialog.preview()->data() || dialog.preview()->data()->crimes.size() != 300)
        QVERIFY(previewed.wait(10000));
    const SyntheticCityData data = SyntheticCity::generateData(expected);
    QCOMPARE(dialog.preview()->data()->streets.size(), data.streets.size());
    QCOMPARE(dialog.preview()->data()->removedBlocks, data.removedBlocks);
    QCOMPARE(dialog.preview()->data()->hotspots, data.hotspots);
    QCOMPARE(dialog.preview()->data()->crimes.front().position, data.crimes.front().position);
    QVERIFY(dialog.summaryLabel()->text().contains(QStringLiteral("300")));
    if (qEnvironmentVariableIsSet("PATROL_SCREENSHOTS")) {
        dialog.setPreset(QStringLiteral("classroom"));
        dialog.setFolder(QStringLiteral("/home/teacher/class"));
        previewed.clear();
        QVERIFY(previewed.wait(10000));
        dialog.grab().save(qEnvironmentVariable("PATROL_SCREENSHOTS") + QStringLiteral("/screenshot-synthetic-city.png"));
    }
}

void TestStudioSyntheticCity::generatesAndBuildsTheGrid()
{
    QTemporaryDir dir;
    SyntheticCityDialog dialog;
    dialog.setPreset(QStringLiteral("classroom"));
    dialog.seedBox()->setValue(9);
    dialog.crimesBox()->setValue(800);
    dialog.setFolder(dir.filePath(QStringLiteral("class")));
    dialog.nameEdit()->setText(QStringLiteral("town"));
    const SyntheticCityConfig config = dialog.config();
    QCOMPARE(config.seed, uint64_t{9});

    StudioOptions options;
    options.showDialogs = false;
    options.restoreWindowState = false;
    MainWindow window(options);
    window.resize(1200, 800);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    // File › New Synthetic City… is the dialog's entry point.
    const QAction *menuAction = window.findChild<QAction *>(QStringLiteral("actionNewSyntheticCity"));
    QVERIFY(menuAction);
    QVERIFY(menuAction->isEnabled());
    QSignalSpy created(window.session(), &StudioSession::syntheticCityCreated);
    QSignalSpy shown(&window, &MainWindow::gridShown);
    QSignalSpy errors(&window, &MainWindow::errorReported);
    QVERIFY(window.newSyntheticCity(config, dialog.folder(), dialog.cityName()));
    QVERIFY2(created.wait(30000), qPrintable(errors.isEmpty() ? QString() : errors.last().at(0).toString()));
    const QString projectPath = dir.filePath(QStringLiteral("class/town.patrolproj"));
    const QString gpkg = dir.filePath(QStringLiteral("class/town.gpkg"));
    QCOMPARE(created.at(0).at(0).toString(), projectPath);
    QCOMPARE(window.session()->projectPath(), projectPath);
    while (!window.session()->result() || window.session()->result()->cells.size() == 0)
        QVERIFY(shown.wait(30000));
    QVERIFY(errors.isEmpty());

    // The file equals SyntheticCity::generate's for the same config, feature by feature.
    const QString reference = dir.filePath(QStringLiteral("reference.gpkg"));
    const SyntheticCityResult generated = SyntheticCity::generate(config, reference);
    const QStringList expectedFeatures = features(reference);
    QCOMPARE(expectedFeatures.size(), generated.streetFeatures + 800 + 1);
    QCOMPARE(features(gpkg), expectedFeatures);
    // The project: the three layers, with crime types and dates.
    const StudioProject &p = window.session()->project();
    QCOMPARE(p.name, QStringLiteral("town"));
    QCOMPARE(p.streets.path, gpkg);
    QCOMPARE(p.streets.layer, QStringLiteral("streets"));
    QCOMPARE(p.crimes.layer, QStringLiteral("crimes"));
    QCOMPARE(p.crimes.typeField, QStringLiteral("type"));
    QCOMPARE(p.crimes.dateField, QStringLiteral("date"));
    QCOMPARE(p.zones.size(), size_t{1});
    QCOMPARE(p.zones[0].source.layer, QStringLiteral("zone"));
    QCOMPARE(p.zones[0].name, config.zoneName);
    QVERIFY(!window.session()->isModified());
    // The grid equals GridBuilder's on the reference file (same cells, same statistics).
    GridRequest request = generated.gridRequest();
    const GridBuildResult built = GridBuilder::build(request);
    QVERIFY(built.cells.size() > 0);
    QVERIFY(window.session()->result()->cells == built.cells);
    QCOMPARE(window.session()->result()->statistics.toJson(), built.statistics.toJson());
    QCOMPARE(window.session()->result()->statistics.crimePoints, 800);
    // Reopened from its file, the project builds the same grid again.
    MainWindow again(options);
    QSignalSpy shownAgain(&again, &MainWindow::gridShown);
    QVERIFY(again.session()->openProject(projectPath));
    while (!again.session()->result() || again.session()->result()->cells.size() == 0)
        QVERIFY(shownAgain.wait(30000));
    QCOMPARE(again.session()->result()->statistics.toJson(), built.statistics.toJson());
}

void TestStudioSyntheticCity::badFolderIsReported()
{
    QTemporaryDir dir;
    // A file where the folder should be.
    const QString blocker = dir.filePath(QStringLiteral("file"));
    QFile f(blocker);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.close();
    StudioOptions options;
    options.showDialogs = false;
    options.restoreWindowState = false;
    MainWindow window(options);
    QSignalSpy errors(&window, &MainWindow::errorReported);
    QVERIFY(!window.newSyntheticCity(SyntheticCityConfig::classroom(), blocker + QStringLiteral("/sub"), QStringLiteral("town")));
    QCOMPARE(errors.size(), 1);
    SyntheticCityConfig bad = SyntheticCityConfig::classroom();
    bad.blocksX = 0;
    QVERIFY(!window.newSyntheticCity(bad, dir.path(), QStringLiteral("town")));
    QCOMPARE(errors.size(), 2);
    QVERIFY(errors.last().at(0).toString().contains(QStringLiteral("blocks_x")));
    QVERIFY(!QFileInfo::exists(dir.filePath(QStringLiteral("town.gpkg"))));
}

QTEST_MAIN(TestStudioSyntheticCity)
#include "TestStudioSyntheticCity.moc"
