// The value mixers of model-spec §7.2 and the joint-input orders of §7.2 (VDPPO agent-relative
// state) and §7.8 (MAPPO central critic).

#include "learn/JointObservation.h"
#include "learn/LearnConfig.h"
#include "learn/PolicyModel.h"
#include "learn/QMixHead.h"
#include "learn/QMixer.h"

#include <QTest>

#include <torch/torch.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

namespace {

// The QMIX forward of model-spec §7.2 as a plain scalar loop over the parameters (the mixer's
// named parameters, row-major): W1 = |A₁s + a₁| read as N × E (agent k, unit e at k·E + e),
// b1 = B s + b, hid = ELU(v·W1 + b1), Wf = |F s + f|, V = v2·ReLU(V1 s + c1) + c2.
using Parameters = std::map<std::string, std::vector<double>>;

double scalarQmix(const Parameters &p, const std::vector<double> &v, const std::vector<double> &s, int n, int e)
{
    const int in = static_cast<int>(s.size());
    auto linear = [&](const std::string &name, int outputs, int o) {
        const auto &w = p.at(name + ".weight");
        double x = p.at(name + ".bias")[o];
        for (int k = 0; k < in; ++k)
            x += w[o * in + k] * s[k];
        (void)outputs;
        return x;
    };
    double vtot = 0;
    for (int u = 0; u < e; ++u) {
        double pre = linear("hyper_b1", e, u);
        for (int k = 0; k < n; ++k)
            pre += v[k] * std::abs(linear("hyper_w1", n * e, k * e + u));
        const double hid = pre > 0 ? pre : std::exp(pre) - 1.0; // ELU, α = 1
        vtot += hid * std::abs(linear("hyper_wf", e, u));
    }
    const auto &v2 = p.at("v2.weight");
    double value = p.at("v2.bias")[0];
    for (int u = 0; u < e; ++u)
        value += v2[u] * std::max(0.0, linear("v1", e, u));
    return vtot + value;
}

Parameters parametersOf(torch::nn::Module &m)
{
    Parameters p;
    for (const auto &item : m.named_parameters()) {
        auto flat = item.value().detach().to(torch::kFloat64).contiguous().view({-1});
        p[item.key()] = std::vector<double>(flat.data_ptr<double>(), flat.data_ptr<double>() + flat.numel());
    }
    return p;
}

} // namespace

class TestMixer : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void qmixIsMonotonicInEveryAgentValue_data();
    void qmixIsMonotonicInEveryAgentValue();
    void qmixForwardByHand();
    void qmixMatchesAScalarLoopWithItsGradients();
    void fusedHeadEqualsTheComposition_data();
    void fusedHeadEqualsTheComposition();
    void blockwiseEqualsTheDirectForm_data();
    void blockwiseEqualsTheDirectForm();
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

void TestMixer::qmixForwardByHand()
{
    // N = 2, D = 1 (state s = (1, −1)), E = 2, values v = (2, −3), weights set by hand:
    //   hyper_w1 rows (1,0) (0,1) (1,1) (−1,0), bias (0,0,0.5,0) → (1, −1, 0.5, −1) → |·|:
    //            W1 = [[1, 1], [0.5, 1]]   (a missing |·| would flip two signs)
    //   hyper_b1 = 0·s + (−1, 2)          → hid pre = 2·(1,1) − 3·(0.5,1) + (−1,2) = (−0.5, 1)
    //   ELU → (e^−0.5 − 1, 1) = (−0.3934693, 1)   (ReLU would give (0, 1))
    //   hyper_wf rows (1,0) (0,2)          → (1, −2) → |·| = (1, 2); hid·Wf = 1.6065307
    //   v1 rows (1,1) (−2,0), bias (0.5,0) → (0.5, −2) → ReLU (0.5, 0); v2 (2, 5), bias 0.25 → V(s) = 1.25
    //   Vtot = 1.6065307 + 1.25 = 2.8565307.
    patrol::QMixer mixer(2, 2, 2);
    const std::map<std::string, std::vector<float>> values{
        {"hyper_w1.weight", {1, 0, 0, 1, 1, 1, -1, 0}}, {"hyper_w1.bias", {0, 0, 0.5, 0}},
        {"hyper_b1.weight", {0, 0, 0, 0}},              {"hyper_b1.bias", {-1, 2}},
        {"hyper_wf.weight", {1, 0, 0, 2}},              {"hyper_wf.bias", {0, 0}},
        {"v1.weight", {1, 1, -2, 0}},                   {"v1.bias", {0.5, 0}},
        {"v2.weight", {2, 5}},                          {"v2.bias", {0.25}},
    };
    {
        torch::NoGradGuard noGrad;
        for (auto &p : mixer->named_parameters()) {
            const auto &x = values.at(p.key());
            QCOMPARE(p.value().numel(), int64_t(x.size()));
            p.value().copy_(torch::tensor(x).view_as(p.value()));
        }
    }
    const auto vtot = mixer->forward(torch::tensor({2.0f, -3.0f}).view({1, 2}), torch::tensor({1.0f, -1.0f}).view({1, 2}));
    QVERIFY(std::abs(vtot.item<double>() - (std::exp(-0.5) - 1.0 + 2.0 + 1.25)) < 1e-6);
    QVERIFY(std::abs(vtot.item<double>() - 2.8565307) < 1e-6);
}

void TestMixer::qmixMatchesAScalarLoopWithItsGradients()
{
    // Random weights (N = 3, D = 2, E = 4) in double precision: the forward equals the scalar loop,
    // and autograd's gradients on the values and on every parameter equal central differences of
    // the scalar loop.
    torch::manual_seed(9);
    const int n = 3, d = 2, e = 4, b = 3;
    patrol::QMixer mixer(n, n * d, e);
    mixer->to(torch::kFloat64);
    auto state = torch::randn({b, n * d}, torch::kFloat64) * 2;
    auto v = (torch::randn({b, n}, torch::kFloat64) * 3).requires_grad_(true);
    auto vtot = mixer->forward(v, state);
    vtot.sum().backward();
    const Parameters p = parametersOf(*mixer);
    auto rowOf = [](const torch::Tensor &x, int r) {
        auto c = x.detach()[r].contiguous();
        return std::vector<double>(c.data_ptr<double>(), c.data_ptr<double>() + c.numel());
    };
    const double h = 1e-6;
    for (int r = 0; r < b; ++r) {
        const auto s = rowOf(state, r), values = rowOf(v, r);
        QVERIFY(std::abs(vtot[r].item<double>() - scalarQmix(p, values, s, n, e)) < 1e-10);
        for (int k = 0; k < n; ++k) {
            auto up = values, down = values;
            up[k] += h;
            down[k] -= h;
            const double fd = (scalarQmix(p, up, s, n, e) - scalarQmix(p, down, s, n, e)) / (2 * h);
            QVERIFY2(std::abs(v.grad()[r][k].item<double>() - fd) < 1e-6, qPrintable(QStringLiteral("dv row %1 agent %2").arg(r).arg(k)));
        }
    }
    int checked = 0;
    for (const auto &item : mixer->named_parameters()) {
        const auto grad = item.value().grad().contiguous().view({-1});
        for (int64_t j = 0; j < grad.numel(); ++j) {
            auto up = p, down = p;
            up[item.key()][j] += h;
            down[item.key()][j] -= h;
            double fd = 0;
            for (int r = 0; r < b; ++r)
                fd += (scalarQmix(up, rowOf(v, r), rowOf(state, r), n, e) - scalarQmix(down, rowOf(v, r), rowOf(state, r), n, e)) / (2 * h);
            QVERIFY2(std::abs(grad[j].item<double>() - fd) < 1e-6, qPrintable(QStringLiteral("%1[%2]").arg(QString::fromStdString(item.key())).arg(j)));
            ++checked;
        }
    }
    QCOMPARE(checked, (n * e + e + e + e) * (n * d + 1) + e + 1); // four hypernetworks + v2
}

void TestMixer::fusedHeadEqualsTheComposition_data()
{
    QTest::addColumn<int>("rows");
    QTest::addColumn<int>("agents");
    QTest::addColumn<int>("embedding");
    QTest::addColumn<bool>("doublePrecision");
    QTest::newRow("small, double") << 7 << 3 << 4 << true;
    QTest::newRow("small, float") << 7 << 3 << 4 << false;
    QTest::newRow("one agent") << 5 << 1 << 6 << true;
    QTest::newRow("paper widths, float") << 64 << 5 << 256 << false;
}

void TestMixer::fusedHeadEqualsTheComposition()
{
    // qmixHead against libtorch's composition of the same formula (|·|, ELU, ReLU, products),
    // forward and every gradient, on random inputs with exact zeros where the derivatives have
    // their corners: |x| at 0, ELU at 0 (pre-activation b1 + Σ v·|W1| = 0) and ReLU at 0.
    QFETCH(int, rows);
    QFETCH(int, agents);
    QFETCH(int, embedding);
    QFETCH(bool, doublePrecision);
    const auto type = doublePrecision ? torch::kFloat64 : torch::kFloat32;
    const int64_t b = rows, n = agents, e = embedding;
    torch::manual_seed(17);
    auto hyperData = torch::randn({b, e * (n + 3)}, type);
    hyperData[0].narrow(0, 0, n * e).zero_();          // row 0: W1 = 0 ...
    hyperData[0].narrow(0, n * e, e).zero_();          // ... and b1 = 0, so ELU sees exactly 0
    hyperData[1].narrow(0, (n + 1) * e, 2 * e).zero_(); // row 1: Wf = 0 and V1 = 0
    auto valuesData = torch::randn({b, n}, type) * 3;
    auto v2wData = torch::randn({1, e}, type), v2bData = torch::randn({1}, type);
    auto upstream = torch::randn({b}, type);

    auto leaf = [](const torch::Tensor &x) { return x.clone().requires_grad_(true); };
    auto h1 = leaf(hyperData), v1 = leaf(valuesData), w1 = leaf(v2wData), c1 = leaf(v2bData);
    auto fused = patrol::qmixHead(h1, v1, w1, c1);
    (fused * upstream).sum().backward();

    auto h2 = leaf(hyperData), v2 = leaf(valuesData), w2 = leaf(v2wData), c2 = leaf(v2bData);
    const auto parts = h2.split_with_sizes({n * e, e, e, e}, 1);
    auto hid = torch::elu((v2.unsqueeze(2) * torch::abs(parts[0]).view({b, n, e})).sum(1) + parts[1]);
    auto composed = (hid * torch::abs(parts[2])).sum(1) + torch::mm(torch::relu(parts[3]), w2.t()).squeeze(1) + c2;
    (composed * upstream).sum().backward();

    const double tolerance = doublePrecision ? 1e-12 : 1e-5;
    auto close = [&](const torch::Tensor &x, const torch::Tensor &y) {
        const double scale = std::max(1.0, y.abs().max().item<double>());
        return (x - y).abs().max().item<double>() <= tolerance * scale;
    };
    QVERIFY(close(fused, composed));
    QVERIFY(close(h1.grad(), h2.grad()));
    QVERIFY(close(v1.grad(), v2.grad()));
    QVERIFY(close(w1.grad(), w2.grad()));
    QVERIFY(close(c1.grad(), c2.grad()));
    // The corners: W1's gradient is 0 where W1 = 0, and ELU' = 1 at 0 reaches b1's gradient.
    QCOMPARE(h1.grad()[0].narrow(0, 0, n * e).abs().max().item<double>(), 0.0);
    const auto wf0 = hyperData[0].narrow(0, (n + 1) * e, e).abs();
    QVERIFY(close(h1.grad()[0].narrow(0, n * e, e), upstream[0] * wf0));
}

void TestMixer::blockwiseEqualsTheDirectForm_data()
{
    QTest::addColumn<int>("agents");
    QTest::addColumn<int>("embedding");
    QTest::newRow("N=1") << 1 << 8;
    QTest::newRow("N=2") << 2 << 8;
    QTest::newRow("N=5 (13 block products of 25)") << 5 << 32;
    QTest::newRow("N=10") << 10 << 16;
}

void TestMixer::blockwiseEqualsTheDirectForm()
{
    // forwardAllAgents (3N − 2 block products) against forward() on the N agent-relative states
    // built here by hand, on random inputs: Vtot and the gradients on the values and on every
    // parameter agree within 1e-5 (relative to the largest magnitude).
    QFETCH(int, agents);
    QFETCH(int, embedding);
    const int n = agents, d = 7, b = 24;
    torch::manual_seed(21);
    patrol::QMixer mixer(n, n * d, embedding);
    const auto observations = torch::randn({b, n, d}) * 2;
    const auto values = torch::randn({b, n, n}) * 5;
    std::vector<torch::Tensor> states;
    for (int i = 0; i < n; ++i) {
        std::vector<torch::Tensor> slots{observations.select(1, i)};
        for (int j = 0; j < n; ++j)
            if (j != i)
                slots.push_back(observations.select(1, j));
        states.push_back(torch::cat(slots, 1)); // [B, N·D]
    }
    auto close = [](const torch::Tensor &x, const torch::Tensor &y) {
        const double scale = std::max(1.0, y.abs().max().item<double>());
        return (x - y).abs().max().item<double>() <= 1e-5 * scale;
    };
    auto run = [&](bool blockwise) {
        mixer->zero_grad();
        auto v = values.clone().requires_grad_(true);
        torch::Tensor vtot;
        if (blockwise) {
            vtot = mixer->forwardAllAgents(v, observations);
        } else {
            std::vector<torch::Tensor> columns;
            for (int i = 0; i < n; ++i)
                columns.push_back(mixer->forward(v.select(1, i), states[i]));
            vtot = torch::stack(columns, 1);
        }
        // A loss that weighs every output differently, so that a swapped agent would show.
        auto weights = torch::arange(1, b * n + 1, torch::kFloat32).view({b, n}) / (b * n);
        (vtot * weights).sum().backward();
        std::vector<torch::Tensor> grads{v.grad().clone()};
        for (const auto &p : mixer->parameters())
            grads.push_back(p.grad().clone());
        return std::make_pair(vtot.detach(), grads);
    };
    const auto direct = run(false);
    const auto blockwise = run(true);
    QCOMPARE(blockwise.first.sizes(), (std::vector<int64_t>{b, n}));
    QVERIFY(close(blockwise.first, direct.first));
    QCOMPARE(blockwise.second.size(), direct.second.size());
    for (size_t k = 0; k < direct.second.size(); ++k)
        QVERIFY2(close(blockwise.second[k], direct.second[k]), qPrintable(QStringLiteral("gradient %1").arg(k)));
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
