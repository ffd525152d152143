#include "TestEnvFixtures.h"
#include "env/BatchedPatrolEnv.h"
#include "env/GreedyPolicy.h"

#include <QTest>

using namespace patrol;
using namespace patrol::testing;

Q_DECLARE_METATYPE(std::vector<float>)

// The greedy rule of model-spec §5 on hand-made L = 6 observations, and its masked-choice quirk
// in the environment.
class TestGreedyPolicy : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void choosesPerSpec_data();
    void choosesPerSpec();
    void allMinusOneTakesMaskedCodeAndDoesNotMove();
    void batchedRowsDecideTogether();
};

void TestGreedyPolicy::choosesPerSpec_data()
{
    QTest::addColumn<std::vector<float>>("centre"); // CRIMES values of the 3×3 centre, d order
    QTest::addColumn<std::vector<float>>("mask");
    QTest::addColumn<int>("action");
    const std::vector<float> all(9, 1.0f);
    QTest::newRow("highest wins") << std::vector<float>{1, 2, 3, 4, 5, 6, 7, 8, 9} << all << 8;
    QTest::newRow("tie -> lowest code") << std::vector<float>{5, 0, 5, 0, 5, 0, 0, 0, 0} << all << 0;
    QTest::newRow("masked scores -1") << std::vector<float>{9, 0, 0, 0, 1, 0, 0, 0, 0}
                                      << std::vector<float>{0, 1, 1, 1, 1, 1, 1, 1, 1} << 4;
    QTest::newRow("auxiliary (-1) loses to 0") << std::vector<float>{-1, -1, -1, -1, 0, -1, -1, -1, -1} << all << 4;
    QTest::newRow("stay scored with own cell") << std::vector<float>{2, 2, 2, 2, 3, 2, 2, 2, 2} << all << 4;
    QTest::newRow("zero ties: lowest valid") << std::vector<float>{0, 0, 0, 0, 0, 0, 0, 0, 0}
                                             << std::vector<float>{0, 0, 0, 1, 1, 0, 0, 0, 0} << 3;
    QTest::newRow("all -1: code 0 even if masked") << std::vector<float>{-2, -2, -1, -2, -1, -2, -1, -2, -2}
                                                   << std::vector<float>{0, 0, 1, 0, 1, 0, 1, 0, 0} << 0;
    QTest::newRow("auxiliary equals masked: -1 tie to lowest") << std::vector<float>{-2, -1, -2, -2, -1, -2, -2, -2, -2}
                                                               << std::vector<float>{0, 1, 0, 0, 1, 0, 0, 0, 0} << 0;
}

void TestGreedyPolicy::choosesPerSpec()
{
    QFETCH(std::vector<float>, centre);
    QFETCH(std::vector<float>, mask);
    QFETCH(int, action);
    // N = 2, L = 6: D = 2 + 2·169; the CRIMES box starts at 2, its centre row is 6, column 6.
    const int n = 2, side = 13;
    std::vector<float> obs(static_cast<size_t>(n + 2 * side * side), 7.0f); // far cells must not matter
    for (int d = 0; d < 9; ++d)
        obs[static_cast<size_t>(n + (6 + d / 3 - 1) * side + (6 + d % 3 - 1))] = centre[static_cast<size_t>(d)];
    GreedyPolicy greedy;
    QCOMPARE(greedy.choose(obs.data(), mask.data(), n), action);
}

void TestGreedyPolicy::allMinusOneTakesMaskedCodeAndDoesNotMove()
{
    // An auxiliary node (0,0) whose only neighbour (0,1) is auxiliary too: every score is −1, the
    // greedy picks code 0 (NW, masked) and the agent stays put without a visit. A zone node far
    // away keeps the zone non-empty.
    const PatrolGraph graph(makeTable({{0, 0, false, 5.0}, {0, 1, false, 5.0}, {0, 9, true, 1.0}}, {{{0, 0}, {0, 1}}}));
    ScenarioConfig config;
    config.agents = 1;
    config.lineOfSight = 6;
    BatchedPatrolEnv env(graph, config, 1);
    std::vector<float> obs(static_cast<size_t>(env.observationSize())), masks(9);
    const EnvBuffers out{obs.data(), masks.data(), nullptr};
    const int32_t start = 0;
    env.resetWithStarts(0, &start, out);
    GreedyPolicy greedy;
    int32_t action = -7;
    greedy.act(PolicyInput::fromEnv(env, obs.data(), masks.data()), &action);
    QCOMPARE(action, 0);
    QCOMPARE(masks[0], 0.0f);
    env.step(&action, out);
    QCOMPARE(env.positions()[0], 0);
    QCOMPARE(env.visits(0)[0], 1);
    QCOMPARE(env.moved()[0], uint8_t{0});
}

void TestGreedyPolicy::batchedRowsDecideTogether()
{
    // Line 0..4 with est 1..5; two agents side by side on nodes 1 and 2 decide from the same
    // observation: both move east (agent on 1 sees 3 at east > 2 own, agent on 2 sees 4 > 3).
    const PatrolGraph graph(makeLine(5));
    ScenarioConfig config;
    config.agents = 2;
    config.lineOfSight = 6;
    BatchedPatrolEnv env(graph, config, 1);
    std::vector<float> obs(2 * static_cast<size_t>(env.observationSize())), masks(18);
    const EnvBuffers out{obs.data(), masks.data(), nullptr};
    const int32_t starts[2] = {1, 2};
    env.resetWithStarts(0, starts, out);
    GreedyPolicy greedy;
    int32_t actions[2];
    greedy.act(PolicyInput::fromEnv(env, obs.data(), masks.data()), actions);
    QCOMPARE(actions[0], 5);
    QCOMPARE(actions[1], 5);
    env.step(actions, out);
    QCOMPARE(env.positions()[0], 2);
    QCOMPARE(env.positions()[1], 3);
    // Node 2 had vis 1 (start) and gets agent 0: 2 visits; est 3 / 2 = 1.5 -> 2 (tie to even).
    QCOMPARE(env.visits(0)[2], 2);
    greedy.act(PolicyInput::fromEnv(env, obs.data(), masks.data()), actions);
    // Agent 0 on node 2: west node 1 (est 2, vis 1) = 2, own 2, east node 3 (est 4, vis 1) = 4 -> east.
    QCOMPARE(actions[0], 5);
}

QTEST_GUILESS_MAIN(TestGreedyPolicy)
#include "TestGreedyPolicy.moc"
