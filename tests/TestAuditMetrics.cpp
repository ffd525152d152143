#include "audit/AuditMetrics.h"
#include "env/PatrolGraph.h"
#include "TestEnvFixtures.h"

#include <QJsonArray>
#include <QJsonObject>
#include <QTest>

#include <cmath>

using namespace patrol;
using namespace patrol::testing;

Q_DECLARE_METATYPE(std::vector<double>)

// Every audit metric on tiny fixtures, the expected values worked out by hand in the test.
class TestAuditMetrics : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void gini_data();
    void gini();
    void generalisedGini_data();
    void generalisedGini();
    void lorenzCurve();
    void dissimilarity_data();
    void dissimilarity();
    void median_data();
    void median();
    void lineFixture_data();
    void lineFixture();
    void returnTimeEntropy_data();
    void returnTimeEntropy();
    void topShares();
    void deterministicSingleRun();
    void jsonHasTheListedKeys();

private:
    static std::vector<EpisodeRun> lineRuns();
};

void TestAuditMetrics::gini_data()
{
    QTest::addColumn<std::vector<double>>("values");
    QTest::addColumn<double>("expected");
    // Equal shares: every |x_i − x_j| = 0.
    QTest::newRow("equal") << std::vector<double>{0.25, 0.25, 0.25, 0.25} << 0.0;
    // One cell holds it all: 3 unordered pairs |1 − 0| → ordered Σ = 6; 2·n²·mean = 2·16·0.25 = 8.
    QTest::newRow("one of four") << std::vector<double>{1.0, 0.0, 0.0, 0.0} << 6.0 / 8.0;
    // 0.5, 0.3, 0.2: unordered |.5−.3| + |.5−.2| + |.3−.2| = 0.6 → ordered 1.2; 2·9·(1/3) = 6.
    QTest::newRow("three") << std::vector<double>{0.5, 0.3, 0.2} << 1.2 / 6.0;
    // Bernasco & Steenbeek's example (5, 2, 1, seven zeros): among the non-zero 3 + 4 + 1 = 8, against
    // the zeros (5 + 2 + 1)·7 = 56 → unordered 64, ordered 128; 2·100·0.8 = 160.
    QTest::newRow("5 2 1 and 7 zeros") << std::vector<double>{5, 2, 1, 0, 0, 0, 0, 0, 0, 0} << 128.0 / 160.0;
    QTest::newRow("all zero") << std::vector<double>{0.0, 0.0} << 0.0;
}

void TestAuditMetrics::gini()
{
    QFETCH(std::vector<double>, values);
    QFETCH(double, expected);
    QVERIFY2(std::abs(AuditMetrics::gini(values) - expected) < 1e-12, qPrintable(QString::number(AuditMetrics::gini(values), 'g', 17)));
}

void TestAuditMetrics::generalisedGini_data()
{
    QTest::addColumn<double>("gini");
    QTest::addColumn<qint64>("units");
    QTest::addColumn<qint64>("events");
    QTest::addColumn<double>("expected");
    // 10 cells, 8 visits, G = 0.8: max(1, 10/8)·(0.8 − 1) + 1 = 1 − 0.25 = 0.75.
    QTest::newRow("sparse") << 0.8 << qint64(10) << qint64(8) << 0.75;
    // More visits than cells: the factor is 1 and G stays.
    QTest::newRow("dense") << 0.78 << qint64(10) << qint64(20) << 0.78;
    // 5 visits one each on 5 of 10 cells: G = (5·5·2) / (2·100·0.5) = 0.5, the most equal spread 5 visits
    // can have, so 2·(0.5 − 1) + 1 = 0.
    QTest::newRow("most equal given the data") << 0.5 << qint64(10) << qint64(5) << 0.0;
}

void TestAuditMetrics::generalisedGini()
{
    QFETCH(double, gini);
    QFETCH(qint64, units);
    QFETCH(qint64, events);
    QFETCH(double, expected);
    QVERIFY(std::abs(AuditMetrics::generalisedGini(gini, units, events) - expected) < 1e-12);
}

void TestAuditMetrics::lorenzCurve()
{
    // Sorted 0, 0.2, 0.3, 0.5: cumulative 0, 0.2, 0.5, 1.0 at 1/4, 2/4, 3/4, 1.
    const auto curve = AuditMetrics::lorenzCurve({0.5, 0.2, 0.3, 0.0});
    QCOMPARE(curve.size(), size_t(5));
    const double x[] = {0.0, 0.25, 0.5, 0.75, 1.0};
    const double y[] = {0.0, 0.0, 0.2, 0.5, 1.0};
    for (size_t k = 0; k < 5; ++k) {
        QCOMPARE(curve[k].cellShare, x[k]);
        QVERIFY(std::abs(curve[k].timeShare - y[k]) < 1e-12);
    }
}

void TestAuditMetrics::dissimilarity_data()
{
    QTest::addColumn<std::vector<double>>("p");
    QTest::addColumn<std::vector<double>>("q");
    QTest::addColumn<double>("expected");
    // ½(|.5−.2| + |.5−.3| + |0−.5|) = ½(0.3 + 0.2 + 0.5) = 0.5
    QTest::newRow("half to move") << std::vector<double>{0.5, 0.5, 0.0} << std::vector<double>{0.2, 0.3, 0.5} << 0.5;
    QTest::newRow("matched") << std::vector<double>{0.4, 0.6} << std::vector<double>{0.4, 0.6} << 0.0;
    QTest::newRow("disjoint") << std::vector<double>{1.0, 0.0} << std::vector<double>{0.0, 1.0} << 1.0;
}

void TestAuditMetrics::dissimilarity()
{
    QFETCH(std::vector<double>, p);
    QFETCH(std::vector<double>, q);
    QFETCH(double, expected);
    QVERIFY(std::abs(AuditMetrics::dissimilarity(p, q) - expected) < 1e-12);
}

void TestAuditMetrics::median_data()
{
    QTest::addColumn<std::vector<double>>("values");
    QTest::addColumn<double>("expected");
    QTest::newRow("odd") << std::vector<double>{3.0, 1.0, 2.0} << 2.0;
    QTest::newRow("even: mean of the middle two") << std::vector<double>{4.0, 1.0, 3.0, 2.0} << 2.5;
}

void TestAuditMetrics::median()
{
    QFETCH(std::vector<double>, values);
    QFETCH(double, expected);
    QCOMPARE(*AuditMetrics::median(values), expected);
}

// A line of four zone cells, node k at col k with est k + 1 (Σ = 10, q = 0.1, 0.2, 0.3, 0.4).
// N = 1, T = 2, post-step routes (MARL kind), two episodes:
//   episode 0: start 0, route 1, 2   visited {1, 2}
//   episode 1: start 3, route 3, 2   visited {2, 3}
std::vector<EpisodeRun> TestAuditMetrics::lineRuns()
{
    std::vector<EpisodeRun> runs(2);
    runs[0].starts = {0};
    runs[0].routes = {{1, 2}};
    runs[0].visited = {1, 2};
    runs[1].episode = 1;
    runs[1].starts = {3};
    runs[1].routes = {{3, 2}};
    runs[1].visited = {2, 3};
    return runs;
}

void TestAuditMetrics::lineFixture_data()
{
    // §6.3 counts: node 1 once, node 2 twice, node 3 once (starts do not count) → Σ = 4,
    // p = (0, 0.25, 0.5, 0.25); cov = (0, 0.5, 1, 0.5).
    QTest::addColumn<QString>("metric");
    QTest::addColumn<double>("expected");
    // Unordered |Δp|: (0,.25) .25, (0,.5) .5, (0,.25) .25, (.25,.5) .25, (.25,.25) 0, (.5,.25) .25 → 1.5;
    // ordered 3.0 / (2·16·0.25 = 8).
    QTest::newRow("gini") << "gini" << 3.0 / 8.0;
    // 4 visits on 4 cells: factor max(1, 4/4) = 1.
    QTest::newRow("gini_generalised") << "gini_generalised" << 3.0 / 8.0;
    // ½(|0−.1| + |.25−.2| + |.5−.3| + |.25−.4|) = ½(0.1 + 0.05 + 0.2 + 0.15)
    QTest::newRow("dissimilarity") << "dissimilarity" << 0.25;
    // p/q = 0, 1.25, 5/3, 0.625
    QTest::newRow("dosage_max") << "dosage_max" << 0.5 / 0.3;
    QTest::newRow("dosage_median") << "dosage_median" << (0.625 + 1.25) / 2.0;
    // Never visited: node 0 → q = 0.1.
    QTest::newRow("unwatched_crime") << "unwatched_crime" << 0.1;
    // Episode 0 misses {0, 3}: 0.1 + 0.4; episode 1 misses {0, 1}: 0.1 + 0.2 → mean (0.5 + 0.3) / 2.
    QTest::newRow("unwatched per episode") << "unwatched_per_episode" << 0.4;
    // q·(1 − cov) = 0.1, 0.1, 0, 0.2 → 0.2 on node 3.
    QTest::newRow("exposure_max") << "exposure_max" << 0.2;
    QTest::newRow("exposure_node") << "exposure_node" << 3.0;
    // t = 1: nodes 1 and 3 → max P = 1/2; t = 2: node 2 in both → 1; mean 0.75.
    QTest::newRow("positional_predictability") << "positional_predictability" << 0.75;
    // {1, 2} and {2, 3}: 1 in common of 3.
    QTest::newRow("route_overlap") << "route_overlap" << 1.0 / 3.0;
    // Moves 0→1, 1→2, 3→3, 3→2 (n = 4): only node 3 has two successors, 1/2 each:
    // −(1/4)·ln(1/2) − (1/4)·ln(1/2) = ½ ln 2.
    QTest::newRow("entropy_rate") << "entropy_rate" << 0.5 * std::log(2.0);
    // §6.3: p = count / (100·T·N = 200): 1/200, 2/200, 1/200.
    const double e = -(2.0 * (1.0 / 200.0) * std::log(1.0 / 200.0) + (2.0 / 200.0) * std::log(2.0 / 200.0));
    QTest::newRow("entropy") << "entropy" << e;
    QTest::newRow("entropy normalised") << "entropy_normalised" << e / std::log(4.0);
}

void TestAuditMetrics::lineFixture()
{
    QFETCH(QString, metric);
    QFETCH(double, expected);
    const PatrolGraph graph(makeLine(4));
    ScenarioConfig scenario;
    scenario.agents = 1;
    scenario.steps = 2;
    const PolicyAudit a = AuditMetrics::compute(graph, lineRuns(), scenario, RouteKind::PostStep, false, QStringLiteral("line"));
    const QJsonObject o = a.toJson();
    double got = 0.0;
    if (metric == QLatin1String("unwatched_per_episode"))
        got = a.unwatchedCrimePerEpisode;
    else if (metric == QLatin1String("entropy_normalised"))
        got = a.entropyNormalised;
    else
        got = o.value(metric).toDouble(-999.0);
    QVERIFY2(std::abs(got - expected) < 1e-12, qPrintable(QStringLiteral("%1 = %2, expected %3").arg(metric).arg(got, 0, 'g', 17).arg(expected, 0, 'g', 17)));
}

void TestAuditMetrics::returnTimeEntropy_data()
{
    // A line of three cells, N = 1, start-and-post-step routes (greedy kind) of T = 4:
    //   episode 0: 0 1 0 1 1   cell 1 at t = 1, 3, 4 → returns 2, 1; cell 0 at t = 0, 2 → return 2
    //   episode 1: 1 1 0 1 2   cell 1 at t = 0, 1, 3 → returns 1, 2; cell 0 at t = 2 only
    QTest::addColumn<int>("cell");
    QTest::addColumn<double>("expected");
    // Cell 1: return times {2, 1, 1, 2} → ½, ½ → ln 2.
    QTest::newRow("cell 1") << 1 << std::log(2.0);
    // Cell 0: one return time {2} → 0.
    QTest::newRow("cell 0") << 0 << 0.0;
    // Cell 2: at t = 4 of episode 1 only, no return → 0.
    QTest::newRow("cell 2 never returned to") << 2 << 0.0;
}

void TestAuditMetrics::returnTimeEntropy()
{
    QFETCH(int, cell);
    QFETCH(double, expected);
    std::vector<EpisodeRun> runs(2);
    runs[0].starts = {0};
    runs[0].routes = {{0, 1, 0, 1, 1}};
    runs[1].starts = {1};
    runs[1].routes = {{1, 1, 0, 1, 2}};
    QVERIFY(std::abs(AuditMetrics::cellReturnTimeEntropy(runs, RouteKind::StartAndPostStep, cell, 4) - expected) < 1e-12);
    // The mean over cells 0 and 1: (0 + ln 2) / 2.
    QVERIFY(std::abs(AuditMetrics::returnTimeEntropy(runs, RouteKind::StartAndPostStep, {0, 1}, 4) - std::log(2.0) / 2.0) < 1e-12);
}

void TestAuditMetrics::topShares()
{
    // 34 zone cells in a line, est = col + 1 (Σ = 34·35/2 = 595): |Top 3| = floor(34·3/100) = 1, node 33.
    const PatrolGraph graph(makeLine(34));
    std::vector<EpisodeRun> runs(1);
    runs[0].starts = {33};
    runs[0].routes = {{33, 32}};
    runs[0].visited = {32, 33};
    ScenarioConfig scenario;
    scenario.agents = 1;
    scenario.steps = 2;
    const PolicyAudit a = AuditMetrics::compute(graph, runs, scenario, RouteKind::PostStep, false, QStringLiteral("line"));
    QCOMPARE(a.topSize, 1);
    QCOMPARE(a.topTimeShare, 0.5);           // 1 of the 2 route entries
    QCOMPARE(a.topCrimeShare, 34.0 / 595.0); // its est over Σ est
    // 2 visits on 34 cells, G = 32 zeros against two halves: ordered Σ|Δ| = 2·(2·32·0.5) = 64, over 2·34²·(1/34) = 68;
    // generalised: 17·(64/68 − 1) + 1 = 0 (two visits, on two cells: as even as two visits can be).
    QVERIFY(std::abs(a.gini - 64.0 / 68.0) < 1e-12);
    QVERIFY(std::abs(a.giniGeneralised) < 1e-12);
}

void TestAuditMetrics::deterministicSingleRun()
{
    // One greedy episode (start + 2 entries) on the line of four: entropy printed 0 as the paper does,
    // the same route every shift (overlap 1) and one position per step (predictability 1).
    const PatrolGraph graph(makeLine(4));
    std::vector<EpisodeRun> runs(1);
    runs[0].starts = {3};
    runs[0].routes = {{3, 2, 1}};
    runs[0].visited = {1, 2, 3};
    ScenarioConfig scenario;
    scenario.agents = 1;
    scenario.steps = 2;
    const PolicyAudit a = AuditMetrics::compute(graph, runs, scenario, RouteKind::StartAndPostStep, true, QStringLiteral("greedy"));
    QCOMPARE(a.entropy, 0.0);
    QCOMPARE(*a.routeOverlap, 1.0);
    QCOMPARE(a.positionalPredictability, 1.0);
    // The start entry counts for the greedy (§6.1): p = 1/3 on nodes 1, 2, 3.
    QCOMPARE(a.recordedVisits, qint64(3));
    QVERIFY(std::abs(a.patrolShare[3] - 1.0 / 3.0) < 1e-15);
    // Moves 3→2, 2→1: one successor each → 0.
    QCOMPARE(a.entropyRate, 0.0);
    // The same audit as a stochastic single run has no overlap to report.
    QVERIFY(!AuditMetrics::compute(graph, runs, scenario, RouteKind::StartAndPostStep, false, QStringLiteral("one")).routeOverlap);
}

void TestAuditMetrics::jsonHasTheListedKeys()
{
    const PatrolGraph graph(makeLine(4));
    ScenarioConfig scenario;
    scenario.agents = 1;
    scenario.steps = 2;
    const QJsonObject o = AuditMetrics::compute(graph, lineRuns(), scenario, RouteKind::PostStep, false, QStringLiteral("line")).toJson();
    QStringList keys = o.keys();
    keys.sort();
    QStringList expected{"name", "gini", "gini_generalised", "dissimilarity", "dosage_max", "dosage_median", "top3_time_share",
                         "top3_crime_share", "unwatched_crime", "exposure_max", "exposure_node", "positional_predictability",
                         "route_overlap", "entropy_rate", "return_time_entropy", "entropy", "areas", "feedback"};
    expected.sort();
    QCOMPARE(keys, expected);
    QVERIFY(o.value(QStringLiteral("feedback")).isNull());
    QCOMPARE(o.value(QStringLiteral("areas")).toArray().size(), 0);
}

QTEST_GUILESS_MAIN(TestAuditMetrics)
#include "TestAuditMetrics.moc"
