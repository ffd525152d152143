// The sweep spec (core/sweep/SweepSpec): every bad spec is one error naming the file and the key;
// the manifest crosses the lists with the seeds fastest and each run's hash is the SHA-256 of its
// configuration (computed here by hand); the Slurm scripts' array lists and MaxArraySize parts; a
// sweep planned from a Training panel's settings trains those settings with each seed.

#include "PatrolError.h"
#include "TestPaths.h"
#include "learn/Trainer.h"
#include "learn/TrainerArguments.h"
#include "sweep/SlurmScripts.h"
#include "sweep/SweepFolder.h"
#include "sweep/SweepSpec.h"

#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

using namespace patrol;

class TestSweepSpec : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void initTestCase();
    void badSpecIsOneClearError_data();
    void badSpecIsOneClearError();
    void manifestCrossesWithSeedsFastest();
    void hashIsTheConfigurationsSha256();
    void replanKeepsHashesAndDoneRuns();
    void arrayListsAndParts_data();
    void arrayListsAndParts();
    void emittedScriptsSplitByMaxArraySize();
    void specFromTrainerSettings_data();
    void specFromTrainerSettings();

private:
    QString writeSpec(const QString &name, const QByteArray &text);
    QTemporaryDir m_dir;
    QString m_cells;
};

void TestSweepSpec::initTestCase()
{
    QVERIFY(m_dir.isValid());
    m_cells = m_dir.filePath(QStringLiteral("mesa-cells.jsonl"));
    QVERIFY(QFile::copy(TestPaths::testData(u"/mesa-reference/cells.jsonl"), m_cells));
}

QString TestSweepSpec::writeSpec(const QString &name, const QByteArray &text)
{
    const QString path = m_dir.filePath(name);
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly) || f.write(text) != text.size())
        return QString();
    return path;
}

void TestSweepSpec::badSpecIsOneClearError_data()
{
    QTest::addColumn<QByteArray>("spec");
    QTest::addColumn<QString>("error"); // after "<file>: "
    QTest::newRow("not JSON") << QByteArray("{\"cells\": ") << QStringLiteral("not JSON");
    QTest::newRow("not an object") << QByteArray("[1]") << QStringLiteral("expected a JSON object with \"cells\" and \"cross\"");
    QTest::newRow("unknown top key") << QByteArray(R"({"cells": "mesa-cells.jsonl", "crosss": {}})")
                                     << QStringLiteral("unknown key \"crosss\" (expected cells, cross, fixed, set, evaluate)");
    QTest::newRow("no cells") << QByteArray(R"({"cross": {"seed": [1]}})") << QStringLiteral("\"cells\": expected the path of a cells.jsonl file");
    QTest::newRow("missing cells file") << QByteArray(R"({"cells": "nowhere.jsonl"})") << QStringLiteral("\"cells\": no such file");
    QTest::newRow("unknown cross key") << QByteArray(R"({"cells": "mesa-cells.jsonl", "cross": {"sead": [1, 2]}})")
                                       << QStringLiteral("\"cross\": unknown key \"sead\" (expected one of algo, preset,");
    QTest::newRow("empty list") << QByteArray(R"({"cells": "mesa-cells.jsonl", "cross": {"seed": []}})")
                                << QStringLiteral("\"cross\".seed: the list is empty");
    QTest::newRow("cross not a list") << QByteArray(R"({"cells": "mesa-cells.jsonl", "cross": {"seed": 3}})")
                                      << QStringLiteral("\"cross\".seed: expected a list of values");
    QTest::newRow("repeated value") << QByteArray(R"({"cells": "mesa-cells.jsonl", "cross": {"algo": ["ippo", "ippo"]}})")
                                    << QStringLiteral("\"cross\".algo: the value ippo is listed twice");
    QTest::newRow("bad algo") << QByteArray(R"({"cells": "mesa-cells.jsonl", "cross": {"algo": ["vdppo", "dqn"]}})")
                              << QStringLiteral("\"cross\".algo: --algo");
    QTest::newRow("bad agents") << QByteArray(R"({"cells": "mesa-cells.jsonl", "fixed": {"agents": 0}})")
                                << QStringLiteral("\"fixed\".agents: --agents: expected an integer >= 1, got \"0\"");
    QTest::newRow("fixed and cross") << QByteArray(R"({"cells": "mesa-cells.jsonl", "cross": {"seed": [1]}, "fixed": {"seed": 2}})")
                                     << QStringLiteral("\"fixed\".seed: the key is also in \"cross\"");
    QTest::newRow("unknown set key") << QByteArray(R"({"cells": "mesa-cells.jsonl", "set": {"entropy_coef": 0.01}})")
                                     << QStringLiteral("\"set\".entropy_coef: --set entropy_coef=0.01: unknown learn-config key");
    QTest::newRow("bad evaluate") << QByteArray(R"({"cells": "mesa-cells.jsonl", "evaluate": {"episodes": 0}})")
                                  << QStringLiteral("\"evaluate\".episodes: expected a whole number >= 1");
    QTest::newRow("unknown evaluate key") << QByteArray(R"({"cells": "mesa-cells.jsonl", "evaluate": {"seeds": 3}})")
                                          << QStringLiteral("\"evaluate\": unknown key \"seeds\"");
}

void TestSweepSpec::badSpecIsOneClearError()
{
    QFETCH(QByteArray, spec);
    QFETCH(QString, error);
    const QString path = writeSpec(QStringLiteral("bad.json"), spec);
    QVERIFY(!path.isEmpty());
    try {
        SweepSpec::read(path);
        QFAIL("no error");
    } catch (const PatrolError &e) {
        QVERIFY2(e.message().startsWith(path + QStringLiteral(": ") + error), qPrintable(e.message()));
        QVERIFY(!e.message().contains(QLatin1Char('\n')));
    }
}

void TestSweepSpec::manifestCrossesWithSeedsFastest()
{
    const QString spec = writeSpec(QStringLiteral("cross.json"), R"({"cells": "mesa-cells.jsonl",
        "cross": {"seed": [101, 102], "algo": ["vdppo", "ippo"], "los": [1, 3]},
        "fixed": {"preset": "lean", "env_steps": 20000}})");
    const SweepFolder sweep = SweepFolder::plan(SweepSpec::read(spec), m_dir.filePath(QStringLiteral("cross")));
    QCOMPARE(sweep.entries().size(), size_t(8));
    QFile manifest(sweep.manifestPath());
    QVERIFY(manifest.open(QIODevice::ReadOnly));
    const QStringList lines = QString::fromUtf8(manifest.readAll()).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    QCOMPARE(lines.size(), 9);
    QCOMPARE(lines[0], QStringLiteral("index\tconfig_hash\talgo\tpreset\tlos\tenv_steps\tseed"));
    // algo, then los, then seed (fastest): the order of patrol train's flags.
    const QStringList expected{QStringLiteral("vdppo\tlean\t1\t20000\t101"), QStringLiteral("vdppo\tlean\t1\t20000\t102"),
                               QStringLiteral("vdppo\tlean\t3\t20000\t101"), QStringLiteral("vdppo\tlean\t3\t20000\t102"),
                               QStringLiteral("ippo\tlean\t1\t20000\t101"),  QStringLiteral("ippo\tlean\t1\t20000\t102"),
                               QStringLiteral("ippo\tlean\t3\t20000\t101"),  QStringLiteral("ippo\tlean\t3\t20000\t102")};
    for (int i = 0; i < 8; ++i) {
        const QStringList cells = lines[i + 1].split(QLatin1Char('\t'));
        QCOMPARE(cells[0], QString::number(i));
        QCOMPARE(cells[1], sweep.entry(i).configHash);
        QCOMPARE(cells.mid(2).join(QLatin1Char('\t')), expected[i]);
    }
    QCOMPARE(sweep.entry(5).trainArguments({}),
             (QStringList{QStringLiteral("--algo"), QStringLiteral("ippo"), QStringLiteral("--env-steps"), QStringLiteral("20000"),
                          QStringLiteral("--los"), QStringLiteral("1"), QStringLiteral("--preset"), QStringLiteral("lean"),
                          QStringLiteral("--seed"), QStringLiteral("102")}));
    QCOMPARE(sweep.spec().varyingKeys(), (QStringList{QStringLiteral("algo"), QStringLiteral("los"), QStringLiteral("seed")}));
    QFile json(sweep.sweepJsonPath());
    QVERIFY(json.open(QIODevice::ReadOnly));
    const QByteArray sweepJson = json.readAll();
    QVERIFY(sweepJson.contains("\"cells_sha256\": \"" + Trainer::cellsSha256(m_cells).toLatin1() + "\""));
    QVERIFY(sweepJson.contains("\"version\": \"" PATROL_VERSION "\""));
}

void TestSweepSpec::hashIsTheConfigurationsSha256()
{
    const QString spec = writeSpec(QStringLiteral("hash.json"), R"({"cells": "mesa-cells.jsonl", "cross": {"seed": [7]},
        "fixed": {"algo": "ippo", "nu": -25.5}, "set": {"entropy_coeff": 0.01}})");
    const SweepFolder sweep = SweepFolder::plan(SweepSpec::read(spec), m_dir.filePath(QStringLiteral("hash")));
    // SHA-256 of the compact JSON, keys sorted, written out here by hand.
    const QByteArray canonical = "{\"cells_sha256\":\"" + Trainer::cellsSha256(m_cells).toLatin1()
                                 + "\",\"parameters\":{\"algo\":\"ippo\",\"nu\":-25.5,\"seed\":7},\"set\":{\"entropy_coeff\":0.01}}";
    const QString expected = QString::fromLatin1(QCryptographicHash::hash(canonical, QCryptographicHash::Sha256).toHex().left(16));
    QCOMPARE(sweep.entry(0).configHash, expected);
    // Another "set" value is another configuration.
    const QString other = writeSpec(QStringLiteral("hash2.json"), R"({"cells": "mesa-cells.jsonl", "cross": {"seed": [7]},
        "fixed": {"algo": "ippo", "nu": -25.5}, "set": {"entropy_coeff": 0.02}})");
    QVERIFY(SweepSpec::read(other).entries(Trainer::cellsSha256(m_cells))[0].configHash != expected);
}

void TestSweepSpec::replanKeepsHashesAndDoneRuns()
{
    const QString spec = writeSpec(QStringLiteral("replan.json"), R"({"cells": "mesa-cells.jsonl", "cross": {"seed": [1, 2]}})");
    const QString dir = m_dir.filePath(QStringLiteral("replan"));
    const SweepFolder first = SweepFolder::plan(SweepSpec::read(spec), dir);
    QCOMPARE(toString(first.status(1).state), toString(SweepRunState::Missing));
    first.writeEntry(1);
    first.writeDone(1, {});
    QCOMPARE(toString(first.status(1).state), toString(SweepRunState::Done));
    const SweepFolder again = SweepFolder::plan(SweepSpec::read(spec), dir);
    QCOMPARE(again.entry(1).configHash, first.entry(1).configHash);
    QVERIFY(again.isDone(1));
    QVERIFY(!again.isDone(0));
    // A DONE marker of another configuration does not count.
    const QString changed = writeSpec(QStringLiteral("replan.json"), R"({"cells": "mesa-cells.jsonl", "cross": {"seed": [1, 2]}, "fixed": {"los": 2}})");
    const SweepFolder replanned = SweepFolder::plan(SweepSpec::read(changed), dir);
    QVERIFY(!replanned.isDone(1));
    QCOMPARE(toString(replanned.status(1).state), toString(SweepRunState::Missing));
}

void TestSweepSpec::arrayListsAndParts_data()
{
    QTest::addColumn<QList<int>>("indices");
    QTest::addColumn<int>("offset");
    QTest::addColumn<QString>("list");
    QTest::newRow("one range") << QList<int>{0, 1, 2, 3} << 0 << QStringLiteral("0-3");
    QTest::newRow("gaps") << QList<int>{0, 1, 2, 5, 7, 8} << 0 << QStringLiteral("0-2,5,7-8");
    QTest::newRow("offset") << QList<int>{1000, 1001, 1003} << 1000 << QStringLiteral("0-1,3");
    QTest::newRow("single") << QList<int>{4} << 0 << QStringLiteral("4");
}

void TestSweepSpec::arrayListsAndParts()
{
    QFETCH(QList<int>, indices);
    QFETCH(int, offset);
    QFETCH(QString, list);
    QCOMPARE(SlurmScripts::arrayList(indices, offset), list);
}

void TestSweepSpec::emittedScriptsSplitByMaxArraySize()
{
    const QString spec = writeSpec(QStringLiteral("five.json"), R"({"cells": "mesa-cells.jsonl", "cross": {"seed": [1, 2, 3, 4, 5]}})");
    const SweepFolder sweep = SweepFolder::plan(SweepSpec::read(spec), m_dir.filePath(QStringLiteral("five")));
    sweep.writeEntry(3);
    sweep.writeDone(3, {});
    SlurmOptions o;
    o.maxParallel = 2;
    o.maxArraySize = 2; // task ids 0 and 1 only: runs 0-1, 2-3, 4-5 are three parts
    o.patrolExecutable = TestPaths::binaryDir(u"/TestSweepSpec");
    o.time = QStringLiteral("01:30:00");
    o.extraSbatch << QStringLiteral("--mem=2G");
    SlurmEmitResult all = SlurmScripts::write(sweep, o);
    QCOMPARE(all.indices, (QList<int>{0, 1, 2, 3, 4}));
    QCOMPARE(all.parts, (QList<QList<int>>{{0, 1}, {2, 3}, {4}}));
    o.onlyMissing = true;
    const SlurmEmitResult missing = SlurmScripts::write(sweep, o);
    QCOMPARE(missing.parts, (QList<QList<int>>{{0, 1}, {2}, {4}}));
    QFile submit(QDir(sweep.path()).filePath(QStringLiteral("submit.sh")));
    QVERIFY(submit.open(QIODevice::ReadOnly));
    const QString text = QString::fromUtf8(submit.readAll());
    QVERIFY2(text.contains(QLatin1String("--array=0-1%2 --export=ALL,PATROL_SWEEP_OFFSET=0 ")), qPrintable(text));
    QVERIFY2(text.contains(QLatin1String("--array=0%2 --export=ALL,PATROL_SWEEP_OFFSET=2 ${previous:+--dependency=afterany:$previous}")), qPrintable(text));
    QVERIFY2(text.contains(QLatin1String("--array=0%2 --export=ALL,PATROL_SWEEP_OFFSET=4 ")), qPrintable(text));
    QVERIFY2(text.contains(QLatin1String("sbatch --parsable --dependency=afterany$deps merge.sbatch")), qPrintable(text));
    QFile array(QDir(sweep.path()).filePath(QStringLiteral("array.sbatch")));
    QVERIFY(array.open(QIODevice::ReadOnly));
    const QString script = QString::fromUtf8(array.readAll());
    for (const char *line : {"#SBATCH --array=0-1%2\n", "#SBATCH --signal=B:USR1@120\n", "#SBATCH --requeue\n", "#SBATCH --time=01:30:00\n",
                             "#SBATCH --mem=2G\n", "/logs/%A_%a.out\n", "-eq 75 ]"})
        QVERIFY2(script.contains(QLatin1String(line)), line);
    o.time = QStringLiteral("90 minutes");
    QVERIFY_THROWS_EXCEPTION(PatrolError, SlurmScripts::write(sweep, o));
}

void TestSweepSpec::specFromTrainerSettings_data()
{
    QTest::addColumn<QString>("preset");
    QTest::addColumn<QString>("algo");
    QTest::addColumn<double>("learningRate"); // 0: the preset's
    QTest::addColumn<int>("gruSize");         // -1: the preset's
    QTest::addColumn<QStringList>("setKeys");  // the learn-config keys the flags cannot give
    QTest::newRow("lean as the preset has it") << QStringLiteral("lean") << QStringLiteral("ippo") << 0.0 << -1 << QStringList();
    QTest::newRow("lean, another learning rate")
        << QStringLiteral("lean") << QStringLiteral("vdppo") << 5e-4 << -1 << QStringList{QStringLiteral("learning_rate")};
    QTest::newRow("paper, small GRU") << QStringLiteral("paper") << QStringLiteral("mappo") << 0.0 << 16 << QStringList{QStringLiteral("gru_size")};
}

void TestSweepSpec::specFromTrainerSettings()
{
    QFETCH(QString, preset);
    QFETCH(QString, algo);
    QFETCH(double, learningRate);
    QFETCH(int, gruSize);
    QFETCH(QStringList, setKeys);
    TrainerSettings s;
    s.learn = LearnConfig::fromPreset(preset);
    s.learn.algorithm = learnAlgorithmFromString(algo);
    s.learn.totalEnvSteps = 7000;
    if (learningRate > 0)
        s.learn.learningRate = learningRate;
    if (gruSize >= 0)
        s.learn.gruSize = gruSize;
    s.scenario.agents = 3;
    s.scenario.lineOfSight = 2;
    s.scenario.start = StartMode::Random;
    s.scenario.nu = -30;
    s.scenario.alpha = 40;
    s.scenario.eta = 0.25;
    const SweepSpec spec = SweepSpec::fromTrainerSettings(s, {101, 102, 103}, m_cells, 20, 9);
    QCOMPARE(spec.cross.keys(), QStringList{QStringLiteral("seed")});
    QCOMPARE(spec.set.keys(), setKeys);
    QCOMPARE(spec.evaluateEpisodes, 20);
    QCOMPARE(spec.evaluateSeed, uint64_t(9));
    const std::vector<SweepEntry> entries = spec.entries(Trainer::cellsSha256(m_cells));
    QCOMPARE(entries.size(), size_t(3));
    for (const SweepEntry &e : entries) {
        QStringList args = e.trainArguments(spec.set);
        args << QStringLiteral("--cells") << m_cells;
        const TrainerSettings back = trainerSettingsFromArguments(args, false);
        QCOMPARE(back.seed, static_cast<unsigned long long>(101 + e.index));
        QCOMPARE(back.learn.toJson(), s.learn.toJson());
        QCOMPARE(back.scenario.agents, 3);
        QCOMPARE(back.scenario.lineOfSight, 2);
        QCOMPARE(startModeName(back.scenario.start), QStringLiteral("random"));
        QCOMPARE(back.scenario.nu, -30.0);
        QCOMPARE(back.scenario.alpha, 40.0);
        QCOMPARE(back.scenario.eta, 0.25);
    }
    try {
        SweepSpec::fromTrainerSettings(s, {101, 101}, m_cells);
        QFAIL("a repeated seed was accepted");
    } catch (const PatrolError &e) {
        QVERIFY2(e.message().contains(QStringLiteral("\"cross\".seed: the value 101 is listed twice")), qPrintable(e.message()));
    }
    QVERIFY_THROWS_EXCEPTION(PatrolError, SweepSpec::fromTrainerSettings(s, {}, m_cells));
}

QTEST_GUILESS_MAIN(TestSweepSpec)
#include "TestSweepSpec.moc"
