#include "TestEnvFixtures.h"
#include "env/CoverageMetrics.h"
#include "env/EvaluationRunner.h"
#include "env/PatrolGraph.h"

#include <QTest>

#include <cmath>

using namespace patrol;
using namespace patrol::testing;

// Coverage index, entropy, crimes surveilled and PAI* (model-spec §6.2–6.5).
class TestMetricsCoverage : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void topSize_data();
    void topSize();
    void workedExampleCoverage_data();
    void workedExampleCoverage();
    void workedExampleEntropy();
    void roundTo_data();
    void roundTo();
    void crimesSurveilledByHand();
    void computeOnSmallZone();
    void smallZoneReportsNotAvailable();
};

void TestMetricsCoverage::topSize_data()
{
    QTest::addColumn<int>("zone");
    QTest::addColumn<int>("psi");
    QTest::addColumn<int>("size");
    // §6.5: |C| = 40
    QTest::newRow("40, 3") << 40 << 3 << 1;
    QTest::newRow("40, 5") << 40 << 5 << 2;
    QTest::newRow("40, 10") << 40 << 10 << 4;
    QTest::newRow("40, 20") << 40 << 20 << 8;
    // expected.md (Mesa, |C| = 308): 9, 15, 30, 61
    QTest::newRow("308, 3") << 308 << 3 << 9;
    QTest::newRow("308, 5") << 308 << 5 << 15;
    QTest::newRow("308, 10") << 308 << 10 << 30;
    QTest::newRow("308, 20") << 308 << 20 << 61;
    // floor(33·0.03) = 0 < 1 = floor(34·0.03)
    QTest::newRow("33, 3 (empty)") << 33 << 3 << 0;
    QTest::newRow("34, 3") << 34 << 3 << 1;
}

void TestMetricsCoverage::topSize()
{
    QFETCH(int, zone);
    QFETCH(int, psi);
    QFETCH(int, size);
    QCOMPARE(CoverageMetrics::topSize(zone, psi), size);
}

void TestMetricsCoverage::workedExampleCoverage_data()
{
    QTest::addColumn<int>("psi");
    QTest::addColumn<double>("w");
    // §6.5: hits of ranked nodes #1..#8 = 100, 80, 50, 30, 10, 0, 0, 30 over S = 100.
    QTest::newRow("W3") << 3 << 1.000;
    QTest::newRow("W5") << 5 << 0.900;
    QTest::newRow("W10") << 10 << 0.650;
    QTest::newRow("W20") << 20 << 0.375;
}

void TestMetricsCoverage::workedExampleCoverage()
{
    QFETCH(int, psi);
    QFETCH(double, w);
    const std::vector<int> ranked{100, 80, 50, 30, 10, 0, 0, 30};
    const int size = CoverageMetrics::topSize(40, psi);
    const std::vector<int> hits(ranked.begin(), ranked.begin() + size);
    const auto raw = CoverageMetrics::coverageIndex(hits, 100);
    QVERIFY(raw.has_value());
    QVERIFY(CoverageMetrics::roundTo(*raw, 3) == w);
}

void TestMetricsCoverage::workedExampleEntropy()
{
    // 10,000 agent-steps (100·50·2); zone nodes occur 2500, 2500, 2000, 1000 times (plus a zone node
    // never visited); 2000 steps on auxiliary nodes are not counted.
    const std::vector<int64_t> counts{2500, 0, 2500, 2000, 1000};
    const double h = CoverageMetrics::entropy(counts, 100.0 * 50 * 2);
    // 2·0.25·1.386294 + 0.2·1.609438 + 0.1·2.302585 = 1.2453
    QVERIFY(std::abs(h - 1.2453) < 1e-4);
    QCOMPARE(CoverageMetrics::roundTo(h, 2), 1.25);
    // Normalised: counts / 8000 over 5 zone nodes, divided by ln 5.
    const double p[4] = {2500.0 / 8000, 2500.0 / 8000, 2000.0 / 8000, 1000.0 / 8000};
    double hn = 0.0;
    for (double x : p)
        hn -= x * std::log(x);
    QVERIFY(std::abs(CoverageMetrics::normalisedEntropy(counts) - hn / std::log(5.0)) < 1e-15);
}

void TestMetricsCoverage::roundTo_data()
{
    QTest::addColumn<double>("value");
    QTest::addColumn<int>("decimals");
    QTest::addColumn<double>("rounded");
    // Python round(): decimal rounding of the exact binary value.
    QTest::newRow("2.675 is below the tie") << 2.675 << 2 << 2.67;
    QTest::newRow("0.125 exact tie to even") << 0.125 << 2 << 0.12;
    QTest::newRow("0.375 exact tie to even") << 0.375 << 2 << 0.38;
    QTest::newRow("2/9") << 2.0 / 9.0 << 3 << 0.222;
    QTest::newRow("13/61") << 13.0 / 61.0 << 3 << 0.213;
    QTest::newRow("7/61") << 7.0 / 61.0 << 3 << 0.115;
}

void TestMetricsCoverage::roundTo()
{
    QFETCH(double, value);
    QFETCH(int, decimals);
    QFETCH(double, rounded);
    QVERIFY2(CoverageMetrics::roundTo(value, decimals) == rounded, qPrintable(QString::number(CoverageMetrics::roundTo(value, decimals), 'g', 17)));
}

void TestMetricsCoverage::crimesSurveilledByHand()
{
    // est (6, 10, 4), visits (3, 1, 0): 6/1 + 6/2 + 6/3 + 10/1 = 21.
    QCOMPARE(CoverageMetrics::crimesSurveilled({6.0, 10.0, 4.0}, {3, 1, 0}), 21.0);
}

void TestMetricsCoverage::computeOnSmallZone()
{
    // 40 zone nodes in a line (est 1..40: rank k is node 39−k) and one auxiliary node.
    std::vector<FixtureCell> cells;
    for (int k = 0; k < 40; ++k)
        cells.push_back({0, k, true, static_cast<double>(k + 1)});
    cells.push_back({0, 40, false, 0.0});
    const PatrolGraph graph(makeTable(cells));
    QCOMPARE(graph.zoneNodeCount(), 40);
    QCOMPARE(graph.zoneNodesByEstDescending().front(), 39);
    // Two episodes, N = 1, post-step routes of T = 2.
    std::vector<EpisodeRun> runs(2);
    runs[0].routes = {{39, 38}};
    runs[0].visited = {38, 39};
    runs[0].counts.assign(41, 0);
    runs[0].counts[38] = 1;
    runs[0].counts[39] = 1;
    runs[1].routes = {{39, 40}};
    runs[1].visited = {39, 40};
    runs[1].counts.assign(41, 0);
    runs[1].counts[39] = 1;
    runs[1].counts[40] = 1;
    const CoverageResult r = CoverageMetrics::compute(graph, runs, 1, 2, false, 2);
    QCOMPARE(r.episodes, 2);
    const PsiCoverage *w3 = r.find(3);
    const PsiCoverage *w5 = r.find(5);
    QVERIFY(w3 && w5);
    QCOMPARE(w3->topSize, 1);
    QCOMPARE(*w3->wRaw, 1.0);       // node 39 in both
    QCOMPARE(w5->topSize, 2);
    QCOMPARE(*w5->wRaw, 0.75);      // (2/2 + 1/2) / 2
    QCOMPARE(w5->perEpisode->mean, 0.75);
    QCOMPARE(w5->perEpisode->min, 0.5);
    QCOMPARE(w5->perEpisode->max, 1.0);
    QCOMPARE(w5->perEpisode->sd, 0.25);
    // PAI*: (Σ_Top est / Σ_C est) / (|Top| / |C|) = ((40 + 39) / 820) / (2 / 40)
    QVERIFY(*w5->pai == (79.0 / 820.0) / (2.0 / 40.0));
    // Entropy, p = count / (2·2·1): node 39 p = 0.5, node 38 p = 0.25 (the auxiliary 40 is skipped).
    QVERIFY(r.entropyFormula == -(0.25 * std::log(0.25)) - 0.5 * std::log(0.5));
    QCOMPARE(r.entropyPaper, CoverageMetrics::roundTo(r.entropyFormula, 2));
    // Crimes surveilled: episode 0: 39 + 40 = 79; episode 1: 40 + 0 (auxiliary est 0) -> mean 59.5.
    QCOMPARE(r.crimesSurveilled, 59.5);
}

void TestMetricsCoverage::smallZoneReportsNotAvailable()
{
    // 20 zone nodes: |Top_3| = 0 -> "n/a" (empty optionals), no division by zero.
    const PatrolGraph graph(makeLine(20));
    std::vector<EpisodeRun> runs(1);
    runs[0].routes = {{19, 18}};
    runs[0].visited = {18, 19};
    runs[0].counts.assign(20, 0);
    const CoverageResult r = CoverageMetrics::compute(graph, runs, 1, 2, true);
    const PsiCoverage *w3 = r.find(3);
    QVERIFY(w3);
    QCOMPARE(w3->topSize, 0);
    QVERIFY(!w3->w.has_value());
    QVERIFY(!w3->wRaw.has_value());
    QVERIFY(!w3->pai.has_value());
    QVERIFY(!w3->perEpisode.has_value());
    QVERIFY(r.toJson().value(QStringLiteral("W")).toObject().value(QStringLiteral("3")).isNull());
    const PsiCoverage *w5 = r.find(5);
    QCOMPARE(w5->topSize, 1);
    QCOMPARE(*w5->w, 1.0);
    QCOMPARE(r.entropyPaper, 0.0); // deterministic single run
}

QTEST_GUILESS_MAIN(TestMetricsCoverage)
#include "TestMetricsCoverage.moc"
