// The replay's per-patrol panel values against the spec's worked examples, on the fixtures of
// TestEnvWorkedExamples: §4.4 (the reward terms of a known step: ratio, exploration bonus,
// low-interest penalty, cooperative sum, total) and §3.7 (the observation window with −2/−1 codes
// and tie-to-even rounding, and the action mask), each reached by replaying recorded routes.

#include "env/EvaluationRunner.h"
#include "env/GreedyPolicy.h"
#include "env/PatrolGraph.h"
#include "eval/EpisodeReplay.h"

#include "TestEnvFixtures.h"

#include <QTest>

#include <cmath>

using namespace patrol;
using namespace patrol::testing;

class TestReplayWorkedExamples : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void rewardBreakdown_data();
    void rewardBreakdown();
    void observationWindow_data();
    void observationWindow();
    void actionMaskAndActions();
    void greedyMaskedStay();
};

namespace {

// §4.4's fixture (TestEnvWorkedExamples::rewardExample): nodes 0 (5,0) est 0, 1 (5,1) est 37.5,
// 2 (5,5) est 12, 3 (5,8) zone est 1, 4 (5,9) auxiliary; edges (5,0)-(5,1) and (5,8)-(5,9).
std::shared_ptr<const PatrolGraph> example44()
{
    return std::make_shared<const PatrolGraph>(makeTable({{5, 0, true, 0.0}, {5, 1, true, 37.5}, {5, 5, true, 12.0}, {5, 8, true, 1.0}, {5, 9, false, 3.0}},
                                                         {{{5, 0}, {5, 1}}, {{5, 8}, {5, 9}}}));
}

ScenarioConfig config44()
{
    ScenarioConfig c;
    c.agents = 3;
    c.lineOfSight = 1;
    c.steps = 2;
    c.nu = -25;
    c.eta = 10;
    c.alpha = 5;
    return c;
}

// Agents start on 0, 2, 3 and all stay once; then agent 0 enters node 1 (est 37.5, never visited),
// agent 1 stays on node 2 (vis becomes 3) and agent 2 steps onto the auxiliary node 4.
EpisodeRun run44(RouteKind kind)
{
    EpisodeRun run;
    run.starts = {0, 2, 3};
    run.routes = {{0, 1}, {2, 2}, {3, 4}};
    if (kind == RouteKind::StartAndPostStep)
        for (size_t i = 0; i < 3; ++i)
            run.routes[i].insert(run.routes[i].begin(), run.starts[i]);
    return run;
}

// §3.7's fixture (TestEnvWorkedExamples::example37): node order 0 (11,20), 1 (11,21) aux,
// 2 (10,19), 3 (10,20), 4 (10,21), 5 (10,22), 6 (9,19), 7 (9,21), 8 (9,22).
std::shared_ptr<const PatrolGraph> example37()
{
    return std::make_shared<const PatrolGraph>(
        makeTable({{11, 20, true, 37.4}, {11, 21, false, 99.0}, {10, 19, true, 12.5}, {10, 20, true, 8.0},
                   {10, 21, true, 2.5}, {10, 22, true, 1.0}, {9, 19, true, 0.0}, {9, 21, true, 7.6}, {9, 22, true, 1.0}},
                  {{{10, 20}, {11, 20}}, {{10, 20}, {11, 21}}, {{10, 20}, {10, 19}}, {{10, 20}, {10, 21}},
                   {{10, 20}, {9, 19}}, {{10, 20}, {9, 21}}, {{10, 21}, {10, 22}}, {{9, 21}, {9, 22}}}));
}

// Routes that reach §3.7's state without masked actions: agents 0 and 2 start on (9,21) (vis 2),
// agent 1 on (10,20) (vis 1). Step 1: agent 0 stays on (9,21) (vis 3), agent 1 goes east to
// (10,21) (vis 1), agent 2 east to (9,22). Step 2: agent 0 east to (9,22), agent 1 back west to
// (10,20) (vis 2), agent 2 stays. Own node vis 2, (10,21) vis 1, (9,21) vis 3, the rest 0.
EpisodeRun run37()
{
    EpisodeRun run;
    run.starts = {7, 3, 7};
    run.routes = {{7, 8}, {4, 3}, {8, 8}};
    return run;
}

} // namespace

void TestReplayWorkedExamples::rewardBreakdown_data()
{
    QTest::addColumn<int>("kind");
    QTest::addColumn<int>("agent");
    QTest::addColumn<double>("ratio");
    QTest::addColumn<double>("bonus");
    QTest::addColumn<double>("penalty");
    QTest::addColumn<double>("individual");
    QTest::addColumn<double>("total");
    for (const RouteKind kind : {RouteKind::PostStep, RouteKind::StartAndPostStep}) {
        const QByteArray k = routeKindName(kind).toLatin1();
        // §4.4: 3.75 + 50 = 53.75; 0.4 − 12.5 = −12.1; −25 off the zone. Σ R' = 16.65.
        QTest::addRow("%s: agent 0 enters est 37.5", k.constData()) << int(kind) << 0 << 3.75 << 50.0 << 0.0 << 53.75 << 70.40;
        QTest::addRow("%s: agent 1 stays, vis 3", k.constData()) << int(kind) << 1 << 0.4 << 0.0 << -12.5 << -12.1 << 4.55;
        QTest::addRow("%s: agent 2 auxiliary", k.constData()) << int(kind) << 2 << 0.0 << 0.0 << -25.0 << -25.0 << -8.35;
    }
}

void TestReplayWorkedExamples::rewardBreakdown()
{
    QFETCH(int, kind);
    QFETCH(int, agent);
    QFETCH(double, ratio);
    QFETCH(double, bonus);
    QFETCH(double, penalty);
    QFETCH(double, individual);
    QFETCH(double, total);
    const EpisodeReplay replay(example44(), config44(), run44(RouteKind(kind)), RouteKind(kind));
    QCOMPARE(replay.frameCount(), 3);
    const ReplayReward &r = replay.frame(2).patrols[static_cast<size_t>(agent)].reward;
    // QCOMPARE on doubles is fuzzy: the terms are compared with ==.
    QVERIFY2(r.ratio == ratio, qPrintable(QString::number(r.ratio, 'g', 17)));
    QVERIFY(r.explorationBonus == bonus);
    QVERIFY(r.lowInterestPenalty == penalty);
    QVERIFY(r.individual == individual);
    QVERIFY(r.cooperativeSum == 16.65);
    // The spec prints R_i with 2 decimals.
    QVERIFY2(std::abs(r.total - total) < 1e-12, qPrintable(QString::number(r.total, 'g', 17)));
    // The step that led to t = 2: agent 0 east (5), agent 1 stay (4), agent 2 east (5).
    const int actions[3] = {5, 4, 5};
    QCOMPARE(replay.frame(2).patrols[static_cast<size_t>(agent)].action, actions[agent]);
    // Step 1 (everyone waits): agent 1 on est 12 with vis 2: 0.6 − 12.5.
    if (agent == 1) {
        QVERIFY(replay.frame(1).patrols[1].reward.ratio == 12.0 / 2 / 10);
        QVERIFY(replay.frame(1).patrols[1].reward.lowInterestPenalty == -12.5);
    }
    QVERIFY(replay.frame(0).patrols[static_cast<size_t>(agent)].reward.total == 0.0);
}

void TestReplayWorkedExamples::observationWindow_data()
{
    patrol::testing::addObservationExampleRows();
}

void TestReplayWorkedExamples::observationWindow()
{
    QFETCH(int, lat);
    QFETCH(int, lon);
    QFETCH(float, crimes);
    QFETCH(float, visits);
    ScenarioConfig c;
    c.agents = 3;
    c.lineOfSight = 1;
    c.steps = 2;
    const EpisodeReplay replay(example37(), c, run37(), RouteKind::PostStep);
    QCOMPARE(replay.windowRows(), 3);
    QCOMPARE(replay.windowCols(), 3);
    const ReplayPatrol &p = replay.frame(2).patrols[1];
    QCOMPARE(p.node, 3);
    // Find the entry of (lat, lon) through the replay's own geometry, then check the spec's place
    // for it: row k = r + L − lat, column m = lon − c + L around (10, 20).
    int found = -1;
    for (int k = 0; k < 3; ++k)
        for (int m = 0; m < 3; ++m)
            if (replay.windowCell(p.node, k, m) == std::pair<int, int>(lat, lon))
                found = k * 3 + m;
    QCOMPARE(found, (10 + 1 - lat) * 3 + (lon - 20 + 1));
    QCOMPARE(p.crimes[static_cast<size_t>(found)], crimes);
    QCOMPARE(p.visits[static_cast<size_t>(found)], visits);
}

void TestReplayWorkedExamples::actionMaskAndActions()
{
    ScenarioConfig c;
    c.agents = 3;
    c.lineOfSight = 1;
    c.steps = 2;
    const EpisodeReplay replay(example37(), c, run37(), RouteKind::PostStep);
    const ReplayPatrol &p = replay.frame(2).patrols[1];
    // §3.7: edges to N, NE, W, E, SW and SE.
    const std::array<float, 9> mask{0, 1, 1, 1, 1, 1, 1, 0, 1};
    QCOMPARE(p.mask, mask);
    // The whole windows, as the spec's obs_1 after its 3 position entries.
    QCOMPARE(p.crimes, (std::vector<float>{-2, 37, -1, 12, 4, 2, 0, -2, 3}));
    QCOMPARE(p.visits, (std::vector<float>{-2, 0, -1, 0, 2, 1, 0, -2, 3}));
    // Actions derived from consecutive nodes: agent 1 went east (5) then west (3); agent 0 stayed (4)
    // then east; agent 2 east then stayed.
    QCOMPARE(replay.frame(1).patrols[1].action, 5);
    QCOMPARE(replay.frame(2).patrols[1].action, 3);
    QCOMPARE(replay.frame(1).patrols[0].action, 4);
    QCOMPARE(replay.frame(2).patrols[0].action, 5);
    QCOMPARE(replay.frame(1).patrols[2].action, 5);
    QCOMPARE(replay.frame(2).patrols[2].action, 4);
    QCOMPARE(replay.frame(2).visits, (std::vector<int32_t>{0, 0, 0, 2, 1, 0, 0, 3, 3}));
    // Remaining value σ / max(vis, 1): own node 8 / 2, (9,21) 7.6 / 3.
    QVERIFY(replay.frame(2).remaining[3] == 4.0);
    QVERIFY(replay.frame(2).remaining[7] == 7.6 / 3);
    QVERIFY(replay.frame(0).remaining[7] == 7.6 / 2);
}

void TestReplayWorkedExamples::greedyMaskedStay()
{
    // §5 [QUIRK]: a greedy agent on an auxiliary node whose only neighbour is auxiliary scores −1
    // everywhere and takes direction 0 (NW), which is masked: it stays without a visit (§2.3).
    // Nodes: 0 (5,0) auxiliary, 1 (5,1) auxiliary, 2 (5,2) zone est 5; street 0-1-2.
    auto graph = std::make_shared<const PatrolGraph>(makeTable({{5, 0, false, 0.0}, {5, 1, false, 0.0}, {5, 2, true, 5.0}},
                                                               {{{5, 0}, {5, 1}}, {{5, 1}, {5, 2}}}));
    EvaluationRequest request;
    request.scenario.agents = 1;
    request.scenario.lineOfSight = GreedyPolicy::kGreedyLineOfSight;
    request.scenario.steps = 5;
    request.starts = {{0}};
    request.routes = RouteKind::StartAndPostStep;
    GreedyPolicy policy;
    const EvaluationResult recorded = EvaluationRunner::run(*graph, request, policy);
    QCOMPARE(recorded.policy, QStringLiteral("greedy"));
    QCOMPARE(recorded.runs[0].routes[0], (std::vector<int>{0, 0, 0, 0, 0, 0}));
    QCOMPARE(recorded.runs[0].counts[0], 1); // the start placement only

    // Replayed as the greedy's run: the same visits, and the masked action 0 is the one shown.
    const EpisodeReplay exact(graph, recorded.scenario, recorded.runs[0], recorded.routes, QStringLiteral("episode"), recorded.policy);
    QCOMPARE(exact.frame(5).visits, recorded.runs[0].counts);
    QCOMPARE(exact.frame(1).patrols[0].action, 0);
    QVERIFY(exact.frame(1).patrols[0].reward.individual == -25.0);
    // Without the policy's name a stay is action 4, which counts a visit at every step.
    const EpisodeReplay plain(graph, recorded.scenario, recorded.runs[0], recorded.routes);
    QCOMPARE(plain.frame(5).visits[0], 6);
    QCOMPARE(plain.frame(1).patrols[0].action, 4);
}

QTEST_GUILESS_MAIN(TestReplayWorkedExamples)
#include "TestReplayWorkedExamples.moc"
