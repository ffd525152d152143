// Checkpoints: round trip, validation against the scenario, corrupt files, unwritable run folders.

#include "TestLearnFixtures.h"

#include "PatrolError.h"
#include "env/PatrolGraph.h"
#include "learn/Checkpoint.h"
#include "learn/PolicyModel.h"
#include "learn/TrainedPolicy.h"
#include "learn/RunFolder.h"
#include "learn/Trainer.h"

#include <QFile>
#include <QJsonDocument>
#include <QTemporaryDir>
#include <QTest>

#include <torch/torch.h>

#include <chrono>
#include <cstring>
#include <future>
#include <map>
#include <string>
#include <sstream>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

class TestCheckpoint : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void initTestCase();
    void roundTrip();
    void checkpointFromAnotherScenario_data();
    void checkpointFromAnotherScenario();
    void corruptCheckpoint_data();
    void corruptCheckpoint();
    void damagedCheckpointIsRefused_data();
    void damagedCheckpointIsRefused();
    void versionOneCheckpointStillLoads();
    void unwritableRunFolder();
    void existingRunNeedsResume();

private:
    QString trainedRun(const QString &name);
    static QString errorOf(const std::function<void()> &f);
    static void rewrite(const QString &path, const std::function<void(patrol::CheckpointState &, patrol::PolicyModel &)> &change);
    QTemporaryDir m_dir;
    QString m_cells;
};

QString TestCheckpoint::errorOf(const std::function<void()> &f)
{
    try {
        f();
    } catch (const patrol::PatrolError &e) {
        return e.message();
    }
    return {};
}

void TestCheckpoint::initTestCase()
{
    QVERIFY(m_dir.isValid());
    m_cells = m_dir.filePath(QStringLiteral("cells.jsonl"));
    patrol::testing::hotspotGrid().writeJsonl(m_cells);
}

QString TestCheckpoint::trainedRun(const QString &name)
{
    auto s = patrol::testing::tinySettings(m_cells, m_dir.filePath(name), 1);
    patrol::Trainer trainer(s);
    trainer.run(nullptr);
    return s.runDir;
}

void TestCheckpoint::roundTrip()
{
    auto settings = patrol::testing::tinySettings(m_cells, m_dir.filePath(QStringLiteral("roundtrip")), 1);
    const QString run = settings.runDir;
    const QString path = patrol::Trainer::checkpointPath(run);
    // The trainer's own weights and buffers, copied before it goes (it holds the run folder's lock).
    std::map<std::string, torch::Tensor> trainedParameters, trainedBuffers;
    {
        patrol::Trainer trainer(settings);
        trainer.run(nullptr);
        for (const auto &p : trainer.model()->named_parameters())
            trainedParameters[p.key()] = p.value().detach().clone();
        for (const auto &b : trainer.model()->named_buffers())
            trainedBuffers[b.key()] = b.value().detach().clone();
    }
    const auto state = patrol::Checkpoint::readState(path);
    QCOMPARE(state.iteration, 1);
    QCOMPARE(state.envSteps, 32LL * 50);
    QCOMPARE(state.scenario.agents, 3);
    QCOMPARE(state.learn, patrol::testing::tinyLearnConfig(1));
    QCOMPARE(state.shape.observationSize, 3 + 2 * 9);
    QVERIFY(!state.shuffleRngState.isEmpty());
    QVERIFY(!QFile::exists(path + QStringLiteral(".tmp")));

    // The trainer's own weights (and buffers) come back bit for bit, into a model built with other
    // random weights; and a resumed trainer starts from them.
    torch::manual_seed(12345);
    patrol::PolicyModel loaded(state.learn, state.shape);
    QVERIFY(!torch::equal(loaded->named_parameters()[trainedParameters.begin()->first], trainedParameters.begin()->second));
    patrol::Checkpoint::load(path, loaded, nullptr);
    const auto pl = loaded->named_parameters();
    QCOMPARE(pl.size(), trainedParameters.size());
    for (const auto &[key, value] : trainedParameters)
        QVERIFY2(torch::equal(value, pl[key]), key.c_str());
    const auto bl = loaded->named_buffers();
    QCOMPARE(bl.size(), trainedBuffers.size());
    for (const auto &[key, value] : trainedBuffers)
        QVERIFY2(torch::equal(value, bl[key]), key.c_str());
    {
        auto more = settings;
        more.resume = true;
        more.learn.totalEnvSteps = 2LL * 32 * 50;
        more.budgetGiven = true;
        patrol::Trainer resumed(more);
        QCOMPARE(resumed.iteration(), 1);
        const auto pr = resumed.model()->named_parameters();
        for (const auto &[key, value] : trainedParameters)
            QVERIFY2(torch::equal(value, pr[key]), key.c_str());
    }

    // evaluate --policy: the loader checks the scenario.
    patrol::ScenarioConfig scenario = state.scenario;
    auto policy = patrol::TrainedPolicy::load(run, QString(), scenario, scenario.observationSize(), false);
    QCOMPARE(policy->checkpointState().iteration, 1);
}

void TestCheckpoint::checkpointFromAnotherScenario_data()
{
    QTest::addColumn<int>("agents");
    QTest::addColumn<int>("los");
    QTest::addColumn<QString>("preset");
    QTest::addColumn<QString>("field");
    QTest::newRow("N") << 2 << 1 << QStringLiteral("lean") << QStringLiteral("agents (N)");
    QTest::newRow("L") << 3 << 2 << QStringLiteral("lean") << QStringLiteral("line of sight (L)");
    QTest::newRow("preset") << 3 << 1 << QStringLiteral("paper") << QStringLiteral("preset");
}

void TestCheckpoint::checkpointFromAnotherScenario()
{
    QFETCH(int, agents);
    QFETCH(int, los);
    QFETCH(QString, preset);
    QFETCH(QString, field);
    const QString run = trainedRun(QStringLiteral("other-") + QString::fromLatin1(QTest::currentDataTag()));
    auto s = patrol::testing::tinySettings(m_cells, run, 2);
    s.scenario.agents = agents;
    s.scenario.lineOfSight = los;
    s.learn.preset = preset;
    s.resume = true;
    const QString message = errorOf([&] { patrol::Trainer trainer(s); });
    QVERIFY2(message.contains(field), qPrintable(message));
    QVERIFY2(message.contains(QStringLiteral("checkpoint.pt")), qPrintable(message));
    if (preset == QLatin1String("lean")) {
        patrol::ScenarioConfig scenario = s.scenario;
        const QString m2 = errorOf([&] { patrol::TrainedPolicy::load(run, QString(), scenario, scenario.observationSize(), false); });
        QVERIFY2(m2.contains(field), qPrintable(m2));
    }
}

void TestCheckpoint::corruptCheckpoint_data()
{
    QTest::addColumn<QString>("kind");
    QTest::newRow("garbage") << QStringLiteral("garbage");
    QTest::newRow("truncated") << QStringLiteral("truncated");
    QTest::newRow("empty") << QStringLiteral("empty");
}

void TestCheckpoint::corruptCheckpoint()
{
    QFETCH(QString, kind);
    const QString run = trainedRun(QStringLiteral("corrupt-") + kind);
    const QString path = patrol::Trainer::checkpointPath(run);
    QFile f(path);
    QVERIFY(f.open(QIODevice::ReadOnly));
    QByteArray bytes = f.readAll();
    f.close();
    if (kind == QLatin1String("garbage"))
        bytes = QByteArray(4096, 'x');
    else if (kind == QLatin1String("truncated"))
        bytes.truncate(bytes.size() / 2);
    else
        bytes.clear();
    QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
    f.write(bytes);
    f.close();
    // Nothing to fall back to (the fallback itself is TestTrainer::damagedCheckpointFallsBack).
    QFile::remove(patrol::RunFolder(run).previousCheckpointPath());
    QFile::remove(patrol::Trainer::bestCheckpointPath(run));
    auto s = patrol::testing::tinySettings(m_cells, run, 2);
    s.resume = true;
    const QString message = errorOf([&] { patrol::Trainer trainer(s); });
    QVERIFY2(message.contains(path), qPrintable(message));
    QVERIFY2(message.contains(QStringLiteral("corrupt")), qPrintable(message));
}

// Loads a real checkpoint, changes its state or weights, and saves it the ordinary way (a valid
// hash): what a diverged run or a buggy writer would leave, as opposed to damage on disk.
void TestCheckpoint::rewrite(const QString &path, const std::function<void(patrol::CheckpointState &, patrol::PolicyModel &)> &change)
{
    auto state = patrol::Checkpoint::readState(path);
    patrol::PolicyModel model(state.learn, state.shape);
    torch::optim::Adam optimizer(model->parameters(), torch::optim::AdamOptions(state.learn.learningRate));
    patrol::Checkpoint::load(path, model, &optimizer);
    change(state, model);
    patrol::Checkpoint::save(path, state, model, optimizer);
}

void TestCheckpoint::damagedCheckpointIsRefused_data()
{
    // Each row evaluated with exit 0 and plausible numbers, resumed as "done", or hung (the FIFO).
    QTest::addColumn<QString>("kind");
    QTest::addColumn<QString>("message");
    QTest::newRow("a flipped byte in the weights") << QStringLiteral("flip") << QStringLiteral("field \"sha256\" is");
    QTest::newRow("NaN weights") << QStringLiteral("nan") << QStringLiteral("holds NaN or Inf: expected finite weights");
    QTest::newRow("Inf weights") << QStringLiteral("inf") << QStringLiteral("holds NaN or Inf: expected finite weights");
    QTest::newRow("1e38-sized weights") << QStringLiteral("huge") << QStringLiteral("holds a weight of magnitude 1e+38: expected at most 1e+06");
    QTest::newRow("iteration 99 of 1") << QStringLiteral("iteration") << QStringLiteral("field \"iteration\" is 99, expected 0 to 1");
    QTest::newRow("env steps -5") << QStringLiteral("negative") << QStringLiteral("field \"env_steps\": expected a whole number >= 0");
    QTest::newRow("a FIFO") << QStringLiteral("fifo") << QStringLiteral("not a regular file");
}

void TestCheckpoint::damagedCheckpointIsRefused()
{
    QFETCH(QString, kind);
    QFETCH(QString, message);
    const QString run = trainedRun(QStringLiteral("damaged-") + kind);
    const QString path = patrol::Trainer::checkpointPath(run);
    if (kind == QLatin1String("flip")) {
        // One byte inside the first weight matrix's data, found by its own bytes in the file.
        const auto state = patrol::Checkpoint::readState(path);
        patrol::PolicyModel model(state.learn, state.shape);
        patrol::Checkpoint::load(path, model, nullptr);
        const torch::Tensor weight = model->named_parameters().front().value().contiguous();
        QVERIFY(weight.numel() >= 16);
        const QByteArray needle(reinterpret_cast<const char *>(weight.data_ptr<float>()), 64);
        QFile f(path);
        QVERIFY(f.open(QIODevice::ReadOnly));
        QByteArray bytes = f.readAll();
        f.close();
        const qsizetype at = bytes.indexOf(needle);
        QVERIFY(at > 0);
        bytes[at + 10] = char(bytes[at + 10] ^ 0x10);
        QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
        QCOMPARE(f.write(bytes), bytes.size());
        f.close();
    } else if (kind == QLatin1String("nan") || kind == QLatin1String("inf") || kind == QLatin1String("huge")) {
        const float value = kind == QLatin1String("nan") ? std::numeric_limits<float>::quiet_NaN()
            : kind == QLatin1String("inf")                ? std::numeric_limits<float>::infinity()
                                                          : 1e38f;
        rewrite(path, [&](patrol::CheckpointState &, patrol::PolicyModel &model) {
            torch::NoGradGuard noGrad;
            model->named_parameters().front().value().view(-1)[3].fill_(value);
        });
    } else if (kind == QLatin1String("iteration")) {
        rewrite(path, [](patrol::CheckpointState &state, patrol::PolicyModel &) {
            state.iteration = 99;
            state.envSteps = 99LL * state.learn.episodesPerIteration * state.scenario.steps;
        });
    } else if (kind == QLatin1String("negative")) {
        rewrite(path, [](patrol::CheckpointState &state, patrol::PolicyModel &) { state.envSteps = -5; });
    } else {
        QVERIFY(QFile::remove(path));
        QCOMPARE(::mkfifo(QFile::encodeName(path).constData(), 0600), 0);
    }

    // The evaluate path (TrainedPolicy) and the resume path (Trainer) both refuse, naming the
    // file. A reader that opens the FIFO would block: give it 20 s, then unblock it with a writer.
    const patrol::ScenarioConfig scenario = patrol::testing::tinySettings(m_cells, run, 1).scenario;
    const int observationSize = patrol::PatrolGraph(patrol::CellTable::readJsonl(m_cells)).observationSize(scenario);
    auto evaluating = std::async(std::launch::async, [&] {
        return errorOf([&] { patrol::TrainedPolicy::load(run, QString(), scenario, observationSize, false); });
    });
    if (evaluating.wait_for(std::chrono::seconds(20)) != std::future_status::ready) {
        // Feed the blocked reader garbage and an end of file until it gives up (it may reopen).
        for (int k = 0; k < 600 && evaluating.wait_for(std::chrono::milliseconds(100)) != std::future_status::ready; ++k) {
            const int fd = ::open(QFile::encodeName(path).constData(), O_WRONLY | O_NONBLOCK);
            if (fd >= 0) {
                const QByteArray garbage(4096, 'x');
                [[maybe_unused]] const auto written = ::write(fd, garbage.constData(), size_t(garbage.size()));
                ::close(fd);
            }
        }
        if (evaluating.wait_for(std::chrono::seconds(1)) == std::future_status::ready)
            QFAIL("loading the checkpoint blocked on the FIFO");
        qFatal("loading the checkpoint blocked on the FIFO and could not be unblocked");
    }
    const QString evaluateError = evaluating.get();
    QVERIFY2(evaluateError.contains(path) && evaluateError.contains(message), qPrintable(evaluateError));

    // Nothing to fall back to (the fallback itself is TestTrainer::damagedCheckpointFallsBack).
    QFile::remove(patrol::RunFolder(run).previousCheckpointPath());
    QFile::remove(patrol::Trainer::bestCheckpointPath(run));
    auto s = patrol::testing::tinySettings(m_cells, run, 2);
    s.resume = true;
    const QString resumeError = errorOf([&] { patrol::Trainer trainer(s); });
    QVERIFY2(resumeError.contains(path) && resumeError.contains(message), qPrintable(resumeError));
}

void TestCheckpoint::versionOneCheckpointStillLoads()
{
    // A checkpoint of the first format (nested archives, no hash) made from a real run's weights,
    // as the earlier writer laid it out: it loads, bit for bit, with a notice.
    const QString run = trainedRun(QStringLiteral("version-one"));
    const QString path = patrol::Trainer::checkpointPath(run);
    auto state = patrol::Checkpoint::readState(path);
    QVERIFY(state.notice.isEmpty());
    patrol::PolicyModel trained(state.learn, state.shape);
    torch::optim::Adam optimizer(trained->parameters(), torch::optim::AdamOptions(state.learn.learningRate));
    patrol::Checkpoint::load(path, trained, &optimizer);
    {
        torch::serialize::OutputArchive archive, modelArchive, optimArchive;
        trained->save(modelArchive);
        archive.write("model", modelArchive);
        optimizer.save(optimArchive);
        archive.write("optimizer", optimArchive);
        QJsonObject meta = state.toJson();
        meta[QStringLiteral("format_version")] = 1;
        const QByteArray json = QJsonDocument(meta).toJson(QJsonDocument::Compact);
        auto metaTensor = torch::empty({json.size()}, torch::kUInt8);
        std::memcpy(metaTensor.data_ptr<uint8_t>(), json.constData(), size_t(json.size()));
        archive.write("meta", metaTensor);
        archive.save_to(path.toStdString());
    }
    patrol::PolicyModel loaded(state.learn, state.shape);
    const auto old = patrol::Checkpoint::load(path, loaded, nullptr);
    QVERIFY2(old.notice.contains(path) && old.notice.contains(QStringLiteral("without the integrity check")), qPrintable(old.notice));
    QCOMPARE(old.iteration, 1);
    const auto a = trained->named_parameters();
    for (const auto &p : loaded->named_parameters())
        QVERIFY(torch::equal(p.value(), a[p.key()]));
}

void TestCheckpoint::unwritableRunFolder()
{
    // A run folder below a regular file cannot be created (works as root too).
    const QString file = m_dir.filePath(QStringLiteral("plain-file"));
    QFile f(file);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("x");
    f.close();
    auto s = patrol::testing::tinySettings(m_cells, file + QStringLiteral("/run"), 1);
    const QString message = errorOf([&] { patrol::Trainer trainer(s); });
    QVERIFY2(message.contains(QStringLiteral("--out")) && message.contains(QStringLiteral("writable")), qPrintable(message));
    // Writing a checkpoint there fails cleanly as well.
    const QString m2 = errorOf([&] { patrol::Checkpoint::writeAtomically(file + QStringLiteral("/run/checkpoint.pt"), "bytes"); });
    QVERIFY2(m2.contains(QStringLiteral("cannot write")), qPrintable(m2));
}

void TestCheckpoint::existingRunNeedsResume()
{
    const QString run = trainedRun(QStringLiteral("existing"));
    auto s = patrol::testing::tinySettings(m_cells, run, 1);
    const QString message = errorOf([&] { patrol::Trainer trainer(s); });
    QVERIFY2(message.contains(QStringLiteral("resume it")), qPrintable(message)); // the CLI and the studio word it alike
    auto r = s;
    r.resume = true;
    r.runDir = m_dir.filePath(QStringLiteral("nothing-here"));
    QVERIFY(errorOf([&] { patrol::Trainer trainer(r); }).contains(QStringLiteral("no checkpoint.pt")));
}

QTEST_GUILESS_MAIN(TestCheckpoint)
#include "TestCheckpoint.moc"
