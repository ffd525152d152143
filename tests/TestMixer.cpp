// The value mixers of model-spec §7.2 and the joint-input orders of §7.2 (VDPPO agent-relative
// state) and §7.8 (MAPPO central critic).

#include "learn/JointObservation.h"
#include "learn/LearnConfig.h"
#include "learn/PolicyModel.h"
#include "learn/QMixer.h"

#include <QTest>

#include <torch/torch.h>

class TestMixer : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void qmixIsMonotonicInEveryAgentValue_data();
    void qmixIsMonotonicInEveryAgentValue();
    void vdnIsThePlainSum();
    void agentRelativeOrder();
    void centralOrder();
    void gatherJointBuildsTheStates_data();
    void gatherJointBuildsTheStates();
};

void TestMixer::qmixIsMonotonicInEveryAgentValue_data()
{
    QTest::addColumn<int>("agents");
    QTest::addColumn<int>("embedding");
    QTest::newRow("N=2 E=8") << 2 << 8;
    QTest::newRow("N=5 E=256 (paper)") << 5 << 256;
}

void TestMixer::qmixIsMonotonicInEveryAgentValue()
{
    QFETCH(int, agents);
    QFETCH(int, embedding);
    torch::manual_seed(3);
    const int d = 7;
    patrol::QMixer mixer(agents, agents * d, embedding);
    const int b = 64;
    auto state = torch::randn({b, agents * d}) * 3;
    auto values = (torch::randn({b, agents}) * 50).requires_grad_(true);
    auto vtot = mixer->forward(values, state);
    QCOMPARE(vtot.sizes(), (std::vector<int64_t>{b}));
    vtot.sum().backward();
    // ∂Vtot/∂v_k = Σ_e |W1|_ke · ELU'(·) · |Wf|_e ≥ 0 for every row and agent.
    QVERIFY(values.grad().min().item<float>() >= 0.0f);
    // And the finite version: raising one agent's value never lowers Vtot.
    torch::NoGradGuard noGrad;
    for (int k = 0; k < agents; ++k) {
        auto higher = values.detach().clone();
        higher.select(1, k).add_(10.0);
        auto diff = mixer->forward(higher, state) - mixer->forward(values.detach(), state);
        QVERIFY2(diff.min().item<float>() >= -1e-4f, qPrintable(QStringLiteral("agent %1").arg(k)));
        QVERIFY(diff.max().item<float>() > 0.0f);
    }
}

void TestMixer::vdnIsThePlainSum()
{
    patrol::LearnConfig c = patrol::LearnConfig::paper();
    c.mixer = patrol::ValueMixer::Vdn;
    c.encoderLayers = {8};
    c.criticLayers = {8};
    c.gruSize = 8;
    patrol::ModelShape shape{3, 11, 40, 100.0, 50};
    patrol::PolicyModel model(c, shape);
    auto values = torch::tensor({1.0f, 2.5f, -4.0f, 0.0f, 0.0f, 7.0f}).view({2, 3});
    auto vtot = model->mix(values, torch::zeros({2, 33}));
    QCOMPARE(vtot[0].item<float>(), -0.5f);
    QCOMPARE(vtot[1].item<float>(), 7.0f);
    // VDN has no mixer parameters: actor + critic only.
    for (const auto &p : model->named_parameters())
        QVERIFY2(!p.key().starts_with("mixer"), p.key().c_str());
}

void TestMixer::agentRelativeOrder()
{
    // §7.2: s^(i) = (obs_i, obs_j for j ≠ i ascending).
    auto order = patrol::agentRelativeOrder(4);
    const std::vector<std::vector<int64_t>> expected{{0, 1, 2, 3}, {1, 0, 2, 3}, {2, 0, 1, 3}, {3, 0, 1, 2}};
    for (int i = 0; i < 4; ++i)
        for (int k = 0; k < 4; ++k)
            QCOMPARE(order[i][k].item<int64_t>(), expected[i][k]);
}

void TestMixer::centralOrder()
{
    // §7.8: all N observations in fixed agent order 0..N−1, whoever the agent is.
    auto order = patrol::centralOrder(3);
    for (int i = 0; i < 3; ++i)
        for (int k = 0; k < 3; ++k)
            QCOMPARE(order[i][k].item<int64_t>(), static_cast<int64_t>(k));
}

void TestMixer::gatherJointBuildsTheStates_data()
{
    QTest::addColumn<bool>("central");
    QTest::addColumn<int>("chunks");
    QTest::newRow("vdppo state") << false << 1;
    QTest::newRow("mappo critic input") << true << 1;
    QTest::newRow("mappo, 3 chunks") << true << 3;
}

void TestMixer::gatherJointBuildsTheStates()
{
    QFETCH(bool, central);
    QFETCH(int, chunks);
    // E = 2 episodes, N = 3 agents, L = 2 steps, F = 2 features; the value of sequence
    // q = (e·N + i)·C + c at (t, f) is 1000·e + 100·i + 10·c + f (t adds 0.5·t).
    const int e = 2, n = 3, l = 2, f = 2;
    auto per = torch::empty({e * n * chunks, l, f});
    for (int ep = 0; ep < e; ++ep)
        for (int i = 0; i < n; ++i)
            for (int c = 0; c < chunks; ++c)
                for (int t = 0; t < l; ++t)
                    for (int k = 0; k < f; ++k)
                        per[(ep * n + i) * chunks + c][t][k] = 1000.0f * ep + 100.0f * i + 10.0f * c + k + 0.5f * t;
    const auto order = central ? patrol::centralOrder(n) : patrol::agentRelativeOrder(n);
    // Sequence of episode 1, agent 2, last chunk.
    const int c = chunks - 1;
    auto ids = torch::tensor({static_cast<int64_t>((1 * n + 2) * chunks + c)});
    auto joint = patrol::gatherJoint(per, ids, order, n, chunks); // [1, L, N, F]
    QCOMPARE(joint.sizes(), (std::vector<int64_t>{1, l, n, f}));
    const std::vector<int> agentsExpected = central ? std::vector<int>{0, 1, 2} : std::vector<int>{2, 0, 1};
    auto flat = joint.view({1, l, n * f}); // the network input [obs_a0 ⊕ obs_a1 ⊕ obs_a2]
    for (int t = 0; t < l; ++t)
        for (int slot = 0; slot < n; ++slot)
            for (int k = 0; k < f; ++k)
                QCOMPARE(flat[0][t][slot * f + k].item<float>(),
                         1000.0f + 100.0f * agentsExpected[slot] + 10.0f * c + k + 0.5f * t);
}

QTEST_GUILESS_MAIN(TestMixer)
#include "TestMixer.moc"
