#include "CellTable.h"
#include "cli/CliCommand.h"
#include "InProcessCli.h"
#include "TestPaths.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

#include <gdal_priv.h>
#include <ogrsf_frmts.h>

#include <algorithm>
#include <cmath>
#include <set>

using namespace patrol;

// `patrol audit` end to end on real `patrol evaluate --runs` output of the Mesa cells (the greedy
// from the best start and 20 random-walk episodes), through the registered commands in process.
class TestAuditCli : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void initTestCase();
    void auditsTwoPolicies();
    void tables_data();
    void tables();
    void areasSplitTheZone();
    void feedbackIsReproducible();
    void plannerFeedbackSeesMore();
    void columnsTellPoliciesApart();
    void rejectsBadInput_data();
    void rejectsBadInput();

private:
    using Result = patrol::test::InProcessRun;
    Result patrol(const QStringList &args) const;
    QJsonObject readJson(const QString &path) const;
    void writeJson(const QString &path, const QJsonObject &o) const;
    // Two rectangles in EPSG:32612 split at x = 422700 m (col 8454 of the 50 m grid), over the zone.
    QString writeAreas(const QString &name, bool withCrs) const;
    // p over the zone nodes, counted here from the runs file: every route entry (§6.3).
    std::vector<double> patrolShares(const QJsonObject &runs) const;

    QTemporaryDir m_dir;
    QString m_cellsPath = TestPaths::testData(u"/mesa-reference/cells.jsonl");
    CellTable m_cells;
    QString m_greedy, m_random;
};

TestAuditCli::Result TestAuditCli::patrol(const QStringList &args) const
{
    return patrol::test::runInProcess(m_dir.path(), args);
}

QJsonObject TestAuditCli::readJson(const QString &path) const
{
    return patrol::test::readJsonObject(path);
}

void TestAuditCli::writeJson(const QString &path, const QJsonObject &o) const
{
    QFile f(path);
    if (f.open(QIODevice::WriteOnly))
        f.write(QJsonDocument(o).toJson());
}

QString TestAuditCli::writeAreas(const QString &name, bool withCrs) const
{
    GDALAllRegister();
    const QString path = m_dir.filePath(name);
    GDALDriver *driver = GetGDALDriverManager()->GetDriverByName("GPKG");
    GDALDatasetUniquePtr ds(driver->Create(path.toUtf8().constData(), 0, 0, 0, GDT_Unknown, nullptr));
    OGRSpatialReference utm;
    utm.importFromEPSG(32612);
    OGRLayer *layer = ds->CreateLayer("hoods", withCrs ? &utm : nullptr, wkbPolygon, nullptr);
    OGRFieldDefn nameField("hood", OFTString);
    OGRFieldDefn weightField("pop", OFTInteger);
    layer->CreateField(&nameField);
    layer->CreateField(&weightField);
    const struct
    {
        const char *name;
        double x0, x1;
        int pop;
    } areas[] = {{"west", 421500.0, 422700.0, 1000}, {"east", 422700.0, 424000.0, 3000}};
    for (const auto &a : areas) {
        OGRFeature feature(layer->GetLayerDefn());
        feature.SetField("hood", a.name);
        feature.SetField("pop", a.pop);
        OGRLinearRing ring;
        ring.addPoint(a.x0, 3696500.0);
        ring.addPoint(a.x1, 3696500.0);
        ring.addPoint(a.x1, 3698750.0);
        ring.addPoint(a.x0, 3698750.0);
        ring.closeRings();
        OGRPolygon polygon;
        polygon.addRing(&ring);
        feature.SetGeometry(&polygon);
        if (layer->CreateFeature(&feature) != OGRERR_NONE)
            return QString();
    }
    return path;
}

std::vector<double> TestAuditCli::patrolShares(const QJsonObject &runs) const
{
    std::vector<double> count(static_cast<size_t>(m_cells.size()), 0.0);
    double total = 0.0;
    for (const QJsonValue &e : runs.value(QStringLiteral("episodes")).toArray())
        for (const QJsonValue &route : e.toObject().value(QStringLiteral("routes")).toArray())
            for (const QJsonValue &v : route.toArray())
                if (m_cells.cell(v.toInt()).zone) {
                    count[static_cast<size_t>(v.toInt())] += 1.0;
                    total += 1.0;
                }
    for (double &c : count)
        c /= total;
    return count;
}

void TestAuditCli::initTestCase()
{
    QVERIFY(m_dir.isValid());
    m_cells = CellTable::readJsonl(m_cellsPath);
    m_greedy = m_dir.filePath(QStringLiteral("greedy.json"));
    m_random = m_dir.filePath(QStringLiteral("random.json"));
    Result r = patrol({QStringLiteral("evaluate"), QStringLiteral("--cells"), m_cellsPath, QStringLiteral("--policy"), QStringLiteral("greedy"),
                       QStringLiteral("--init"), QStringLiteral("best"), QStringLiteral("--runs"), m_greedy});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    r = patrol({QStringLiteral("evaluate"), QStringLiteral("--cells"), m_cellsPath, QStringLiteral("--policy"), QStringLiteral("random"),
                QStringLiteral("--init"), QStringLiteral("best"), QStringLiteral("--episodes"), QStringLiteral("20"), QStringLiteral("--runs"), m_random});
    QVERIFY2(r.code == 0, qPrintable(r.err));
}

void TestAuditCli::auditsTwoPolicies()
{
    const QString json = m_dir.filePath(QStringLiteral("audit.json"));
    const Result r = patrol({QStringLiteral("audit"), QStringLiteral("--cells"), m_cellsPath, QStringLiteral("--runs"), m_greedy,
                             QStringLiteral("--runs"), m_random, QStringLiteral("--json"), json});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    QVERIFY2(r.out.startsWith(QStringLiteral("| Metric | greedy | random |")), qPrintable(r.out));
    const QJsonArray policies = readJson(json).value(QStringLiteral("policies")).toArray();
    QCOMPARE(policies.size(), 2);
    QStringList expectedKeys{"name", "gini", "gini_generalised", "dissimilarity", "dosage_max", "dosage_median", "top3_time_share",
                             "top3_crime_share", "unwatched_crime", "exposure_max", "exposure_node", "positional_predictability",
                             "route_overlap", "entropy_rate", "return_time_entropy", "entropy", "areas", "feedback"};
    expectedKeys.sort();
    for (const QJsonValue &p : policies) {
        QStringList keys = p.toObject().keys();
        keys.sort();
        QCOMPARE(keys, expectedKeys);
    }
    const QJsonObject greedy = policies[0].toObject(), random = policies[1].toObject();
    QCOMPARE(greedy.value(QStringLiteral("name")).toString(), QStringLiteral("greedy"));

    // Gini and dissimilarity of the greedy, brute force over all pairs of the 308 zone cells.
    const std::vector<double> p = patrolShares(readJson(m_greedy));
    double estTotal = 0.0;
    std::vector<int> zone;
    for (const GridCell &c : m_cells.cells())
        if (c.zone) {
            zone.push_back(c.node);
            estTotal += c.est;
        }
    double pairs = 0.0, mismatch = 0.0;
    for (int u : zone) {
        for (int v : zone)
            pairs += std::abs(p[static_cast<size_t>(u)] - p[static_cast<size_t>(v)]);
        mismatch += std::abs(p[static_cast<size_t>(u)] - m_cells.cell(u).est / estTotal);
    }
    const double n = static_cast<double>(zone.size());
    const double gini = pairs / (2.0 * n * n * (1.0 / n));
    QVERIFY2(std::abs(greedy.value(QStringLiteral("gini")).toDouble() - gini) < 1e-9, qPrintable(QString::number(gini)));
    QVERIFY(std::abs(greedy.value(QStringLiteral("dissimilarity")).toDouble() - 0.5 * mismatch) < 1e-9);
    // 5 patrols × 51 entries of one deterministic episode on 308 cells: fewer visits than cells.
    double visits = 0.0;
    for (const QJsonValue &route : readJson(m_greedy).value(QStringLiteral("episodes")).toArray()[0].toObject().value(QStringLiteral("routes")).toArray())
        for (const QJsonValue &v : route.toArray())
            visits += m_cells.cell(v.toInt()).zone ? 1.0 : 0.0;
    QVERIFY(visits < n);
    QVERIFY(std::abs(greedy.value(QStringLiteral("gini_generalised")).toDouble() - ((n / visits) * (gini - 1.0) + 1.0)) < 1e-9);
    // One deterministic route: fully predictable, overlap 1, entropy printed 0.
    QCOMPARE(greedy.value(QStringLiteral("positional_predictability")).toDouble(), 1.0);
    QCOMPARE(greedy.value(QStringLiteral("route_overlap")).toDouble(), 1.0);
    QCOMPARE(greedy.value(QStringLiteral("entropy")).toDouble(), 0.0);

    // Route overlap of the random walks, brute force over the 190 episode pairs of the visited sets.
    const QJsonArray episodes = readJson(m_random).value(QStringLiteral("episodes")).toArray();
    std::vector<std::set<int>> sets;
    for (const QJsonValue &e : episodes) {
        std::set<int> s;
        for (const QJsonValue &v : e.toObject().value(QStringLiteral("visited")).toArray())
            s.insert(v.toInt());
        sets.push_back(s);
    }
    double jaccard = 0.0;
    int count = 0;
    for (size_t a = 0; a < sets.size(); ++a)
        for (size_t b = a + 1; b < sets.size(); ++b) {
            int common = 0;
            for (int v : sets[a])
                common += sets[b].count(v) ? 1 : 0;
            jaccard += static_cast<double>(common) / static_cast<double>(sets[a].size() + sets[b].size() - common);
            ++count;
        }
    QCOMPARE(count, 190);
    QVERIFY(std::abs(random.value(QStringLiteral("route_overlap")).toDouble() - jaccard / count) < 1e-9);
    QVERIFY(random.value(QStringLiteral("positional_predictability")).toDouble() < 1.0);
    QVERIFY(random.value(QStringLiteral("entropy")).toDouble() > 0.0);
}

void TestAuditCli::tables_data()
{
    QTest::addColumn<QString>("format");
    QTest::addColumn<QString>("header");
    QTest::addColumn<QString>("giniRow");
    QTest::newRow("md") << "md" << "| Metric | greedy |" << "| Gini | ";
    QTest::newRow("csv") << "csv" << "Metric,greedy" << "Gini,";
    QTest::newRow("latex") << "latex" << "Metric & greedy \\\\" << "Gini & ";
}

void TestAuditCli::tables()
{
    QFETCH(QString, format);
    QFETCH(QString, header);
    QFETCH(QString, giniRow);
    const Result r = patrol({QStringLiteral("audit"), QStringLiteral("--cells"), m_cellsPath, QStringLiteral("--runs"), m_greedy,
                             QStringLiteral("--table"), format});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    const QStringList lines = r.out.split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    QCOMPARE(lines.first(), header);
    QVERIFY2(std::any_of(lines.begin(), lines.end(), [&](const QString &l) { return l.startsWith(giniRow); }), qPrintable(r.out));
}

void TestAuditCli::areasSplitTheZone()
{
    const QString json = m_dir.filePath(QStringLiteral("areas.json"));
    // No --crs: the UTM zone of the areas' centre is the grid's (EPSG:32612).
    const Result r = patrol({QStringLiteral("audit"), QStringLiteral("--cells"), m_cellsPath, QStringLiteral("--runs"), m_random,
                             QStringLiteral("--areas"), writeAreas(QStringLiteral("hoods.gpkg"), true), QStringLiteral("--area-field"),
                             QStringLiteral("hood"), QStringLiteral("--weight-field"), QStringLiteral("pop"), QStringLiteral("--json"), json});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    QVERIFY(r.out.contains(QStringLiteral("| west: exposure ratio |")));
    const QJsonArray areas = readJson(json).value(QStringLiteral("policies")).toArray()[0].toObject().value(QStringLiteral("areas")).toArray();
    QCOMPARE(areas.size(), 2);
    // West: the zone cells whose centre x = (col + 0.5)·50 lies below 422700, counted here.
    const std::vector<double> p = patrolShares(readJson(m_random));
    double westShare = 0.0;
    int westCells = 0, zoneCells = 0;
    for (const GridCell &c : m_cells.cells()) {
        if (!c.zone)
            continue;
        ++zoneCells;
        if ((c.col + 0.5) * 50.0 < 422700.0) {
            westShare += p[static_cast<size_t>(c.node)];
            ++westCells;
        }
    }
    const QJsonObject west = areas[0].toObject(), east = areas[1].toObject();
    QCOMPARE(west.value(QStringLiteral("name")).toString(), QStringLiteral("west"));
    QCOMPARE(west.value(QStringLiteral("cells")).toInt(), westCells);
    QCOMPARE(east.value(QStringLiteral("cells")).toInt(), zoneCells - westCells);
    QVERIFY(std::abs(west.value(QStringLiteral("patrol_share")).toDouble() - westShare) < 1e-9);
    QCOMPARE(west.value(QStringLiteral("weight_share")).toDouble(), 0.25); // 1000 of 4000 people
    QVERIFY(std::abs(west.value(QStringLiteral("exposure_ratio")).toDouble() - westShare / 0.25) < 1e-9);
    QVERIFY(std::abs(east.value(QStringLiteral("exposure_ratio")).toDouble() - (1.0 - westShare) / 0.75) < 1e-9);
    const bool westHigher = westShare / 0.25 > (1.0 - westShare) / 0.75;
    QCOMPARE(west.value(QStringLiteral("highest")).toBool(), westHigher);
    QCOMPARE(east.value(QStringLiteral("lowest")).toBool(), westHigher);
}

void TestAuditCli::feedbackIsReproducible()
{
    QJsonArray drifts[2];
    for (int k = 0; k < 2; ++k) {
        const QString json = m_dir.filePath(QStringLiteral("feedback-%1.json").arg(k));
        const Result r = patrol({QStringLiteral("audit"), QStringLiteral("--cells"), m_cellsPath, QStringLiteral("--runs"), m_greedy,
                                 QStringLiteral("--feedback-rounds"), QStringLiteral("3"), QStringLiteral("--feedback-seed"), QStringLiteral("5"),
                                 QStringLiteral("--json"), json});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY(r.out.contains(QStringLiteral("| Feedback drift after 3 rounds |")));
        const QJsonObject f = readJson(json).value(QStringLiteral("policies")).toArray()[0].toObject().value(QStringLiteral("feedback")).toObject();
        drifts[k] = f.value(QStringLiteral("drift")).toArray();
        QCOMPARE(drifts[k].size(), 4); // round 0 and 3 rounds
        QCOMPARE(drifts[k][0].toDouble(), 0.0);
        QCOMPARE(f.value(QStringLiteral("final_drift")).toDouble(), drifts[k][3].toDouble());
        QCOMPARE(f.value(QStringLiteral("drift_corrected")).toArray().size(), 4);
    }
    QCOMPARE(drifts[0], drifts[1]);
}

void TestAuditCli::plannerFeedbackSeesMore()
{
    // Re-planned by the planner (the most estimated crime in the Top 20 % cells), the patrols
    // see far more of the crimes than the greedy's few cells do, so the estimate drifts less
    // from the true map. The same seed gives the same drift.
    QJsonObject loops[3];
    const QStringList policies{QStringLiteral("planner"), QStringLiteral("planner"), QStringLiteral("greedy")};
    for (int k = 0; k < 3; ++k) {
        const QString json = m_dir.filePath(QStringLiteral("feedback-policy-%1.json").arg(k));
        const Result r = patrol({QStringLiteral("audit"), QStringLiteral("--cells"), m_cellsPath, QStringLiteral("--runs"), m_greedy,
                                 QStringLiteral("--feedback-rounds"), QStringLiteral("3"), QStringLiteral("--feedback-seed"), QStringLiteral("5"),
                                 QStringLiteral("--feedback-policy"), policies[k], QStringLiteral("--json"), json});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        loops[k] = readJson(json).value(QStringLiteral("policies")).toArray()[0].toObject().value(QStringLiteral("feedback")).toObject();
        QCOMPARE(loops[k].value(QStringLiteral("policy")).toString(), policies[k]);
        QCOMPARE(loops[k].value(QStringLiteral("drift")).toArray().size(), 4);
    }
    QCOMPARE(loops[0].value(QStringLiteral("drift")).toArray(), loops[1].value(QStringLiteral("drift")).toArray());
    QCOMPARE(loops[0].value(QStringLiteral("drift_corrected")).toArray(), loops[1].value(QStringLiteral("drift_corrected")).toArray());
    // Round 1 is the audited greedy shift in both; from round 2 on the re-planning differs.
    const QJsonArray planner = loops[0].value(QStringLiteral("drift")).toArray(), greedy = loops[2].value(QStringLiteral("drift")).toArray();
    QCOMPARE(planner[1].toDouble(), greedy[1].toDouble());
    QVERIFY2(planner[3].toDouble() < greedy[3].toDouble(), qPrintable(QStringLiteral("planner %1, greedy %2").arg(planner[3].toDouble()).arg(greedy[3].toDouble())));
}

void TestAuditCli::columnsTellPoliciesApart()
{
    // Two greedy files: the start mode tells them apart.
    const QString randomStart = m_dir.filePath(QStringLiteral("greedy-random.json"));
    Result r = patrol({QStringLiteral("evaluate"), QStringLiteral("--cells"), m_cellsPath, QStringLiteral("--policy"), QStringLiteral("greedy"),
                       QStringLiteral("--init"), QStringLiteral("random"), QStringLiteral("--episodes"), QStringLiteral("5"), QStringLiteral("--runs"), randomStart});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    r = patrol({QStringLiteral("audit"), QStringLiteral("--cells"), m_cellsPath, QStringLiteral("--runs"), m_greedy, QStringLiteral("--runs"), randomStart});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    QVERIFY2(r.out.startsWith(QStringLiteral("| Metric | greedy, best start | greedy, random start |")), qPrintable(r.out));
    // "ln |C|" keeps the Markdown row whole.
    QVERIFY(r.out.contains(QStringLiteral("| Entropy / ln \\|C\\| | ")));
}

void TestAuditCli::rejectsBadInput_data()
{
    QTest::addColumn<QString>("mutation");
    QTest::addColumn<QString>("message");
    QTest::newRow("node id outside the table") << "node" << "node 5000 is out of range 0..310";
    QTest::newRow("wrong N") << "agents" << "5 start nodes, expected 4";
    QTest::newRow("areas without a CRS") << "areas-no-crs" << "the layer has no CRS";
    QTest::newRow("unknown table") << "table" << "--table: expected md, csv or latex";
    QTest::newRow("unknown feedback policy") << "feedback-policy" << "--feedback-policy: expected greedy or planner, got \"random\"";
    QTest::newRow("no runs") << "no-runs" << "--runs: at least one runs file";
    QTest::newRow("feedback seed without rounds") << "seed-no-rounds" << "need --feedback-rounds R";
}

void TestAuditCli::rejectsBadInput()
{
    QFETCH(QString, mutation);
    QFETCH(QString, message);
    QJsonObject runs = readJson(m_greedy);
    QStringList extra;
    if (mutation == QLatin1String("node")) {
        QJsonArray episodes = runs.value(QStringLiteral("episodes")).toArray();
        QJsonObject e = episodes[0].toObject();
        QJsonArray routes = e.value(QStringLiteral("routes")).toArray();
        QJsonArray route = routes[1].toArray();
        route[7] = 5000;
        routes[1] = route;
        e.insert(QStringLiteral("routes"), routes);
        episodes[0] = e;
        runs.insert(QStringLiteral("episodes"), episodes);
    } else if (mutation == QLatin1String("agents")) {
        QJsonObject scenario = runs.value(QStringLiteral("scenario")).toObject();
        scenario.insert(QStringLiteral("agents"), 4);
        runs.insert(QStringLiteral("scenario"), scenario);
    } else if (mutation == QLatin1String("areas-no-crs")) {
        extra << QStringLiteral("--areas") << writeAreas(QStringLiteral("no-crs.gpkg"), false) << QStringLiteral("--area-field") << QStringLiteral("hood")
              << QStringLiteral("--weight-field") << QStringLiteral("pop");
    } else if (mutation == QLatin1String("table")) {
        extra << QStringLiteral("--table") << QStringLiteral("html");
    } else if (mutation == QLatin1String("seed-no-rounds")) {
        extra << QStringLiteral("--feedback-seed") << QStringLiteral("3");
    } else if (mutation == QLatin1String("feedback-policy")) {
        extra << QStringLiteral("--feedback-rounds") << QStringLiteral("2") << QStringLiteral("--feedback-policy") << QStringLiteral("random");
    }
    const QString path = m_dir.filePath(QStringLiteral("bad-%1.json").arg(mutation));
    writeJson(path, runs);
    QStringList args{QStringLiteral("audit"), QStringLiteral("--cells"), m_cellsPath};
    if (mutation != QLatin1String("no-runs"))
        args << QStringLiteral("--runs") << path;
    const Result r = patrol(args + extra);
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains(message), qPrintable(r.err));
    QVERIFY2(r.err.startsWith(QStringLiteral("patrol audit: ")), qPrintable(r.err));
    QCOMPARE(r.err.count(QLatin1Char('\n')), 1); // one line
    if (mutation == QLatin1String("node") || mutation == QLatin1String("agents"))
        QVERIFY2(r.err.contains(QStringLiteral("does not match --cells")), qPrintable(r.err));
}

QTEST_MAIN(TestAuditCli)
#include "TestAuditCli.moc"
