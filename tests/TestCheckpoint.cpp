// Checkpoints: round trip, validation against the scenario, corrupt files, unwritable run folders.

#include "TestLearnFixtures.h"

#include "PatrolError.h"
#include "env/PatrolGraph.h"
#include "learn/Checkpoint.h"
#include "learn/PolicyModel.h"
#include "learn/TrainedPolicy.h"
#include "learn/Trainer.h"

#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <torch/torch.h>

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
    void unwritableRunFolder();
    void existingRunNeedsResume();

private:
    QString trainedRun(const QString &name);
    static QString errorOf(const std::function<void()> &f);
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
    const QString run = trainedRun(QStringLiteral("roundtrip"));
    const QString path = patrol::Trainer::checkpointPath(run);
    const auto state = patrol::Checkpoint::readState(path);
    QCOMPARE(state.iteration, 1);
    QCOMPARE(state.envSteps, 32LL * 50);
    QCOMPARE(state.scenario.agents, 3);
    QCOMPARE(state.learn, patrol::testing::tinyLearnConfig(1));
    QCOMPARE(state.shape.observationSize, 3 + 2 * 9);
    QVERIFY(!state.shuffleRngState.isEmpty());
    QVERIFY(!QFile::exists(path + QStringLiteral(".tmp")));

    // Weights come back bit for bit.
    patrol::PolicyModel a(state.learn, state.shape);
    patrol::PolicyModel b(state.learn, state.shape);
    patrol::Checkpoint::load(path, a, nullptr);
    patrol::Checkpoint::load(path, b, nullptr);
    const auto pa = a->named_parameters();
    const auto pb = b->named_parameters();
    QCOMPARE(pa.size(), pb.size());
    for (const auto &p : pa)
        QVERIFY(torch::equal(p.value(), pb[p.key()]));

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
    auto s = patrol::testing::tinySettings(m_cells, run, 2);
    s.resume = true;
    const QString message = errorOf([&] { patrol::Trainer trainer(s); });
    QVERIFY2(message.contains(path), qPrintable(message));
    QVERIFY2(message.contains(QStringLiteral("corrupt")), qPrintable(message));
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
    QVERIFY2(message.contains(QStringLiteral("--resume")), qPrintable(message));
    auto r = s;
    r.resume = true;
    r.runDir = m_dir.filePath(QStringLiteral("nothing-here"));
    QVERIFY(errorOf([&] { patrol::Trainer trainer(r); }).contains(QStringLiteral("no checkpoint.pt")));
}

QTEST_GUILESS_MAIN(TestCheckpoint)
#include "TestCheckpoint.moc"
