#include "TestEnvFixtures.h"
#include "env/BatchedPatrolEnv.h"

#include <QTest>

using namespace patrol;
using namespace patrol::testing;

// The worked examples of model-spec §1.9 (est rounding), §3.7 (an observation with −2/−1 codes and
// tie-to-even rounding) and §4.4 (rewards), each as Qt Test data rows with the spec's numbers.
class TestEnvWorkedExamples : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void crimesValueRounding_data();
    void crimesValueRounding();
    void observationExample_data();
    void observationExample();
    void observationExampleLayout();
    void rewardExample_data();
    void rewardExample();
    void rewardParameters_data();
    void rewardParameters();
};

void TestEnvWorkedExamples::crimesValueRounding_data()
{
    QTest::addColumn<double>("est");
    QTest::addColumn<int>("visits");
    QTest::addColumn<float>("crimes");
    // §1.9: real_crimes 14, total 20000: rate 0.0007, est = (rate·100)·50 = 3.4999999999999996 -> 3, not 4.
    QTest::newRow("spec 1.9 est order") << ((14.0 / 20000.0) * 100.0) * 50.0 << 1 << 3.0f;
    QTest::newRow("exact 3.5 ties to 4 (even)") << 3.5 << 1 << 4.0f;
    QTest::newRow("12.5 ties to 12") << 12.5 << 1 << 12.0f;
    QTest::newRow("2.5 ties to 2") << 2.5 << 1 << 2.0f;
    QTest::newRow("8 / 2 visits") << 8.0 << 2 << 4.0f;
    QTest::newRow("7.6 / 3 visits = 2.53") << 7.6 << 3 << 3.0f;
    QTest::newRow("37.4") << 37.4 << 1 << 37.0f;
    QTest::newRow("15 / 2 = 7.5 ties to 8") << 15.0 << 2 << 8.0f;
}

void TestEnvWorkedExamples::crimesValueRounding()
{
    QFETCH(double, est);
    QFETCH(int, visits);
    QFETCH(float, crimes);
    QCOMPARE(((14.0 / 20000.0) * 100.0) * 50.0, 3.4999999999999996);
    // One zone node; the agent starts on it (vis 1) and stays visits-1 times.
    const CellTable table = makeTable({{0, 0, true, est}});
    const PatrolGraph graph(table);
    ScenarioConfig config;
    config.agents = 1;
    config.lineOfSight = 0; // the box is the own cell only: D = 1 + 2
    config.start = StartMode::Best;
    BatchedPatrolEnv env(graph, config, 1);
    QCOMPARE(env.observationSize(), 3);
    float obs[3], masks[9];
    const EnvBuffers out{obs, masks, nullptr};
    env.reset(0, out);
    const int32_t stay = 4;
    for (int k = 1; k < visits; ++k)
        env.step(&stay, out);
    QCOMPARE(env.visits(0)[0], visits);
    QCOMPARE(obs[0], 0.0f);
    QCOMPARE(obs[1], crimes);
    QCOMPARE(obs[2], static_cast<float>(visits));
}

namespace {

// §3.7 around the observing agent's node at grid (10, 20), plus (10, 22) and (9, 22) outside the
// L = 1 box where agents 0 and 2 end. Node order: 0 (11,20), 1 (11,21) aux, 2 (10,19), 3 (10,20),
// 4 (10,21), 5 (10,22), 6 (9,19), 7 (9,21), 8 (9,22).
CellTable example37()
{
    return makeTable({{11, 20, true, 37.4}, {11, 21, false, 99.0}, {10, 19, true, 12.5}, {10, 20, true, 8.0},
                      {10, 21, true, 2.5}, {10, 22, true, 1.0}, {9, 19, true, 0.0}, {9, 21, true, 7.6}, {9, 22, true, 1.0}},
                     {{{10, 20}, {11, 20}}, {{10, 20}, {11, 21}}, {{10, 20}, {10, 19}}, {{10, 20}, {10, 21}},
                      {{10, 20}, {9, 19}}, {{10, 20}, {9, 21}}, {{10, 21}, {10, 22}}, {{9, 21}, {9, 22}}});
}

// Drives the fixture to the state of §3.7: own node vis 2, (10,21) vis 1, (9,21) vis 3, the rest 0.
// Agent 0 starts on (10,21) and leaves east; agent 1 starts on (10,20), stays once, then takes a
// masked action (NW: no node) twice; agent 2 starts on (9,21), stays twice, then leaves east.
std::vector<float> observeExample37(const PatrolGraph &graph, std::vector<float> &masks, BatchedPatrolEnv &env)
{
    std::vector<float> obs(3 * static_cast<size_t>(env.observationSize()));
    masks.assign(27, 0.0f);
    const EnvBuffers out{obs.data(), masks.data(), nullptr};
    const int32_t starts[3] = {4, 3, 7};
    env.resetWithStarts(0, starts, out);
    const int32_t steps[3][3] = {{5, 4, 4}, {4, 0, 4}, {4, 0, 5}};
    for (const auto &a : steps)
        env.step(a, out);
    return obs;
}

} // namespace

void TestEnvWorkedExamples::observationExample_data()
{
    patrol::testing::addObservationExampleRows();
}

void TestEnvWorkedExamples::observationExample()
{
    QFETCH(int, lat);
    QFETCH(int, lon);
    QFETCH(float, crimes);
    QFETCH(float, visits);
    const PatrolGraph graph(example37());
    ScenarioConfig config;
    config.agents = 3;
    config.lineOfSight = 1;
    BatchedPatrolEnv env(graph, config, 1);
    std::vector<float> masks;
    const std::vector<float> obs = observeExample37(graph, masks, env);
    // Box row k = lat r + L − k, column m = lon c − L + m, around (10, 20); agent 1's row.
    const int k = 10 + 1 - lat, m = lon - 20 + 1;
    const float *o1 = obs.data() + env.observationSize();
    QCOMPARE(o1[3 + k * 3 + m], crimes);
    QCOMPARE(o1[3 + 9 + k * 3 + m], visits);
}

void TestEnvWorkedExamples::observationExampleLayout()
{
    const PatrolGraph graph(example37());
    ScenarioConfig config;
    config.agents = 3;
    config.lineOfSight = 1;
    BatchedPatrolEnv env(graph, config, 1);
    QCOMPARE(env.observationSize(), 21);
    std::vector<float> masks;
    const std::vector<float> obs = observeExample37(graph, masks, env);
    QCOMPARE(env.positions()[0], 5);
    QCOMPARE(env.positions()[1], 3);
    QCOMPARE(env.positions()[2], 8);
    // The spec's vector with its node ids 102, 57, 340 replaced by this fixture's 3, 5, 8.
    const std::vector<float> expected{3, 5, 8, -2, 37, -1, 12, 4, 2, 0, -2, 3, -2, 0, -1, 0, 2, 1, 0, -2, 3};
    const std::vector<float> agent1(obs.begin() + 21, obs.begin() + 42);
    QCOMPARE(agent1, expected);
    // Edges to N, NE, W, E, SW and SE.
    const std::vector<float> expectedMask{0, 1, 1, 1, 1, 1, 1, 0, 1};
    QCOMPARE(std::vector<float>(masks.begin() + 9, masks.begin() + 18), expectedMask);
    // The masked NW actions of agent 1 did not move it nor count a visit.
    QCOMPARE(env.visits(0)[3], 2);
}

void TestEnvWorkedExamples::rewardExample_data()
{
    QTest::addColumn<int>("agent");
    QTest::addColumn<double>("individual");
    QTest::addColumn<double>("cooperative");
    QTest::addColumn<double>("bonus");
    QTest::addColumn<double>("penalty");
    QTest::newRow("agent 0 enters a fresh est 37.5 node") << 0 << 53.75 << 70.40 << 50.0 << 0.0;
    QTest::newRow("agent 1 stays, est 12, vis 3") << 1 << -12.1 << 4.55 << 0.0 << -12.5;
    QTest::newRow("agent 2 steps onto an auxiliary node") << 2 << -25.0 << -8.35 << 0.0 << -25.0;
}

void TestEnvWorkedExamples::rewardExample()
{
    QFETCH(int, agent);
    QFETCH(double, individual);
    QFETCH(double, cooperative);
    QFETCH(double, bonus);
    QFETCH(double, penalty);
    // §4.4: ν = −25, η = 10, α = 5, N = 3. Nodes: 0 (5,0) est 0 where agent 0 waits, 1 (5,1) est 37.5
    // never visited before step 2; 2 (5,5) est 12 where agent 1 stays (vis 1 -> 2 -> 3);
    // 3 (5,8) zone est 1 where agent 2 waits, 4 (5,9) auxiliary.
    const CellTable table = makeTable({{5, 0, true, 0.0}, {5, 1, true, 37.5}, {5, 5, true, 12.0}, {5, 8, true, 1.0}, {5, 9, false, 3.0}},
                                      {{{5, 0}, {5, 1}}, {{5, 8}, {5, 9}}});
    const PatrolGraph graph(table);
    ScenarioConfig config;
    config.agents = 3;
    config.lineOfSight = 1;
    config.nu = -25;
    config.eta = 10;
    config.alpha = 5;
    BatchedPatrolEnv env(graph, config, 1);
    double rewards[3];
    const EnvBuffers out{nullptr, nullptr, rewards};
    const int32_t starts[3] = {0, 2, 3};
    env.resetWithStarts(0, starts, out);
    const int32_t wait[3] = {4, 4, 4};
    env.step(wait, out);
    const int32_t go[3] = {5, 4, 5};
    env.step(go, out);
    // QCOMPARE on doubles is fuzzy: compare with ==.
    QVERIFY(env.individualRewards()[agent] == individual);
    QVERIFY(env.cooperativeSums()[0] == 16.65);
    QVERIFY(env.explorationBonuses()[agent] == bonus);
    QVERIFY(env.lowInterestPenalties()[agent] == penalty);
    // R_i = R'_i + Σ_j R'_j (sum left to right first): the spec prints 2 decimals.
    QVERIFY(std::abs(rewards[agent] - cooperative) < 1e-12);
    QVERIFY(rewards[agent] == individual + ((53.75 + -12.1) + -25.0));
}

void TestEnvWorkedExamples::rewardParameters_data()
{
    QTest::addColumn<double>("est");
    QTest::addColumn<bool>("zone");
    QTest::addColumn<bool>("secondVisit"); // false: first arrival (vis 1); true: vis 2
    QTest::addColumn<double>("nu");
    QTest::addColumn<double>("eta");
    QTest::addColumn<double>("alpha");
    QTest::addColumn<double>("alphaPlus"); // < 0: default 10·α
    QTest::addColumn<double>("phi");
    QTest::addColumn<double>("reward");    // R'_i by hand (§4.1)
    // ratio = (est / vis) / η; bonus α (α⁺ when est >= φ) on a first visit with est > 0;
    // ν/2 added when ratio < 1.
    QTest::newRow("est 37.5 first: 3.75 + 50") << 37.5 << true << false << -25.0 << 10.0 << 5.0 << -1.0 << 10.0 << 53.75;
    QTest::newRow("est 5 first: 0.5 + (5 - 12.5)") << 5.0 << true << false << -25.0 << 10.0 << 5.0 << -1.0 << 10.0 << -7.0;
    QTest::newRow("phi 5: 0.5 + (50 - 12.5)") << 5.0 << true << false << -25.0 << 10.0 << 5.0 << -1.0 << 5.0 << 38.0;
    QTest::newRow("alpha+ 70, phi 5: 0.5 + 57.5") << 5.0 << true << false << -25.0 << 10.0 << 5.0 << 70.0 << 5.0 << 58.0;
    QTest::newRow("est 0 first: no bonus, 0 - 12.5") << 0.0 << true << false << -25.0 << 10.0 << 5.0 << -1.0 << 10.0 << -12.5;
    QTest::newRow("est 20 second visit: ratio 1, no penalty") << 20.0 << true << true << -25.0 << 10.0 << 5.0 << -1.0 << 10.0 << 1.0;
    QTest::newRow("eta 40: 0.5 + (50 - 12.5)") << 20.0 << true << false << -25.0 << 40.0 << 5.0 << -1.0 << 10.0 << 38.0;
    QTest::newRow("alpha 10, nu -10: 2 + 100") << 20.0 << true << false << -10.0 << 10.0 << 10.0 << -1.0 << 10.0 << 102.0;
    QTest::newRow("auxiliary: nu") << 20.0 << false << false << -10.0 << 10.0 << 10.0 << -1.0 << 10.0 << -10.0;
}

void TestEnvWorkedExamples::rewardParameters()
{
    QFETCH(double, est);
    QFETCH(bool, zone);
    QFETCH(bool, secondVisit);
    QFETCH(double, nu);
    QFETCH(double, eta);
    QFETCH(double, alpha);
    QFETCH(double, alphaPlus);
    QFETCH(double, phi);
    QFETCH(double, reward);
    // Node 0 (0,0) zone est 0, node 1 (0,1) the tested node; one agent.
    const PatrolGraph graph(makeTable({{0, 0, true, 0.0}, {0, 1, zone, est}}, {{{0, 0}, {0, 1}}}));
    ScenarioConfig config;
    config.agents = 1;
    config.lineOfSight = 1;
    config.nu = nu;
    config.eta = eta;
    config.alpha = alpha;
    if (alphaPlus >= 0)
        config.alphaPlus = alphaPlus;
    config.phi = phi;
    BatchedPatrolEnv env(graph, config, 1);
    double r = 0.0;
    const EnvBuffers out{nullptr, nullptr, &r};
    const int32_t start = secondVisit ? 1 : 0;
    env.resetWithStarts(0, &start, out);
    const int32_t action = secondVisit ? 4 : 5; // stay on node 1, or enter it from the west
    env.step(&action, out);
    QCOMPARE(env.positions()[0], 1);
    QCOMPARE(env.visits(0)[1], secondVisit ? 2 : 1);
    QVERIFY2(env.individualRewards()[0] == reward, qPrintable(QString::number(env.individualRewards()[0], 'g', 17)));
    QVERIFY(r == reward + reward); // N = 1: R = R' + Σ R'
}

QTEST_GUILESS_MAIN(TestEnvWorkedExamples)
#include "TestEnvWorkedExamples.moc"
