// The actor and its action distribution (model-spec §3.5, §7.2), the presets (§7.9) and the
// trained policy behind PatrolPolicy.

#include "TestLearnFixtures.h"

#include "env/BatchedPatrolEnv.h"
#include "env/PatrolGraph.h"
#include "learn/ActionSampling.h"
#include "learn/ActorNetwork.h"
#include "learn/LearnConfig.h"
#include "learn/PolicyModel.h"
#include "learn/RolloutCollector.h"
#include "learn/TrainedPolicy.h"

#include "PatrolError.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QTest>

#include <torch/torch.h>

#include <cmath>
#include <random>

class TestLearnPolicy : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void maskedActionsHaveProbabilityZero();
    void maskedActionsAreNeverSampled();
    void normcInitialisation();
    void sequenceEqualsStepByStep();
    void rolloutHiddenStatesEqualTheSequenceRerun_data();
    void rolloutHiddenStatesEqualTheSequenceRerun();
    void trainedPolicyOnlyPlaysAvailableMoves();
    void paperPresetIsTheSpec();
    void configJsonRoundTrip();
    void schedules_data();
    void schedules();
    void exploringStartsSchedule_data();
    void exploringStartsSchedule();
    void criticTimeInput();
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

void TestLearnPolicy::rolloutHiddenStatesEqualTheSequenceRerun_data()
{
    QTest::addColumn<int>("sequenceLength");
    QTest::newRow("one sequence of 50 (VDPPO, IPPO)") << 50;
    QTest::newRow("chunks of 20 (MAPPO)") << 20;
}

void TestLearnPolicy::rolloutHiddenStatesEqualTheSequenceRerun()
{
    // A real rollout (the collector carries the GRU state step by step) against the training-time
    // rerun over whole sequences: the rerun from h0 = 0 gives the stored masked logits and log-probs
    // at every step, and its hidden state after 20 and 40 steps is the stored chunk start state,
    // from which each later chunk reruns to the same logits.
    QFETCH(int, sequenceLength);
    const patrol::PatrolGraph graph(patrol::testing::hotspotGrid());
    patrol::ScenarioConfig scenario;
    scenario.agents = 3;
    scenario.lineOfSight = 1;
    scenario.start = patrol::StartMode::Random;
    auto c = patrol::testing::tinyLearnConfig(1);
    c.gruSize = 12;
    torch::manual_seed(8);
    patrol::PolicyModel model(c, patrol::ModelShape{3, scenario.observationSize(), graph.nodeCount(), 120.0, 50});
    patrol::RolloutCollector collector(graph, scenario, 4, 5);
    const auto batch = collector.collect(model, 0, sequenceLength);
    QVERIFY(batch.complete);
    const int chunks = (50 + sequenceLength - 1) / sequenceLength;
    QCOMPARE(batch.chunkHidden.sizes(), (std::vector<int64_t>{12, chunks, 12}));
    torch::NoGradGuard noGrad;
    const auto whole = model->actor(batch.observations);
    const auto masked = patrol::maskLogits(whole.logits, batch.masks);
    QVERIFY(torch::allclose(masked, batch.logits, 1e-5, 1e-5));
    const auto logp = torch::log_softmax(masked, -1).gather(-1, batch.actions.unsqueeze(-1)).squeeze(-1);
    QVERIFY(torch::allclose(logp, batch.logProbs, 1e-5, 1e-5));
    QCOMPARE(batch.chunkHidden.select(1, 0).abs().max().item<float>(), 0.0f); // h0 = 0
    for (int k = 1; k < chunks; ++k) {
        const int t0 = k * sequenceLength;
        const auto prefix = model->actor(batch.observations.slice(1, 0, t0));
        QVERIFY(torch::allclose(prefix.hidden[0], batch.chunkHidden.select(1, k), 1e-5, 1e-6));
        const auto chunk = model->actor(batch.observations.slice(1, t0, std::min(50, t0 + sequenceLength)),
                                        batch.chunkHidden.select(1, k).unsqueeze(0).contiguous());
        QVERIFY(torch::allclose(patrol::maskLogits(chunk.logits, batch.masks.slice(1, t0, t0 + chunk.logits.size(1))),
                                batch.logits.slice(1, t0, t0 + chunk.logits.size(1)), 1e-5, 1e-5));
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
    c.criticTimeInput = !c.criticTimeInput;
    c.learningRateFinal = 2.5e-4;
    c.entropyCoeffFinal = 0.002;
    c.firstStepEntropyCoeff = 0.2;
    c.firstStepEntropyCoeffFinal = 0.05;
    c.exploringStarts = 0.25;
    c.exploringStartsUntil = 0.6;
    c.gradClipNorm = 2.5;
    c.klEarlyStop = 1.5;
    QCOMPARE(patrol::LearnConfig::fromJson(c.toJson()), c);
    const auto json = c.toJson();
    QCOMPARE(json.value(QStringLiteral("critic_time_input")).toBool(), c.criticTimeInput);
    QCOMPARE(json.value(QStringLiteral("learning_rate_final")).toDouble(), 2.5e-4);
    QCOMPARE(json.value(QStringLiteral("entropy_coeff_final")).toDouble(), 0.002);
    QCOMPARE(json.value(QStringLiteral("first_step_entropy_coeff")).toDouble(), 0.2);
    // The paper preset has no schedules and a critic on the observation only (§7.2, §7.9).
    QVERIFY(!patrol::LearnConfig::paper().criticTimeInput);
    QCOMPARE(patrol::LearnConfig::paper().learningRateFinal, -1.0);
    QCOMPARE(patrol::LearnConfig::paper().entropyCoeffFinal, -1.0);
    QCOMPARE(patrol::LearnConfig::paper().firstStepEntropyCoeff, -1.0);
    QCOMPARE(patrol::LearnConfig::paper().gradClipNorm, 0.0); // §7.6: no gradient clipping
    QCOMPARE(patrol::LearnConfig::paper().klEarlyStop, 0.0);
    QCOMPARE(json.value(QStringLiteral("grad_clip_norm")).toDouble(), 2.5);
    QCOMPARE(json.value(QStringLiteral("kl_early_stop")).toDouble(), 1.5);
    QCOMPARE(patrol::LearnConfig::fromPreset(QStringLiteral("lean")).preset, QStringLiteral("lean"));
}

void TestLearnPolicy::schedules_data()
{
    QTest::addColumn<double>("start");
    QTest::addColumn<double>("final");
    QTest::addColumn<int>("iteration");
    QTest::addColumn<int>("iterations");
    QTest::addColumn<double>("expected");
    // Linear from iteration 0 (start) to the last iteration, iterations − 1 (final).
    QTest::newRow("first") << 1e-3 << 1e-4 << 0 << 10 << 1e-3;
    QTest::newRow("last") << 1e-3 << 1e-4 << 9 << 10 << 1e-4;
    QTest::newRow("a third") << 1e-3 << 1e-4 << 3 << 10 << 7e-4;          // 1e-3 − 0.9e-3 · 3/9
    QTest::newRow("to zero, middle") << 0.02 << 0.0 << 50 << 101 << 0.01;
    QTest::newRow("past the end") << 0.02 << 0.0 << 120 << 101 << 0.0;   // a resumed run with a larger budget
    QTest::newRow("constant") << 0.01 << -1.0 << 7 << 10 << 0.01;        // final < 0: no schedule
    QTest::newRow("one iteration") << 0.01 << 0.0 << 0 << 1 << 0.01;
}

void TestLearnPolicy::schedules()
{
    QFETCH(double, start);
    QFETCH(double, final);
    QFETCH(int, iteration);
    QFETCH(int, iterations);
    QFETCH(double, expected);
    patrol::LearnConfig c;
    c.learningRate = start;
    c.learningRateFinal = final;
    c.entropyCoeff = start;
    c.entropyCoeffFinal = final;
    QVERIFY(std::abs(c.learningRateAt(iteration, iterations) - expected) < 1e-12);
    QVERIFY(std::abs(c.entropyCoeffAt(iteration, iterations) - expected) < 1e-12);
    c.firstStepEntropyCoeff = start;
    c.firstStepEntropyCoeffFinal = final;
    QVERIFY(std::abs(c.firstStepEntropyCoeffAt(iteration, iterations) - expected) < 1e-12);
    c.firstStepEntropyCoeff = -1.0; // off, whatever the final value
    QCOMPARE(c.firstStepEntropyCoeffAt(iteration, iterations), -1.0);
}

void TestLearnPolicy::exploringStartsSchedule_data()
{
    QTest::addColumn<double>("probability");
    QTest::addColumn<double>("until");
    QTest::addColumn<int>("iteration");
    QTest::addColumn<double>("expected");
    // p · max(0, 1 − iteration / (until · iterations)), 800 iterations: 0 from iteration 480 (60 %).
    QTest::newRow("start") << 0.2 << 0.6 << 0 << 0.2;
    QTest::newRow("half way to the end") << 0.2 << 0.6 << 240 << 0.1;
    QTest::newRow("a quarter") << 0.2 << 0.6 << 120 << 0.15;
    QTest::newRow("the end of the exploring part") << 0.2 << 0.6 << 480 << 0.0;
    QTest::newRow("after it") << 0.2 << 0.6 << 700 << 0.0;
    QTest::newRow("over the whole run") << 0.4 << 1.0 << 200 << 0.3;
    QTest::newRow("off") << 0.0 << 0.6 << 0 << 0.0;
}

void TestLearnPolicy::exploringStartsSchedule()
{
    QFETCH(double, probability);
    QFETCH(double, until);
    QFETCH(int, iteration);
    QFETCH(double, expected);
    patrol::LearnConfig c;
    c.exploringStarts = probability;
    c.exploringStartsUntil = until;
    QVERIFY(std::abs(c.exploringStartsAt(iteration, 800) - expected) < 1e-12);
    // Off in the paper preset (the reference trains on the scenario's own start); the lean preset
    // starts at 0.2 and reaches 0 at iteration 480 of 800.
    QCOMPARE(patrol::LearnConfig::paper().exploringStartsAt(0, 800), 0.0);
    QVERIFY(std::abs(patrol::LearnConfig::lean().exploringStartsAt(0, 800) - 0.2) < 1e-12);
    QVERIFY(std::abs(patrol::LearnConfig::lean().exploringStartsAt(240, 800) - 0.1) < 1e-12);
    QCOMPARE(patrol::LearnConfig::lean().exploringStartsAt(480, 800), 0.0);
}

void TestLearnPolicy::criticTimeInput()
{
    // With critic_time_input the critic reads [obs, t/T] (D + 1 inputs), so the same observation
    // gets different values at different times; the actor is unchanged.
    patrol::ModelShape shape;
    shape.agents = 3;
    shape.observationSize = 21;
    shape.nodeCount = 40;
    shape.maxEst = 120;
    auto c = patrol::LearnConfig::lean();
    c.criticTimeInput = true;
    c.criticLayers = {16, 16};
    auto widthOfCriticInput = [](patrol::PolicyModel &m) {
        for (const auto &p : m->named_parameters())
            if (p.key() == "critic.fc1.weight")
                return p.value().size(1);
        return int64_t{-1};
    };
    torch::manual_seed(3);
    patrol::PolicyModel withTime(c, shape);
    QCOMPARE(widthOfCriticInput(withTime), int64_t{22});
    // The output layer is initialised with normc(0.01), so give it weight to see the input.
    {
        torch::NoGradGuard g;
        for (auto &p : withTime->named_parameters())
            if (p.key() == "critic.value.weight")
                p.value().fill_(1.0f);
    }
    const auto obs = torch::full({2, 21}, 1.0f);
    const auto early = withTime->value(obs, torch::tensor({0.0f, 0.0f}));
    const auto late = withTime->value(obs, torch::tensor({0.5f, 0.5f}));
    QCOMPARE(early.size(0), int64_t{2});
    QVERIFY((early - late).abs().min().item<float>() > 1e-6f);
    QCOMPARE(early[0].item<float>(), early[1].item<float>());
    bool threw = false;
    try {
        withTime->value(obs);
    } catch (const c10::Error &) {
        threw = true; // the time is required
    }
    QVERIFY(threw);
    c.criticTimeInput = false;
    patrol::PolicyModel without(c, shape);
    QCOMPARE(widthOfCriticInput(without), int64_t{21});
    QCOMPARE(without->value(obs, torch::tensor({0.0f, 0.0f})).size(0), int64_t{2}); // the time is ignored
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
    expectError(QJsonObject{{QStringLiteral("exploring_starts"), 1.5}}, QStringLiteral("key \"exploring_starts\": expected a probability from 0 to 1"));
    expectError(QJsonObject{{QStringLiteral("exploring_starts"), -0.1}}, QStringLiteral("exploring_starts"));
    expectError(QJsonObject{{QStringLiteral("exploring_starts_until"), 0}}, QStringLiteral("exploring_starts_until"));
    expectError(QJsonObject{{QStringLiteral("exploring_starts_until"), 1.2}}, QStringLiteral("exploring_starts_until"));
    // Found by FuzzConfigJson: a budget beyond long long's range was converted before its check
    // (undefined behaviour); it is refused with the range, as 10¹⁵ + 1 is.
    expectError(QJsonObject{{QStringLiteral("total_env_steps"), 6.6666666666666666e26}}, QStringLiteral("total_env_steps"));
    expectError(QJsonObject{{QStringLiteral("total_env_steps"), 1e15 + 1}}, QStringLiteral("an integer from 1 to 1000000000000000"));
    try {
        patrol::LearnConfig::fromPreset(QStringLiteral("huge"));
        QFAIL("no error");
    } catch (const patrol::PatrolError &e) {
        QVERIFY(e.message().contains(QStringLiteral("--preset")));
    }
}

QTEST_GUILESS_MAIN(TestLearnPolicy)
#include "TestLearnPolicy.moc"
