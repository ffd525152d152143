#include "grid/BackgroundLayer.h"
#include "PatrolError.h"

#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <cpl_string.h>
#include <gdal_priv.h>
#include <ogrsf_frmts.h>

#include <cmath>
#include <functional>

using namespace patrol;

// Background layers read into the working CRS: rasters the test writes (GeoTIFF, paletted, in
// UTM and in lon/lat) and vector layers, checked against values known without GDAL: on UTM zone
// 31N's central meridian (lon 3°) easting is 500 000 m by definition, and latitude 45° lies at
// northing 0.9996 × 4 984 944.378 m (the WGS 84 meridian arc) = 4 982 950.400 m.
class TestBackgroundLayer : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void initTestCase();
    void rasterInItsOwnCrs();
    void rasterClippedToTheArea();
    void rasterShrunkToMaxSide();
    void rasterReprojectedFromLonLat();
    void palettedRasterWithNoData();
    void tiledRasters_data();
    void tiledRasters();
    void vectorReprojected();
    void vectorOutsideTheAreaIsLeftOut();
    void sourceJsonRoundTrip();
    void rejectsBadSources_data();
    void rejectsBadSources();

private:
    struct Raster
    {
        int width = 0;
        int height = 0;
        int epsg = 0;             // 0: no CRS
        double geo[6] = {};
        std::function<int(int band, int x, int y)> value; // bands 1..3
        int bands = 3;
        bool palette = false;
        std::optional<double> noData;
    };
    QString writeRaster(const QString &name, const Raster &r) const;
    // 4 × 2 pixels of 100 m in UTM 12N from (400 000, 3 700 000), coloured by pattern().
    static Raster utmPattern();
    QString writeText(const QString &name, const QByteArray &content) const;

    QTemporaryDir m_dir;
};

namespace {

quint32 opaque(int r, int g, int b)
{
    return 0xff000000u | (quint32(r) << 16) | (quint32(g) << 8) | quint32(b);
}

// A colour per pixel of a 4 × 2 grid, distinct in every band.
int pattern(int band, int x, int y)
{
    return 10 + 60 * x + 100 * y + band;
}

// Bilinear resampling may round a channel either way.
bool closeColour(quint32 actual, quint32 expected)
{
    for (int shift : {0, 8, 16, 24})
        if (std::abs(int((actual >> shift) & 0xff) - int((expected >> shift) & 0xff)) > 1)
            return false;
    return true;
}

QString messageOf(const std::function<void()> &f)
{
    try {
        f();
    } catch (const PatrolError &e) {
        return e.message();
    }
    return {};
}

} // namespace

void TestBackgroundLayer::initTestCase()
{
    QVERIFY(m_dir.isValid());
    GDALAllRegister();
}

QString TestBackgroundLayer::writeRaster(const QString &name, const Raster &r) const
{
    const QString path = m_dir.filePath(name);
    GDALDriver *driver = GetGDALDriverManager()->GetDriverByName("GTiff");
    GDALDatasetUniquePtr ds(driver->Create(path.toUtf8().constData(), r.width, r.height, r.bands, GDT_Byte, nullptr));
    double geo[6];
    std::copy(std::begin(r.geo), std::end(r.geo), geo);
    ds->SetGeoTransform(geo);
    if (r.epsg) {
        OGRSpatialReference srs;
        srs.importFromEPSG(r.epsg);
        ds->SetSpatialRef(&srs);
    }
    for (int b = 1; b <= r.bands; ++b) {
        std::vector<GByte> values(size_t(r.width) * r.height);
        for (int y = 0; y < r.height; ++y)
            for (int x = 0; x < r.width; ++x)
                values[size_t(y) * r.width + x] = GByte(r.value(b, x, y));
        GDALRasterBand *band = ds->GetRasterBand(b);
        if (band->RasterIO(GF_Write, 0, 0, r.width, r.height, values.data(), r.width, r.height, GDT_Byte, 0, 0, nullptr) != CE_None)
            return {};
        if (r.noData)
            band->SetNoDataValue(*r.noData);
        if (r.palette) {
            GDALColorTable table;
            const GDALColorEntry red{200, 30, 40, 255}, blue{20, 40, 220, 255};
            table.SetColorEntry(1, &red);
            table.SetColorEntry(2, &blue);
            band->SetColorTable(&table);
        }
    }
    return path;
}

TestBackgroundLayer::Raster TestBackgroundLayer::utmPattern()
{
    Raster r;
    r.width = 4;
    r.height = 2;
    r.epsg = 32612;
    const double geo[6] = {400000, 100, 0, 3700200, 0, -100};
    std::copy(std::begin(geo), std::end(geo), r.geo);
    r.value = pattern;
    return r;
}

QString TestBackgroundLayer::writeText(const QString &name, const QByteArray &content) const
{
    const QString path = m_dir.filePath(name);
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly) || f.write(content) != content.size())
        return {};
    return path;
}

void TestBackgroundLayer::rasterInItsOwnCrs()
{
    // 4 × 2 pixels of 100 m in UTM 12N, read into the same CRS: every pixel as written.
    const Raster r = utmPattern();
    BackgroundSource source;
    source.path = writeRaster(QStringLiteral("rgb.tif"), r);
    const BackgroundLayer layer = BackgroundLayer::read(source, 32612, QRectF());
    QCOMPARE(layer.kind, BackgroundLayer::Kind::Raster);
    QCOMPARE(layer.width, 4);
    QCOMPARE(layer.height, 2);
    QCOMPARE(layer.world.left(), 400000.0);
    QCOMPARE(layer.world.right(), 400400.0);
    QCOMPARE(layer.world.top(), 3700000.0);
    QCOMPARE(layer.world.bottom(), 3700200.0);
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 4; ++x)
            QVERIFY2(closeColour(layer.argb[size_t(y) * 4 + x], opaque(pattern(1, x, y), pattern(2, x, y), pattern(3, x, y))),
                     qPrintable(QString::number(layer.argb[size_t(y) * 4 + x], 16)));
    QVERIFY2(layer.description.contains(QStringLiteral("4 × 2 px")), qPrintable(layer.description));
}

void TestBackgroundLayer::rasterClippedToTheArea()
{
    const Raster r = utmPattern();
    BackgroundSource source;
    source.path = writeRaster(QStringLiteral("clip.tif"), r);
    // The western half, and a little beyond the raster to the west and south.
    const QRectF area(QPointF(399000, 3699000), QPointF(400200, 3700200));
    const BackgroundLayer layer = BackgroundLayer::read(source, 32612, area);
    QCOMPARE(layer.width, 2);
    QCOMPARE(layer.height, 2);
    QCOMPARE(layer.world.left(), 400000.0);
    QCOMPARE(layer.world.right(), 400200.0);
    QVERIFY(closeColour(layer.argb[0], opaque(pattern(1, 0, 0), pattern(2, 0, 0), pattern(3, 0, 0))));
    QVERIFY(closeColour(layer.argb[3], opaque(pattern(1, 1, 1), pattern(2, 1, 1), pattern(3, 1, 1))));
    // An area that misses the raster: nothing to draw, and said so.
    const BackgroundLayer away = BackgroundLayer::read(source, 32612, QRectF(QPointF(0, 0), QPointF(1000, 1000)));
    QVERIFY(away.isEmpty());
    QVERIFY(away.description.contains(QLatin1String("does not overlap")));
}

void TestBackgroundLayer::rasterShrunkToMaxSide()
{
    Raster r;
    r.width = 400;
    r.height = 40;
    r.epsg = 32612;
    const double geo[6] = {400000, 10, 0, 3700400, 0, -10};
    std::copy(std::begin(geo), std::end(geo), r.geo);
    r.value = [](int, int x, int) { return x < 200 ? 0 : 250; };
    BackgroundSource source;
    source.path = writeRaster(QStringLiteral("wide.tif"), r);
    const BackgroundLayer layer = BackgroundLayer::read(source, 32612, QRectF(), 100);
    QCOMPARE(layer.width, 100);
    QCOMPARE(layer.height, 10);
    QCOMPARE(layer.argb.size(), size_t(1000));
    QCOMPARE(layer.argb[10], opaque(0, 0, 0));      // well inside the west half
    QCOMPARE(layer.argb[90], opaque(250, 250, 250)); // well inside the east half
}

void TestBackgroundLayer::rasterReprojectedFromLonLat()
{
    // Quadrants around (lon 3°, lat 45°): NW red, NE green, SW blue, SE white, each 0.01°.
    Raster r;
    r.width = 2;
    r.height = 2;
    r.epsg = 4326;
    const double geo[6] = {2.99, 0.01, 0, 45.01, 0, -0.01};
    std::copy(std::begin(geo), std::end(geo), r.geo);
    r.value = [](int band, int x, int y) {
        static const int colours[2][2][3] = {{{255, 0, 0}, {0, 255, 0}}, {{0, 0, 255}, {255, 255, 255}}};
        return colours[y][x][band - 1];
    };
    BackgroundSource source;
    source.path = writeRaster(QStringLiteral("lonlat.tif"), r);
    const BackgroundLayer layer = BackgroundLayer::read(source, 32631, QRectF());
    QVERIFY(layer.world.contains(QPointF(500000.0, 4982950.4)));
    QVERIFY2(std::abs(layer.world.center().x() - 500000.0) < 1.0, qPrintable(QString::number(layer.world.center().x(), 'f', 3)));
    // 0.02° of longitude at 45° is about 1 576 m, 0.02° of latitude about 2 222 m.
    QVERIFY2(std::abs(layer.world.width() - 1576.0) < 30.0, qPrintable(QString::number(layer.world.width())));
    QVERIFY2(std::abs(layer.world.height() - 2222.0) < 30.0, qPrintable(QString::number(layer.world.height())));
    const auto at = [&](double fx, double fy) { // fractions from the west and from the north
        return layer.argb[size_t(int(fy * layer.height)) * layer.width + size_t(int(fx * layer.width))];
    };
    QCOMPARE(at(0.25, 0.25), opaque(255, 0, 0));
    QCOMPARE(at(0.75, 0.25), opaque(0, 255, 0));
    QCOMPARE(at(0.25, 0.75), opaque(0, 0, 255));
    QCOMPARE(at(0.75, 0.75), opaque(255, 255, 255));
}

void TestBackgroundLayer::palettedRasterWithNoData()
{
    Raster r;
    r.width = 3;
    r.height = 1;
    r.epsg = 32612;
    r.bands = 1;
    r.palette = true;
    r.noData = 0;
    const double geo[6] = {400000, 100, 0, 3700100, 0, -100};
    std::copy(std::begin(geo), std::end(geo), r.geo);
    r.value = [](int, int x, int) { return x; }; // 0 (no data), 1 (red), 2 (blue)
    BackgroundSource source;
    source.path = writeRaster(QStringLiteral("palette.tif"), r);
    const BackgroundLayer layer = BackgroundLayer::read(source, 32612, QRectF());
    QCOMPARE(layer.width, 3);
    QCOMPARE(layer.argb[0] >> 24, 0u);
    QCOMPARE(layer.argb[1], opaque(200, 30, 40));
    QCOMPARE(layer.argb[2], opaque(20, 40, 220));
}

void TestBackgroundLayer::tiledRasters_data()
{
    QTest::addColumn<QByteArray>("driver");
    QTest::addColumn<QString>("file");
    QTest::addColumn<QString>("layer"); // the tile table to read; empty: the file's first raster
    QTest::newRow("GeoPackage tiles") << QByteArray("GPKG") << "tiles.gpkg" << QString();
    QTest::newRow("GeoPackage tiles, table named") << QByteArray("GPKG") << "named.gpkg" << "orthophoto";
    QTest::newRow("MBTiles") << QByteArray("MBTiles") << "tiles.mbtiles" << QString();
    // Two tile tables: the one named is read (a decoy table of another colour is written first).
    QTest::newRow("GeoPackage, second of two tables") << QByteArray("GPKG") << "two.gpkg" << "second";
}

void TestBackgroundLayer::tiledRasters()
{
    // One colour over 2 km of web mercator around (lon 3°, lat 45°), written by GDAL's tile
    // drivers (both store web-mercator tiles), read back into UTM 31 N.
    QFETCH(QByteArray, driver);
    QFETCH(QString, file);
    QFETCH(QString, layer);
    GDALDriver *mem = GetGDALDriverManager()->GetDriverByName("MEM");
    GDALDatasetUniquePtr source(mem->Create("", 256, 256, 3, GDT_Byte, nullptr));
    // lon 3° is x = 333 958.47 m in EPSG:3857; lat 45° is y = 5 621 521.49 m.
    double geo[6] = {333958.47 - 1000, 2000.0 / 256, 0, 5621521.49 + 1000, 0, -2000.0 / 256};
    source->SetGeoTransform(geo);
    OGRSpatialReference mercator;
    mercator.importFromEPSG(3857);
    source->SetSpatialRef(&mercator);
    const int colour[3] = {30, 120, 210};
    for (int b = 0; b < 3; ++b) {
        std::vector<GByte> band(256 * 256, GByte(colour[b]));
        QCOMPARE(source->GetRasterBand(b + 1)->RasterIO(GF_Write, 0, 0, 256, 256, band.data(), 256, 256, GDT_Byte, 0, 0, nullptr), CE_None);
    }
    const QString path = m_dir.filePath(file);
    CPLStringList options;
    if (layer == QLatin1String("second")) {
        GDALDatasetUniquePtr decoy(mem->Create("", 256, 256, 3, GDT_Byte, nullptr));
        decoy->SetGeoTransform(geo);
        decoy->SetSpatialRef(&mercator);
        for (int b = 1; b <= 3; ++b) {
            std::vector<GByte> band(256 * 256, GByte(250));
            QCOMPARE(decoy->GetRasterBand(b)->RasterIO(GF_Write, 0, 0, 256, 256, band.data(), 256, 256, GDT_Byte, 0, 0, nullptr), CE_None);
        }
        CPLStringList first;
        first.SetNameValue("RASTER_TABLE", "first");
        GDALDatasetUniquePtr(GetGDALDriverManager()->GetDriverByName("GPKG")->CreateCopy(path.toUtf8().constData(), decoy.get(), FALSE, first.List(), nullptr, nullptr));
        options.SetNameValue("APPEND_SUBDATASET", "YES");
    }
    if (!layer.isEmpty())
        options.SetNameValue("RASTER_TABLE", layer.toUtf8().constData());
    GDALDatasetUniquePtr written(GetGDALDriverManager()->GetDriverByName(driver.constData())->CreateCopy(path.toUtf8().constData(), source.get(), FALSE,
                                                                                                         options.List(), nullptr, nullptr));
    QVERIFY(written);
    written.reset();
    BackgroundSource s;
    s.path = path;
    s.layer = layer;
    const BackgroundLayer read = BackgroundLayer::read(s, 32631, QRectF(QPointF(499000, 4982000), QPointF(501000, 4984000)));
    QCOMPARE(read.kind, BackgroundLayer::Kind::Raster);
    QVERIFY(read.width > 0 && read.height > 0);
    QVERIFY(read.world.contains(QPointF(500000.0, 4982950.4)));
    const quint32 centre = read.argb[size_t(read.height / 2) * read.width + size_t(read.width / 2)];
    QVERIFY2(closeColour(centre, opaque(30, 120, 210)), qPrintable(QString::number(centre, 16)));
}

void TestBackgroundLayer::vectorReprojected()
{
    BackgroundSource source;
    source.path = writeText(QStringLiteral("features.geojson"), R"({"type": "FeatureCollection", "features": [
        {"type": "Feature", "properties": {"name": "pump"}, "geometry": {"type": "Point", "coordinates": [3, 45]}},
        {"type": "Feature", "properties": {}, "geometry": {"type": "MultiPoint", "coordinates": [[3, 45.001], [3, 44.999]]}},
        {"type": "Feature", "properties": {}, "geometry": {"type": "LineString", "coordinates": [[3, 45], [3, 45.01]]}},
        {"type": "Feature", "properties": {}, "geometry": {"type": "Polygon", "coordinates": [
            [[2.99, 44.99], [3.01, 44.99], [3.01, 45.01], [2.99, 45.01], [2.99, 44.99]],
            [[2.999, 44.999], [3.001, 44.999], [3.001, 45.001], [2.999, 45.001], [2.999, 44.999]]]}}]})");
    const BackgroundLayer layer = BackgroundLayer::read(source, 32631, QRectF());
    QCOMPARE(layer.kind, BackgroundLayer::Kind::Vector);
    QCOMPARE(layer.points.size(), size_t(3));
    QVERIFY(std::abs(layer.points[0].x() - 500000.0) < 0.01);
    QVERIFY2(std::abs(layer.points[0].y() - 4982950.40) < 0.01, qPrintable(QString::number(layer.points[0].y(), 'f', 3)));
    QCOMPARE(layer.lines.size(), size_t(1));
    QCOMPARE(layer.lines[0].size(), size_t(2));
    QVERIFY(std::abs(layer.lines[0][1].x() - 500000.0) < 0.01);
    // 0.01° of latitude north of 45°: about 1 111.4 m on the meridian, times 0.9996.
    QVERIFY(std::abs(layer.lines[0][1].y() - layer.lines[0][0].y() - 1111.0) < 2.0);
    QCOMPARE(layer.polygons.size(), size_t(1));
    QCOMPARE(layer.polygons[0].size(), size_t(2));
    QCOMPARE(layer.polygons[0][0].size(), size_t(5));
    QVERIFY2(layer.description.contains(QLatin1String("4 feature(s)")), qPrintable(layer.description));
}

void TestBackgroundLayer::vectorOutsideTheAreaIsLeftOut()
{
    BackgroundSource source;
    source.path = writeText(QStringLiteral("two-points.geojson"), R"({"type": "FeatureCollection", "features": [
        {"type": "Feature", "properties": {}, "geometry": {"type": "Point", "coordinates": [3, 45]}},
        {"type": "Feature", "properties": {}, "geometry": {"type": "Point", "coordinates": [3.5, 45.5]}}]})");
    const QRectF area(QPointF(499000, 4982000), QPointF(501000, 4984000));
    const BackgroundLayer layer = BackgroundLayer::read(source, 32631, area);
    QCOMPARE(layer.points.size(), size_t(1));
    QVERIFY(area.contains(layer.points[0]));
}

void TestBackgroundLayer::sourceJsonRoundTrip()
{
    BackgroundSource s;
    s.path = QStringLiteral("/data/pumps.gpkg");
    s.layer = QStringLiteral("pumps");
    s.visible = false;
    s.opacity = 0.25;
    s.colour = QStringLiteral("#123abc");
    QCOMPARE(BackgroundSource::fromJson(s.toJson(), QStringLiteral("ctx")), s);
    QCOMPARE(s.displayName(), QStringLiteral("pumps (pumps)"));
    QVERIFY(!s.isConnectionString());
    BackgroundSource wms;
    wms.path = QStringLiteral("WMS:https://example.org/wms?SERVICE=WMS");
    QVERIFY(wms.isConnectionString());
    wms.path = QStringLiteral("<GDAL_WMS><Service name=\"TMS\"/></GDAL_WMS>");
    QVERIFY(wms.isConnectionString());
    QCOMPARE(messageOf([] { BackgroundSource::fromJson(QJsonObject{{QStringLiteral("path"), QStringLiteral("a.tif")}, {QStringLiteral("opacity"), 2}},
                                                        QStringLiteral("ctx")); }),
             QStringLiteral("ctx: field \"opacity\" must be a number from 0 to 1"));
    QCOMPARE(messageOf([] { BackgroundSource::fromJson(QJsonObject{{QStringLiteral("path"), QStringLiteral("a.tif")}, {QStringLiteral("colour"), QStringLiteral("red")}},
                                                        QStringLiteral("ctx")); }),
             QStringLiteral("ctx: field \"colour\" must be a colour as #rrggbb"));
    QCOMPARE(messageOf([] { BackgroundSource::fromJson(QJsonObject{}, QStringLiteral("ctx")); }),
             QStringLiteral("ctx: field \"path\" must be the layer's file or GDAL connection string"));
}

void TestBackgroundLayer::rejectsBadSources_data()
{
    QTest::addColumn<QString>("kind");
    QTest::addColumn<QString>("message");
    QTest::newRow("missing") << "missing" << "the file does not exist";
    QTest::newRow("not a map") << "text" << "is not a map file that PatrolStudio can read (GDAL:";
    QTest::newRow("raster without a CRS") << "nocrs" << "the raster has no coordinate reference system";
    QTest::newRow("no such layer") << "layer" << "no layer \"pumps\"; the layers are: two-points";
}

void TestBackgroundLayer::rejectsBadSources()
{
    QFETCH(QString, kind);
    QFETCH(QString, message);
    BackgroundSource source;
    if (kind == QLatin1String("missing")) {
        source.path = m_dir.filePath(QStringLiteral("nothing.tif"));
    } else if (kind == QLatin1String("text")) {
        source.path = writeText(QStringLiteral("notes.txt"), "just some notes\n");
    } else if (kind == QLatin1String("nocrs")) {
        Raster r;
        r.width = 2;
        r.height = 2;
        const double geo[6] = {400000, 100, 0, 3700200, 0, -100};
        std::copy(std::begin(geo), std::end(geo), r.geo);
        r.value = pattern;
        source.path = writeRaster(QStringLiteral("nocrs.tif"), r);
    } else {
        source.path = writeText(QStringLiteral("two-points.geojson"), R"({"type": "FeatureCollection", "features": [
            {"type": "Feature", "properties": {}, "geometry": {"type": "Point", "coordinates": [3, 45]}}]})");
        source.layer = QStringLiteral("pumps");
    }
    const QString error = messageOf([&] { BackgroundLayer::read(source, 32612, QRectF()); });
    QVERIFY2(error.startsWith(QStringLiteral("background layer ") + source.path), qPrintable(error));
    QVERIFY2(error.contains(message), qPrintable(error));
}

QTEST_GUILESS_MAIN(TestBackgroundLayer)
#include "TestBackgroundLayer.moc"
