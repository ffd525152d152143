// Background layers in the studio, on the real Mesa sample and the real builder: the sample's
// schools (a real vector layer, 8 points in the GeoDaNet data), a GeoTIFF the test writes, an XYZ
// tile service read through GDAL's own WMS driver from file:// tiles (offline), and the Layers
// dock's add, order, opacity, remove and the project round trip.
#include "TestStudioFixtures.h"
#include "TestPaths.h"

#include "MapView.h"
#include "studio/BackgroundLoader.h"
#include "studio/LayersDock.h"
#include "studio/MainWindow.h"

#include <QListWidget>
#include <QPainter>
#include <QPushButton>
#include <QSignalSpy>
#include <QSlider>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <gdal_priv.h>

using namespace patrol;
using namespace patrol::studio;
using namespace patrol::studio::testing;

class TestStudioBackgrounds : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void initTestCase();
    void init();
    void cleanup();
    void sampleShowsItsSchools();
    void rasterAddedInTheDock();
    void dockOrdersHidesAndRemoves();
    void unreadableFileIsReported();
    void xyzTilesThroughGdal();

private:
    // Waits until every background layer is read (or failed).
    bool waitForBackgrounds();
    // A GeoTIFF in EPSG:4326 over Mesa (lon -111.86..-111.80, lat 33.38..33.44) in one colour.
    QString writeMesaRaster(const QString &name, QColor colour) const;
    // The map's layers only (no grid layers, no overlays), at the centre of `world`.
    QColor backgroundPixelAt(QPointF world) const;

    QTemporaryDir m_dir;
    std::unique_ptr<MainWindow> m_window;
    StudioSession *m_session = nullptr;
};

void TestStudioBackgrounds::initTestCase()
{
    QStandardPaths::setTestModeEnabled(true);
    QVERIFY(m_dir.isValid());
    GDALAllRegister();
}

void TestStudioBackgrounds::init()
{
    StudioOptions options;
    options.showDialogs = false;
    options.restoreWindowState = false;
    m_window = std::make_unique<MainWindow>(options);
    m_window->resize(1200, 800);
    m_window->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_window.get()));
    m_session = m_window->session();
    QSignalSpy grids(m_session, &StudioSession::gridChanged);
    QVERIFY(m_session->openProject(TestPaths::resources(u"/samples/mesa/mesa.patrolproj")));
    QVERIFY(grids.wait(60000));
    QVERIFY(waitForBackgrounds());
}

void TestStudioBackgrounds::cleanup()
{
    m_window.reset();
}

bool TestStudioBackgrounds::waitForBackgrounds()
{
    return QTest::qWaitFor(
        [&] {
            if (m_session->backgrounds()->isLoading())
                return false;
            for (const MapBackground &b : m_session->backgrounds()->backgrounds())
                if (!b.layer && b.error.isEmpty())
                    return false;
            return true;
        },
        30000);
}

QString TestStudioBackgrounds::writeMesaRaster(const QString &name, QColor colour) const
{
    const QString path = m_dir.filePath(name);
    GDALDriver *driver = GetGDALDriverManager()->GetDriverByName("GTiff");
    GDALDatasetUniquePtr ds(driver->Create(path.toUtf8().constData(), 60, 60, 3, GDT_Byte, nullptr));
    double geo[6] = {-111.86, 0.001, 0, 33.44, 0, -0.001};
    ds->SetGeoTransform(geo);
    OGRSpatialReference wgs84;
    wgs84.importFromEPSG(4326);
    ds->SetSpatialRef(&wgs84);
    const int values[3] = {colour.red(), colour.green(), colour.blue()};
    for (int b = 0; b < 3; ++b) {
        std::vector<GByte> band(60 * 60, GByte(values[b]));
        if (ds->GetRasterBand(b + 1)->RasterIO(GF_Write, 0, 0, 60, 60, band.data(), 60, 60, GDT_Byte, 0, 0, nullptr) != CE_None)
            return {};
    }
    return path;
}

QColor TestStudioBackgrounds::backgroundPixelAt(QPointF world) const
{
    MapRenderer renderer = m_window->mapView()->renderer();
    MapStyle style = renderer.style();
    for (LayerStyle &l : style.layers)
        l.visible = false;
    style.showLegend = style.showScaleBar = style.showNorthArrow = false;
    renderer.setStyle(style);
    renderer.setZones({});
    QImage image(QSize(21, 21), QImage::Format_ARGB32);
    QPainter painter(&image);
    renderer.render(painter, MapViewport(world, 1.0, image.size()));
    painter.end();
    return image.pixelColor(10, 10);
}

void TestStudioBackgrounds::sampleShowsItsSchools()
{
    const std::vector<MapBackground> &backgrounds = m_session->backgrounds()->backgrounds();
    QCOMPARE(backgrounds.size(), size_t(1));
    QVERIFY2(backgrounds[0].error.isEmpty(), qPrintable(backgrounds[0].error));
    QCOMPARE(backgrounds[0].layer->kind, BackgroundLayer::Kind::Vector);
    QCOMPARE(backgrounds[0].layer->points.size(), size_t(8));
    // In the working CRS (UTM 12N), near the streets: inside the area read around them.
    const QRectF area = BackgroundLoader::areaAround(*m_session->result());
    for (const QPointF &p : backgrounds[0].layer->points)
        QVERIFY(area.contains(p));
    // The map and the Layers dock show it.
    QCOMPARE(m_window->mapView()->renderer().backgrounds().size(), size_t(1));
    QCOMPARE(m_window->layersDock()->backgroundList()->count(), 1);
    QCOMPARE(m_window->layersDock()->backgroundList()->item(0)->text(), QStringLiteral("schools"));
    QVERIFY(m_window->layersDock()->backgroundList()->item(0)->toolTip().contains(QLatin1String("8 feature(s)")));
}

void TestStudioBackgrounds::rasterAddedInTheDock()
{
    const QString tif = writeMesaRaster(QStringLiteral("green.tif"), QColor(10, 200, 30));
    QVERIFY(!tif.isEmpty());
    LayersDock *dock = m_window->layersDock();
    dock->addBackground(tif);
    QVERIFY(m_session->isModified());
    QVERIFY(waitForBackgrounds());
    const std::vector<MapBackground> &backgrounds = m_session->backgrounds()->backgrounds();
    QCOMPARE(backgrounds.size(), size_t(2));
    QCOMPARE(backgrounds[1].source.path, tif);
    QVERIFY2(backgrounds[1].error.isEmpty(), qPrintable(backgrounds[1].error));
    QCOMPARE(backgrounds[1].layer->kind, BackgroundLayer::Kind::Raster);
    // On the map, at the default opacity 0.6 over the background colour (242, 241, 237):
    // 0.6 × (10, 200, 30) + 0.4 × (242, 241, 237) = (102.8, 216.4, 112.8).
    const QPointF centre = backgrounds[1].layer->world.center();
    const QColor pixel = backgroundPixelAt(centre);
    QVERIFY2(std::abs(pixel.red() - 103) <= 2 && std::abs(pixel.green() - 216) <= 2 && std::abs(pixel.blue() - 113) <= 2, qPrintable(pixel.name()));
    // The top row is the new layer; its opacity slider sets the project's opacity.
    QCOMPARE(dock->backgroundList()->currentRow(), 0);
    dock->backgroundOpacitySlider()->setValue(100);
    QCOMPARE(m_session->project().backgrounds[1].opacity, 1.0);
    QCOMPARE(backgroundPixelAt(centre), QColor(10, 200, 30));
    // Saved and opened again: the same layers, the raster's path relative to the project.
    const QString project = m_dir.filePath(QStringLiteral("with-raster.patrolproj"));
    QVERIFY(m_session->saveProject(project));
    QFile f(project);
    QVERIFY(f.open(QIODevice::ReadOnly));
    QVERIFY(f.readAll().contains("\"path\": \"green.tif\""));
    QSignalSpy grids(m_session, &StudioSession::gridChanged);
    QVERIFY(m_session->openProject(project));
    QVERIFY(grids.wait(60000));
    QVERIFY(waitForBackgrounds());
    QCOMPARE(m_session->project().backgrounds.size(), size_t(2));
    QCOMPARE(m_session->project().backgrounds[1].path, tif);
    QCOMPARE(m_session->project().backgrounds[1].opacity, 1.0);
    QCOMPARE(backgroundPixelAt(centre), QColor(10, 200, 30));
}

void TestStudioBackgrounds::dockOrdersHidesAndRemoves()
{
    const QString red = writeMesaRaster(QStringLiteral("red.tif"), QColor(220, 20, 20));
    LayersDock *dock = m_window->layersDock();
    dock->addBackground(red);
    QVERIFY(waitForBackgrounds());
    dock->backgroundOpacitySlider()->setValue(100);
    const QPointF centre = m_session->backgrounds()->backgrounds()[1].layer->world.center();
    QCOMPARE(backgroundPixelAt(centre), QColor(220, 20, 20));
    // Lowered under the schools: the order of the project changes (the raster first).
    QVERIFY(dock->lowerBackgroundButton()->isEnabled());
    dock->lowerBackgroundButton()->click();
    QCOMPARE(m_session->project().backgrounds[0].path, red);
    QCOMPARE(dock->backgroundList()->item(1)->text(), QStringLiteral("red"));
    QCOMPARE(dock->backgroundList()->currentRow(), 1);
    QVERIFY(!dock->lowerBackgroundButton()->isEnabled());
    // Hidden: unticked in the list, not drawn.
    dock->backgroundList()->item(1)->setCheckState(Qt::Unchecked);
    QVERIFY(!m_session->project().backgrounds[0].visible);
    QCOMPARE(backgroundPixelAt(centre), MapRenderer::backgroundColour());
    // Removed: the project keeps the schools only.
    dock->backgroundList()->setCurrentRow(1);
    dock->removeBackgroundButton()->click();
    QCOMPARE(m_session->project().backgrounds.size(), size_t(1));
    QCOMPARE(QFileInfo(m_session->project().backgrounds[0].path).fileName(), QStringLiteral("schools.shp"));
    QCOMPARE(m_window->mapView()->renderer().backgrounds().size(), size_t(1));
}

void TestStudioBackgrounds::unreadableFileIsReported()
{
    const QString notes = m_dir.filePath(QStringLiteral("notes.txt"));
    QFile f(notes);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("not a map\n");
    f.close();
    QSignalSpy errors(m_session, &StudioSession::errorReported);
    m_window->layersDock()->addBackground(notes);
    QVERIFY(errors.wait(30000));
    const QString message = errors.first().first().toString();
    QVERIFY2(message.startsWith(QStringLiteral("background layer ") + notes) && message.contains(QLatin1String("is not a map file that PatrolStudio can read")),
             qPrintable(message));
    QVERIFY(waitForBackgrounds());
    // The row stays (it is in the project) and says why it shows nothing.
    QListWidgetItem *row = m_window->layersDock()->backgroundList()->item(0);
    QCOMPARE(row->text(), QStringLiteral("notes"));
    QVERIFY(row->toolTip().contains(QLatin1String("is not a map file")));
}

void TestStudioBackgrounds::xyzTilesThroughGdal()
{
    // Zoom level 1 of the web-mercator square: four 256 px tiles {z}/{x}/{y}.png; Mesa (lon < 0,
    // lat > 0) lies in tile x 0, y 0, the north-west one. Each tile has its own colour.
    const QString root = m_dir.filePath(QStringLiteral("tiles"));
    GDALDriver *mem = GetGDALDriverManager()->GetDriverByName("MEM");
    GDALDriver *png = GetGDALDriverManager()->GetDriverByName("PNG");
    const QColor colours[2][2] = {{QColor(200, 40, 40), QColor(40, 200, 40)}, {QColor(40, 40, 200), QColor(200, 200, 40)}}; // [y][x]
    for (int x = 0; x < 2; ++x)
        for (int y = 0; y < 2; ++y) {
            QVERIFY(QDir().mkpath(QStringLiteral("%1/1/%2").arg(root).arg(x)));
            GDALDatasetUniquePtr tile(mem->Create("", 256, 256, 3, GDT_Byte, nullptr));
            const QColor c = colours[y][x];
            const int values[3] = {c.red(), c.green(), c.blue()};
            for (int b = 0; b < 3; ++b) {
                std::vector<GByte> band(256 * 256, GByte(values[b]));
                QCOMPARE(tile->GetRasterBand(b + 1)->RasterIO(GF_Write, 0, 0, 256, 256, band.data(), 256, 256, GDT_Byte, 0, 0, nullptr), CE_None);
            }
            const QString file = QStringLiteral("%1/1/%2/%3.png").arg(root).arg(x).arg(y);
            GDALDatasetUniquePtr written(png->CreateCopy(file.toUtf8().constData(), tile.get(), FALSE, nullptr, nullptr, nullptr));
            QVERIFY(written);
        }
    const QString url = QStringLiteral("file://%1/{z}/{x}/{y}.png").arg(root);
    const QString path = BackgroundSource::tileServicePath(url, 1);
    QVERIFY(path.startsWith(QLatin1String("<GDAL_WMS>")));
    BackgroundSource source;
    source.path = path;
    std::vector<BackgroundSource> sources = m_session->project().backgrounds;
    sources.push_back(source);
    m_session->setBackgrounds(sources);
    QVERIFY(waitForBackgrounds());
    const MapBackground &tiles = m_session->backgrounds()->backgrounds()[1];
    QVERIFY2(tiles.error.isEmpty(), qPrintable(tiles.error));
    QCOMPARE(tiles.layer->kind, BackgroundLayer::Kind::Raster);
    const quint32 centre = tiles.layer->argb[size_t(tiles.layer->height / 2) * tiles.layer->width + size_t(tiles.layer->width / 2)];
    QCOMPARE(QColor::fromRgba(centre), QColor(200, 40, 40));
}

QTEST_MAIN(TestStudioBackgrounds)
#include "TestStudioBackgrounds.moc"
