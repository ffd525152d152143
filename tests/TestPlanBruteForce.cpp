#include "TestEnvFixtures.h"
#include "env/PatrolGraph.h"
#include "plan/PatrolPlanner.h"

#include <QTest>

#include <algorithm>
#include <functional>
#include <set>

using namespace patrol;
using namespace patrol::testing;

// The planner on tiny graphs against an exhaustive enumeration of every joint walk: the
// optimum (also the tightest possible bound) is known, so the plan must reach it, and B0, B1 and
// the reported bound must all lie at or above it, B1 at or below B0.
class TestPlanBruteForce : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void matchesEnumeration_data();
    void matchesEnumeration();

private:
    struct Fixture
    {
        CellTable cells;
        bool skipNodeZero = false;
    };
    static Fixture fixture(const QString &name);
};

namespace {

// Every walk of `steps` moves from a start: positions at t = 1..T, following the action table
// (8 neighbours and the stay, slots the mask allows).
void walksFrom(const PatrolGraph &graph, int at, int steps, std::vector<int> &prefix, std::vector<std::vector<int>> &out)
{
    if (static_cast<int>(prefix.size()) == steps) {
        out.push_back(prefix);
        return;
    }
    std::set<int> next;
    for (int d = 0; d < 9; ++d)
        if (graph.actionMask(at)[d] == 1.0f)
            next.insert(graph.actionTarget(at, d));
    for (int w : next) {
        prefix.push_back(w);
        walksFrom(graph, w, steps, prefix, out);
        prefix.pop_back();
    }
}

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

double bruteForce(const PatrolGraph &graph, const std::vector<int> &starts, int steps, int psi, bool sigma, bool withStarts)
{
    std::vector<std::vector<std::vector<int>>> walks(starts.size());
    for (size_t i = 0; i < starts.size(); ++i) {
        std::vector<int> prefix;
        walksFrom(graph, starts[i], steps, prefix, walks[i]);
    }
    const std::vector<int> top = topNodes(graph, psi);
    double best = -1.0;
    std::vector<size_t> choice(starts.size(), 0);
    std::function<void(size_t)> recurse = [&](size_t agent) {
        if (agent == starts.size()) {
            std::set<int> visited;
            if (withStarts)
                visited.insert(starts.begin(), starts.end());
            for (size_t i = 0; i < starts.size(); ++i)
                visited.insert(walks[i][choice[i]].begin(), walks[i][choice[i]].end());
            double value = 0.0;
            for (int v : top)
                if (visited.count(v))
                    value += sigma ? graph.est(v) : 1.0;
            best = std::max(best, value);
            return;
        }
        for (choice[agent] = 0; choice[agent] < walks[agent].size(); ++choice[agent])
            recurse(agent + 1);
    };
    recurse(0);
    return best;
}

} // namespace

TestPlanBruteForce::Fixture TestPlanBruteForce::fixture(const QString &name)
{
    if (name == QLatin1String("line")) // 0 - 1 - ... - 7, est 1..8
        return {makeLine(8), false};
    if (name == QLatin1String("grid")) {
        // A 3 × 4 block of streets (rook edges), one auxiliary cell, crimes spread unevenly.
        std::vector<FixtureCell> cells;
        std::vector<FixtureEdge> edges;
        const double est[3][4] = {{9, 1, 0, 7}, {2, 8, 3, 0}, {6, 0, 5, 4}};
        for (int r = 0; r < 3; ++r) {
            for (int c = 0; c < 4; ++c) {
                cells.push_back({r, c, !(r == 1 && c == 3), est[r][c]});
                if (c > 0)
                    edges.push_back({{r, c - 1}, {r, c}});
                if (r > 0)
                    edges.push_back({{r - 1, c}, {r, c}});
            }
        }
        return {makeTable(cells, edges), false};
    }
    if (name == QLatin1String("star")) {
        // Three arms of two cells around a centre (diagonal arms too): far prizes compete.
        std::vector<FixtureCell> cells{{0, 0, true, 1}, {0, 1, true, 2}, {0, 2, true, 9}, {1, 0, true, 3}, {2, 0, true, 8},
                                       {-1, -1, true, 4}, {-2, -2, true, 7}};
        std::vector<FixtureEdge> edges{{{0, 0}, {0, 1}}, {{0, 1}, {0, 2}}, {{0, 0}, {1, 0}}, {{1, 0}, {2, 0}},
                                       {{0, 0}, {-1, -1}}, {{-1, -1}, {-2, -2}}};
        return {makeTable(cells, edges), false};
    }
    // "node zero": the line with the §1.6 quirk on, so no move leads into node 0 (a directed graph).
    Fixture f{makeLine(7)};
    f.skipNodeZero = true;
    return f;
}

void TestPlanBruteForce::matchesEnumeration_data()
{
    QTest::addColumn<QString>("graph");
    QTest::addColumn<QList<int>>("starts");
    QTest::addColumn<int>("steps");
    QTest::addColumn<int>("psi");
    QTest::addColumn<bool>("sigma");
    QTest::addColumn<bool>("withStarts");
    QTest::newRow("line, 1 patrol, post-step") << "line" << QList<int>{3} << 4 << 50 << false << false;
    QTest::newRow("line, 2 patrols share a start") << "line" << QList<int>{3, 3} << 3 << 100 << false << false;
    QTest::newRow("line, with starts, sigma") << "line" << QList<int>{0, 7} << 3 << 75 << true << true;
    QTest::newRow("grid, 2 patrols") << "grid" << QList<int>{0, 11} << 4 << 60 << false << false;
    QTest::newRow("grid, 2 patrols, sigma") << "grid" << QList<int>{5, 6} << 4 << 100 << true << false;
    QTest::newRow("grid, with starts") << "grid" << QList<int>{5, 5} << 3 << 50 << false << true;
    QTest::newRow("grid, 3 patrols") << "grid" << QList<int>{0, 5, 11} << 3 << 100 << false << false;
    QTest::newRow("star, 2 patrols, too few steps") << "star" << QList<int>{3, 3} << 4 << 100 << false << false;
    QTest::newRow("star, sigma") << "star" << QList<int>{3, 3} << 4 << 100 << true << false;
    QTest::newRow("star, 1 patrol") << "star" << QList<int>{3} << 6 << 100 << false << false;
    QTest::newRow("node zero, directed") << "node zero" << QList<int>{2, 5} << 3 << 100 << false << false;
}

void TestPlanBruteForce::matchesEnumeration()
{
    QFETCH(QString, graph);
    QFETCH(QList<int>, starts);
    QFETCH(int, steps);
    QFETCH(int, psi);
    QFETCH(bool, sigma);
    QFETCH(bool, withStarts);
    const Fixture f = fixture(graph);
    const PatrolGraph g(f.cells, f.skipNodeZero);
    const std::vector<int> s(starts.begin(), starts.end());
    const double optimum = bruteForce(g, s, steps, psi, sigma, withStarts);

    PlanConfig config;
    config.psi = psi;
    config.objective = sigma ? PlanObjective::Sigma : PlanObjective::Top;
    config.convention = withStarts ? PlanConvention::WithStarts : PlanConvention::PostStep;
    config.searchIterations = 200;
    config.boundIterations = 300;
    PlanRequest request;
    request.scenario.agents = static_cast<int>(s.size());
    request.scenario.steps = steps;
    request.scenario.start = StartMode::Random;
    request.plan = config;
    request.starts = {s};
    const PlanReport report = PatrolPlanner::plan(g, request);
    QCOMPARE(report.plans.size(), size_t(1));
    const PlanResult &r = report.plans.front();

    qInfo("optimum %g value %g B0 %g B1 %g bound %g", optimum, r.value, r.b0, r.b1 ? *r.b1 : -1.0, r.bound);
    QCOMPARE(r.value, optimum);
    QVERIFY2(r.bound >= optimum - 1e-9, qPrintable(QStringLiteral("bound %1 < optimum %2").arg(r.bound).arg(optimum)));
    QVERIFY(r.b0 >= optimum - 1e-9);
    if (r.b1) {
        QVERIFY2(*r.b1 >= optimum - 1e-9, qPrintable(QStringLiteral("B1 %1 < optimum %2").arg(*r.b1).arg(optimum)));
        QVERIFY(*r.b1 <= r.b0 + 1e-9);
    }
    QVERIFY(r.bound <= r.b0 + 1e-9);
    QCOMPARE(r.optimal, r.bound <= optimum + 1e-6 * optimum);
    // On graphs this small the bound closes the gap: B0 where it is met, B1 (ng = 8 remembers
    // every Top cell) elsewhere.
    QVERIFY2(r.optimal, qPrintable(QStringLiteral("bound %1 above the optimum %2").arg(r.bound).arg(optimum)));
    // Every subgradient iterate is a bound: stopped after 1, 2, 3, 5 or 10 steps, B1 stays above the optimum.
    if (r.b1) {
        for (int steps : {1, 2, 3, 5, 10}) {
            PlanConfig early = config;
            early.boundIterations = steps;
            const PlanResult e = PatrolPlanner::planStarts(g, s, request.scenario.steps, early);
            QVERIFY(e.b1);
            QVERIFY2(*e.b1 >= optimum - 1e-9, qPrintable(QStringLiteral("B1 after %1 steps: %2 < %3").arg(steps).arg(*e.b1).arg(optimum)));
            QVERIFY(*e.b1 <= e.b0 + 1e-9);
        }
    }
    // The walks are legal moves of T steps each, as the enumeration's walks are.
    for (size_t i = 0; i < s.size(); ++i) {
        QCOMPARE(static_cast<int>(r.walks[i].size()), steps);
        int at = s[i];
        for (int t = 0; t < steps; ++t) {
            const int d = r.actions[i][static_cast<size_t>(t)];
            QCOMPARE(g.actionMask(at)[d], 1.0f);
            QCOMPARE(g.actionTarget(at, d), r.walks[i][static_cast<size_t>(t)]);
            at = r.walks[i][static_cast<size_t>(t)];
        }
    }
}

QTEST_GUILESS_MAIN(TestPlanBruteForce)
#include "TestPlanBruteForce.moc"
