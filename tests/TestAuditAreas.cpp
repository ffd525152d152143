#include "audit/AreaLayer.h"
#include "PatrolError.h"
#include "TestEnvFixtures.h"

#include <QTemporaryDir>
#include <QTest>

#include <gdal_priv.h>
#include <ogrsf_frmts.h>

#include <cmath>

using namespace patrol;
using namespace patrol::testing;

// Areas and people: which cells fall in which polygon, and the shares and exposure ratios by hand.
class TestAuditAreas : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void initTestCase();
    void sharesByHand();
    void readsPolygonLayer();
    void rejectsBadLayers_data();
    void rejectsBadLayers();

private:
    // Two rectangles side by side over the line fixture's cells (row 0, cols 0..3, 50 m cells:
    // centres x = 25, 75, 125, 175, y = 25): "west" x 0..100 and "east" x 100..200.
    QString writeAreas(const QString &name, bool withCrs, OGRFieldType weightType, double westX0 = 0.0) const;

    QTemporaryDir m_dir;
};

void TestAuditAreas::initTestCase()
{
    QVERIFY(m_dir.isValid());
    GDALAllRegister();
}

QString TestAuditAreas::writeAreas(const QString &name, bool withCrs, OGRFieldType weightType, double westX0) const
{
    const QString path = m_dir.filePath(name);
    GDALDriver *driver = GetGDALDriverManager()->GetDriverByName("GPKG");
    GDALDatasetUniquePtr ds(driver->Create(path.toUtf8().constData(), 0, 0, 0, GDT_Unknown, nullptr));
    OGRSpatialReference utm;
    utm.importFromEPSG(32612);
    OGRLayer *layer = ds->CreateLayer("areas", withCrs ? &utm : nullptr, wkbPolygon, nullptr);
    OGRFieldDefn nameField("hood", OFTString);
    OGRFieldDefn weightField("pop", weightType);
    layer->CreateField(&nameField);
    layer->CreateField(&weightField);
    const struct
    {
        const char *name;
        double x0, x1;
        const char *pop;
    } areas[] = {{"west", westX0, 100.0, "300"}, {"east", 100.0, 200.0, "100"}};
    for (const auto &a : areas) {
        OGRFeature feature(layer->GetLayerDefn());
        feature.SetField("hood", a.name);
        feature.SetField("pop", a.pop);
        OGRLinearRing ring;
        ring.addPoint(a.x0, 0.0);
        ring.addPoint(a.x1, 0.0);
        ring.addPoint(a.x1, 50.0);
        ring.addPoint(a.x0, 50.0);
        ring.closeRings();
        OGRPolygon polygon;
        polygon.addRing(&ring);
        feature.SetGeometry(&polygon);
        if (layer->CreateFeature(&feature) != OGRERR_NONE)
            return QString();
    }
    return path;
}

void TestAuditAreas::sharesByHand()
{
    // The line fixture of TestAuditMetrics: p = (0, .25, .5, .25), q = (.1, .2, .3, .4); nodes 0, 1 in
    // "west" (weight 300), nodes 2, 3 in "east" (weight 100); weight shares .75 and .25.
    const AreaLayer layer({{QStringLiteral("west"), 300.0}, {QStringLiteral("east"), 100.0}, {QStringLiteral("empty"), 50.0}}, {0, 0, 1, 1});
    const auto shares = layer.shares({0.0, 0.25, 0.5, 0.25}, {0.1, 0.2, 0.3, 0.4}, {0, 1, 2, 3});
    QCOMPARE(shares.size(), size_t(2)); // "empty" holds no zone cell
    const AreaShare &west = shares[0], &east = shares[1];
    QCOMPARE(west.cells, 2);
    QCOMPARE(west.patrolShare, 0.25);                                  // 0 + .25
    QVERIFY(std::abs(west.crimeShare - 0.3) < 1e-15);                  // .1 + .2
    QCOMPARE(west.weightShare, 0.75);                                  // 300 / 400
    QVERIFY(std::abs(*west.exposureRatio - 0.25 / 0.75) < 1e-15);      // a third of its people's share
    QCOMPARE(east.patrolShare, 0.75);                                  // .5 + .25
    QVERIFY(std::abs(east.crimeShare - 0.7) < 1e-15);                  // .3 + .4
    QCOMPARE(*east.exposureRatio, 3.0);                                // .75 / .25
    QVERIFY(east.highest && !east.lowest);
    QVERIFY(west.lowest && !west.highest);
}

void TestAuditAreas::readsPolygonLayer()
{
    const CellTable cells = makeLine(4);
    const AreaLayer layer = AreaLayer::read(writeAreas(QStringLiteral("areas.gpkg"), true, OFTInteger), QStringLiteral("hood"),
                                            QStringLiteral("pop"), cells, 32612, 50.0);
    QCOMPARE(layer.epsg(), 32612);
    QCOMPARE(layer.areas().size(), size_t(2));
    QCOMPARE(layer.areas()[0].name, QStringLiteral("west"));
    QCOMPARE(layer.areas()[0].weight, 300.0);
    // Centres x = 25, 75 in west (0..100); 125, 175 in east.
    QCOMPARE(layer.nodeArea(), (std::vector<int>{0, 0, 1, 1}));
}

void TestAuditAreas::rejectsBadLayers_data()
{
    QTest::addColumn<bool>("withCrs");
    QTest::addColumn<int>("weightType");
    QTest::addColumn<QString>("weightField");
    QTest::addColumn<double>("westX0");
    QTest::addColumn<QString>("message");
    QTest::newRow("no CRS") << false << int(OFTInteger) << "pop" << 0.0 << "the layer has no CRS";
    QTest::newRow("missing field") << true << int(OFTInteger) << "people" << 0.0 << "there is no field \"people\" (--weight-field)";
    QTest::newRow("text weight") << true << int(OFTString) << "pop" << 0.0 << "expected a number";
    // Both rectangles moved off the cells: no cell centre lies in an area.
    QTest::newRow("no cell in any area") << true << int(OFTInteger) << "pop" << 90.0 << "no zone cell lies in any area";
}

void TestAuditAreas::rejectsBadLayers()
{
    QFETCH(bool, withCrs);
    QFETCH(int, weightType);
    QFETCH(QString, weightField);
    QFETCH(double, westX0);
    QFETCH(QString, message);
    CellTable cells = makeLine(4);
    if (westX0 > 0.0)
        cells = makeTable({{10, 0, true, 1.0}, {10, 1, true, 2.0}}); // row 10: y = 525, above both areas
    const QString path = writeAreas(QStringLiteral("bad-%1.gpkg").arg(QTest::currentDataTag()).replace(QLatin1Char(' '), QLatin1Char('-')), withCrs,
                                    static_cast<OGRFieldType>(weightType), westX0);
    try {
        AreaLayer::read(path, QStringLiteral("hood"), weightField, cells, 32612, 50.0);
        QFAIL("accepted");
    } catch (const PatrolError &e) {
        QVERIFY2(e.message().contains(message), qPrintable(e.message()));
        QVERIFY2(e.message().contains(path), qPrintable(e.message()));
    }
}

QTEST_GUILESS_MAIN(TestAuditAreas)
#include "TestAuditAreas.moc"
