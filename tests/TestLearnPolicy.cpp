// The actor and its action distribution (model-spec §3.5, §7.2), the presets (§7.9) and the
// trained policy behind PatrolPolicy.

#include "TestLearnFixtures.h"

#include "env/BatchedPatrolEnv.h"
#include "env/PatrolGraph.h"
#include "learn/ActionSampling.h"
#include "learn/ActorNetwork.h"
#include "learn/LearnConfig.h"
#include "learn/PolicyModel.h"
#include "learn/TrainedPolicy.h"

#include "PatrolError.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QTest>

#include <torch/torch.h>

#include <random>

class TestLearnPolicy : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void maskedActionsHaveProbabilityZero();
    void maskedActionsAreNeverSampled();
    void normcInitialisation();
    void sequenceEqualsStepByStep();
    void trainedPolicyOnlyPlaysAvailableMoves();
    void paperPresetIsTheSpec();
    void configJsonRoundTrip();
    void configRejectsBadValues();
};

void TestLearnPolicy::maskedActionsHaveProbabilityZero()
{
    // Logits that favour the masked actions heavily: after the mask they still get exactly 0.
    auto logits = torch::tensor({30.f, 0.f, 25.f, 0.f, -1.f, 0.f, 40.f, 2.f, 0.f}).view({1, 9});
    auto mask = torch::tensor({0.f, 1.f, 0.f, 1.f, 1.f, 1.f, 0.f, 1.f, 1.f}).view({1, 9});
    auto p = torch::softmax(patrol::maskLogits(logits, mask), -1);
    for (int a : {0, 2, 6})
        QCOMPARE(p[0][a].item<float>(), 0.0f);
    QVERIFY(std::abs(p.sum().item<float>() - 1.0f) < 1e-6f);
    // The unmasked ones keep their softmax ratios: p7 / p1 = e².
    QVERIFY(std::abs(p[0][7].item<float>() / p[0][1].item<float>() - std::exp(2.0f)) < 1e-4f);
    // The masked logit is finite (−3.4e38 + logit), so entropies and KLs stay finite.
    auto lp = torch::log_softmax(patrol::maskLogits(logits, mask), -1);
    QVERIFY(torch::isfinite(lp).all().item<bool>());
    QVERIFY(std::isfinite(-(lp.exp() * lp).sum().item<float>()));
}

void TestLearnPolicy::maskedActionsAreNeverSampled()
{
    // Probabilities that put 90 % on masked actions (a distribution that ignored the mask).
    const float probs[9] = {0.3f, 0.01f, 0.3f, 0.02f, 0.03f, 0.01f, 0.3f, 0.02f, 0.01f};
    const float mask[9] = {0, 1, 0, 1, 1, 1, 0, 1, 1};
    std::mt19937_64 rng(11);
    int counts[9] = {};
    for (int k = 0; k < 20000; ++k)
        ++counts[patrol::sampleAction(probs, mask, rng)];
    QCOMPARE(counts[0] + counts[2] + counts[6], 0);
    // Among the available ones, frequencies follow the renormalised probabilities (0.03/0.1 for 4).
    QVERIFY(std::abs(counts[4] / 20000.0 - 0.3) < 0.02);
    QCOMPARE(patrol::greedyAction(probs, mask), 4);
}

void TestLearnPolicy::normcInitialisation()
{
    torch::manual_seed(1);
    patrol::ActorNetwork actor(23, std::vector<int>{256, 256}, 256);
    for (const auto &p : actor->named_parameters()) {
        const auto &name = p.key();
        if (name == "fc1.weight" || name == "fc2.weight") {
            auto norms = p.value().pow(2).sum(1).sqrt();
            QVERIFY(torch::allclose(norms, torch::ones_like(norms), 1e-5, 1e-5));
        } else if (name == "logits.weight") {
            auto norms = p.value().pow(2).sum(1).sqrt();
            QCOMPARE(norms.size(0), 9);
            QVERIFY(torch::allclose(norms, torch::full_like(norms, 0.01), 1e-5, 1e-7));
        } else if (name == "fc1.bias" || name == "fc2.bias" || name == "logits.bias") {
            QCOMPARE(p.value().abs().max().item<float>(), 0.0f);
        } else if (name.starts_with("gru.")) {
            // libtorch default: U(±1/sqrt(256)) = U(±1/16).
            QVERIFY(p.value().abs().max().item<float>() <= 1.0f / 16.0f + 1e-6f);
        }
    }
}

void TestLearnPolicy::sequenceEqualsStepByStep()
{
    // The rollout runs the GRU one step at a time; training reruns whole sequences from h0 = 0.
    torch::manual_seed(2);
    patrol::ActorNetwork actor(11, std::vector<int>{16, 16}, 12);
    auto obs = torch::randn({4, 6, 11});
    torch::NoGradGuard noGrad;
    auto whole = actor->forward(obs).logits;
    torch::Tensor h;
    for (int t = 0; t < 6; ++t) {
        auto step = actor->forward(obs.slice(1, t, t + 1), h);
        h = step.hidden;
        QVERIFY(torch::allclose(step.logits.squeeze(1), whole.select(1, t), 1e-5, 1e-6));
    }
}

void TestLearnPolicy::trainedPolicyOnlyPlaysAvailableMoves()
{
    const patrol::PatrolGraph graph(patrol::testing::hotspotGrid());
    patrol::ScenarioConfig scenario;
    scenario.agents = 3;
    scenario.lineOfSight = 1;
    scenario.start = patrol::StartMode::Random;
    patrol::LearnConfig c = patrol::testing::tinyLearnConfig(1);
    torch::manual_seed(5);
    patrol::PolicyModel model(c, patrol::ModelShape{3, scenario.observationSize(), graph.nodeCount(), 120.0, 50});
    patrol::TrainedPolicy policy(model, false);
    const int e = 20, n = 3, d = scenario.observationSize();
    patrol::BatchedPatrolEnv env(graph, scenario, e, 3);
    std::vector<float> obs(e * n * d), masks(e * n * 9);
    std::vector<int32_t> actions(e * n);
    patrol::EnvBuffers out{obs.data(), masks.data(), nullptr};
    env.reset(0, out);
    policy.beginEpisodes(e * n);
    int moves = 0;
    while (!env.done()) {
        policy.act(patrol::PolicyInput::fromEnv(env, obs.data(), masks.data()), actions.data());
        for (int r = 0; r < e * n; ++r) {
            QVERIFY(actions[r] >= 0 && actions[r] < 9);
            QCOMPARE(masks[r * 9 + actions[r]], 1.0f);
            moves += actions[r] != 4;
        }
        env.step(actions.data(), out);
    }
    QVERIFY(moves > 0); // an untrained policy is close to uniform: it does move
}

void TestLearnPolicy::paperPresetIsTheSpec()
{
    const auto p = patrol::LearnConfig::paper();
    QCOMPARE(p.encoderLayers, (std::vector<int>{256, 256}));
    QCOMPARE(p.gruSize, 256);
    QCOMPARE(p.criticLayers, (std::vector<int>{256, 256}));
    QCOMPARE(p.mixerEmbedding, 256);
    QVERIFY(p.mixer == patrol::ValueMixer::Qmix);
    QCOMPARE(p.gamma, 0.99);
    QCOMPARE(p.lambda, 0.95);
    QCOMPARE(p.clip, 0.3);
    QCOMPARE(p.valueClip, 2000.0);
    QVERIFY(p.valueClipCentre == patrol::ValueClipCentre::OldIndividual);
    QCOMPARE(p.klInitial, 0.3);
    QCOMPARE(p.klTarget, 0.01);
    QCOMPARE(p.entropyCoeff, 0.01);
    QCOMPARE(p.valueLossCoeff, 1.0);
    QCOMPARE(p.episodesPerIteration, 500);
    QCOMPARE(p.epochs, 15);
    QCOMPARE(p.effectiveMinibatchSteps(50), 25000); // 500 sequences of 50: N blocks per epoch
    QVERIFY(!p.shuffleSequences);
    QCOMPARE(p.learningRate, 5e-4);
    QCOMPARE(p.effectiveSequenceLength(), 50);
    QVERIFY(!p.normaliseObservations);
    auto mappo = p;
    mappo.algorithm = patrol::LearnAlgorithm::Mappo;
    QCOMPARE(mappo.effectiveSequenceLength(), 20); // [RLlib] default max_seq_len
    QCOMPARE(p.effectiveEvaluationEvery(4000), 200); // about every 5 % of the run
}

void TestLearnPolicy::configJsonRoundTrip()
{
    for (const auto &c : {patrol::LearnConfig::paper(), patrol::LearnConfig::lean()}) {
        const auto json = c.toJson();
        const auto text = QJsonDocument(json).toJson();
        QCOMPARE(patrol::LearnConfig::fromJson(QJsonDocument::fromJson(text).object()), c);
    }
    auto c = patrol::LearnConfig::lean();
    c.algorithm = patrol::LearnAlgorithm::Ippo;
    c.valueClipCentre = patrol::ValueClipCentre::OldTotal;
    c.gruSize = 0;
    QCOMPARE(patrol::LearnConfig::fromJson(c.toJson()), c);
    QCOMPARE(patrol::LearnConfig::fromPreset(QStringLiteral("lean")).preset, QStringLiteral("lean"));
}

void TestLearnPolicy::configRejectsBadValues()
{
    auto expectError = [](const QJsonObject &o, const QString &needle) {
        try {
            patrol::LearnConfig::fromJson(o);
            QFAIL("no error");
        } catch (const patrol::PatrolError &e) {
            QVERIFY2(e.message().contains(needle), qPrintable(e.message()));
        }
    };
    expectError(QJsonObject{{QStringLiteral("epochs"), 0}}, QStringLiteral("epochs"));
    expectError(QJsonObject{{QStringLiteral("epochs"), 2.5}}, QStringLiteral("epochs"));
    expectError(QJsonObject{{QStringLiteral("algorithm"), QStringLiteral("dqn")}}, QStringLiteral("algorithm"));
    expectError(QJsonObject{{QStringLiteral("encoder_layers"), QJsonArray{64, -1}}}, QStringLiteral("encoder_layers"));
    expectError(QJsonObject{{QStringLiteral("value_clip_centre"), QStringLiteral("middle")}}, QStringLiteral("value_clip_centre"));
    try {
        patrol::LearnConfig::fromPreset(QStringLiteral("huge"));
        QFAIL("no error");
    } catch (const patrol::PatrolError &e) {
        QVERIFY(e.message().contains(QStringLiteral("--preset")));
    }
}

QTEST_GUILESS_MAIN(TestLearnPolicy)
#include "TestLearnPolicy.moc"
