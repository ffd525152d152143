#include "TestEnvFixtures.h"
#include "env/EvaluationRunner.h"
#include "env/GreedyPolicy.h"
#include "env/PatrolGraph.h"
#include "plan/RandomisedPlanner.h"

#include <QTest>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

using namespace patrol;
using namespace patrol::testing;

// The randomised planner on tiny graphs: every drawn episode a legal walk whose coverage is
// recounted here, the expected coverage at the target, the optimum against an enumeration of
// every optimal plan, and the draws fixed by the seed.
class TestRandomisedPlanner : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void twoDisjointOptimalPlansAreMixedEvenly();
    void drawnPlansAreLegalAndMeetTheTarget_data();
    void drawnPlansAreLegalAndMeetTheTarget();
    void reproducibleBySeed();
    void tradeOffOnTheSamePool();
    void randomStartsGiveEachEpisodeItsOwnPool();
};

namespace {

// Top_ψ computed here: zone nodes stable-sorted by est descending, the first floor(|C|·ψ/100).
std::vector<int> topNodes(const PatrolGraph &graph, int psi)
{
    std::vector<int> zone;
    for (int v = 0; v < graph.nodeCount(); ++v)
        if (graph.isZone(v))
            zone.push_back(v);
    std::stable_sort(zone.begin(), zone.end(), [&](int a, int b) { return graph.est(a) > graph.est(b); });
    zone.resize(static_cast<size_t>(zone.size() * psi / 100));
    return zone;
}

void walksFrom(const PatrolGraph &graph, int at, int steps, std::vector<int> &prefix, std::set<std::vector<int>> &out)
{
    if (static_cast<int>(prefix.size()) == steps) {
        out.insert(prefix);
        return;
    }
    for (int d = 0; d < 9; ++d) {
        if (graph.actionMask(at)[d] != 1.0f)
            continue;
        prefix.push_back(graph.actionTarget(at, d));
        walksFrom(graph, prefix.back(), steps, prefix, out);
        prefix.pop_back();
    }
}

// A 3 × 4 block of streets (rook edges), crimes spread unevenly (as TestPlanBruteForce's "grid").
CellTable gridTable()
{
    std::vector<FixtureCell> cells;
    std::vector<FixtureEdge> edges;
    const double est[3][4] = {{9, 1, 0, 7}, {2, 8, 3, 0}, {6, 0, 5, 4}};
    for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 4; ++c) {
            cells.push_back({r, c, true, est[r][c]});
            if (c > 0)
                edges.push_back({{r, c - 1}, {r, c}});
            if (r > 0)
                edges.push_back({{r - 1, c}, {r, c}});
        }
    }
    return makeTable(cells, edges);
}

RandomisedPlanRequest request(int agents, int steps, std::vector<int> starts, std::vector<int> psi, double target, int pool, int episodes)
{
    RandomisedPlanRequest r;
    r.scenario.agents = agents;
    r.scenario.steps = steps;
    r.scenario.lineOfSight = 1;
    r.scenario.skipEdgesTowardNodeZero = false;
    r.starts = std::move(starts);
    r.config.psi = std::move(psi);
    r.config.target = target;
    r.config.pool = pool;
    r.episodes = episodes;
    r.seed = 7;
    return r;
}

} // namespace

void TestRandomisedPlanner::twoDisjointOptimalPlansAreMixedEvenly()
{
    // A line 0 - 1 - 2 - 3 - 4 with crimes at both ends (est 5, 1, 0, 1, 5); Top 40 % = {0, 4}. One
    // patrol from the middle with T = 2 reaches one end at most, so the optimal plans, enumerated
    // below, are 1 → 0 and 3 → 4: disjoint at every step. Mixed ½ / ½ each step is a coin toss:
    // predictability ½, and every episode covers one of the two (W = ½, the bound).
    const CellTable cells = makeTable({{0, 0, true, 5}, {0, 1, true, 1}, {0, 2, true, 0}, {0, 3, true, 1}, {0, 4, true, 5}},
                                      {{{0, 0}, {0, 1}}, {{0, 1}, {0, 2}}, {{0, 2}, {0, 3}}, {{0, 3}, {0, 4}}});
    const PatrolGraph graph(cells, false);
    const std::vector<int> top = topNodes(graph, 40);
    QCOMPARE(top.size(), size_t(2));
    std::set<std::vector<int>> all, optimal;
    std::vector<int> prefix;
    walksFrom(graph, 2, 2, prefix, all);
    size_t best = 0;
    for (const auto &w : all)
        best = std::max<size_t>(best, std::count_if(top.begin(), top.end(), [&](int v) { return std::count(w.begin(), w.end(), v) > 0; }));
    for (const auto &w : all)
        if (static_cast<size_t>(std::count_if(top.begin(), top.end(), [&](int v) { return std::count(w.begin(), w.end(), v) > 0; })) == best)
            optimal.insert(w);
    QCOMPARE(best, size_t(1));
    QCOMPARE(optimal.size(), size_t(2));

    const RandomisedPlanReport report = RandomisedPlanner::plan(graph, request(1, 2, {2}, {40}, 1.0, 2, 200));
    QCOMPARE(report.sets.front().pool.size(), size_t(2));
    for (const auto &plan : report.sets.front().pool)
        QVERIFY(optimal.count(plan.front()));
    QCOMPARE(report.boundW.front(), 0.5);
    QVERIFY(report.sets.front().mixture.constraintMet);
    QVERIFY(std::abs(report.sets.front().mixture.weights[0] - 0.5) < 0.01);
    QVERIFY(std::abs(report.sets.front().mixture.predictability - 0.5) < 0.005);
    // Measured over 200 draws: the share of the more frequent plan, within 4 standard deviations of ½.
    const auto first = std::count(report.draws.begin(), report.draws.end(), report.draws.front());
    const double share = std::max<double>(first, 200 - first) / 200.0;
    QVERIFY(std::abs(report.predictability - share) < 1e-12);
    QVERIFY(share < 0.5 + 4 * std::sqrt(0.25 / 200));
}

void TestRandomisedPlanner::drawnPlansAreLegalAndMeetTheTarget_data()
{
    QTest::addColumn<int>("agents");
    QTest::addColumn<int>("steps");
    QTest::addColumn<QList<int>>("starts");
    QTest::addColumn<double>("target");
    QTest::newRow("grid, 1 patrol, T 5") << 1 << 5 << QList<int>{5} << 0.8;
    QTest::newRow("grid, 2 patrols, T 4") << 2 << 4 << QList<int>{0, 11} << 0.9;
    QTest::newRow("grid, 2 patrols, T 3, target 1") << 2 << 3 << QList<int>{5, 6} << 1.0;
}

void TestRandomisedPlanner::drawnPlansAreLegalAndMeetTheTarget()
{
    QFETCH(int, agents);
    QFETCH(int, steps);
    QFETCH(QList<int>, starts);
    QFETCH(double, target);
    const PatrolGraph graph(gridTable(), false);
    const std::vector<int> psi{20, 40};
    const RandomisedPlanReport report =
        RandomisedPlanner::plan(graph, request(agents, steps, std::vector<int>(starts.begin(), starts.end()), psi, target, 30, 50));
    QVERIFY(!report.sets.front().pool.empty());
    QCOMPARE(report.evaluation.runs.size(), size_t(50));
    std::vector<double> expected(psi.size(), 0.0);
    for (size_t p = 0; p < report.sets.front().pool.size(); ++p)
        for (size_t j = 0; j < psi.size(); ++j)
            expected[j] += report.sets.front().mixture.weights[p] * report.sets.front().poolW[p][j];
    for (size_t k = 0; k < report.evaluation.runs.size(); ++k) {
        const EpisodeRun &run = report.evaluation.runs[k];
        const auto &plan = report.sets.front().pool[static_cast<size_t>(report.draws[k])];
        std::set<int> visited;
        for (int i = 0; i < agents; ++i) {
            // Every step a move the action table allows, and the walk the plan drew.
            int at = starts[i];
            QCOMPARE(run.routes[static_cast<size_t>(i)], plan[static_cast<size_t>(i)]);
            for (int v : run.routes[static_cast<size_t>(i)]) {
                bool legal = false;
                for (int d = 0; d < 9; ++d)
                    legal = legal || (graph.actionMask(at)[d] == 1.0f && graph.actionTarget(at, d) == v);
                QVERIFY2(legal, qPrintable(QStringLiteral("episode %1: %2 -> %3").arg(k).arg(at).arg(v)));
                visited.insert(v);
                at = v;
            }
        }
        // Coverage recounted from the walks (post-step: the route nodes).
        for (size_t j = 0; j < psi.size(); ++j) {
            const std::vector<int> top = topNodes(graph, psi[j]);
            const auto covered = std::count_if(top.begin(), top.end(), [&](int v) { return visited.count(v) > 0; });
            QCOMPARE(report.sets.front().poolW[static_cast<size_t>(report.draws[k])][j], static_cast<double>(covered) / top.size());
        }
    }
    QVERIFY(report.sets.front().mixture.constraintMet);
    for (size_t j = 0; j < psi.size(); ++j) {
        QVERIFY(expected[j] >= target * report.boundW[j] - 1e-9);
        QVERIFY(report.boundW[j] <= 1.0);
    }
    // Predictability never exceeds 1 and the mix is never more predictable than one plan.
    QVERIFY(report.sets.front().mixture.predictability <= 1.0 + 1e-12);
}

void TestRandomisedPlanner::reproducibleBySeed()
{
    const PatrolGraph graph(gridTable(), false);
    const RandomisedPlanRequest r = request(2, 4, {0, 11}, {20, 40}, 0.9, 20, 30);
    const RandomisedPlanReport a = RandomisedPlanner::plan(graph, r);
    const RandomisedPlanReport b = RandomisedPlanner::plan(graph, r);
    QCOMPARE(a.sets.front().pool, b.sets.front().pool);
    QCOMPARE(a.sets.front().mixture.weights, b.sets.front().mixture.weights);
    QCOMPARE(a.draws, b.draws);
    QCOMPARE(a.evaluation.runsJson(), b.evaluation.runsJson());
    // Episode k of seed S is the same draw whatever the episode count.
    RandomisedPlanRequest shorter = r;
    shorter.episodes = 10;
    const RandomisedPlanReport c = RandomisedPlanner::plan(graph, shorter);
    QCOMPARE(c.draws, std::vector<int>(a.draws.begin(), a.draws.begin() + 10));
    for (int k = 0; k < 30; ++k)
        QCOMPARE(RandomisedPlanner::draw(r.seed, k, a.sets.front().mixture.weights), a.draws[static_cast<size_t>(k)]);
}

void TestRandomisedPlanner::tradeOffOnTheSamePool()
{
    // The line of twoDisjointOptimalPlansAreMixedEvenly: the two optimal plans go to node 0 or to
    // node 4. Top_20 = floor(5 · 20 / 100) = 1 node, node 0 (est 5, first in node order on the tie),
    // so an episode's W20 is 1 when it went to node 0.
    const CellTable cells = makeTable({{0, 0, true, 5}, {0, 1, true, 1}, {0, 2, true, 0}, {0, 3, true, 1}, {0, 4, true, 5}},
                                      {{{0, 0}, {0, 1}}, {{0, 1}, {0, 2}}, {{0, 2}, {0, 3}}, {{0, 3}, {0, 4}}});
    const PatrolGraph graph(cells, false);
    QCOMPARE(topNodes(graph, 20), std::vector<int>{0});
    const RandomisedPlanReport report = RandomisedPlanner::plan(graph, request(1, 2, {2}, {40}, 1.0, 2, 200));
    const std::vector<TradeOffPoint> points = RandomisedPlanner::tradeOff(graph, report, {1.0});
    QCOMPARE(points.size(), size_t(2));
    // The deterministic plan: the same walk every shift.
    QCOMPARE(points[0].policy, QStringLiteral("planner"));
    QVERIFY(!points[0].target);
    QCOMPARE(points[0].predictability, 1.0);
    const std::vector<int> &plan = report.deterministic.front().plans.front().walks.front();
    QCOMPARE(*points[0].w[3], plan.back() == 0 ? 1.0 : 0.0);
    QVERIFY(!points[0].w[0]); // |Top_3| = 0: no W3
    // Target 1.0 again on the same pool: the report's own draws. Counted here from the draws:
    // W20 = the share of episodes whose plan ends on node 0, the predictability the share of the
    // more frequent plan.
    int toZero = 0;
    for (int d : report.draws)
        toZero += report.sets.front().pool[static_cast<size_t>(d)].front().back() == 0 ? 1 : 0;
    QCOMPARE(*points[1].target, 1.0);
    QVERIFY(std::abs(*points[1].w[3] - toZero / 200.0) < 1e-12);
    QVERIFY(std::abs(points[1].predictability - std::max(toZero, 200 - toZero) / 200.0) < 1e-12);
    QVERIFY(std::abs(points[1].predictability - report.predictability) < 1e-12);
}


void TestRandomisedPlanner::randomStartsGiveEachEpisodeItsOwnPool()
{
    // One patrol, T = 4, on the 3 × 4 block, random starts: episode k starts where the
    // environment's reset puts it (read here from a greedy evaluation of the same seed), and draws
    // from a pool of its own starts. Each pool's best plan can be no better than the best of all
    // walks from those starts (enumerated here), and no walk beats the set's bound.
    const PatrolGraph graph(gridTable(), false);
    RandomisedPlanRequest r = request(1, 4, {}, {20, 40}, 0.9, 18, 6);
    r.scenario.start = StartMode::Random;
    const RandomisedPlanReport report = RandomisedPlanner::plan(graph, r);
    QCOMPARE(report.sets.size(), size_t(6));
    QCOMPARE(report.evaluation.runs.size(), size_t(6));

    EvaluationRequest greedyRequest;
    greedyRequest.scenario = r.scenario;
    greedyRequest.scenario.lineOfSight = GreedyPolicy::kGreedyLineOfSight;
    greedyRequest.episodes = 6;
    greedyRequest.seed = r.seed;
    GreedyPolicy greedy;
    const EvaluationResult greedyRuns = EvaluationRunner::run(graph, greedyRequest, greedy);

    const std::vector<std::vector<int>> tops{topNodes(graph, 20), topNodes(graph, 40)};
    std::vector<std::vector<int>> positions; // [k][t]
    for (int k = 0; k < 6; ++k) {
        const RandomisedStartSet &set = report.sets[static_cast<size_t>(k)];
        const EpisodeRun &run = report.evaluation.runs[static_cast<size_t>(k)];
        QCOMPARE(run.starts, greedyRuns.runs[static_cast<size_t>(k)].starts);
        QCOMPARE(set.starts, run.starts);
        QVERIFY(set.pool.size() >= 1 && set.pool.size() <= 3); // 18 plans shared out among 6 sets
        QCOMPARE(run.routes.front(), set.pool[static_cast<size_t>(report.draws[static_cast<size_t>(k)])].front());
        positions.push_back(run.routes.front());

        std::set<std::vector<int>> walks;
        std::vector<int> prefix;
        walksFrom(graph, run.starts.front(), 4, prefix, walks);
        QVERIFY(walks.count(run.routes.front())); // a legal walk
        double expected[2] = {0.0, 0.0};
        for (size_t j = 0; j < 2; ++j) {
            size_t best = 0;
            for (const auto &w : walks)
                best = std::max<size_t>(best, std::count_if(tops[j].begin(), tops[j].end(), [&](int v) { return std::count(w.begin(), w.end(), v) > 0; }));
            const double optimum = static_cast<double>(best) / tops[j].size();
            QVERIFY(set.boundW[j] >= optimum - 1e-12);
            for (size_t p = 0; p < set.pool.size(); ++p) {
                const auto &w = set.pool[p].front();
                const auto covered = std::count_if(tops[j].begin(), tops[j].end(), [&](int v) { return std::count(w.begin(), w.end(), v) > 0; });
                QCOMPARE(set.poolW[p][j], static_cast<double>(covered) / tops[j].size());
                QVERIFY(set.poolW[p][j] <= optimum + 1e-12);
                expected[j] += set.mixture.weights[p] * set.poolW[p][j];
            }
            if (set.mixture.constraintMet)
                QVERIFY(expected[j] >= 0.9 * set.boundW[j] - 1e-9);
        }
    }
    // The positional predictability over the six episodes, counted here: at each step the share of
    // episodes on the most common node, averaged over the steps.
    double predictability = 0.0;
    for (int t = 0; t < 4; ++t) {
        std::map<int, int> at;
        int most = 0;
        for (const auto &p : positions)
            most = std::max(most, ++at[p[static_cast<size_t>(t)]]);
        predictability += most / 6.0 / 4.0;
    }
    QVERIFY(std::abs(report.predictability - predictability) < 1e-12);

    // Reproducible by seed, and episode k's starts do not depend on the episode count.
    const RandomisedPlanReport again = RandomisedPlanner::plan(graph, r);
    QCOMPARE(again.evaluation.runsJson(), report.evaluation.runsJson());
    RandomisedPlanRequest fewer = r;
    fewer.episodes = 3;
    QCOMPARE(RandomisedPlanner::plan(graph, fewer).sets[2].starts, report.sets[2].starts);
}

QTEST_GUILESS_MAIN(TestRandomisedPlanner)
#include "TestRandomisedPlanner.moc"
