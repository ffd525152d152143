#include "CellTable.h"
#include "PatrolError.h"
#include "TestEnvFixtures.h"
#include "env/BatchedPatrolEnv.h"
#include "env/EpisodeSeed.h"
#include "env/EvaluationRunner.h"
#include "env/RandomPolicy.h"
#include "TestPaths.h"

#include <QTest>

#include <algorithm>
#include <cmath>
#include <set>

using namespace patrol;
using namespace patrol::testing;

// Starts (random, best, hybrid, given), per-episode seeding, batch independence and config errors.
class TestEnvReset : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void initTestCase();
    void randomStartsAreUniform();
    void bestStartsFollowEst();
    void exploringStartsReplaceBestStarts_data();
    void exploringStartsReplaceBestStarts();
    void hybridStartsAreDistinctLowNodes();
    void givenStartsCountVisits();
    void reproduciblePerSeed();
    void episodeSeedsAreSplitMix64();
    void differentSeedsShareNoEpisodes();
    void batchSizeDoesNotChangeEpisodes_data();
    void batchSizeDoesNotChangeEpisodes();
    void envBatchesGiveIdenticalObservations();
    void fullObservationOrientation();
    void configJsonRoundTrip();
    void rejectsBadConfig_data();
    void rejectsBadConfig();
    void rejectsBadActionsAndStarts();

private:
    CellTable m_mesa;
};

void TestEnvReset::initTestCase()
{
    m_mesa = CellTable::readJsonl(TestPaths::testData(u"/mesa-reference/cells.jsonl"));
}

void TestEnvReset::randomStartsAreUniform()
{
    const PatrolGraph graph(m_mesa);
    QCOMPARE(graph.zoneNodeCount(), 308);
    ScenarioConfig config;
    config.agents = 5;
    config.lineOfSight = 1;
    config.start = StartMode::Random;
    std::vector<int> counts(static_cast<size_t>(graph.nodeCount()), 0);
    int shared = 0, draws = 0;
    // 30 seeds × 100 episodes (3000 distinct generators: EpisodeSeed.h).
    for (int s = 1; s <= 30; ++s) {
        BatchedPatrolEnv env(graph, config, 100, static_cast<uint64_t>(s) * 1000);
        env.reset(0, {});
        for (int e = 0; e < 100; ++e) {
            std::set<int> distinct;
            for (int i = 0; i < 5; ++i) {
                const int v = env.positions()[e * 5 + i];
                QVERIFY(graph.isZone(v));
                ++counts[static_cast<size_t>(v)];
                distinct.insert(v);
                ++draws;
            }
            shared += distinct.size() < 5 ? 1 : 0;
        }
    }
    QCOMPARE(draws, 15000);
    const double expected = 15000.0 / 308.0;
    double chi2 = 0.0;
    for (int v : graph.zoneNodes())
        chi2 += (counts[v] - expected) * (counts[v] - expected) / expected;
    // Wilson–Hilferty quantiles of chi-square with 307 degrees of freedom at 0.1 % and 99.9 %.
    const double df = 307.0, z = 3.090232;
    const auto quantile = [&](double zz) { return df * std::pow(1.0 - 2.0 / (9 * df) + zz * std::sqrt(2.0 / (9 * df)), 3); };
    qInfo("chi-square = %.2f (0.1%%: %.2f, 99.9%%: %.2f)", chi2, quantile(-z), quantile(z));
    QVERIFY(chi2 < quantile(z));
    QVERIFY(chi2 > quantile(-z)); // not suspiciously regular either
    // With replacement: about 1 − Π(1 − k/308) ≈ 3.2 % of episodes put two agents on one node.
    QVERIFY(shared > 30 && shared < 200);
}

void TestEnvReset::bestStartsFollowEst()
{
    const PatrolGraph graph(m_mesa);
    std::vector<int> zone;
    for (const GridCell &c : m_mesa.cells())
        if (c.zone)
            zone.push_back(c.node);
    std::stable_sort(zone.begin(), zone.end(), [&](int a, int b) { return m_mesa.cell(a).est > m_mesa.cell(b).est; });
    ScenarioConfig config;
    config.agents = 30;
    config.start = StartMode::Best;
    BatchedPatrolEnv env(graph, config, 2, 7);
    env.reset(5, {});
    for (int e = 0; e < 2; ++e)
        for (int i = 0; i < 30; ++i)
            QCOMPARE(env.positions()[e * 30 + i], zone[static_cast<size_t>(i)]);
    // Placement counts as a visit.
    QCOMPARE(env.visits(0)[zone[0]], 1);
}

void TestEnvReset::exploringStartsReplaceBestStarts_data()
{
    QTest::addColumn<double>("probability");
    QTest::newRow("0: the best start, no draw") << 0.0;
    QTest::newRow("0.3") << 0.3;
    QTest::newRow("1: every agent drawn") << 1.0;
}

void TestEnvReset::exploringStartsReplaceBestStarts()
{
    // With the best start and exploring probability p, agent i draws u ~ U[0, 1) from its episode's
    // generator (SplitMix64 of the base seed and the episode), and if u < p a zone node uniformly
    // (then the next agent draws); otherwise it keeps the i-th best node. Replayed here draw by draw.
    QFETCH(double, probability);
    const PatrolGraph graph(m_mesa);
    ScenarioConfig config;
    config.agents = 5;
    config.start = StartMode::Best;
    const int episodes = 40;
    BatchedPatrolEnv env(graph, config, episodes, 11);
    env.setExploringStarts(probability);
    env.reset(100, {});
    const auto &zone = graph.zoneNodes();
    const auto &best = graph.zoneNodesByEstDescending();
    int moved = 0;
    for (int e = 0; e < episodes; ++e) {
        std::mt19937_64 rng(episodeSeed(11, static_cast<uint64_t>(100 + e)));
        std::uniform_real_distribution<double> u(0, 1);
        std::uniform_int_distribution<int> pick(0, static_cast<int>(zone.size()) - 1);
        for (int i = 0; i < config.agents; ++i) {
            int expected = best[static_cast<size_t>(i)];
            if (probability > 0 && u(rng) < probability)
                expected = zone[static_cast<size_t>(pick(rng))];
            QCOMPARE(env.positions()[e * config.agents + i], expected);
            moved += expected != best[static_cast<size_t>(i)];
        }
    }
    if (probability == 0)
        QCOMPARE(moved, 0);
    else
        QVERIFY(moved > 0);
    if (probability == 1)
        QVERIFY(moved > episodes * config.agents * 9 / 10); // 5 of the ~300 zone nodes are best starts
    // The random start ignores the setting (it is already exploring).
    ScenarioConfig random = config;
    random.start = StartMode::Random;
    BatchedPatrolEnv plain(graph, random, 4, 3), set(graph, random, 4, 3);
    set.setExploringStarts(probability);
    plain.reset(0, {});
    set.reset(0, {});
    QVERIFY(std::equal(plain.positions(), plain.positions() + 20, set.positions()));
}

void TestEnvReset::hybridStartsAreDistinctLowNodes()
{
    const PatrolGraph graph(m_mesa);
    std::vector<int> zone;
    for (const GridCell &c : m_mesa.cells())
        if (c.zone)
            zone.push_back(c.node);
    std::stable_sort(zone.begin(), zone.end(), [&](int a, int b) { return m_mesa.cell(a).est < m_mesa.cell(b).est; });
    const std::set<int> lowest(zone.begin(), zone.begin() + 30);
    ScenarioConfig config;
    config.agents = 10;
    config.start = StartMode::Hybrid;
    BatchedPatrolEnv env(graph, config, 50, 3);
    env.reset(0, {});
    std::set<int> seen;
    for (int e = 0; e < 50; ++e) {
        std::set<int> distinct;
        for (int i = 0; i < 10; ++i) {
            const int v = env.positions()[e * 10 + i];
            QVERIFY(lowest.count(v) == 1);
            distinct.insert(v);
            seen.insert(v);
        }
        QCOMPARE(static_cast<int>(distinct.size()), 10);
    }
    QVERIFY(seen.size() > 20); // the draws range over the 30
}

void TestEnvReset::givenStartsCountVisits()
{
    const PatrolGraph graph(makeLine(5));
    ScenarioConfig config;
    config.agents = 3;
    config.lineOfSight = 1;
    BatchedPatrolEnv env(graph, config, 1);
    const int32_t starts[3] = {2, 2, 4};
    env.resetWithStarts(0, starts, {});
    QCOMPARE(env.visits(0)[2], 2); // two agents on one start node give 2
    QCOMPARE(env.visits(0)[4], 1);
    QCOMPARE(env.visits(0)[0], 0);
}

namespace {

EvaluationResult randomRun(const PatrolGraph &graph, uint64_t seed, int batch, int episodes = 64)
{
    EvaluationRequest request;
    request.scenario.agents = 3;
    request.scenario.lineOfSight = 2;
    request.scenario.start = StartMode::Random;
    request.episodes = episodes;
    request.seed = seed;
    request.batch = batch;
    RandomPolicy policy;
    return EvaluationRunner::run(graph, request, policy);
}

bool sameRuns(const EvaluationResult &a, const EvaluationResult &b)
{
    if (a.runs.size() != b.runs.size())
        return false;
    for (size_t k = 0; k < a.runs.size(); ++k)
        if (a.runs[k].starts != b.runs[k].starts || a.runs[k].routes != b.runs[k].routes)
            return false;
    return true;
}

} // namespace

void TestEnvReset::reproduciblePerSeed()
{
    const PatrolGraph graph(m_mesa);
    for (uint64_t seed = 1; seed <= 30; ++seed) {
        const EvaluationResult a = randomRun(graph, seed * 1000, 100, 100);
        const EvaluationResult b = randomRun(graph, seed * 1000, 100, 100);
        QVERIFY(sameRuns(a, b));
        QCOMPARE(a.coverage.entropyFormula, b.coverage.entropyFormula);
        if (seed == 1) {
            const EvaluationResult c = randomRun(graph, 2 * 1000 + 1, 100, 100);
            QVERIFY(!sameRuns(a, c));
        }
    }
}

void TestEnvReset::episodeSeedsAreSplitMix64()
{
    // SplitMix64's published output for state 0 (Vigna's splitmix64.c): 0xe220a8397b1dcdaf,
    // 0x6e789e6aa1b965f4, 0x06c45d188009454f, written here as the plain generator (state += γ).
    uint64_t state = 0;
    auto next = [&] {
        state += 0x9e3779b97f4a7c15ULL;
        return splitMix64(state);
    };
    QCOMPARE(next(), 0xe220a8397b1dcdafULL);
    QCOMPARE(next(), 0x6e789e6aa1b965f4ULL);
    QCOMPARE(next(), 0x06c45d188009454fULL);
    // Episode k of seed s: output k of the generator started at state = the first output for s.
    for (uint64_t seed : {0ULL, 1ULL, 2ULL, 321ULL}) {
        state = seed;
        state = next();
        for (uint64_t k = 0; k < 5; ++k)
            QCOMPARE(episodeSeed(seed, k), next());
    }
}

void TestEnvReset::differentSeedsShareNoEpisodes()
{
    // With mt19937_64(seed + k), episode k + 1 of seed 1 was episode k of seed 2 (99 of 100 shared).
    // Now no generator seed repeats over seeds 1..50 × 1000 episodes, and the random starts of
    // seed 1's episodes 1..99 are not seed 2's episodes 0..98: five agents on 308 nodes repeat a
    // whole start only by chance (probability about 308⁻⁵ per pair).
    std::set<uint64_t> seeds;
    for (uint64_t s = 1; s <= 50; ++s)
        for (uint64_t k = 0; k < 1000; ++k)
            seeds.insert(episodeSeed(s, k));
    QCOMPARE(seeds.size(), size_t{50000});
    const PatrolGraph graph(m_mesa);
    ScenarioConfig config;
    config.agents = 5;
    config.lineOfSight = 1;
    config.start = StartMode::Random;
    BatchedPatrolEnv one(graph, config, 100, 1), two(graph, config, 100, 2);
    one.reset(0, {});
    two.reset(0, {});
    int same = 0;
    for (int k = 0; k + 1 < 100; ++k)
        same += std::equal(one.positions() + (k + 1) * 5, one.positions() + (k + 2) * 5, two.positions() + k * 5) ? 1 : 0;
    QCOMPARE(same, 0);
}

void TestEnvReset::batchSizeDoesNotChangeEpisodes_data()
{
    QTest::addColumn<int>("batch");
    QTest::newRow("E = 64") << 64;
    QTest::newRow("E = 7 (partial last batch)") << 7;
}

void TestEnvReset::batchSizeDoesNotChangeEpisodes()
{
    QFETCH(int, batch);
    const PatrolGraph graph(m_mesa);
    const EvaluationResult one = randomRun(graph, 42, 1);
    const EvaluationResult many = randomRun(graph, 42, batch);
    QVERIFY(sameRuns(one, many));
    QCOMPARE(many.coverage.find(20)->wRaw, one.coverage.find(20)->wRaw);
}

void TestEnvReset::envBatchesGiveIdenticalObservations()
{
    // E = 64 in one env against 64 envs of E = 1, same seed: every observation, mask and reward.
    const PatrolGraph graph(m_mesa);
    ScenarioConfig config;
    config.agents = 4;
    config.lineOfSight = 3;
    config.start = StartMode::Random;
    const int n = 4, e64 = 64;
    BatchedPatrolEnv big(graph, config, e64, 11);
    const int d = big.observationSize();
    std::vector<float> obs(static_cast<size_t>(e64) * n * d), masks(static_cast<size_t>(e64) * n * 9);
    std::vector<double> rewards(static_cast<size_t>(e64) * n);
    std::vector<int32_t> actions(static_cast<size_t>(e64) * n);
    const EnvBuffers out{obs.data(), masks.data(), rewards.data()};
    RandomPolicy policy;
    big.reset(0, out);
    std::vector<std::vector<float>> bigObs{obs};
    std::vector<std::vector<double>> bigRewards;
    while (!big.done()) {
        policy.act(PolicyInput::fromEnv(big, obs.data(), masks.data()), actions.data());
        big.step(actions.data(), out);
        bigObs.push_back(obs);
        bigRewards.push_back(rewards);
    }
    for (int k = 0; k < e64; k += 9) {
        BatchedPatrolEnv small(graph, config, 1, 11);
        std::vector<float> o(static_cast<size_t>(n) * d), m(static_cast<size_t>(n) * 9);
        std::vector<double> r(static_cast<size_t>(n));
        std::vector<int32_t> a(static_cast<size_t>(n));
        const EnvBuffers so{o.data(), m.data(), r.data()};
        small.reset(k, so);
        QCOMPARE(small.episodeIndex(0), int64_t{k});
        int t = 0;
        QVERIFY(std::equal(o.begin(), o.end(), bigObs[0].begin() + static_cast<ptrdiff_t>(k) * n * d));
        while (!small.done()) {
            policy.act(PolicyInput::fromEnv(small, o.data(), m.data()), a.data());
            small.step(a.data(), so);
            ++t;
            QVERIFY(std::equal(o.begin(), o.end(), bigObs[t].begin() + static_cast<ptrdiff_t>(k) * n * d));
            QVERIFY(std::equal(r.begin(), r.end(), bigRewards[t - 1].begin() + static_cast<ptrdiff_t>(k) * n));
        }
        QCOMPARE(t, 50);
    }
}

void TestEnvReset::fullObservationOrientation()
{
    // §3.4 (L < 0): the whole rectangle, rows SOUTH first. Cells: (1,0) est 4, (0,1) est 6,
    // (0,0) missing, (1,1) auxiliary. Node order: 0 (1,0), 1 (1,1), 2 (0,1).
    const PatrolGraph graph(makeTable({{1, 0, true, 4.0}, {1, 1, false, 0.0}, {0, 1, true, 6.0}}));
    ScenarioConfig config;
    config.agents = 1;
    config.lineOfSight = -1;
    BatchedPatrolEnv env(graph, config, 1);
    QCOMPARE(env.observationSize(), 1 + 2 * 2 * 2);
    float obs[9];
    const int32_t start = 0;
    env.resetWithStarts(0, &start, {obs, nullptr, nullptr});
    // crimes: south row (0,0) −2, (0,1) 6; north row (1,0) 4/1, (1,1) −1; visits likewise.
    const float expected[9] = {0, -2, 6, 4, -1, -2, 0, 1, -1};
    for (int k = 0; k < 9; ++k)
        QCOMPARE(obs[k], expected[k]);
}

void TestEnvReset::configJsonRoundTrip()
{
    ScenarioConfig c;
    c.agents = 10;
    c.lineOfSight = 6;
    c.start = StartMode::Hybrid;
    c.nu = -10;
    c.alpha = 10;
    c.eta = 12.5;
    c.phi = 8;
    c.skipEdgesTowardNodeZero = false;
    QCOMPARE(ScenarioConfig::fromJson(c.toJson()), c);
    QCOMPARE(c.alphaPlusValue(), 100.0);
    c.alphaPlus = 70.0;
    QCOMPARE(ScenarioConfig::fromJson(c.toJson()), c);
    QCOMPARE(ScenarioConfig::fromJson({}), ScenarioConfig{});
    QCOMPARE(ScenarioConfig{}.observationSize(), 5 + 2 * 49);
}

void TestEnvReset::rejectsBadConfig_data()
{
    QTest::addColumn<int>("agents");
    QTest::addColumn<int>("los");
    QTest::addColumn<QString>("init");
    QTest::addColumn<int>("zoneNodes");
    QTest::addColumn<QString>("flag");
    QTest::newRow("N = 0") << 0 << 3 << "random" << 50 << "--agents";
    QTest::newRow("N = 31 with best") << 31 << 3 << "best" << 50 << "--agents";
    QTest::newRow("N = 31 with hybrid") << 31 << 3 << "hybrid" << 50 << "--agents";
    QTest::newRow("N larger than the zone") << 9 << 3 << "random" << 8 << "--agents";
    QTest::newRow("L = 21") << 2 << 21 << "random" << 50 << "--los";
}

void TestEnvReset::rejectsBadConfig()
{
    QFETCH(int, agents);
    QFETCH(int, los);
    QFETCH(QString, init);
    QFETCH(int, zoneNodes);
    QFETCH(QString, flag);
    const PatrolGraph graph(makeLine(zoneNodes));
    ScenarioConfig config;
    config.agents = agents;
    config.lineOfSight = los;
    config.start = startModeFromName(init);
    try {
        BatchedPatrolEnv env(graph, config, 1);
        QFAIL("no error");
    } catch (const PatrolError &e) {
        QVERIFY2(e.message().startsWith(flag), qPrintable(e.message()));
    }
    // The boundary values are accepted: 30 with best, the zone size, L = 20.
    config.agents = std::min({agents < 1 ? 1 : agents, 30, zoneNodes});
    config.lineOfSight = std::min(los, 20);
    BatchedPatrolEnv ok(graph, config, 1);
    QCOMPARE(ok.agents(), config.agents);
    // The largest box reaches 20 cells past the map on every side: all −2 out there.
    std::vector<float> obs(static_cast<size_t>(ok.agents()) * ok.observationSize());
    std::vector<int32_t> stay(static_cast<size_t>(ok.agents()), 4);
    ok.reset(0, {obs.data(), nullptr, nullptr});
    ok.step(stay.data(), {obs.data(), nullptr, nullptr});
    QCOMPARE(obs[static_cast<size_t>(ok.agents())], -2.0f); // north-west corner of agent 0's box
}

void TestEnvReset::rejectsBadActionsAndStarts()
{
    const PatrolGraph graph(makeLine(5));
    ScenarioConfig config;
    config.agents = 2;
    config.lineOfSight = 1;
    BatchedPatrolEnv env(graph, config, 1);
    const int32_t badStarts[2] = {0, 5};
    QVERIFY_THROWS_EXCEPTION(PatrolError, env.resetWithStarts(0, badStarts, {}));
    env.reset(0, {});
    const int32_t bad[2] = {4, 9};
    QVERIFY_THROWS_EXCEPTION(PatrolError, env.step(bad, {}));
    QCOMPARE(env.stepCount(), 0); // nothing half-done
    const int32_t stay[2] = {4, 4};
    for (int t = 0; t < 50; ++t)
        env.step(stay, {});
    QVERIFY(env.done());
    QVERIFY_THROWS_EXCEPTION(PatrolError, env.step(stay, {}));
    QVERIFY_THROWS_EXCEPTION(PatrolError, startModeFromName(QStringLiteral("worst")));
}

QTEST_GUILESS_MAIN(TestEnvReset)
#include "TestEnvReset.moc"
