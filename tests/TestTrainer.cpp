// The trainer end to end on a small graph built here (TestLearnFixtures.h): learning beats the
// greedy, determinism, resume equivalence, the run folder's files.

#include "TestLearnFixtures.h"

#include "Feedback.h"
#include "PatrolError.h"
#include "env/GreedyPolicy.h"
#include "env/PatrolGraph.h"
#include "learn/Checkpoint.h"
#include "learn/PolicyEvaluation.h"
#include "learn/RunFolder.h"
#include "learn/TrainedPolicy.h"
#include "learn/Trainer.h"

#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

#include <atomic>

#include <chrono>
#include <cmath>
#include <future>
#include <vector>

class TestTrainer : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void initTestCase();
    void greedyBaselineFromTheBestStart();
    void learnsToBeatTheGreedy();
    void sameSeedSameMetrics();
    void resumeEqualsUninterrupted_data();
    void resumeEqualsUninterrupted();
    void pauseAndCancel();
    void paperShapedRun();
    void actorCriticSplitSameMetrics();
    void schedulesInTheRecords();
    void firstStepEntropy();
    void exploringStarts();
    void bestCheckpointHoldsTheBestEvaluation();
    void stabilisers_data();
    void stabilisers();
    void firstCheckpointComesEarly();
    void damagedCheckpointFallsBack_data();
    void damagedCheckpointFallsBack();
    void configMustMatchTheCheckpoint();
    void errorsNameTheFolderAsTheCallerDoes();

private:
    static QByteArray readAll(const QString &path);
    static std::vector<QJsonObject> iterationRecords(const QString &metricsPath);
    QTemporaryDir m_dir;
    QString m_cells;
};

QByteArray TestTrainer::readAll(const QString &path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    return f.readAll();
}

std::vector<QJsonObject> TestTrainer::iterationRecords(const QString &metricsPath)
{
    std::vector<QJsonObject> records;
    for (const QByteArray &line : readAll(metricsPath).split('\n')) {
        const auto o = QJsonDocument::fromJson(line).object();
        if (o.value(QStringLiteral("type")).toString() == QLatin1String("iteration"))
            records.push_back(o);
    }
    return records;
}

void TestTrainer::initTestCase()
{
    QVERIFY(m_dir.isValid());
    m_cells = m_dir.filePath(QStringLiteral("cells.jsonl"));
    patrol::testing::hotspotGrid().writeJsonl(m_cells);
}

void TestTrainer::greedyBaselineFromTheBestStart()
{
    // Best start on the hotspot grid, N = 3: the agents start on the three hotspots (est 120, 90,
    // 60), and greedy routes include the start node (§6.1), so Top_3 = {corner} and
    // Top_5 = {corner, est 90} are covered in the single deterministic episode: W3 = W5 = 1.000,
    // entropy printed 0.00 (§6.3 [QUIRK]).
    const patrol::PatrolGraph graph(patrol::testing::hotspotGrid());
    patrol::ScenarioConfig scenario;
    scenario.agents = 3;
    scenario.start = patrol::StartMode::Best;
    const auto m = patrol::evaluateGreedyBaseline(graph, scenario, 100, 1);
    QCOMPARE(m.episodes, 1);
    QCOMPARE(m.w3, 1.0);
    QCOMPARE(m.w5, 1.0);
    QCOMPARE(m.entropy, 0.0);
    // From a random start: 100 episodes.
    scenario.start = patrol::StartMode::Random;
    QCOMPARE(patrol::evaluateGreedyBaseline(graph, scenario, 100, 1).episodes, 100);
}

void TestTrainer::learnsToBeatTheGreedy()
{
    // 3 patrols from random starts on the 40-node hotspot grid. The greedy mostly drifts north-west
    // and misses the south-east corner; a short seeded VDPPO run learns to go there.
    auto s = patrol::testing::tinySettings(m_cells, m_dir.filePath(QStringLiteral("learn")), 40);
    s.scenario.lineOfSight = 3;
    s.learn.episodesPerIteration = 64;
    s.learn.minibatchSteps = 1600;
    s.learn.epochs = 3;
    s.learn.learningRate = 3e-3;
    s.learn.totalEnvSteps = 40LL * 64 * 50;
    s.learn.evaluationEvery = 40;
    s.learn.evaluationEpisodes = 100;
    s.learn.checkpointEvery = 40;
    patrol::Trainer trainer(s);
    const auto result = trainer.run(nullptr);
    QCOMPARE(result.iterations, 40);
    QCOMPARE(result.envSteps, 40LL * 64 * 50);
    QCOMPARE(result.baseline.episodes, 100);
    qInfo("greedy W3 %.3f W5 %.3f; trained W3 %.3f W5 %.3f W10 %.3f", result.baseline.w3, result.baseline.w5,
          result.lastEvaluation.w3, result.lastEvaluation.w5, result.lastEvaluation.w10);
    QVERIFY(result.baseline.w3 < 0.6);
    QVERIFY2(result.lastEvaluation.w3 > result.baseline.w3 + 0.2, "the trained policy does not beat the greedy");
}

void TestTrainer::sameSeedSameMetrics()
{
    auto run = [&](const QString &name, unsigned long long seed) {
        auto s = patrol::testing::tinySettings(m_cells, m_dir.filePath(name), 3);
        s.seed = seed;
        patrol::Trainer trainer(s);
        trainer.run(nullptr);
        return readAll(m_dir.filePath(name + QStringLiteral("/metrics.jsonl")));
    };
    const auto a = run(QStringLiteral("det-a"), 7);
    const auto b = run(QStringLiteral("det-b"), 7);
    const auto c = run(QStringLiteral("det-c"), 8);
    QVERIFY(!a.isEmpty());
    QCOMPARE(a.count('\n'), 1 + 3 + 2); // baseline, 3 iterations, evaluations at 2 and 3 (the end)
    QCOMPARE(a, b);
    QVERIFY(a != c);

    // config.json: scenario, preset, seed, threads, versions and the cells' sha256.
    const auto config = QJsonDocument::fromJson(readAll(m_dir.filePath(QStringLiteral("det-a/config.json")))).object();
    QCOMPARE(config.value(QStringLiteral("preset")).toString(), QStringLiteral("lean"));
    QCOMPARE(config.value(QStringLiteral("seed")).toString(), QStringLiteral("7"));
    QCOMPARE(config.value(QStringLiteral("threads")).toInt(), 1);
    QCOMPARE(config.value(QStringLiteral("scenario")).toObject().value(QStringLiteral("agents")).toInt(), 3);
    QVERIFY(config.value(QStringLiteral("versions")).toObject().contains(QStringLiteral("libtorch")));
    QCOMPARE(config.value(QStringLiteral("cells")).toObject().value(QStringLiteral("sha256")).toString().size(), 64);
    // Every iteration record has all the training-metric fields below.
    const auto first = QJsonDocument::fromJson(a.split('\n').at(1)).object();
    for (const char *key : {"iteration", "env_steps", "reward_mean", "reward_min", "reward_max", "policy_loss", "value_loss",
                            "entropy", "kl", "kl_coeff", "clip_fraction", "lr"})
        QVERIFY2(first.contains(QLatin1String(key)), key);
    QVERIFY(QFile::exists(m_dir.filePath(QStringLiteral("det-a/timing.jsonl"))));
}

void TestTrainer::resumeEqualsUninterrupted_data()
{
    QTest::addColumn<QString>("algorithm");
    QTest::newRow("vdppo") << QStringLiteral("vdppo");
    QTest::newRow("ippo") << QStringLiteral("ippo");
    QTest::newRow("mappo") << QStringLiteral("mappo");
}

void TestTrainer::resumeEqualsUninterrupted()
{
    QFETCH(QString, algorithm);
    auto settings = [&](const QString &name) {
        auto s = patrol::testing::tinySettings(m_cells, m_dir.filePath(name), 4);
        s.learn.algorithm = patrol::learnAlgorithmFromString(algorithm);
        return s;
    };
    const QString whole = QStringLiteral("whole-") + algorithm;
    const QString parts = QStringLiteral("parts-") + algorithm;
    {
        patrol::Trainer trainer(settings(whole));
        QCOMPARE(trainer.run(nullptr).iterations, 4);
    }
    {
        // Cancel after iteration 2 (as Ctrl-C does): a checkpoint of iteration 2 is written.
        patrol::Feedback feedback;
        patrol::Trainer trainer(settings(parts));
        trainer.setRecordCallback([&](const QJsonObject &r) {
            if (r.value(QStringLiteral("type")).toString() == QLatin1String("iteration") && r.value(QStringLiteral("iteration")).toInt() == 2)
                feedback.cancel();
        });
        const auto result = trainer.run(&feedback);
        QVERIFY(result.canceled);
        QCOMPARE(result.iterations, 2);
    }
    {
        auto s = settings(parts);
        s.resume = true;
        patrol::Trainer trainer(s);
        QCOMPARE(trainer.iteration(), 2);
        const auto result = trainer.run(nullptr);
        QVERIFY(!result.canceled);
        QCOMPARE(result.iterations, 4);
    }
    const auto a = readAll(m_dir.filePath(whole + QStringLiteral("/metrics.jsonl")));
    const auto b = readAll(m_dir.filePath(parts + QStringLiteral("/metrics.jsonl")));
    QVERIFY(a.count('\n') >= 5);
    QCOMPARE(b, a);
    // best.pt: the resumed run ends with the same best checkpoint as the uninterrupted one.
    const auto bestWhole = patrol::Checkpoint::readState(patrol::Trainer::bestCheckpointPath(m_dir.filePath(whole)));
    const auto bestParts = patrol::Checkpoint::readState(patrol::Trainer::bestCheckpointPath(m_dir.filePath(parts)));
    QCOMPARE(bestParts.iteration, bestWhole.iteration);
    QCOMPARE(bestParts.extra.value(QStringLiteral("evaluation")).toObject(), bestWhole.extra.value(QStringLiteral("evaluation")).toObject());
}

void TestTrainer::pauseAndCancel()
{
    // Canceled before the first iteration: nothing trained, a checkpoint of iteration 0 exists.
    patrol::Feedback feedback;
    feedback.cancel();
    auto s = patrol::testing::tinySettings(m_cells, m_dir.filePath(QStringLiteral("cancel")), 3);
    patrol::Trainer trainer(s);
    const auto r = trainer.run(&feedback);
    QVERIFY(r.canceled);
    QCOMPARE(r.iterations, 0);
    QVERIFY(QFile::exists(patrol::Trainer::checkpointPath(s.runDir)));
    // Progress is reported in env steps (percent of the budget).
    patrol::Feedback progress;
    auto s2 = patrol::testing::tinySettings(m_cells, m_dir.filePath(QStringLiteral("progress")), 2);
    patrol::Trainer t2(s2);
    t2.run(&progress);
    QCOMPARE(progress.progress(), 100.0);

    // A real pause: paused from the records of iteration 1 (on the trainer's thread), the trainer
    // starts no iteration while paused, and resumed it finishes the run. The pause is held for three
    // times what iteration 1 took (at least 0.5 s): a trainer that ignored it would have recorded
    // iteration 2 by then.
    patrol::Feedback pausing;
    auto s3 = patrol::testing::tinySettings(m_cells, m_dir.filePath(QStringLiteral("pause")), 3);
    patrol::Trainer t3(s3);
    std::atomic<int> recorded{0};
    std::promise<double> paused;
    t3.setRecordCallback([&](const QJsonObject &r) {
        const QString type = r.value(QStringLiteral("type")).toString();
        if (type == QLatin1String("iteration"))
            ++recorded;
        else if (type == QLatin1String("timing") && r.value(QStringLiteral("iteration")).toInt() == 1) {
            pausing.pause();
            paused.set_value(r.value(QStringLiteral("rollout_s")).toDouble() + r.value(QStringLiteral("prepare_s")).toDouble()
                             + r.value(QStringLiteral("update_s")).toDouble());
        }
    });
    auto running = std::async(std::launch::async, [&] { return t3.run(&pausing); });
    auto pausedAt = paused.get_future();
    QVERIFY(pausedAt.wait_for(std::chrono::minutes(3)) == std::future_status::ready);
    const auto hold = std::chrono::milliseconds(std::max<long long>(500, static_cast<long long>(3000 * pausedAt.get())));
    QVERIFY(running.wait_for(hold) == std::future_status::timeout);
    QCOMPARE(recorded.load(), 1);
    QCOMPARE(t3.iteration(), 1);
    QCOMPARE(iterationRecords(m_dir.filePath(QStringLiteral("pause/metrics.jsonl"))).size(), size_t{1});
    pausing.resume();
    const auto resumed = running.get();
    QVERIFY(!resumed.canceled);
    QCOMPARE(resumed.iterations, 3);
    QCOMPARE(recorded.load(), 3);
}

void TestTrainer::paperShapedRun()
{
    // The paper preset end to end at widths 16: QMIX, GRU, raw observations, minibatch_steps 0
    // (one minibatch = episodes_per_iteration · T rows), contiguous blocks. N = 5 and 10 episodes per
    // iteration: every epoch has N blocks of 2 whole episodes (TestPpoUpdate checks the blocks), so
    // each iteration takes epochs · N = 10 optimiser steps. κ follows §7.6 from 0.3, checked here
    // from the recorded KLs with ×1.5 above 0.02 and ×0.5 below 0.005.
    auto s = patrol::testing::tinySettings(m_cells, m_dir.filePath(QStringLiteral("paper")), 1);
    s.scenario.agents = 5;
    s.learn = patrol::LearnConfig::paper();
    s.learn.encoderLayers = {16, 16};
    s.learn.gruSize = 16;
    s.learn.criticLayers = {16, 16};
    s.learn.mixerEmbedding = 16;
    s.learn.episodesPerIteration = 10;
    s.learn.epochs = 2;
    s.learn.learningRate = 3e-3; // enough movement for κ to change
    s.learn.totalEnvSteps = 4LL * 10 * 50;
    s.learn.evaluationEvery = 2;
    s.learn.evaluationEpisodes = 10;
    s.learn.checkpointEvery = 4;
    patrol::Trainer trainer(s);
    const auto result = trainer.run(nullptr);
    QCOMPARE(result.iterations, 4);
    const auto records = iterationRecords(m_dir.filePath(QStringLiteral("paper/metrics.jsonl")));
    QCOMPARE(records.size(), size_t{4});
    double kappa = 0.3;
    for (const auto &r : records) {
        QCOMPARE(r.value(QStringLiteral("optimizer_steps")).toInt(), 10);
        QVERIFY(std::isfinite(r.value(QStringLiteral("value_loss")).toDouble()));
        QCOMPARE(r.value(QStringLiteral("kl_coeff")).toDouble(), kappa);
        const double kl = r.value(QStringLiteral("kl")).toDouble();
        QVERIFY(kl > 0);
        if (kl > 0.02)
            kappa *= 1.5;
        else if (kl < 0.005)
            kappa *= 0.5;
    }
    QCOMPARE(patrol::Checkpoint::readState(result.checkpointPath).klCoeff, kappa); // the κ the next iteration uses
    const auto config = QJsonDocument::fromJson(readAll(m_dir.filePath(QStringLiteral("paper/config.json")))).object();
    QCOMPARE(config.value(QStringLiteral("preset")).toString(), QStringLiteral("paper"));
}

void TestTrainer::actorCriticSplitSameMetrics()
{
    // --threads 2 with the actor-critic split back-propagates the two losses on two threads: the
    // gradients, hence the metrics, are those of the single-threaded run (VDPPO with QMIX, and
    // MAPPO's central critic with the time input).
    for (const auto algorithm : {patrol::LearnAlgorithm::Vdppo, patrol::LearnAlgorithm::Mappo}) {
        auto run = [&](const QString &name, int threads) {
            auto s = patrol::testing::tinySettings(m_cells, m_dir.filePath(name), 2);
            s.learn.algorithm = algorithm;
            s.learn.criticTimeInput = algorithm == patrol::LearnAlgorithm::Mappo;
            s.threads = threads;
            s.threadSplit = patrol::ThreadSplit::ActorCritic;
            patrol::Trainer trainer(s);
            trainer.run(nullptr);
            return readAll(m_dir.filePath(name + QStringLiteral("/metrics.jsonl")));
        };
        const QString tag = patrol::toString(algorithm);
        const auto one = run(QStringLiteral("split1-") + tag, 1);
        const auto two = run(QStringLiteral("split2-") + tag, 2);
        QVERIFY(one.count('\n') >= 3);
        QCOMPARE(two, one);
    }
    patrol::TrainerSettings s;
    s.threads = 2;
    QCOMPARE(s.intraOpThreads(), 1); // actor-critic: T/2 intra-op threads on each side
    s.threadSplit = patrol::ThreadSplit::IntraOp;
    QCOMPARE(s.intraOpThreads(), 2);
    QVERIFY(patrol::threadSplitFromString(QStringLiteral("intra-op")) == patrol::ThreadSplit::IntraOp);
}

void TestTrainer::schedulesInTheRecords()
{
    // 3 iterations, lr 1e-3 → 2e-4 and entropy 0.02 → 0: the iteration records carry the values
    // used, and the scheduled run differs from the constant one.
    auto run = [&](const QString &name, bool scheduled) {
        auto s = patrol::testing::tinySettings(m_cells, m_dir.filePath(name), 3);
        s.learn.learningRate = 1e-3;
        s.learn.entropyCoeff = 0.02;
        if (scheduled) {
            s.learn.learningRateFinal = 2e-4;
            s.learn.entropyCoeffFinal = 0.0;
        }
        patrol::Trainer trainer(s);
        trainer.run(nullptr);
        return iterationRecords(m_dir.filePath(name + QStringLiteral("/metrics.jsonl")));
    };
    const auto scheduled = run(QStringLiteral("sched"), true);
    const auto constant = run(QStringLiteral("const"), false);
    QCOMPARE(scheduled.size(), size_t{3});
    const double lr[] = {1e-3, 6e-4, 2e-4};
    const double entropy[] = {0.02, 0.01, 0.0};
    for (int k = 0; k < 3; ++k) {
        QVERIFY(std::abs(scheduled[k].value(QStringLiteral("lr")).toDouble() - lr[k]) < 1e-12);
        QVERIFY(std::abs(scheduled[k].value(QStringLiteral("entropy_coeff")).toDouble() - entropy[k]) < 1e-12);
        QCOMPARE(constant[k].value(QStringLiteral("lr")).toDouble(), 1e-3);
        QCOMPARE(constant[k].value(QStringLiteral("entropy_coeff")).toDouble(), 0.02);
    }
    // Iteration 1 uses the start values in both runs (same update); iteration 3 differs.
    QCOMPARE(scheduled[0].value(QStringLiteral("policy_loss")).toDouble(), constant[0].value(QStringLiteral("policy_loss")).toDouble());
    QVERIFY(scheduled[2].value(QStringLiteral("policy_loss")).toDouble() != constant[2].value(QStringLiteral("policy_loss")).toDouble());
}

void TestTrainer::firstStepEntropy()
{
    // first_step_entropy_coeff replaces the entropy coefficient on t = 0 only: equal to the
    // coefficient it changes nothing (byte-identical metrics), larger it changes the updates.
    auto run = [&](const QString &name, double firstStep) {
        auto s = patrol::testing::tinySettings(m_cells, m_dir.filePath(name), 3);
        s.learn.entropyCoeff = 0.02;
        s.learn.firstStepEntropyCoeff = firstStep;
        patrol::Trainer trainer(s);
        trainer.run(nullptr);
        return readAll(m_dir.filePath(name + QStringLiteral("/metrics.jsonl")));
    };
    const auto off = run(QStringLiteral("first-off"), -1.0);
    const auto same = run(QStringLiteral("first-same"), 0.02);
    const auto more = run(QStringLiteral("first-more"), 2.0);
    QVERIFY(off.count('\n') >= 3);
    QCOMPARE(same, off);
    QVERIFY(more != off);
}


void TestTrainer::exploringStarts()
{
    // exploring_starts moves training episodes' starts off the best start: the first iteration's
    // rewards change (same network, other episodes), the same seed gives the same metrics, and
    // config.json records the option. Once the schedule reaches 0 the rollouts are the best start's.
    auto run = [&](const QString &name, double probability, double until) {
        auto s = patrol::testing::tinySettings(m_cells, m_dir.filePath(name), 3);
        s.scenario.start = patrol::StartMode::Best;
        s.learn.exploringStarts = probability;
        s.learn.exploringStartsUntil = until;
        patrol::Trainer trainer(s);
        trainer.run(nullptr);
        return iterationRecords(m_dir.filePath(name + QStringLiteral("/metrics.jsonl")));
    };
    const auto off = run(QStringLiteral("explore-off"), 0.0, 1.0);
    const auto on = run(QStringLiteral("explore-on"), 1.0, 1.0);
    const auto again = run(QStringLiteral("explore-again"), 1.0, 1.0);
    QCOMPARE(off.size(), size_t{3});
    const auto reward = [](const QJsonObject &r) { return r.value(QStringLiteral("reward_mean")).toDouble(); };
    QVERIFY(reward(on[0]) != reward(off[0]));
    QCOMPARE(readAll(m_dir.filePath(QStringLiteral("explore-on/metrics.jsonl"))), readAll(m_dir.filePath(QStringLiteral("explore-again/metrics.jsonl"))));
    const auto config = QJsonDocument::fromJson(readAll(m_dir.filePath(QStringLiteral("explore-on/config.json")))).object();
    QCOMPARE(config.value(QStringLiteral("learn")).toObject().value(QStringLiteral("exploring_starts")).toDouble(), 1.0);
    // until 1/3 of 3 iterations: p is 1 for iteration 0 and 0 from iteration 1, so iteration 1
    // plays the best start: its rewards differ from the run that explores throughout.
    const auto brief = run(QStringLiteral("explore-brief"), 1.0, 1.0 / 3.0);
    QCOMPARE(reward(brief[0]), reward(on[0]));
    QVERIFY(reward(brief[1]) != reward(on[1]));
}

void TestTrainer::bestCheckpointHoldsTheBestEvaluation()
{
    // An evaluation after every iteration; best.pt must hold the weights of the best one, found
    // here from metrics.jsonl (highest W3, then W5, W10, W20; the first of equal ones).
    auto s = patrol::testing::tinySettings(m_cells, m_dir.filePath(QStringLiteral("best")), 8);
    s.learn.evaluationEvery = 1;
    s.learn.learningRate = 3e-3;
    patrol::Trainer trainer(s);
    const auto result = trainer.run(nullptr);
    QCOMPARE(result.iterations, 8);

    QJsonObject best;
    int evaluations = 0;
    for (const QByteArray &line : readAll(m_dir.filePath(QStringLiteral("best/metrics.jsonl"))).split('\n')) {
        const auto o = QJsonDocument::fromJson(line).object();
        if (o.value(QStringLiteral("type")).toString() != QLatin1String("evaluation"))
            continue;
        ++evaluations;
        bool better = best.isEmpty();
        for (const char *key : {"w3", "w5", "w10", "w20"}) {
            if (better)
                break;
            const double a = o.value(QLatin1String(key)).toDouble(), b = best.value(QLatin1String(key)).toDouble();
            if (a != b) {
                better = a > b;
                break;
            }
        }
        if (better)
            best = o;
    }
    QCOMPARE(evaluations, 8);
    const QString bestPath = patrol::Trainer::bestCheckpointPath(s.runDir);
    QCOMPARE(result.bestCheckpointPath, bestPath);
    QCOMPARE(result.bestEvaluation.iteration, best.value(QStringLiteral("iteration")).toInt());
    QCOMPARE(result.bestEvaluation.w3, best.value(QStringLiteral("w3")).toDouble());

    const auto state = patrol::Checkpoint::readState(bestPath);
    QCOMPARE(state.iteration, best.value(QStringLiteral("iteration")).toInt());
    QCOMPARE(state.extra.value(QStringLiteral("evaluation")).toObject(), best);

    // Evaluated again as `patrol evaluate --best` does, the weights give the recorded values.
    const patrol::PatrolGraph graph(patrol::CellTable::readJsonl(m_cells), s.scenario.skipEdgesTowardNodeZero);
    auto policy = patrol::TrainedPolicy::load(s.runDir, bestPath, s.scenario, graph.observationSize(s.scenario), false);
    const auto again = patrol::evaluatePolicy(graph, s.scenario, *policy, s.learn.evaluationEpisodes, patrol::evaluationSeed(s.seed));
    QCOMPARE(again.w3, best.value(QStringLiteral("w3")).toDouble());
    QCOMPARE(again.w5, best.value(QStringLiteral("w5")).toDouble());
    QCOMPARE(again.w10, best.value(QStringLiteral("w10")).toDouble());
    QCOMPARE(again.w20, best.value(QStringLiteral("w20")).toDouble());

    // The ordering itself.
    patrol::EvaluationMetrics none, a, b;
    a.episodes = b.episodes = 1;
    a.w3 = 0.5, a.w5 = 0.2;
    b.w3 = 0.5, b.w5 = 0.3;
    QVERIFY(patrol::Trainer::isBetterEvaluation(a, none));
    QVERIFY(patrol::Trainer::isBetterEvaluation(b, a));
    QVERIFY(!patrol::Trainer::isBetterEvaluation(a, b));
    QVERIFY(!patrol::Trainer::isBetterEvaluation(a, a));
}

void TestTrainer::firstCheckpointComesEarly()
{
    // checkpointEvery 100 in a 3-iteration run: a kill during iteration 2 must still find a
    // checkpoint of iteration 1 to resume.
    auto s = patrol::testing::tinySettings(m_cells, m_dir.filePath(QStringLiteral("early")), 3);
    s.learn.checkpointEvery = 100;
    patrol::Trainer trainer(s);
    int seenAtIteration2 = -1;
    trainer.setRecordCallback([&](const QJsonObject &r) {
        if (r.value(QStringLiteral("type")).toString() == QLatin1String("iteration") && r.value(QStringLiteral("iteration")).toInt() == 2)
            seenAtIteration2 = QFile::exists(patrol::Trainer::checkpointPath(s.runDir))
                                   ? patrol::Checkpoint::readState(patrol::Trainer::checkpointPath(s.runDir)).iteration
                                   : 0;
    });
    QCOMPARE(trainer.run(nullptr).iterations, 3);
    QCOMPARE(seenAtIteration2, 1);
}

void TestTrainer::damagedCheckpointFallsBack_data()
{
    QTest::addColumn<QStringList>("damaged"); // files of the run folder overwritten in the middle
    QTest::addColumn<QString>("expectedFrom");
    QTest::addColumn<int>("expectedIteration");
    // checkpointEvery 1: checkpoint.pt holds iteration 4, checkpoint.previous.pt iteration 3,
    // best.pt the best evaluation (evaluationEvery 1: some iteration 1..4).
    QTest::newRow("latest damaged") << QStringList{QStringLiteral("checkpoint.pt")} << QStringLiteral("checkpoint.previous.pt") << 3;
    QTest::newRow("both damaged") << QStringList{QStringLiteral("checkpoint.pt"), QStringLiteral("checkpoint.previous.pt")} << QStringLiteral("best.pt")
                                  << -1;
}

void TestTrainer::damagedCheckpointFallsBack()
{
    QFETCH(QStringList, damaged);
    QFETCH(QString, expectedFrom);
    QFETCH(int, expectedIteration);
    auto s = patrol::testing::tinySettings(m_cells, m_dir.filePath(QStringLiteral("fallback-") + QString::number(damaged.size())), 4);
    s.learn.checkpointEvery = 1;
    s.learn.evaluationEvery = 1;
    {
        patrol::Trainer trainer(s);
        QCOMPARE(trainer.run(nullptr).iterations, 4);
    }
    const QDir run(s.runDir);
    QCOMPARE(patrol::Checkpoint::readState(run.filePath(QStringLiteral("checkpoint.previous.pt"))).iteration, 3);
    const int bestIteration = patrol::Checkpoint::readState(run.filePath(QStringLiteral("best.pt"))).iteration;
    const QByteArray metrics = readAll(run.filePath(QStringLiteral("metrics.jsonl")));
    for (const QString &name : damaged) {
        QFile f(run.filePath(name));
        QVERIFY(f.open(QIODevice::ReadWrite));
        QVERIFY(f.seek(f.size() / 2));
        f.write(QByteArray(20, '\xff'));
    }
    s.resume = true;
    patrol::Trainer resumed(s);
    QCOMPARE(resumed.resumedFrom(), run.filePath(expectedFrom));
    QCOMPARE(resumed.iteration(), expectedIteration < 0 ? bestIteration : expectedIteration);
    QVERIFY2(resumed.resumeNotice().contains(run.filePath(QStringLiteral("checkpoint.pt"))), qPrintable(resumed.resumeNotice()));
    QVERIFY2(resumed.resumeNotice().endsWith(QStringLiteral("resuming from ") + run.filePath(expectedFrom)), qPrintable(resumed.resumeNotice()));
    // The redone iterations give the same records as the first time (same seed and threads).
    QCOMPARE(resumed.run(nullptr).iterations, 4);
    QCOMPARE(readAll(run.filePath(QStringLiteral("metrics.jsonl"))), metrics);
}

void TestTrainer::configMustMatchTheCheckpoint()
{
    // config.json says seed 2, the checkpoint seed 7 (what two trainings on one folder left).
    auto s = patrol::testing::tinySettings(m_cells, m_dir.filePath(QStringLiteral("mixed")), 2);
    {
        patrol::Trainer trainer(s);
        trainer.run(nullptr);
    }
    const QString configPath = QDir(s.runDir).filePath(QStringLiteral("config.json"));
    QJsonObject config = QJsonDocument::fromJson(readAll(configPath)).object();
    QCOMPARE(config.value(QStringLiteral("seed")).toString(), QStringLiteral("7"));
    config[QStringLiteral("seed")] = QStringLiteral("2");
    QFile f(configPath);
    QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
    f.write(QJsonDocument(config).toJson());
    f.close();
    s.resume = true;
    try {
        patrol::Trainer resumed(s);
        QFAIL("expected a PatrolError");
    } catch (const patrol::PatrolError &e) {
        QCOMPARE(e.message(), QStringLiteral("%1: field \"seed\" is 2 but %2 has 7 (two runs wrote this folder?)")
                                  .arg(configPath, patrol::Trainer::checkpointPath(s.runDir)));
    }
}

void TestTrainer::errorsNameTheFolderAsTheCallerDoes()
{
    // The studio has no --out flag: its training names the folder "run folder" in the lock error.
    auto s = patrol::testing::tinySettings(m_cells, m_dir.filePath(QStringLiteral("locked")), 1);
    QVERIFY(QDir().mkpath(s.runDir));
    const auto held = patrol::RunFolderLock::acquire(s.runDir);
    s.folderLabel = QStringLiteral("run folder");
    try {
        patrol::Trainer trainer(s);
        QFAIL("expected a PatrolError");
    } catch (const patrol::PatrolError &e) {
        QVERIFY2(e.message().startsWith(QStringLiteral("run folder %1: the run folder is in use by another training").arg(s.runDir)), qPrintable(e.message()));
    }
}

void TestTrainer::stabilisers_data()
{
    // The tiny config: 32 episodes × 3 patrols = 96 sequences of 50 steps, minibatches of 800 rows
    // = 16 sequences → 6 minibatches × 2 epochs = 12 optimiser steps per iteration.
    QTest::addColumn<double>("gradClip");
    QTest::addColumn<double>("klStop");
    QTest::addColumn<bool>("sameAsOff");
    QTest::addColumn<int>("maxSteps");
    QTest::newRow("clip that never binds") << 1e12 << 0.0 << true << 12;
    QTest::newRow("clip at 1e-3") << 1e-3 << 0.0 << false << 12;
    QTest::newRow("kl stop that never fires") << 0.0 << 1e12 << true << 12;
    QTest::newRow("kl stop at 1e-3 of the target") << 0.0 << 1e-3 << false << 11;
}

void TestTrainer::stabilisers()
{
    QFETCH(double, gradClip);
    QFETCH(double, klStop);
    QFETCH(bool, sameAsOff);
    QFETCH(int, maxSteps);
    auto iterations = [&](const QString &name, double clipNorm, double stop) {
        auto s = patrol::testing::tinySettings(m_cells, m_dir.filePath(name), 3);
        s.learn.gradClipNorm = clipNorm;
        s.learn.klEarlyStop = stop;
        patrol::Trainer trainer(s);
        trainer.run(nullptr);
        return iterationRecords(m_dir.filePath(name + QStringLiteral("/metrics.jsonl")));
    };
    static const auto off = iterations(QStringLiteral("stab-off"), 0.0, 0.0);
    QCOMPARE(off.size(), size_t{3});
    for (const auto &r : off)
        QCOMPARE(r.value(QStringLiteral("optimizer_steps")).toInt(), 12);
    const auto on = iterations(QStringLiteral("stab-") + QString::fromLatin1(QTest::currentDataTag()).replace(QLatin1Char(' '), QLatin1Char('-')),
                               gradClip, klStop);
    QCOMPARE(on.size(), size_t{3});
    bool same = true;
    for (size_t k = 0; k < 3; ++k) {
        const int steps = on[k].value(QStringLiteral("optimizer_steps")).toInt();
        QVERIFY2(steps >= 1 && steps <= maxSteps, qPrintable(QString::number(steps)));
        same = same && on[k].value(QStringLiteral("policy_loss")) == off[k].value(QStringLiteral("policy_loss"))
            && on[k].value(QStringLiteral("kl")) == off[k].value(QStringLiteral("kl"));
    }
    QCOMPARE(same, sameAsOff);
}

QTEST_GUILESS_MAIN(TestTrainer)
#include "TestTrainer.moc"
