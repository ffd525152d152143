// The PPO update of model-spec §7.4–7.6 against values worked out here: the clipped surrogate with
// the κ·KL term (clip 0.3), the κ adaptation, the value loss with its clip centred on the old
// individual value ([QUIRK]), the value baseline Vtot^(i) of prepare, and the paper's
// contiguous-block minibatches on raw observations. The expected values come from plain scalar
// loops (or by hand), never from the code under test.

#include "TestLearnFixtures.h"

#include "env/PatrolGraph.h"
#include "learn/ActorNetwork.h"
#include "learn/PolicyModel.h"
#include "learn/PpoLoss.h"
#include "learn/PpoUpdate.h"
#include "learn/RolloutCollector.h"

#include <QTest>

#include <torch/torch.h>

#include <array>
#include <cmath>
#include <random>
#include <set>

namespace {

using Logits = std::array<double, 9>;

// One step of the loss by a scalar loop: the distributions over the available actions only (no
// −3.4e38 trick), ratio, clipped surrogate, KL(old ‖ new), entropy of new.
struct ScalarStep
{
    double surrogateLoss = 0, kl = 0, entropy = 0, loss = 0;
};

ScalarStep scalarStep(const Logits &fresh, const Logits &old, const Logits &mask, int action, double advantage, double clip,
                      double klCoeff, double entropyCoeff)
{
    auto probabilities = [&](const Logits &logits) {
        Logits p{};
        double z = 0;
        for (int k = 0; k < 9; ++k)
            z += mask[k] > 0 ? std::exp(logits[k]) : 0.0;
        for (int k = 0; k < 9; ++k)
            p[k] = mask[k] > 0 ? std::exp(logits[k]) / z : 0.0;
        return p;
    };
    const Logits pNew = probabilities(fresh), pOld = probabilities(old);
    ScalarStep s;
    const double ratio = pNew[action] / pOld[action];
    const double clipped = std::min(std::max(ratio, 1.0 - clip), 1.0 + clip);
    s.surrogateLoss = -std::min(advantage * ratio, advantage * clipped);
    for (int k = 0; k < 9; ++k) {
        if (mask[k] == 0)
            continue;
        s.kl += pOld[k] * (std::log(pOld[k]) - std::log(pNew[k]));
        s.entropy -= pNew[k] * std::log(pNew[k]);
    }
    s.loss = s.surrogateLoss + klCoeff * s.kl - entropyCoeff * s.entropy;
    return s;
}

torch::Tensor row(const Logits &x)
{
    return torch::tensor(std::vector<double>(x.begin(), x.end()), torch::kFloat32).view({1, 1, 9});
}

} // namespace

class TestPpoUpdate : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void clippedSurrogateWithKl_data();
    void clippedSurrogateWithKl();
    void paddingStepsDoNotCount();
    void klAdaptation_data();
    void klAdaptation();
    void valueLoss_data();
    void valueLoss();
    void prepareCentresTheClipAndMixesTheBaseline_data();
    void prepareCentresTheClipAndMixesTheBaseline();
    void paperMinibatchesHoldWholeEpisodes();
    void wholeEpisodeBlocksMixLikeTheDirectForm();
    void chunkedGradientsEqualTheWholeMinibatch_data();
    void chunkedGradientsEqualTheWholeMinibatch();
};

void TestPpoUpdate::clippedSurrogateWithKl_data()
{
    // Available actions {1, 4, 5}; π_old uniform (logits 0: 1/3 each); π_new has logit x on the
    // taken action 4 and 0 on the other two, so π_new(4) = eˣ/(eˣ + 2) and ratio = 3eˣ/(eˣ + 2).
    // Masked logits are set to large values: they must not count.
    QTest::addColumn<double>("expX");
    QTest::addColumn<double>("advantage");
    QTest::addColumn<double>("surrogate"); // −min(A·r, A·clip(r, 0.7, 1.3)), by hand
    // eˣ = 2: r = 1.5 > 1.3; A > 0 takes the clipped 1.3·A.
    QTest::newRow("r 1.5, A 1: clipped") << 2.0 << 1.0 << -1.3;
    // A < 0 takes the unclipped r·A = −1.5 (the smaller).
    QTest::newRow("r 1.5, A -1: unclipped") << 2.0 << -1.0 << 1.5;
    // eˣ = 0.5: r = 1.5/2.5 = 0.6 < 0.7; A > 0 takes r·A = 0.6.
    QTest::newRow("r 0.6, A 1: unclipped") << 0.5 << 1.0 << -0.6;
    // A = −2: min(−1.2, −1.4) = −1.4 (clipped).
    QTest::newRow("r 0.6, A -2: clipped") << 0.5 << -2.0 << 1.4;
    // eˣ = 4/3: r = 4/(10/3) = 1.2, inside; A = 0.5 → 0.6.
    QTest::newRow("r 1.2 inside") << 4.0 / 3.0 << 0.5 << -0.6;
}

void TestPpoUpdate::clippedSurrogateWithKl()
{
    QFETCH(double, expX);
    QFETCH(double, advantage);
    QFETCH(double, surrogate);
    const double clip = 0.3, kappa = 0.3, entropyCoeff = 0.01;
    const Logits mask{0, 1, 0, 0, 1, 1, 0, 0, 0};
    Logits fresh{9, 0, 9, 9, std::log(expX), 0, 9, 9, 9};
    const Logits old{-7, 0, -7, -7, 0, 0, -7, -7, -7};
    const int action = 4;
    const auto expected = scalarStep(fresh, old, mask, action, advantage, clip, kappa, entropyCoeff);
    QVERIFY(std::abs(expected.surrogateLoss - surrogate) < 1e-12); // the scalar loop agrees with the hand value
    if (expX == 2.0) {
        // By hand: KL = ⅓[ln(⅓/½) + 2 ln(⅓/¼)] = ⅓[ln ⅔ + 2 ln 4/3] = 0.0566330;
        // H = ½ ln 2 + 2·¼ ln 4 = 1.0397208; with A = 1: loss = −1.3 + 0.3·0.0566330 − 0.01·1.0397208
        // = −1.2934073.
        QVERIFY(std::abs(expected.kl - 0.0566330123) < 1e-9);
        QVERIFY(std::abs(expected.entropy - 1.0397207708) < 1e-9);
        if (advantage == 1.0)
            QVERIFY(std::abs(expected.loss - (-1.2934073)) < 1e-7);
    }

    auto maskT = row(mask);
    auto logits = row(fresh).requires_grad_(true);
    auto oldT = patrol::maskLogits(row(old), maskT);
    auto logpOld = torch::log_softmax(oldT, -1).select(-1, action);
    auto actions = torch::full({1, 1}, action, torch::kInt64);
    auto adv = torch::full({1, 1}, advantage, torch::kFloat32);
    auto valid = torch::ones({1, 1});
    const auto terms = patrol::policyLoss(patrol::maskLogits(logits, maskT), actions, logpOld, oldT, adv, valid, clip, kappa, entropyCoeff);
    QVERIFY(std::abs(terms.surrogateLoss.item<double>() - surrogate) < 1e-6);
    QVERIFY(std::abs(terms.kl.item<double>() - expected.kl) < 1e-6);
    QVERIFY(std::abs(terms.entropy.item<double>() - expected.entropy) < 1e-6);
    QVERIFY(std::abs(terms.loss.item<double>() - expected.loss) < 1e-6);
    QVERIFY(std::abs(terms.ratio.item<double>() - 3 * expX / (expX + 2)) < 1e-6);

    // The gradient on the logits against central differences of the scalar loop (masked logits:
    // no gradient). Where the clip binds only the KL and entropy terms pull.
    terms.loss.backward();
    const auto grad = logits.grad().view({9});
    for (int k = 0; k < 9; ++k) {
        const double h = 1e-5;
        Logits up = fresh, down = fresh;
        up[k] += h;
        down[k] -= h;
        const double fd = (scalarStep(up, old, mask, action, advantage, clip, kappa, entropyCoeff).loss
                           - scalarStep(down, old, mask, action, advantage, clip, kappa, entropyCoeff).loss)
                          / (2 * h);
        QVERIFY2(std::abs(grad[k].item<double>() - fd) < 1e-4,
                 qPrintable(QStringLiteral("logit %1: autograd %2, finite differences %3").arg(k).arg(grad[k].item<double>()).arg(fd)));
    }
}

void TestPpoUpdate::paddingStepsDoNotCount()
{
    // Two steps, the second one padding (valid 0, as the tail of a MAPPO chunk): the means are those
    // of the first step alone, whatever the padding holds.
    const Logits mask{1, 1, 1, 1, 1, 1, 1, 1, 1};
    const Logits fresh{0.5, 0, 0, 0, 1, 0, 0, 0, -1}, old{0, 0, 0, 0, 0, 0, 0, 0, 0};
    const auto expected = scalarStep(fresh, old, mask, 0, 2.0, 0.3, 0.3, 0.01);
    auto logits = torch::cat({row(fresh), torch::full({1, 1, 9}, 40.0f)}, 1);
    auto oldLogits = torch::cat({row(old), torch::full({1, 1, 9}, -40.0f)}, 1);
    auto logpOld = torch::log_softmax(oldLogits, -1).select(-1, 0);
    auto actions = torch::zeros({1, 2}, torch::kInt64);
    auto adv = torch::tensor({2.0f, 1000.0f}).view({1, 2});
    auto valid = torch::tensor({1.0f, 0.0f}).view({1, 2});
    const auto terms = patrol::policyLoss(logits, actions, logpOld, oldLogits, adv, valid, 0.3, 0.3, 0.01);
    QVERIFY(std::abs(terms.loss.item<double>() - expected.loss) < 1e-6);
    QVERIFY(std::abs(terms.kl.item<double>() - expected.kl) < 1e-6);
    auto v = torch::tensor({3.0f, 500.0f}).view({1, 2});
    QCOMPARE(patrol::clippedValueLoss(v, torch::zeros({1, 2}), torch::zeros({1, 2}), 2000.0, valid).item<double>(), 9.0);
}

void TestPpoUpdate::klAdaptation_data()
{
    // §7.6 [RLlib]: target 0.01; above 0.02 → ×1.5, below 0.005 → ×0.5, else unchanged (strict).
    QTest::addColumn<double>("kappa");
    QTest::addColumn<double>("kl");
    QTest::addColumn<double>("expected");
    QTest::newRow("above 2·target") << 0.3 << 0.03 << 0.45;
    QTest::newRow("just above") << 0.3 << 0.0201 << 0.45;
    QTest::newRow("at 2·target: unchanged") << 0.3 << 0.02 << 0.3;
    QTest::newRow("on target") << 0.3 << 0.01 << 0.3;
    QTest::newRow("at target/2: unchanged") << 0.3 << 0.005 << 0.3;
    QTest::newRow("below target/2") << 0.3 << 0.004 << 0.15;
    QTest::newRow("zero kl") << 0.15 << 0.0 << 0.075;
    QTest::newRow("compounds") << 0.45 << 0.5 << 0.675;
}

void TestPpoUpdate::klAdaptation()
{
    QFETCH(double, kappa);
    QFETCH(double, kl);
    QFETCH(double, expected);
    QVERIFY(std::abs(patrol::adaptKlCoefficient(kappa, kl, 0.01) - expected) < 1e-15);
}

void TestPpoUpdate::valueLoss_data()
{
    // max((v − G)², (c + clip(v − c, ±clip) − G)²) with c the old individual value (VDPPO).
    QTest::addColumn<double>("valueClip");
    QTest::addColumn<double>("predicted");
    QTest::addColumn<double>("centre");
    QTest::addColumn<double>("target");
    QTest::addColumn<double>("loss");
    QTest::addColumn<double>("gradient"); // d loss / d v
    // (10 − 4)² = 36; clipped 1 + 2 − 4 = −1 → 1; the unclipped term wins: gradient 2·6.
    QTest::newRow("unclipped larger") << 2.0 << 10.0 << 1.0 << 4.0 << 36.0 << 12.0;
    // (4.5 − 4)² = 0.25; clipped 10 − 2 − 4 = 4 → 16 wins, and it is saturated: no gradient.
    QTest::newRow("clipped larger") << 2.0 << 4.5 << 10.0 << 4.0 << 16.0 << 0.0;
    // Inside the clip both terms are (3 − 0)² = 9.
    QTest::newRow("inside the clip") << 2000.0 << 3.0 << 1.0 << 0.0 << 9.0 << 6.0;
    // The paper's 2000: a Vtot of −100 far from an individual old value of 2500 is pulled back to
    // 500 by the clip, (500 − 0)² = 250,000 > (−100)² (the [QUIRK]: the clip is not centred on Vtot).
    QTest::newRow("paper clip, far centre") << 2000.0 << -100.0 << 2500.0 << 0.0 << 250000.0 << 0.0;
}

void TestPpoUpdate::valueLoss()
{
    QFETCH(double, valueClip);
    QFETCH(double, predicted);
    QFETCH(double, centre);
    QFETCH(double, target);
    QFETCH(double, loss);
    QFETCH(double, gradient);
    auto v = torch::full({1, 1}, predicted, torch::kFloat64).requires_grad_(true);
    auto result = patrol::clippedValueLoss(v, torch::full({1, 1}, target, torch::kFloat64), torch::full({1, 1}, centre, torch::kFloat64),
                                           valueClip, torch::ones({1, 1}, torch::kFloat64));
    QCOMPARE(result.item<double>(), loss);
    result.backward();
    QCOMPARE(v.grad().item<double>(), gradient);
}

void TestPpoUpdate::prepareCentresTheClipAndMixesTheBaseline_data()
{
    QTest::addColumn<bool>("centreOnTotal");
    QTest::newRow("old individual (paper)") << false;
    QTest::newRow("old total") << true;
}

void TestPpoUpdate::prepareCentresTheClipAndMixesTheBaseline()
{
    QFETCH(bool, centreOnTotal);
    // E = 2 episodes, N = 3, T = 4, D = 5, random raw observations and rewards; VDPPO with QMIX.
    const int e = 2, n = 3, t = 4, d = 5;
    patrol::TrainerSettings settings;
    settings.scenario.agents = n;
    settings.scenario.steps = t;
    settings.learn = patrol::LearnConfig::paper();
    settings.learn.encoderLayers = {8};
    settings.learn.gruSize = 0;
    settings.learn.criticLayers = {8};
    settings.learn.mixerEmbedding = 4;
    settings.learn.valueClipCentre = centreOnTotal ? patrol::ValueClipCentre::OldTotal : patrol::ValueClipCentre::OldIndividual;
    torch::manual_seed(11);
    const patrol::ModelShape shape{n, d, 40, 100.0, t};
    patrol::PolicyModel model(settings.learn, shape);
    torch::optim::Adam adam(model->parameters());
    std::mt19937_64 rng(1);
    patrol::PpoUpdate ppo(settings, shape, d, model, adam, rng);

    patrol::RolloutBatch batch;
    batch.observations = torch::randn({e * n, t, d}) * 3;
    batch.masks = torch::ones({e * n, t, 9});
    batch.actions = torch::zeros({e * n, t}, torch::kInt64);
    batch.logits = torch::zeros({e * n, t, 9});
    batch.logProbs = torch::full({e * n, t}, -std::log(9.0f));
    batch.rewards = torch::randn({e * n, t}, torch::kFloat64) * 10;
    const auto b = ppo.prepare(batch);

    // Independently: v_i,t = critic(obs), Vtot^(i)_t = mixer(v self first; s^(i) = obs_i ⊕ obs_j, j ≠ i
    // ascending), G = GAE(rewards, Vtot) + Vtot by a scalar loop (γ 0.99, λ 0.95, terminal V = 0).
    torch::NoGradGuard noGrad;
    const auto individual = model->value(batch.observations); // [E·N, T]
    for (int ep = 0; ep < e; ++ep) {
        for (int i = 0; i < n; ++i) {
            std::vector<int> order{i};
            for (int j = 0; j < n; ++j)
                if (j != i)
                    order.push_back(j);
            std::vector<double> vtot(t);
            for (int s = 0; s < t; ++s) {
                std::vector<torch::Tensor> states, values;
                for (int j : order) {
                    states.push_back(batch.observations[ep * n + j][s]);
                    values.push_back(individual[ep * n + j][s]);
                }
                vtot[s] = model->mix(torch::stack(values).view({1, n}), torch::cat(states).view({1, n * d})).item<double>();
            }
            const int q = ep * n + i;
            double running = 0;
            std::vector<double> returns(t);
            for (int s = t - 1; s >= 0; --s) {
                const double next = s + 1 < t ? vtot[s + 1] : 0.0;
                running = batch.rewards[q][s].item<double>() + 0.99 * next - vtot[s] + 0.99 * 0.95 * running;
                returns[s] = running + vtot[s];
            }
            for (int s = 0; s < t; ++s) {
                const double centre = centreOnTotal ? vtot[s] : individual[q][s].item<double>();
                QVERIFY2(std::abs(b.clipCentre[q][s].item<double>() - centre) < 1e-5, qPrintable(QStringLiteral("q %1 t %2").arg(q).arg(s)));
                QVERIFY(std::abs(b.individualOld[q][s].item<double>() - individual[q][s].item<double>()) < 1e-6);
                QVERIFY(std::abs(b.returns[q][s].item<double>() - returns[s]) < 1e-4 * std::max(1.0, std::abs(returns[s])));
            }
        }
    }
    // Raw observations (the paper does not normalise): the network input is what the env wrote.
    QVERIFY(torch::equal(b.obs, batch.observations));
}

void TestPpoUpdate::paperMinibatchesHoldWholeEpisodes()
{
    // The paper preset's update path at small widths (16): 10 episodes per iteration, N = 5,
    // minibatch_steps 0 = 10·50 rows = 10 sequences, so each epoch has N = 5 contiguous blocks of 2
    // whole episodes in a reshuffled order, over raw observations and a real rollout.
    const patrol::PatrolGraph graph(patrol::testing::hotspotGrid());
    patrol::TrainerSettings settings;
    settings.scenario.agents = 5;
    settings.scenario.lineOfSight = 1;
    settings.scenario.start = patrol::StartMode::Random;
    settings.learn = patrol::LearnConfig::paper();
    settings.learn.encoderLayers = {16, 16};
    settings.learn.gruSize = 16;
    settings.learn.criticLayers = {16, 16};
    settings.learn.mixerEmbedding = 16;
    settings.learn.episodesPerIteration = 10;
    settings.learn.epochs = 3;
    QCOMPARE(settings.learn.minibatchSteps, 0);
    QVERIFY(!settings.learn.shuffleSequences && !settings.learn.normaliseObservations);
    const int n = 5, d = graph.observationSize(settings.scenario);
    torch::manual_seed(4);
    const patrol::ModelShape shape{n, d, graph.nodeCount(), 120.0, 50};
    patrol::PolicyModel model(settings.learn, shape);
    torch::optim::Adam adam(model->parameters(), torch::optim::AdamOptions(5e-4));
    std::mt19937_64 rng(3);
    patrol::PpoUpdate ppo(settings, shape, d, model, adam, rng);
    patrol::RolloutCollector collector(graph, settings.scenario, 10, 77);
    const auto batch = collector.collect(model, 0, 50);
    QVERIFY(batch.complete);
    const auto b = ppo.prepare(batch);
    QCOMPARE(b.sequences, int64_t{50});
    QVERIFY(torch::equal(b.obs, batch.observations)); // raw observations, one sequence per agent trajectory

    std::mt19937_64 copy = rng;
    for (int epoch = 0; epoch < 3; ++epoch) {
        const auto blocks = ppo.epochMinibatches(b.sequences);
        QCOMPARE(blocks.size(), size_t{5});
        std::set<int64_t> firsts;
        for (const auto &ids : blocks) {
            QCOMPARE(ids.size(0), int64_t{10});
            const int64_t first = ids[0].item<int64_t>();
            QCOMPARE(first % n, int64_t{0}); // starts with agent 0 of an episode
            for (int64_t k = 0; k < 10; ++k)
                QCOMPARE(ids[k].item<int64_t>(), first + k); // contiguous, so whole episodes
            firsts.insert(first);
        }
        QCOMPARE(firsts, (std::set<int64_t>{0, 10, 20, 30, 40})); // every sequence once per epoch
    }
    // update() draws the same plan from the same generator state: 3 epochs × 5 blocks = 15 steps.
    rng = copy;
    const auto stats = ppo.update(b, 0, 1, 0.3, nullptr);
    QCOMPARE(stats.minibatches, 15);
    QCOMPARE(stats.steps, 15);
    QVERIFY(!stats.nonFinite && std::isfinite(stats.valueLoss) && std::isfinite(stats.kl));
    QVERIFY(stats.kl > 0);
}

void TestPpoUpdate::wholeEpisodeBlocksMixLikeTheDirectForm()
{
    // The update regroups a block of whole episodes by env step and mixes every agent at once.
    // With lr = 0 (nothing moves) one epoch's mean value loss over its N blocks must be the value
    // loss of the whole batch with Vtot^(i) built here agent by agent with the direct mixer:
    // v_new = v_old, Vtot = mixer(v self first; obs_i ⊕ obs_j), the clip centred on v_i,old.
    const patrol::PatrolGraph graph(patrol::testing::hotspotGrid());
    patrol::TrainerSettings settings;
    settings.scenario.agents = 5;
    settings.scenario.lineOfSight = 1;
    settings.learn = patrol::LearnConfig::paper();
    settings.learn.encoderLayers = {16, 16};
    settings.learn.gruSize = 0;
    settings.learn.criticLayers = {16, 16};
    settings.learn.mixerEmbedding = 16;
    settings.learn.episodesPerIteration = 10;
    settings.learn.epochs = 1;
    settings.learn.valueClip = 0.05; // small, so that the clipped branch matters
    const int n = 5, d = graph.observationSize(settings.scenario), t = 50;
    torch::manual_seed(6);
    const patrol::ModelShape shape{n, d, graph.nodeCount(), 120.0, t};
    patrol::PolicyModel model(settings.learn, shape);
    torch::optim::Adam adam(model->parameters(), torch::optim::AdamOptions(0.0));
    std::mt19937_64 rng(3);
    patrol::PpoUpdate ppo(settings, shape, d, model, adam, rng);
    patrol::RolloutCollector collector(graph, settings.scenario, 10, 99);
    const auto b = ppo.prepare(collector.collect(model, 0, t));
    const auto stats = ppo.update(b, 0, 1, 0.3, nullptr);
    QCOMPARE(stats.minibatches, 5);

    torch::NoGradGuard noGrad;
    const auto v = model->value(b.obs); // [50, T]
    double sum = 0;
    for (int e = 0; e < 10; ++e) {
        for (int i = 0; i < n; ++i) {
            std::vector<int64_t> order{e * n + i};
            for (int j = 0; j < n; ++j)
                if (j != i)
                    order.push_back(e * n + j);
            const auto ids = torch::tensor(order);
            const auto state = b.obs.index_select(0, ids).transpose(0, 1).reshape({t, n * d});
            const auto values = v.index_select(0, ids).transpose(0, 1).contiguous(); // [T, N]
            const auto vtot = model->mix(values, state);
            const auto q = e * n + i;
            const auto centre = b.individualOld[q];
            const auto ret = b.returns[q];
            const auto clipped = centre + torch::clamp(vtot - centre, -0.05, 0.05);
            sum += torch::max((vtot - ret).pow(2), (clipped - ret).pow(2)).sum().item<double>();
        }
    }
    const double expected = sum / (10.0 * n * t);
    QVERIFY2(std::abs(stats.valueLoss - expected) < 1e-5 * std::max(1.0, expected),
             qPrintable(QStringLiteral("update %1, direct %2").arg(stats.valueLoss).arg(expected)));
}

void TestPpoUpdate::chunkedGradientsEqualTheWholeMinibatch_data()
{
    QTest::addColumn<QString>("preset");
    QTest::addColumn<QString>("algorithm");
    QTest::addColumn<int>("chunkSteps");
    // One episode is N·T = 250 agent-steps; chunks smaller than that still hold a whole one.
    QTest::newRow("paper VDPPO QMIX, 1 episode a chunk") << "paper" << "vdppo" << 250;
    QTest::newRow("paper VDPPO QMIX, asked 100 (rounded up to 1 episode)") << "paper" << "vdppo" << 100;
    QTest::newRow("paper VDPPO QMIX, 3 episodes (the last chunk shorter)") << "paper" << "vdppo" << 750;
    QTest::newRow("lean VDPPO VDN, shuffled, 3 sequences") << "lean" << "vdppo" << 150;
    QTest::newRow("paper IPPO, 2 sequences") << "paper" << "ippo" << 100;
    QTest::newRow("paper MAPPO, sequences of 20 with padding, 3 a chunk") << "paper" << "mappo" << 60;
}

void TestPpoUpdate::chunkedGradientsEqualTheWholeMinibatch()
{
    // A minibatch's loss back-propagated in chunks, each mean weighted by its share of the valid
    // steps, gives the gradients and terms of the whole minibatch at once (up to rounding).
    QFETCH(QString, preset);
    QFETCH(QString, algorithm);
    QFETCH(int, chunkSteps);
    const patrol::PatrolGraph graph(patrol::testing::hotspotGrid());
    patrol::TrainerSettings settings;
    settings.scenario.agents = 5;
    settings.scenario.lineOfSight = 1;
    settings.scenario.start = patrol::StartMode::Random;
    settings.learn = preset == QLatin1String("paper") ? patrol::LearnConfig::paper() : patrol::LearnConfig::lean();
    settings.learn.algorithm = algorithm == QLatin1String("ippo")    ? patrol::LearnAlgorithm::Ippo
                               : algorithm == QLatin1String("mappo") ? patrol::LearnAlgorithm::Mappo
                                                                      : patrol::LearnAlgorithm::Vdppo;
    settings.learn.encoderLayers = {16, 16};
    settings.learn.gruSize = preset == QLatin1String("paper") ? 16 : 0;
    settings.learn.criticLayers = {16, 16};
    settings.learn.mixerEmbedding = 16;
    settings.learn.episodesPerIteration = 8;
    settings.learn.minibatchSteps = 0; // one minibatch of everything
    const int n = 5, d = graph.observationSize(settings.scenario);
    torch::manual_seed(8);
    const patrol::ModelShape shape{n, d, graph.nodeCount(), 120.0, 50};
    patrol::PolicyModel model(settings.learn, shape);
    torch::optim::Adam adam(model->parameters());
    std::mt19937_64 rng(5);
    patrol::PpoUpdate ppo(settings, shape, d, model, adam, rng);
    patrol::RolloutCollector collector(graph, settings.scenario, 8, 31);
    const auto b = ppo.prepare(collector.collect(model, 0, std::min(settings.learn.effectiveSequenceLength(), 50)));
    const auto ids = torch::arange(b.sequences, torch::kInt64);
    {
        torch::NoGradGuard noGrad; // move the policy away from the rollout's, so that KL, ratio and clips count
        for (auto &p : model->parameters())
            p.add_(torch::randn_like(p) * 0.3);
    }
    if (algorithm == QLatin1String("mappo"))
        QVERIFY(b.valid.sum().item<double>() < b.valid.numel()); // padding steps present

    auto gradients = [&](int64_t chunk, patrol::MinibatchTerms &terms) {
        adam.zero_grad();
        terms = ppo.accumulateGradients(b, ids, 0.3, 0.01, 0.2, chunk);
        std::vector<torch::Tensor> g;
        for (const auto &p : model->parameters())
            g.push_back(p.grad().defined() ? p.grad().clone() : torch::zeros_like(p));
        return g;
    };
    patrol::MinibatchTerms whole, chunked;
    const auto g0 = gradients(0, whole);
    const auto g1 = gradients(chunkSteps, chunked);
    QCOMPARE(g0.size(), g1.size());
    int nonZero = 0;
    for (size_t k = 0; k < g0.size(); ++k) {
        const double scale = std::max(1e-3, g0[k].abs().max().item<double>());
        const double diff = (g0[k] - g1[k]).abs().max().item<double>();
        QVERIFY2(diff <= 1e-5 * scale, qPrintable(QStringLiteral("parameter %1: %2 against %3").arg(k).arg(diff).arg(scale)));
        nonZero += g0[k].abs().max().item<double>() > 0;
    }
    QVERIFY(nonZero >= static_cast<int>(g0.size()) - 1); // every layer takes part (a bias may be 0)
    auto same = [](double x, double y) { return std::abs(x - y) <= 1e-5 * std::max(1.0, std::abs(y)); };
    QVERIFY(same(chunked.policy, whole.policy));
    QVERIFY(same(chunked.value, whole.value));
    QVERIFY(same(chunked.kl, whole.kl));
    QVERIFY(same(chunked.entropy, whole.entropy));
    QVERIFY(same(chunked.entropyTerm, whole.entropyTerm));
    QVERIFY(same(chunked.clipFraction, whole.clipFraction));
    QVERIFY(whole.value > 0 && whole.entropy > 0 && whole.kl > 0 && whole.clipFraction > 0);
}

QTEST_GUILESS_MAIN(TestPpoUpdate)
#include "TestPpoUpdate.moc"
