// The synthetic city generator (teaching mode): counts worked out by hand on small
// lattices, determinism per seed, hotspot concentration against a bound derived from the Gaussian,
// the grid GridBuilder builds from it, and bad configs and outputs.

#include "CellTable.h"
#include "Feedback.h"
#include "GridCli.h"
#include "PatrolError.h"
#include "grid/GridBuilder.h"
#include "synth/SyntheticCity.h"
#include "synth/SyntheticCityConfig.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

#include <gdal_priv.h>
#include <ogrsf_frmts.h>

#include <cmath>
#include <map>

using namespace patrol;

namespace {

struct LayerCounts
{
    int streets = -1, crimes = -1, zones = -1;
    QStringList streetNames;
    QString zoneName;
    QStringList crimeTypes, crimeDates;
    std::vector<QPointF> crimePoints;
};

LayerCounts readBack(const QString &path)
{
    GDALAllRegister();
    LayerCounts c;
    GDALDatasetUniquePtr ds(GDALDataset::Open(path.toUtf8().constData(), GDAL_OF_VECTOR | GDAL_OF_READONLY));
    if (!ds)
        return c;
    if (OGRLayer *l = ds->GetLayerByName("streets")) {
        c.streets = static_cast<int>(l->GetFeatureCount());
        for (auto &f : *l)
            c.streetNames << QString::fromUtf8(f->GetFieldAsString("name"));
    }
    if (OGRLayer *l = ds->GetLayerByName("crimes")) {
        c.crimes = static_cast<int>(l->GetFeatureCount());
        for (auto &f : *l) {
            c.crimeTypes << QString::fromUtf8(f->GetFieldAsString("type"));
            c.crimeDates << QString::fromUtf8(f->GetFieldAsString("date"));
            const OGRPoint *p = f->GetGeometryRef()->toPoint();
            c.crimePoints.emplace_back(p->getX(), p->getY());
        }
    }
    if (OGRLayer *l = ds->GetLayerByName("zone")) {
        c.zones = static_cast<int>(l->GetFeatureCount());
        for (auto &f : *l)
            c.zoneName = QString::fromUtf8(f->GetFieldAsString("name"));
    }
    return c;
}

SyntheticCityConfig small(int bx, int by, std::vector<QPoint> removed)
{
    SyntheticCityConfig c;
    c.blocksX = bx;
    c.blocksY = by;
    c.removedBlocks = std::move(removed);
    c.removedFraction = 0.0;
    c.crimes = 40;
    c.hotspots = bx > 1 || by > 1 ? 1 : 0; // a 1 x 1 city has no street inside its zone
    c.zoneMargin = 30.0;
    return c;
}

bool sameData(const SyntheticCityData &a, const SyntheticCityData &b)
{
    if (a.streets.size() != b.streets.size() || a.crimes.size() != b.crimes.size() || a.hotspots != b.hotspots
        || a.removedBlocks != b.removedBlocks)
        return false;
    for (size_t k = 0; k < a.streets.size(); ++k)
        if (a.streets[k].name != b.streets[k].name || a.streets[k].points != b.streets[k].points)
            return false;
    for (size_t k = 0; k < a.crimes.size(); ++k)
        if (a.crimes[k].position != b.crimes[k].position || a.crimes[k].type != b.crimes[k].type || a.crimes[k].date != b.crimes[k].date)
            return false;
    return true;
}

QStringList entries(const QString &dir)
{
    return QDir(dir).entryList(QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot);
}

} // namespace

class TestSyntheticCity : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void names_data();
    void names();
    void counts_data();
    void counts();
    void streetNamesAroundARemovedBlock();
    void deterministicPerSeed();
    void streamsAreIndependent();
    void backgroundCrimesLieOnStreets();
    void crimesConcentrateNearHotspots();
    void typesAndDates();
    void gridOfATinyCity();
    void classroomBuilds();
    void largePresetBox();
    void configJsonRoundTrip();
    void badConfig_data();
    void badConfig();
    void badCrs_data();
    void badCrs();
    void unwritableOutput();
    void overwriteIsAtomic();
    void cancelLeavesNothing();
    void cli();
};

void TestSyntheticCity::names_data()
{
    QTest::addColumn<int>("n");
    QTest::addColumn<QString>("ordinal");
    QTest::addColumn<QString>("letters");
    QTest::newRow("1") << 1 << "1st" << "B";
    QTest::newRow("2") << 2 << "2nd" << "C";
    QTest::newRow("3") << 3 << "3rd" << "D";
    QTest::newRow("4") << 4 << "4th" << "E";
    QTest::newRow("11") << 11 << "11th" << "L";
    QTest::newRow("12") << 12 << "12th" << "M";
    QTest::newRow("13") << 13 << "13th" << "N";
    QTest::newRow("21") << 21 << "21st" << "V";
    QTest::newRow("25") << 25 << "25th" << "Z";
    QTest::newRow("26") << 26 << "26th" << "AA";
    QTest::newRow("27") << 27 << "27th" << "AB";
    QTest::newRow("52") << 52 << "52nd" << "BA";
    QTest::newRow("111") << 111 << "111th" << "DH"; // 111 = 4·26 + 7 -> D (4th letter), H
    QTest::newRow("702") << 702 << "702nd" << "AAA"; // 26 + 26² = 702
}

void TestSyntheticCity::names()
{
    QFETCH(int, n);
    QFETCH(QString, ordinal);
    QFETCH(QString, letters);
    QCOMPARE(SyntheticCity::ordinal(n), ordinal);
    QCOMPARE(SyntheticCity::letters(n), letters);
    QCOMPARE(SyntheticCity::letters(0), QStringLiteral("A"));
}

void TestSyntheticCity::counts_data()
{
    // A bx x by lattice has (by+1)·bx east-west and (bx+1)·by north-south segments, on
    // (by+1) + (bx+1) lines. A removed block drops its 4 sides; a line cut in its middle becomes
    // two features.
    QTest::addColumn<int>("bx");
    QTest::addColumn<int>("by");
    QTest::addColumn<std::vector<QPoint>>("removed");
    QTest::addColumn<int>("features");
    QTest::addColumn<int>("segments");
    QTest::newRow("1x1") << 1 << 1 << std::vector<QPoint>{} << 4 << 4;
    QTest::newRow("3x2") << 3 << 2 << std::vector<QPoint>{} << 7 << 17; // 3·3 + 4·2
    // Corner block: its sides are line ends, so no line is cut: 7 features, 17 − 4 segments.
    QTest::newRow("3x2 corner removed") << 3 << 2 << std::vector<QPoint>{{0, 0}} << 7 << 13;
    // Middle of the south row: 1st and 2nd Street are cut in two: 7 + 2 features.
    QTest::newRow("3x2 middle removed") << 3 << 2 << std::vector<QPoint>{{1, 0}} << 9 << 13;
    // Two neighbours share a side, dropped once: 17 − 7 = 10; B Avenue loses its south segment
    // only; no line is cut.
    QTest::newRow("3x2 two neighbours removed") << 3 << 2 << std::vector<QPoint>{{0, 0}, {1, 0}} << 7 << 10;
    // 4x4, the inner block (1,1) and (2,2): 5 + 5 lines; lines 2nd St, 3rd St, B Ave, C Ave are
    // cut once each (one removed block on them); 3rd St and C Ave touch both blocks: 3rd Street
    // (j = 2) loses segment 1 (top of (1,1)) and segment 2 (bottom of (2,2)), one run cut -> 2
    // features; 2nd Street loses segment 1 only -> 2; 4th Street loses segment 2 -> 2; likewise
    // B, C, D Avenue. 10 lines + 6 extra features = 16; segments 40 − 8 = 32.
    QTest::newRow("4x4 diagonal pair") << 4 << 4 << std::vector<QPoint>{{1, 1}, {2, 2}} << 16 << 32;
}

void TestSyntheticCity::counts()
{
    QFETCH(int, bx);
    QFETCH(int, by);
    QFETCH(std::vector<QPoint>, removed);
    QFETCH(int, features);
    QFETCH(int, segments);
    const SyntheticCityConfig config = small(bx, by, removed);
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("city.gpkg"));
    const SyntheticCityResult r = SyntheticCity::generate(config, path);
    QCOMPARE(r.streetFeatures, features);
    QCOMPARE(r.streetSegments, segments);
    QCOMPARE(r.removedBlocks, static_cast<int>(removed.size()));
    QCOMPARE(r.crimes, 40);
    QCOMPARE(r.backgroundCrimes, config.hotspots ? 12 : 40); // round(0.3 · 40); all without hotspots
    QCOMPARE(r.hotspots, config.hotspots);
    QCOMPARE(r.extent, QRectF(400025.0, 3700025.0, bx * 150.0, by * 150.0));
    QCOMPARE(r.zoneRect, QRectF(400055.0, 3700055.0, bx * 150.0 - 60.0, by * 150.0 - 60.0));
    const LayerCounts back = readBack(path);
    QCOMPARE(back.streets, features);
    QCOMPARE(back.crimes, 40);
    QCOMPARE(back.zones, 1);
    QCOMPARE(back.zoneName, QStringLiteral("Synthetic city"));
    QCOMPARE(entries(dir.path()), QStringList{QStringLiteral("city.gpkg")}); // no temporary left
}

void TestSyntheticCity::streetNamesAroundARemovedBlock()
{
    const SyntheticCityData d = SyntheticCity::generateData(small(3, 2, {{1, 0}}));
    QStringList names;
    for (const SyntheticStreet &s : d.streets)
        names << s.name;
    QCOMPARE(names, (QStringList{"1st Street", "1st Street", "2nd Street", "2nd Street", "3rd Street",
                                 "A Avenue", "B Avenue", "C Avenue", "D Avenue"}));
    // 1st Street west of the removed block: junctions (0,0) -> (1,0); B Avenue keeps only (1,1) -> (1,2).
    QCOMPARE(d.streets[0].points, (std::vector<QPointF>{{400025.0, 3700025.0}, {400175.0, 3700025.0}}));
    QCOMPARE(d.streets[6].points, (std::vector<QPointF>{{400175.0, 3700175.0}, {400175.0, 3700325.0}}));
    QCOMPARE(d.streets[8].points.size(), size_t(3)); // D Avenue whole: 3 junctions
}

void TestSyntheticCity::deterministicPerSeed()
{
    SyntheticCityConfig c = SyntheticCityConfig::classroom();
    const SyntheticCityData a = SyntheticCity::generateData(c);
    const SyntheticCityData b = SyntheticCity::generateData(c);
    QVERIFY(sameData(a, b));
    c.seed = 2;
    const SyntheticCityData other = SyntheticCity::generateData(c);
    QVERIFY(!sameData(a, other));
    QVERIFY(a.removedBlocks != other.removedBlocks); // 4 of 80 blocks: the same set by chance is ~1e-6
    QVERIFY(a.crimes[0].position != other.crimes[0].position);

    // The files of one seed hold the same features.
    QTemporaryDir dir;
    SyntheticCity::generate(SyntheticCityConfig::classroom(), dir.filePath(QStringLiteral("a.gpkg")));
    SyntheticCity::generate(SyntheticCityConfig::classroom(), dir.filePath(QStringLiteral("b.gpkg")));
    const LayerCounts fa = readBack(dir.filePath(QStringLiteral("a.gpkg")));
    const LayerCounts fb = readBack(dir.filePath(QStringLiteral("b.gpkg")));
    QCOMPARE(fa.streetNames, fb.streetNames);
    QCOMPARE(fa.crimeTypes, fb.crimeTypes);
    QCOMPARE(fa.crimeDates, fb.crimeDates);
    QCOMPARE(fa.crimePoints, fb.crimePoints);
    QCOMPARE(fa.crimePoints.size(), a.crimes.size());
    QCOMPARE(fa.crimePoints[5], a.crimes[5].position);
}

void TestSyntheticCity::streamsAreIndependent()
{
    SyntheticCityConfig c = SyntheticCityConfig::classroom();
    const SyntheticCityData a = SyntheticCity::generateData(c);
    c.crimes = 10;
    c.backgroundShare = 0.9;
    const SyntheticCityData b = SyntheticCity::generateData(c);
    QCOMPARE(a.removedBlocks, b.removedBlocks);
    QCOMPARE(a.hotspots, b.hotspots);
    QCOMPARE(a.streets.size(), b.streets.size());
}

void TestSyntheticCity::backgroundCrimesLieOnStreets()
{
    SyntheticCityConfig c = SyntheticCityConfig::classroom();
    c.backgroundShare = 1.0;
    const SyntheticCityData d = SyntheticCity::generateData(c);
    QCOMPARE(d.backgroundCrimes, c.crimes);
    for (const SyntheticCrime &crime : d.crimes) {
        QCOMPARE(crime.hotspot, -1);
        // On a lattice line: x or y is a whole number of spacings from the origin.
        const double u = (crime.position.x() - c.originX) / c.blockSpacing;
        const double v = (crime.position.y() - c.originY) / c.blockSpacing;
        QVERIFY2(std::abs(u - std::round(u)) < 1e-9 || std::abs(v - std::round(v)) < 1e-9,
                 qPrintable(QStringLiteral("%1 %2").arg(u).arg(v)));
    }
}

void TestSyntheticCity::crimesConcentrateNearHotspots()
{
    // A hotspot crime is centre + σ(Z1, Z2): its distance r has P(r <= 2σ) = 1 − e^{−2} = 0.8647
    // (Rayleigh). Redrawing points outside the city only removes far points. So with h hotspot
    // crimes out of n, the share within 2σ of the nearest hotspot is at least
    // (h·p − 4·sqrt(h·p(1−p))) / n, four standard deviations below the mean.
    SyntheticCityConfig c;
    c.blocksX = 20;
    c.blocksY = 20;
    c.hotspots = 4;
    c.hotspotSpread = 120.0;
    c.crimes = 5000;
    c.backgroundShare = 0.3;
    const auto nearShare = [](const SyntheticCityData &d, double radius) {
        int near = 0;
        for (const SyntheticCrime &crime : d.crimes) {
            double best = 1e300;
            for (const QPointF &h : d.hotspots)
                best = std::min(best, std::hypot(crime.position.x() - h.x(), crime.position.y() - h.y()));
            near += best <= radius ? 1 : 0;
        }
        return static_cast<double>(near) / static_cast<double>(d.crimes.size());
    };
    const SyntheticCityData d = SyntheticCity::generateData(c);
    const double p = 1.0 - std::exp(-2.0);
    const double h = c.crimes - d.backgroundCrimes;
    QCOMPARE(h, 3500.0);
    const double bound = (h * p - 4.0 * std::sqrt(h * p * (1.0 - p))) / c.crimes;
    const double share = nearShare(d, 2.0 * c.hotspotSpread);
    QVERIFY2(share >= bound, qPrintable(QStringLiteral("share %1 < bound %2").arg(share).arg(bound)));
    // Hotspot crimes alone: each within 2σ of its own hotspot with probability p.
    int own = 0;
    for (const SyntheticCrime &crime : d.crimes)
        if (crime.hotspot >= 0)
            own += std::hypot(crime.position.x() - d.hotspots[crime.hotspot].x(), crime.position.y() - d.hotspots[crime.hotspot].y())
                       <= 2.0 * c.hotspotSpread;
    QVERIFY(std::abs(own / h - p) < 4.0 * std::sqrt(p * (1.0 - p) / h));
    // Without hotspots' crimes the same discs hold far fewer: 4 discs of radius 240 m cover at
    // most 4·π·240² / 3000² = 8 % of the city.
    c.backgroundShare = 1.0;
    const double uniformShare = nearShare(SyntheticCity::generateData(c), 2.0 * c.hotspotSpread);
    QVERIFY2(uniformShare < 0.2, qPrintable(QString::number(uniformShare)));
    // Intensities 1, 1/2, 1/3, 1/4 normalised.
    QCOMPARE(d.hotspotWeights.size(), size_t(4));
    QVERIFY(std::abs(d.hotspotWeights[0] - 12.0 / 25.0) < 1e-12);
    QVERIFY(std::abs(d.hotspotWeights[3] - 3.0 / 25.0) < 1e-12);
    for (const QPointF &centre : d.hotspots)
        QVERIFY(d.zoneRect.contains(centre));
}

void TestSyntheticCity::typesAndDates()
{
    SyntheticCityConfig c = SyntheticCityConfig::classroom();
    c.crimes = 4000;
    c.dateFrom = QStringLiteral("2023-02-27");
    c.dateTo = QStringLiteral("2023-03-02"); // 4 days, across the end of February
    const SyntheticCityData d = SyntheticCity::generateData(c);
    std::map<QString, int> types, dates;
    for (const SyntheticCrime &crime : d.crimes) {
        ++types[crime.type];
        ++dates[crime.date];
    }
    QCOMPARE(dates.size(), size_t(4));
    QVERIFY(dates.count(QStringLiteral("2023-02-27")) && dates.count(QStringLiteral("2023-02-28")) && dates.count(QStringLiteral("2023-03-01"))
            && dates.count(QStringLiteral("2023-03-02")));
    QCOMPARE(types.size(), c.crimeTypes.size());
    // Classroom: weights .45 .2 .15 .2; 3 hotspots of intensity 6/11, 3/11, 2/11 favour theft,
    // burglary and assault (weight × 3): hotspot 0 draws from {1.35, .2, .15, .2} / 1.9, hotspot 1
    // from {.45, .6, .15, .2} / 1.4, hotspot 2 from {.45, .2, .45, .2} / 1.3; 30 % background
    // crimes draw from the base weights.
    const double mixes[4][4] = {{0.45, 0.2, 0.15, 0.2},
                                {1.35 / 1.9, 0.2 / 1.9, 0.15 / 1.9, 0.2 / 1.9},
                                {0.45 / 1.4, 0.6 / 1.4, 0.15 / 1.4, 0.2 / 1.4},
                                {0.45 / 1.3, 0.2 / 1.3, 0.45 / 1.3, 0.2 / 1.3}};
    const double intensity[3] = {6.0 / 11.0, 3.0 / 11.0, 2.0 / 11.0};
    QCOMPARE(d.backgroundCrimes, 1200);
    for (size_t k = 0; k < 4; ++k) {
        const CrimeTypeWeight &t = c.crimeTypes[k];
        double expected = 0.3 * mixes[0][k];
        for (int h = 0; h < 3; ++h)
            expected += 0.7 * intensity[h] * mixes[1 + h][k];
        const double share = types[t.type] / 4000.0;
        QVERIFY2(std::abs(share - expected) < 4.0 * std::sqrt(expected * (1.0 - expected) / 4000.0),
                 qPrintable(QStringLiteral("%1: %2 vs %3").arg(t.type).arg(share).arg(expected)));
        for (int h = 0; h < 4; ++h)
            QVERIFY(std::abs(d.typeWeights[h][k] - mixes[h][k]) < 1e-15);
    }
    // Hotspot 0's own crimes are mostly thefts (1.35 / 1.9 = 71 %), the background's 45 %.
    int own = 0, thefts = 0;
    for (const SyntheticCrime &crime : d.crimes) {
        if (crime.hotspot == 0) {
            ++own;
            thefts += crime.type == QLatin1String("theft");
        }
    }
    const double p = 1.35 / 1.9;
    QVERIFY(own > 1000);
    QVERIFY2(std::abs(double(thefts) / own - p) < 4.0 * std::sqrt(p * (1.0 - p) / own), qPrintable(QString::number(double(thefts) / own)));
    // Boost 1: one mix everywhere.
    c.hotspotTypeBoost = 1.0;
    for (const std::vector<double> &mix : SyntheticCity::typeMixes(c))
        for (size_t k = 0; k < 4; ++k)
            QVERIFY(std::abs(mix[k] - c.crimeTypes[k].weight) < 1e-15); // the weights sum to 1
}

void TestSyntheticCity::gridOfATinyCity()
{
    // 2 x 2 blocks of 100 m from (400025, 3700025): streets along the centres of local cell rows
    // and columns 0, 2, 4 (s = 50), so the walkable cells are those rows and columns of the 5 x 5
    // block: 15 + 15 − 9 = 21. The zone [55, 195]² (local, from 400000) holds the centres 75, 125,
    // 175: its walkable cells are row 2 (cols 1..3) and col 2 (rows 1, 3): 5 cells, which are also
    // the box's walkable cells (no auxiliary). Edges: the 4 around (2, 2); no diagonal, as no one
    // street crosses both cells of a diagonal pair.
    SyntheticCityConfig c;
    c.blocksX = 2;
    c.blocksY = 2;
    c.blockSpacing = 100.0;
    c.removedFraction = 0.0;
    c.zoneMargin = 30.0;
    c.hotspots = 0;
    c.crimes = 200;
    c.backgroundShare = 1.0;
    QTemporaryDir dir;
    const SyntheticCityResult r = SyntheticCity::generate(c, dir.filePath(QStringLiteral("tiny.gpkg")));
    const GridBuildResult g = GridBuilder::build(r.gridRequest());
    QCOMPARE(g.statistics.workingCrs, QStringLiteral("EPSG:32612"));
    QCOMPARE(g.statistics.walkableCells, 21);
    QCOMPARE(g.statistics.keptNodes, 5);
    QCOMPARE(g.statistics.zoneNodes, 5);
    QCOMPARE(g.statistics.auxiliaryNodes, 0);
    QCOMPARE(g.statistics.edges, 4);
    QCOMPARE(g.statistics.boxRowMax - g.statistics.boxRowMin + 1, 3);
    QCOMPARE(g.statistics.boxColMax - g.statistics.boxColMin + 1, 3);
    QCOMPARE(g.statistics.boxColMin, 8001); // floor(400075 / 50)
    QCOMPARE(g.statistics.crimePoints, 200);
    QCOMPARE(g.statistics.crimesDroppedTooFar, 0); // every crime lies on a street
    QCOMPARE(g.statistics.crimesKept + g.statistics.crimesDroppedOutsideKept, 200);
    QCOMPARE(g.streets.size(), size_t(6));
    QCOMPARE(g.streets[0].name, QStringLiteral("1st Street"));
    QCOMPARE(g.crimes.front().type.isEmpty(), false);
    QCOMPARE(g.crimes.front().dateTime.left(4), QStringLiteral("2024"));
}

void TestSyntheticCity::classroomBuilds()
{
    QTemporaryDir dir;
    const SyntheticCityResult r = SyntheticCity::generate(SyntheticCityConfig::classroom(), dir.filePath(QStringLiteral("class.gpkg")));
    const GridBuildResult g = GridBuilder::build(r.gridRequest());
    // A few hundred nodes: the zone is 1350 x 1050 m, 27 x 21 = 567 cells, of which the streets
    // (every third row and column) make a bit more than 5/9 walkable.
    QVERIFY2(g.statistics.zoneNodes >= 200 && g.statistics.keptNodes <= 567, qPrintable(QString::number(g.statistics.keptNodes)));
    QCOMPARE(g.statistics.boxRowMax - g.statistics.boxRowMin + 1, 21);
    QCOMPARE(g.statistics.boxColMax - g.statistics.boxColMin + 1, 27);
    QVERIFY(g.statistics.crimesKept > 300);
    QCOMPARE(g.zone.name, QStringLiteral("Synthetic city"));
}

void TestSyntheticCity::largePresetBox()
{
    // 82 x 82 blocks of 150 m from local x = 25 (x = 400025): the zone is [100, 12250] (margin 75),
    // which holds the cell centres 25 + 50k for k = 2..244: 243 columns and rows, all inside the
    // zone (no auxiliary cell), and streets cross the edge cells, so the box is 243 x 243 = 59,049.
    // Walkable zone cells of the whole lattice: 81 street rows and 81 street columns (k = 3j) of
    // 243 cells: 2·81·243 − 81² = 32,805. The 336 removed blocks drop at most 4·336 = 1,344
    // segments, each taking its 2 inner cells, and can leave at most 2·1,344 / 4 = 672 junctions
    // with no segment: at least 32,805 − 2,688 − 672 = 29,445 nodes remain.
    const SyntheticCityConfig c = SyntheticCityConfig::large();
    QCOMPARE(c.removedCount(), 336); // round(0.05 · 6,724)
    QTemporaryDir dir;
    const SyntheticCityResult r = SyntheticCity::generate(c, dir.filePath(QStringLiteral("large.gpkg")));
    const GridBuildResult g = GridBuilder::build(r.gridRequest());
    const GridStatistics &s = g.statistics;
    QCOMPARE(s.boxRowMax - s.boxRowMin + 1, 243);
    QCOMPARE(s.boxColMax - s.boxColMin + 1, 243);
    QCOMPARE(s.auxiliaryNodes, 0);
    QVERIFY2(s.keptNodes >= 29445 && s.keptNodes <= 32805, qPrintable(QString::number(s.keptNodes)));
    QCOMPARE(s.streetSegments, r.streetSegments);
    QVERIFY(r.streetSegments >= 2 * 83 * 82 - 1344 && r.streetSegments < 2 * 83 * 82); // 13,612 in the full lattice
}

void TestSyntheticCity::configJsonRoundTrip()
{
    SyntheticCityConfig c = SyntheticCityConfig::large();
    c.removedBlocks = {{3, 4}, {0, 1}};
    c.seed = (uint64_t(1) << 63) + 5; // not exact as a JSON double
    c.crimeTypes = {{QStringLiteral("robbery"), 2.0}, {QStringLiteral("fraud"), 0.5}};
    c.dateFrom = QStringLiteral("2020-06-01");
    const SyntheticCityConfig back = SyntheticCityConfig::fromJson(c.toJson());
    QVERIFY(back == c);
    QVERIFY(SyntheticCityConfig::fromJson(QJsonObject{}) == SyntheticCityConfig::classroom());
    try {
        SyntheticCityConfig::fromJson(QJsonObject{{QStringLiteral("spacing"), QStringLiteral("wide")}});
        QFAIL("no error");
    } catch (const PatrolError &e) {
        QVERIFY2(e.message().contains(QLatin1String("\"spacing\"")), qPrintable(e.message()));
    }
}

void TestSyntheticCity::badConfig_data()
{
    QTest::addColumn<QJsonObject>("change");
    QTest::addColumn<QString>("field");
    QTest::newRow("blocks_x 0") << QJsonObject{{"blocks_x", 0}} << "blocks_x (--blocks-x): expected an integer 1..1000";
    QTest::newRow("blocks_y 1001") << QJsonObject{{"blocks_y", 1001}} << "blocks_y (--blocks-y): expected an integer 1..1000";
    QTest::newRow("spacing 5") << QJsonObject{{"spacing", 5}} << "spacing (--spacing): expected a number 20..2000";
    QTest::newRow("removed 0.9") << QJsonObject{{"removed", 0.9}} << "removed (--removed): expected a number 0..0.5";
    QTest::newRow("block outside") << QJsonObject{{"removed_blocks", QJsonArray{QJsonArray{10, 0}}}} << "removed_blocks (--removed-block)";
    QTest::newRow("block twice") << QJsonObject{{"removed_blocks", QJsonArray{QJsonArray{1, 1}, QJsonArray{1, 1}}}} << "removed_blocks (--removed-block): expected each block once";
    QTest::newRow("hotspots -1") << QJsonObject{{"hotspots", -1}} << "hotspots (--hotspots): expected an integer 0..1000";
    QTest::newRow("spread 0") << QJsonObject{{"spread", 0}} << "spread (--spread): expected a number 1..10000";
    QTest::newRow("crimes -5") << QJsonObject{{"crimes", -5}} << "crimes (--crimes): expected an integer 0..5000000";
    QTest::newRow("background 1.5") << QJsonObject{{"background", 1.5}} << "background (--background): expected a number 0..1";
    QTest::newRow("no types") << QJsonObject{{"crime_types", QJsonArray{}}} << "crime_types (--types): expected at least one";
    QTest::newRow("zero weight") << QJsonObject{{"crime_types", QJsonArray{QJsonObject{{"type", "theft"}, {"weight", 0}}}}} << "crime_types (--types): expected weights > 0";
    QTest::newRow("type boost 0.5") << QJsonObject{{"hotspot_type_boost", 0.5}} << "hotspot_type_boost (--type-boost): expected a number 1..100";
    QTest::newRow("bad date") << QJsonObject{{"date_from", "2024-13-01"}} << "date_from (--date-from): expected an ISO date";
    QTest::newRow("dates reversed") << QJsonObject{{"date_to", "2023-12-31"}} << "date_to (--date-to): expected a date on or after";
    QTest::newRow("margin too large") << QJsonObject{{"zone_margin", 600}} << "zone_margin (--margin): expected a number 0..600";
    QTest::newRow("negative margin") << QJsonObject{{"zone_margin", -1}} << "zone_margin (--margin)";
    // One block: its four streets are the city's edge, outside any zone, so no hotspot fits.
    QTest::newRow("no street in the zone") << QJsonObject{{"blocks_x", 1}, {"blocks_y", 1}, {"zone_margin", 30}}
                                           << "hotspots (--hotspots): no street lies inside the zone";
}

void TestSyntheticCity::badConfig()
{
    QFETCH(QJsonObject, change);
    QFETCH(QString, field);
    QJsonObject o = SyntheticCityConfig::classroom().toJson();
    for (auto it = change.begin(); it != change.end(); ++it)
        o.insert(it.key(), it.value());
    const SyntheticCityConfig c = SyntheticCityConfig::fromJson(o);
    QTemporaryDir dir;
    try {
        SyntheticCity::generate(c, dir.filePath(QStringLiteral("x.gpkg")));
        QFAIL("no error");
    } catch (const PatrolError &e) {
        QVERIFY2(e.message().startsWith(QStringLiteral("synthetic city: ") + field), qPrintable(e.message()));
    }
    QVERIFY(entries(dir.path()).isEmpty());
}

void TestSyntheticCity::badCrs_data()
{
    QTest::addColumn<int>("epsg");
    QTest::newRow("geographic 4326") << 4326;
    QTest::newRow("US feet 2223") << 2223; // NAD83 / Arizona Central (ft)
    QTest::newRow("unknown 999999") << 999999;
}

void TestSyntheticCity::badCrs()
{
    QFETCH(int, epsg);
    SyntheticCityConfig c = SyntheticCityConfig::classroom();
    c.epsg = epsg;
    QTemporaryDir dir;
    try {
        SyntheticCity::generate(c, dir.filePath(QStringLiteral("x.gpkg")));
        QFAIL("no error");
    } catch (const PatrolError &e) {
        QVERIFY2(e.message().contains(QLatin1String("epsg (--epsg): expected a projected CRS in metres")), qPrintable(e.message()));
    }
    QVERIFY(entries(dir.path()).isEmpty());
}

void TestSyntheticCity::unwritableOutput()
{
    QTemporaryDir dir;
    const SyntheticCityConfig c = SyntheticCityConfig::classroom();
    try {
        SyntheticCity::generate(c, dir.filePath(QStringLiteral("missing/city.gpkg")));
        QFAIL("no error");
    } catch (const PatrolError &e) {
        QVERIFY2(e.message().contains(QLatin1String("missing/city.gpkg")) && e.message().contains(QLatin1String("does not exist")), qPrintable(e.message()));
    }
    QVERIFY(entries(dir.path()).isEmpty());
    QVERIFY(QDir(dir.path()).mkdir(QStringLiteral("folder")));
    try {
        SyntheticCity::generate(c, dir.filePath(QStringLiteral("folder")));
        QFAIL("no error");
    } catch (const PatrolError &e) {
        QVERIFY2(e.message().contains(QLatin1String("folder")), qPrintable(e.message()));
    }
    QCOMPARE(entries(dir.path()), QStringList{QStringLiteral("folder")});
    QVERIFY(entries(dir.filePath(QStringLiteral("folder"))).isEmpty());
}

void TestSyntheticCity::overwriteIsAtomic()
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("city.gpkg"));
    SyntheticCityConfig c = SyntheticCityConfig::classroom();
    SyntheticCity::generate(c, path);
    c.crimes = 77;
    SyntheticCity::generate(c, path);
    QCOMPARE(readBack(path).crimes, 77);
    QCOMPARE(entries(dir.path()), QStringList{QStringLiteral("city.gpkg")});
    // A failing run keeps the old file as it was.
    c.epsg = 4326;
    QVERIFY_THROWS_EXCEPTION(PatrolError, SyntheticCity::generate(c, path));
    QCOMPARE(readBack(path).crimes, 77);
    QCOMPARE(entries(dir.path()), QStringList{QStringLiteral("city.gpkg")});
}

void TestSyntheticCity::cancelLeavesNothing()
{
    QTemporaryDir dir;
    Feedback feedback;
    feedback.cancel();
    try {
        SyntheticCity::generate(SyntheticCityConfig::classroom(), dir.filePath(QStringLiteral("c.gpkg")), &feedback);
        QFAIL("no error");
    } catch (const PatrolError &e) {
        QCOMPARE(e.message(), QStringLiteral("canceled"));
    }
    QVERIFY(entries(dir.path()).isEmpty());
    // Canceled while writing (after the data were generated).
    const SyntheticCityData data = SyntheticCity::generateData(SyntheticCityConfig::classroom());
    QVERIFY_THROWS_EXCEPTION(PatrolError, SyntheticCity::write(data, dir.filePath(QStringLiteral("c.gpkg")), &feedback));
    QVERIFY(entries(dir.path()).isEmpty());
}

void TestSyntheticCity::cli()
{
    // `patrol synth` with the flags of the 3 x 2 row of counts(): 9 features, 13 segments.
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("cli.gpkg"));
    const test::CliRun run = test::runPatrol({QStringLiteral("synth"), QStringLiteral("--out"), path, QStringLiteral("--blocks-x"), QStringLiteral("3"),
                                              QStringLiteral("--blocks-y"), QStringLiteral("2"), QStringLiteral("--removed-block"), QStringLiteral("1,0"),
                                              QStringLiteral("--crimes"), QStringLiteral("40"), QStringLiteral("--hotspots"), QStringLiteral("1"),
                                              QStringLiteral("--margin"), QStringLiteral("30"), QStringLiteral("--seed"), QStringLiteral("7"),
                                              QStringLiteral("--types"), QStringLiteral("robbery:3,fraud"), QStringLiteral("--json")});
    QVERIFY2(run.exitCode == 0, qPrintable(run.err));
    const QJsonObject o = QJsonDocument::fromJson(run.out.toUtf8()).object();
    QCOMPARE(o.value(QStringLiteral("street_features")).toInt(), 9);
    QCOMPARE(o.value(QStringLiteral("street_segments")).toInt(), 13);
    QCOMPARE(o.value(QStringLiteral("crimes")).toInt(), 40);
    QCOMPARE(o.value(QStringLiteral("background_crimes")).toInt(), 12);
    QCOMPARE(o.value(QStringLiteral("config")).toObject().value(QStringLiteral("seed")).toString(), QStringLiteral("7"));
    // The file holds what generate() makes from the same config.
    SyntheticCityConfig c = small(3, 2, {{1, 0}});
    c.seed = 7;
    c.crimeTypes = {{QStringLiteral("robbery"), 3.0}, {QStringLiteral("fraud"), 1.0}};
    const SyntheticCityData d = SyntheticCity::generateData(c);
    const LayerCounts back = readBack(path);
    QCOMPARE(back.crimePoints.size(), size_t(40));
    QCOMPARE(back.crimePoints[17], d.crimes[17].position);
    QCOMPARE(back.crimeTypes[17], d.crimes[17].type);
    QCOMPARE(QSet<QString>(back.crimeTypes.begin(), back.crimeTypes.end()), (QSet<QString>{QStringLiteral("robbery"), QStringLiteral("fraud")}));
    // Presets and a bad flag.
    const test::CliRun large = test::runPatrol({QStringLiteral("synth"), QStringLiteral("--out"), dir.filePath(QStringLiteral("bad.gpkg")),
                                                QStringLiteral("--preset"), QStringLiteral("large"), QStringLiteral("--spread"), QStringLiteral("0")});
    QCOMPARE(large.exitCode, 1);
    QVERIFY2(large.err.contains(QLatin1String("spread (--spread): expected a number 1..10000, got 0")), qPrintable(large.err));
    const test::CliRun preset = test::runPatrol({QStringLiteral("synth"), QStringLiteral("--out"), dir.filePath(QStringLiteral("bad.gpkg")),
                                                 QStringLiteral("--preset"), QStringLiteral("town")});
    QCOMPARE(preset.exitCode, 1);
    QVERIFY2(preset.err.contains(QLatin1String("--preset: expected classroom or large")), qPrintable(preset.err));
    const test::CliRun types = test::runPatrol({QStringLiteral("synth"), QStringLiteral("--out"), dir.filePath(QStringLiteral("bad.gpkg")),
                                                QStringLiteral("--types"), QStringLiteral("theft:2,fraud:0")});
    QCOMPARE(types.exitCode, 1);
    QVERIFY2(types.err.contains(QLatin1String("crime_types (--types): expected weights > 0, got 0 for \"fraud\"")), qPrintable(types.err));
    QCOMPARE(entries(dir.path()), QStringList{QStringLiteral("cli.gpkg")});
    // --cells builds the grid as well: the same table as GridBuilder on the written file.
    const QString cells = dir.filePath(QStringLiteral("cells.jsonl"));
    const test::CliRun withGrid = test::runPatrol({QStringLiteral("synth"), QStringLiteral("--out"), dir.filePath(QStringLiteral("class.gpkg")),
                                                   QStringLiteral("--cells"), cells, QStringLiteral("--json")});
    QVERIFY2(withGrid.exitCode == 0, qPrintable(withGrid.err));
    const QJsonObject grid = QJsonDocument::fromJson(withGrid.out.toUtf8()).object().value(QStringLiteral("grid")).toObject();
    const GridBuildResult g = GridBuilder::build(SyntheticCity::generate(SyntheticCityConfig::classroom(), dir.filePath(QStringLiteral("again.gpkg"))).gridRequest());
    QCOMPARE(grid.value(QStringLiteral("kept_nodes")).toInt(), g.statistics.keptNodes);
    QCOMPARE(grid.value(QStringLiteral("crimes_kept")).toInt(), g.statistics.crimesKept);
    const CellTable table = CellTable::readJsonl(cells);
    QCOMPARE(table.size(), g.cells.size());
    QCOMPARE(table.cell(7).est, g.cells.cell(7).est);
}

QTEST_GUILESS_MAIN(TestSyntheticCity)
#include "TestSyntheticCity.moc"
