#include "PatrolError.h"
#include "audit/FeedbackLoop.h"
#include "plan/FeedbackPolicy.h"
#include "env/PatrolGraph.h"
#include "TestEnvFixtures.h"
#include "TestPaths.h"

#include <QTest>

#include <cmath>

using namespace patrol;
using namespace patrol::testing;

Q_DECLARE_METATYPE(std::vector<double>)

// The feedback loop of Ensign et al.: its pieces by hand, a loop whose outcome is known without
// the draws, and reproducibility by seed.
class TestFeedbackLoop : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void totalVariation_data();
    void totalVariation();
    void acceptance_data();
    void acceptance();
    void oneCellPatrolDrifts();
    void greedyLoopIsReproducible();
    void rejectsBadSettings();
    void plannerPolicyCoversTheEstimatedHotCells();
    void policyNames();

private:
    static FeedbackPlanner stayOnNodeZero(int *calls);
};

void TestFeedbackLoop::totalVariation_data()
{
    QTest::addColumn<std::vector<double>>("a");
    QTest::addColumn<std::vector<double>>("b");
    QTest::addColumn<double>("expected");
    // (1, 1, 2)/4 = (.25, .25, .5) against (1, 0, 1)/2 = (.5, 0, .5): ½(.25 + .25 + 0)
    QTest::newRow("normalised first") << std::vector<double>{1, 1, 2} << std::vector<double>{1, 0, 1} << 0.25;
    QTest::newRow("same shape, other scale") << std::vector<double>{2, 6} << std::vector<double>{1, 3} << 0.0;
    QTest::newRow("disjoint") << std::vector<double>{1, 0} << std::vector<double>{0, 5} << 1.0;
}

void TestFeedbackLoop::totalVariation()
{
    QFETCH(std::vector<double>, a);
    QFETCH(std::vector<double>, b);
    QFETCH(double, expected);
    QVERIFY(std::abs(FeedbackLoop::totalVariation(a, b) - expected) < 1e-12);
}

void TestFeedbackLoop::acceptance_data()
{
    QTest::addColumn<std::vector<double>>("p");
    QTest::addColumn<std::vector<double>>("expected");
    // 1 − p = (.5, .7, .8, 1), max 1.
    QTest::newRow("an unpatrolled cell") << std::vector<double>{0.5, 0.3, 0.2, 0.0} << std::vector<double>{0.5, 0.7, 0.8, 1.0};
    // 1 − p = (.4, .6), max .6 → (2/3, 1).
    QTest::newRow("two cells") << std::vector<double>{0.6, 0.4} << std::vector<double>{0.4 / 0.6, 1.0};
    // All the time on one cell: nothing found there is kept.
    QTest::newRow("one cell gets it all") << std::vector<double>{1.0, 0.0} << std::vector<double>{0.0, 1.0};
}

void TestFeedbackLoop::acceptance()
{
    QFETCH(std::vector<double>, p);
    QFETCH(std::vector<double>, expected);
    const std::vector<double> got = FeedbackLoop::acceptanceProbabilities(p);
    QCOMPARE(got.size(), expected.size());
    for (size_t k = 0; k < got.size(); ++k)
        QVERIFY(std::abs(got[k] - expected[k]) < 1e-12);
}

// One patrol that stays on node 0 the whole shift (post-step route 0, 0), whatever σ says.
FeedbackPlanner TestFeedbackLoop::stayOnNodeZero(int *calls)
{
    return [calls](const PatrolGraph &, uint64_t) {
        ++*calls;
        PlannedShift shift;
        EpisodeRun run;
        run.starts = {0};
        run.routes = {{0, 0}};
        run.visited = {0};
        shift.runs.push_back(run);
        shift.routes = RouteKind::PostStep;
        return shift;
    };
}

void TestFeedbackLoop::oneCellPatrolDrifts()
{
    // Two zone cells of equal est (q = ½, ½), K = 2 crimes a round, the patrol only ever on cell 0.
    // Start: w = K·q = (1, 1). Only crimes on cell 0 are seen, so after c of them w = (1 + c, 1) and
    // the drift is ½(|(1 + c)/(2 + c) − ½| + |1/(2 + c) − ½|) = c / (2(2 + c)), growing with c.
    // With the correction p = (1, 0): a crime on cell 0 is kept with (1 − 1)/max(0, 1) = 0, so the
    // corrected estimate never moves: drift 0 every round.
    const CellTable cells = makeTable({{0, 0, true, 1.0}, {0, 1, true, 1.0}}, {{{0, 0}, {0, 1}}});
    int calls = 0;
    FeedbackSettings settings;
    settings.rounds = 6;
    settings.crimesPerRound = 2;
    settings.seed = 7;
    const FeedbackResult r = FeedbackLoop::run(cells, true, stayOnNodeZero(&calls), settings);
    QCOMPARE(calls, 12); // 6 rounds × 2 arms
    QCOMPARE(r.drift.size(), size_t(7));
    QCOMPARE(r.driftCorrected.size(), size_t(7));
    int previous = 0;
    for (size_t round = 0; round < r.drift.size(); ++round) {
        QCOMPARE(r.driftCorrected[round], 0.0);
        // Recover c from the drift, d = c / (2(2 + c)) ⇔ c = 4d / (1 − 2d): an integer 0..2·round.
        const double d = r.drift[round];
        const double c = 4.0 * d / (1.0 - 2.0 * d);
        QVERIFY2(std::abs(c - std::round(c)) < 1e-9, qPrintable(QString::number(c, 'g', 17)));
        const int seen = static_cast<int>(std::round(c));
        QVERIFY(seen >= previous && seen <= 2 * static_cast<int>(round));
        previous = seen;
    }
    QVERIFY(r.finalDrift() > 0.0); // 12 fair coin flips all on cell 1: (1/2)^12
}

void TestFeedbackLoop::greedyLoopIsReproducible()
{
    const CellTable cells = CellTable::readJsonl(TestPaths::testData(u"/mesa-reference/cells.jsonl"));
    ScenarioConfig scenario;
    scenario.agents = 5;
    scenario.start = StartMode::Best;
    FeedbackSettings settings;
    settings.rounds = 4;
    settings.seed = 11;
    const FeedbackResult a = FeedbackLoop::run(cells, true, FeedbackLoop::greedyPlanner(scenario), settings);
    const FeedbackResult b = FeedbackLoop::run(cells, true, FeedbackLoop::greedyPlanner(scenario), settings);
    QCOMPARE(a.drift, b.drift);
    QCOMPARE(a.driftCorrected, b.driftCorrected);
    QCOMPARE(a.drift.front(), 0.0);
    QVERIFY(a.finalDrift() > 0.0); // the greedy sees only its own few cells
    int crimes = 0;
    for (const GridCell &c : cells.cells())
        crimes += c.zone ? c.crimes : 0;
    QCOMPARE(a.crimesPerRound, std::max(1, crimes));
    settings.seed = 12;
    const FeedbackResult other = FeedbackLoop::run(cells, true, FeedbackLoop::greedyPlanner(scenario), settings);
    QVERIFY(other.drift != a.drift);
}

void TestFeedbackLoop::rejectsBadSettings()
{
    const CellTable cells = makeTable({{0, 0, true, 0.0}, {0, 1, true, 0.0}}, {{{0, 0}, {0, 1}}});
    int calls = 0;
    FeedbackSettings settings;
    settings.rounds = 0;
    QVERIFY_THROWS_EXCEPTION(PatrolError, FeedbackLoop::run(cells, true, stayOnNodeZero(&calls), settings));
    settings.rounds = 2;
    try {
        FeedbackLoop::run(cells, true, stayOnNodeZero(&calls), settings);
        QFAIL("a zone without crime weight was accepted");
    } catch (const PatrolError &e) {
        QVERIFY2(e.message().contains(QStringLiteral("no crime weight")), qPrintable(e.message()));
    }
}


void TestFeedbackLoop::plannerPolicyCoversTheEstimatedHotCells()
{
    // A street of 10 cells; cells 1 and 2 carry most crime (est 5 and 4), the rest 0.5 each, so
    // Top_20 = floor(10 · 20 / 100) = 2 cells = {1, 2}, and it stays so: only crimes on watched
    // cells raise an estimate. One patrol, one step, counted with its start: the planner starts on
    // the hotter of the two (best start) and steps onto the other, every round. So the loop must
    // see exactly what a hand-written shift on {1, 2} sees: the same drift in both arms.
    std::vector<FixtureCell> cellsIn;
    std::vector<FixtureEdge> edges;
    for (int k = 0; k < 10; ++k) {
        cellsIn.push_back({0, k, true, k == 1 ? 5.0 : k == 2 ? 4.0 : 0.5});
        if (k > 0)
            edges.push_back({{0, k - 1}, {0, k}});
    }
    const CellTable cells = makeTable(cellsIn, edges);
    ScenarioConfig scenario;
    scenario.agents = 1;
    scenario.steps = 1;
    scenario.start = StartMode::Best;
    FeedbackSettings settings;
    settings.rounds = 5;
    settings.crimesPerRound = 4;
    settings.seed = 3;
    settings.policy = QStringLiteral("planner");
    int plannerCalls = 0;
    const FeedbackPlanner plan = FeedbackPolicy::planner(settings.policy, scenario, RouteKind::StartAndPostStep);
    const FeedbackPlanner counted = [&](const PatrolGraph &graph, uint64_t seed) {
        ++plannerCalls;
        const PlannedShift shift = plan(graph, seed);
        [&] {
            QCOMPARE(shift.routes, RouteKind::StartAndPostStep);
            QCOMPARE(shift.runs.size(), size_t{1});
            const std::vector<int> &route = shift.runs.front().routes.front();
            QCOMPARE(route.size(), size_t{2}); // the start and the one step
            QCOMPARE(std::min(route[0], route[1]), 1);
            QCOMPARE(std::max(route[0], route[1]), 2);
        }();
        return shift;
    };
    const FeedbackResult byPlanner = FeedbackLoop::run(cells, true, counted, settings);
    QCOMPARE(plannerCalls, 10); // 5 rounds × 2 arms
    const FeedbackPlanner byHand = [](const PatrolGraph &, uint64_t) {
        PlannedShift shift;
        EpisodeRun run;
        run.starts = {1};
        run.routes = {{1, 2}};
        run.visited = {1, 2};
        shift.runs.push_back(run);
        shift.routes = RouteKind::StartAndPostStep;
        return shift;
    };
    const FeedbackResult expected = FeedbackLoop::run(cells, true, byHand, settings);
    QCOMPARE(byPlanner.drift, expected.drift);
    QCOMPARE(byPlanner.driftCorrected, expected.driftCorrected);
    QVERIFY(expected.finalDrift() > 0.0); // crimes on the 8 cold cells go unseen
}

void TestFeedbackLoop::policyNames()
{
    QCOMPARE(FeedbackPolicy::names(), QStringList({QStringLiteral("greedy"), QStringLiteral("planner")}));
    try {
        FeedbackPolicy::planner(QStringLiteral("trained"), ScenarioConfig{}, RouteKind::PostStep);
        QFAIL("an unknown feedback policy was accepted");
    } catch (const PatrolError &e) {
        QCOMPARE(e.message(), QStringLiteral("--feedback-policy: expected greedy or planner, got \"trained\""));
    }
    // The planner counts as the audited routes count.
    QCOMPARE(FeedbackPolicy::planConfig(RouteKind::StartAndPostStep).convention, PlanConvention::WithStarts);
    QCOMPARE(FeedbackPolicy::planConfig(RouteKind::PostStep).convention, PlanConvention::PostStep);
    QCOMPARE(FeedbackPolicy::planConfig(RouteKind::PostStep).psi, 20);
}

QTEST_GUILESS_MAIN(TestFeedbackLoop)
#include "TestFeedbackLoop.moc"
