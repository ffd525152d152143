// The route sheets' street names (StreetNameIndex, rule 3): on hand-made layers in UTM 12 N
// (EPSG:32612) of parallel east-west streets with OpenStreetMap kinds, the name is the nearest
// named road within 100 m, else a named footway within it, else the nearer of the two, a tram
// platform only when nothing else has a name; the distances are the offsets in metres.

#include "grid/GridRequest.h"
#include "report/StreetNameIndex.h"

#include <QFile>
#include <QTemporaryDir>
#include <QTest>

using namespace patrol;

class TestStreetNameIndex : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void initTestCase();
    void nearestNamedStreetByKind_data();
    void nearestNamedStreetByKind();

private:
    QString write(const QString &name, const QStringList &features);
    QTemporaryDir m_dir;
};

namespace {
constexpr double kX = 400000.0, kY = 3700000.0;

// An east-west street 2 km long at northing kY + dy.
QString street(const QString &name, const QString &highway, double dy)
{
    const QString n = name.isEmpty() ? QStringLiteral("null") : QStringLiteral("\"%1\"").arg(name);
    return QStringLiteral(R"({"type": "Feature", "properties": {"name": %1, "highway": "%2"},
        "geometry": {"type": "LineString", "coordinates": [[%3, %4], [%5, %4]]}})")
        .arg(n, highway)
        .arg(kX - 1000.0, 0, 'f', 1)
        .arg(kY + dy, 0, 'f', 1)
        .arg(kX + 1000.0, 0, 'f', 1);
}
} // namespace

QString TestStreetNameIndex::write(const QString &name, const QStringList &features)
{
    const QString path = m_dir.filePath(name);
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly))
        return {};
    f.write(QStringLiteral(R"({"type": "FeatureCollection", "crs": {"type": "name", "properties": {"name": "urn:ogc:def:crs:EPSG::32612"}},
        "features": [%1]})")
                .arg(features.join(QStringLiteral(", ")))
                .toUtf8());
    return path;
}

void TestStreetNameIndex::initTestCase()
{
    QVERIFY(m_dir.isValid());
    // All four kinds: Main Street 60 m north, a named footway 10 m north, an unnamed residential
    // street 5 m north and tram platform "21" 2 m north of (kX, kY).
    QVERIFY(!write(QStringLiteral("all.geojson"), {street(QStringLiteral("Main Street"), QStringLiteral("residential"), 60),
                                                    street(QStringLiteral("Walk Path"), QStringLiteral("footway"), 10),
                                                    street(QString(), QStringLiteral("residential"), 5),
                                                    street(QStringLiteral("21"), QStringLiteral("platform"), 2)})
                 .isEmpty());
    QVERIFY(!write(QStringLiteral("platform.geojson"), {street(QString(), QStringLiteral("residential"), 5), street(QStringLiteral("21"), QStringLiteral("platform"), 2)})
                 .isEmpty());
    QVERIFY(!write(QStringLiteral("unnamed.geojson"), {street(QString(), QStringLiteral("residential"), 5)}).isEmpty());
}

void TestStreetNameIndex::nearestNamedStreetByKind_data()
{
    QTest::addColumn<QString>("file");
    QTest::addColumn<QStringList>("excluded");
    QTest::addColumn<double>("dy"); // the cell centre's offset north of kY
    QTest::addColumn<QString>("label");
    QTest::addColumn<double>("distance");
    QTest::newRow("road within 100 m beats nearer footway and platform") << "all.geojson" << QStringList{} << 0.0 << "Main Street" << 60.0;
    QTest::newRow("road 140 m away: the footway 90 m away") << "all.geojson" << QStringList{} << -80.0 << "Walk Path" << 90.0;
    QTest::newRow("both farther than 100 m: the nearer, the footway") << "all.geojson" << QStringList{} << -150.0 << "Walk Path" << 160.0;
    QTest::newRow("footways left out: the road 140 m away") << "all.geojson" << QStringList{QStringLiteral("footway")} << -80.0 << "Main Street"
                                                            << 140.0;
    QTest::newRow("only a platform is named") << "platform.geojson" << QStringList{} << 0.0 << "21" << 2.0;
    QTest::newRow("nothing named: empty, the nearest street") << "unnamed.geojson" << QStringList{} << 0.0 << "" << 5.0;
}

void TestStreetNameIndex::nearestNamedStreetByKind()
{
    QFETCH(QString, file);
    QFETCH(QStringList, excluded);
    QFETCH(double, dy);
    QFETCH(QString, label);
    QFETCH(double, distance);
    StreetSource source;
    source.path = m_dir.filePath(file);
    source.excludedRoadTypes = excluded;
    const StreetNameIndex index = StreetNameIndex::read(source, 32612);
    QVERIFY(index.hasNames());
    const StreetNameIndex::Match m = index.nearest(QPointF(kX, kY + dy));
    QCOMPARE(m.label, label);
    QVERIFY2(std::abs(m.distance - distance) < 1e-6, qPrintable(QString::number(m.distance)));
}

QTEST_GUILESS_MAIN(TestStreetNameIndex)
#include "TestStreetNameIndex.moc"
