// A sweep through a real single-node Slurm cluster (tests/SlurmCluster.h): Debian's slurmctld,
// slurmd and munge started by the test. It shows that submit.sh runs the array and the merge, that
// the merged table equals `patrol sweep run` on this machine, that a task signalled mid-run
// requeues and resumes to the metrics of an uninterrupted run, that --only-missing submits nothing
// once all is done, and that %K holds (squeue never shows more than K running tasks).

#include "GridCli.h"
#include "SlurmCluster.h"
#include "TestPaths.h"
#include "TestTiming.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

#include <memory>

using patrol::test::runPatrol;
using patrol::test::SlurmCluster;
using patrol::testing::scaledMs;

class TestSlurmSweep : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void initTestCase();
    void cleanupTestCase();
    void arraySweepEqualsLocalRunWithThrottle();
    void onlyMissingSubmitsNothingWhenDone();
    void signalledTaskRequeuesAndResumes();

private:
    QString writeSpec(const QString &name, const QString &cross, int envSteps, int evalEvery);
    QStringList submit(const QString &sweepDir);
    // Polls squeue until no job is left; returns the largest number of running array tasks seen
    // and whether a task ever waited for the array's task limit.
    std::pair<int, bool> waitForQueueEmpty(int timeoutMs);
    static QJsonObject readJson(const QString &path);
    static QStringList metricsLines(const QString &runDir);

    std::unique_ptr<SlurmCluster> m_cluster;
    QTemporaryDir m_dir;
    QString m_cells;
};

void TestSlurmSweep::initTestCase()
{
    const QStringList missing = SlurmCluster::missingPrograms();
    if (!missing.isEmpty())
        QSKIP(qPrintable(QStringLiteral("not installed: %1 (scripts/packages.txt: slurmctld slurmd slurm-client munge)").arg(missing.join(QStringLiteral(", ")))));
    QVERIFY(m_dir.isValid());
    m_cells = TestPaths::testData(u"/mesa-reference/cells.jsonl");
    QVERIFY(QFile::exists(m_cells));
    m_cluster = std::make_unique<SlurmCluster>();
    const QString why = m_cluster->start();
    QVERIFY2(why.isEmpty(), qPrintable(why));
}

void TestSlurmSweep::cleanupTestCase()
{
    m_cluster.reset(); // cancels the jobs and stops the daemons, also after a failure
}

QString TestSlurmSweep::writeSpec(const QString &name, const QString &cross, int envSteps, int evalEvery)
{
    const QString path = m_dir.filePath(name + QStringLiteral(".json"));
    const QString text = QStringLiteral(R"({"cells": "%1", "cross": %2,
        "fixed": {"preset": "lean", "agents": 5, "los": 3, "init": "best", "env_steps": %3, "episodes": 50, "eval_every": %4},
        "evaluate": {"episodes": 20, "seed": 5000}})")
                             .arg(m_cells, cross, QString::number(envSteps), QString::number(evalEvery));
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly) || f.write(text.toUtf8()) < 0)
        return QString();
    return path;
}

QStringList TestSlurmSweep::submit(const QString &sweepDir)
{
    const auto r = m_cluster->run(QStringLiteral("bash"), {QDir(sweepDir).filePath(QStringLiteral("submit.sh"))});
    if (r.exitCode != 0)
        return {QStringLiteral("submit.sh failed: ") + r.err};
    return r.out.split(QLatin1Char('\n'), Qt::SkipEmptyParts);
}

std::pair<int, bool> TestSlurmSweep::waitForQueueEmpty(int timeoutMs)
{
    int maxRunning = 0;
    bool throttled = false;
    QElapsedTimer timer;
    timer.start();
    while (timer.elapsed() < timeoutMs) {
        const auto q = m_cluster->run(QStringLiteral("squeue"), {QStringLiteral("-h"), QStringLiteral("-r"), QStringLiteral("-o"), QStringLiteral("%j|%T|%r")});
        const QStringList lines = q.out.split(QLatin1Char('\n'), Qt::SkipEmptyParts);
        if (q.exitCode == 0 && lines.isEmpty())
            return {maxRunning, throttled};
        int running = 0;
        for (const QString &line : lines) {
            const QStringList f = line.split(QLatin1Char('|'));
            if (f.value(0) == QLatin1String("patrol-sweep") && f.value(1) == QLatin1String("RUNNING"))
                ++running;
            if (f.value(2) == QLatin1String("JobArrayTaskLimit"))
                throttled = true;
        }
        maxRunning = std::max(maxRunning, running);
        QTest::qWait(300);
    }
    return {-1, throttled};
}

QJsonObject TestSlurmSweep::readJson(const QString &path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    return QJsonDocument::fromJson(f.readAll()).object();
}

QStringList TestSlurmSweep::metricsLines(const QString &runDir)
{
    QFile f(QDir(runDir).filePath(QStringLiteral("metrics.jsonl")));
    if (!f.open(QIODevice::ReadOnly))
        return {};
    return QString::fromUtf8(f.readAll()).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
}

void TestSlurmSweep::arraySweepEqualsLocalRunWithThrottle()
{
    const QString spec = writeSpec(QStringLiteral("two-by-two"), QStringLiteral(R"({"algo": ["vdppo", "ippo"], "seed": [101, 102]})"), 10000, 2);
    QVERIFY(!spec.isEmpty());
    const QString onSlurm = m_dir.filePath(QStringLiteral("slurm-sweep"));
    const QString here = m_dir.filePath(QStringLiteral("local-sweep"));
    for (const QString &dir : {onSlurm, here}) {
        const auto plan = runPatrol({QStringLiteral("sweep"), QStringLiteral("plan"), spec, QStringLiteral("-o"), dir});
        QVERIFY2(plan.exitCode == 0, qPrintable(plan.err));
    }
    // The same manifest on this machine, two at a time, meanwhile.
    QProcess local;
    local.start(TestPaths::binaryDir(u"/patrol"), {QStringLiteral("sweep"), QStringLiteral("run"), here, QStringLiteral("--jobs"), QStringLiteral("2")});
    QVERIFY(local.waitForStarted());
    // K = 1 on a node with 2 CPUs and tasks of 1 CPU: without the throttle two would run at once.
    const auto emit = m_cluster->run(TestPaths::binaryDir(u"/patrol"), {QStringLiteral("sweep"), QStringLiteral("emit-slurm"), onSlurm, QStringLiteral("--max-parallel"),
                                 QStringLiteral("1"), QStringLiteral("--cpus-per-task"), QStringLiteral("1"), QStringLiteral("--time"),
                                 QStringLiteral("00:10:00")});
    QVERIFY2(emit.exitCode == 0, qPrintable(emit.err));
    QVERIFY2(emit.out.contains(QLatin1String("4 task(s) in 1 array(s) (MaxArraySize 1001)")), qPrintable(emit.out));
    QFile array(QDir(onSlurm).filePath(QStringLiteral("array.sbatch")));
    QVERIFY(array.open(QIODevice::ReadOnly));
    const QString script = QString::fromUtf8(array.readAll());
    for (const char *line : {"#SBATCH --array=0-3%1", "#SBATCH --signal=B:USR1@120", "#SBATCH --requeue", "/logs/%A_%a.out"})
        QVERIFY2(script.contains(QLatin1String(line)), line);

    const QStringList submitted = submit(onSlurm);
    QVERIFY2(submitted.size() == 2 && submitted[0].startsWith(QLatin1String("array job ")) && submitted[1].startsWith(QLatin1String("merge job ")),
             qPrintable(submitted.join(QLatin1Char('\n'))));
    const auto [maxRunning, throttled] = waitForQueueEmpty(scaledMs(300000));
    QVERIFY2(maxRunning >= 0, "the sweep did not finish within 5 minutes");
    QCOMPARE(maxRunning, 1);
    QVERIFY2(throttled, "no task ever waited for the array's task limit (JobArrayTaskLimit)");
    const QJsonObject merged = readJson(QDir(onSlurm).filePath(QStringLiteral("merged.json")));
    QVERIFY2(!merged.isEmpty(), "the merge job wrote no merged.json");
    QVERIFY(!QDir(onSlurm + QStringLiteral("/logs")).entryList({QStringLiteral("merge_*.out")}, QDir::Files).isEmpty());
    QCOMPARE(merged.value(QStringLiteral("missing")).toArray().size(), 0);
    QCOMPARE(merged.value(QStringLiteral("rows")).toArray().size(), 2); // vdppo and ippo, two seeds each

    QVERIFY(local.state() == QProcess::NotRunning || local.waitForFinished(scaledMs(300000)));
    QVERIFY2(local.exitStatus() == QProcess::NormalExit && local.exitCode() == 0, local.readAll().constData());
    const auto mergeHere = runPatrol({QStringLiteral("sweep"), QStringLiteral("merge"), here});
    QVERIFY2(mergeHere.exitCode == 0, qPrintable(mergeHere.err));
    const QJsonObject mergedHere = readJson(QDir(here).filePath(QStringLiteral("merged.json")));
    QCOMPARE(mergedHere.value(QStringLiteral("rows")), merged.value(QStringLiteral("rows")));
    const QJsonArray runsSlurm = merged.value(QStringLiteral("runs")).toArray(), runsHere = mergedHere.value(QStringLiteral("runs")).toArray();
    QCOMPARE(runsSlurm.size(), 4);
    for (qsizetype i = 0; i < runsSlurm.size(); ++i)
        QCOMPARE(runsSlurm[i].toObject().value(QStringLiteral("W")), runsHere[i].toObject().value(QStringLiteral("W")));
    for (int i = 0; i < 4; ++i) {
        const QString name = QStringLiteral("/runs/%1").arg(i, 4, 10, QLatin1Char('0'));
        QVERIFY(QFile::exists(onSlurm + name + QStringLiteral("/DONE")));
        QCOMPARE(metricsLines(onSlurm + name), metricsLines(here + name));
    }
}

void TestSlurmSweep::onlyMissingSubmitsNothingWhenDone()
{
    const QString onSlurm = m_dir.filePath(QStringLiteral("slurm-sweep"));
    QVERIFY2(QFile::exists(onSlurm + QStringLiteral("/merged.json")), "needs the sweep of arraySweepEqualsLocalRunWithThrottle");
    const auto emit = m_cluster->run(TestPaths::binaryDir(u"/patrol"), {QStringLiteral("sweep"), QStringLiteral("emit-slurm"), onSlurm, QStringLiteral("--only-missing")});
    QVERIFY2(emit.exitCode == 0, qPrintable(emit.err));
    QVERIFY2(emit.out.contains(QLatin1String("0 task(s) in 0 array(s)")), qPrintable(emit.out));
    const QStringList submitted = submit(onSlurm);
    QCOMPARE(submitted, QStringList{QStringLiteral("nothing to submit: every run of the sweep is done or running")});
    const auto q = m_cluster->run(QStringLiteral("squeue"), {QStringLiteral("-h")});
    QCOMPARE(q.exitCode, 0);
    QCOMPARE(q.out.trimmed(), QString());
}

void TestSlurmSweep::signalledTaskRequeuesAndResumes()
{
    // One run of 24 iterations (2,500 env steps each), signalled after its third.
    const QString spec = writeSpec(QStringLiteral("one"), QStringLiteral(R"({"algo": ["vdppo"], "seed": [7]})"), 60000, 6);
    const QString onSlurm = m_dir.filePath(QStringLiteral("signal-sweep"));
    const QString here = m_dir.filePath(QStringLiteral("signal-local"));
    for (const QString &dir : {onSlurm, here}) {
        const auto plan = runPatrol({QStringLiteral("sweep"), QStringLiteral("plan"), spec, QStringLiteral("-o"), dir});
        QVERIFY2(plan.exitCode == 0, qPrintable(plan.err));
    }
    QProcess local; // the uninterrupted run, meanwhile
    local.start(TestPaths::binaryDir(u"/patrol"), {QStringLiteral("sweep"), QStringLiteral("run"), here, QStringLiteral("--jobs"), QStringLiteral("2")});
    QVERIFY(local.waitForStarted());
    const auto emit = m_cluster->run(TestPaths::binaryDir(u"/patrol"), {QStringLiteral("sweep"), QStringLiteral("emit-slurm"), onSlurm, QStringLiteral("--cpus-per-task"), QStringLiteral("1")});
    QVERIFY2(emit.exitCode == 0, qPrintable(emit.err));
    const QStringList submitted = submit(onSlurm);
    QVERIFY2(submitted.size() == 2, qPrintable(submitted.join(QLatin1Char('\n'))));
    const QString arrayJob = submitted[0].section(QLatin1Char(' '), 2, 2).remove(QLatin1Char(':'));
    const QString task = arrayJob + QStringLiteral("_0");
    const QString runDir = onSlurm + QStringLiteral("/runs/0000");
    const auto iterations = [&] {
        int n = 0;
        for (const QString &line : metricsLines(runDir))
            n += line.contains(QLatin1String("\"type\":\"iteration\"")) ? 1 : 0;
        return n;
    };
    QVERIFY2(QTest::qWaitFor([&] { return iterations() >= 3; }, scaledMs(120000)), "the task did not reach its third iteration");
    const auto signal = m_cluster->run(QStringLiteral("scancel"), {QStringLiteral("--signal=USR1"), QStringLiteral("--batch"), task});
    QVERIFY2(signal.exitCode == 0, qPrintable(signal.err));
    // The task checkpoints, exits 75 and requeues itself. Slurm keeps it pending until the
    // credential of its first launch has expired (cred_expire + 1 s): starting it sooner (the
    // test once did, with StartTime=now) can have slurmd take the new launch for the old one.
    QString state;
    QVERIFY2(QTest::qWaitFor(
                 [&] {
                     state = m_cluster->run(QStringLiteral("squeue"), {QStringLiteral("-h"), QStringLiteral("-j"), task, QStringLiteral("-o"), QStringLiteral("%T|%r")})
                                 .out.trimmed();
                     return state.startsWith(QLatin1String("PENDING"));
                 },
                 scaledMs(60000)),
             qPrintable(QStringLiteral("not requeued: squeue says \"%1\"").arg(state)));
    const int checkpointed = iterations();
    QVERIFY2(checkpointed >= 3 && checkpointed < 24, qPrintable(QString::number(checkpointed)));
    QVERIFY2(waitForQueueEmpty(scaledMs(240000)).first >= 0, "the requeued task and the merge did not finish within 4 minutes");

    // What the task and Slurm said, for any failure below.
    QFile log(QStringLiteral("%1/logs/%2_0.out").arg(onSlurm, arrayJob));
    QVERIFY2(log.open(QIODevice::ReadOnly), qPrintable(log.fileName()));
    const QString text = QString::fromUtf8(log.readAll());
    QFile statusFile(runDir + QStringLiteral("/status.json"));
    const QString statusText = statusFile.open(QIODevice::ReadOnly) ? QString::fromUtf8(statusFile.readAll()) : QStringLiteral("(no status.json)");
    const QString seen = QStringLiteral("task log:\n%1\nstatus.json: %2\nslurmctld log:\n%3\nslurmd log:\n%4")
                             .arg(text, statusText, m_cluster->logTail(QStringLiteral("slurmctld")), m_cluster->logTail(QStringLiteral("slurmd")));
    QVERIFY2(QFile::exists(runDir + QStringLiteral("/DONE")), qPrintable(seen));
    const QJsonObject status = readJson(runDir + QStringLiteral("/status.json"));
    QCOMPARE(status.value(QStringLiteral("status")).toString(), QStringLiteral("finished"));
    QCOMPARE(status.value(QStringLiteral("segments")).toArray().size(), 2); // the first session and the resumed one
    QVERIFY2(text.contains(QLatin1String("checkpointed, requeueing")), qPrintable(text));
    QVERIFY2(text.contains(QStringLiteral("resumed at iteration")), qPrintable(text));
    QVERIFY2(text.contains(QLatin1String("restart 1")), qPrintable(text));

    QVERIFY(local.state() == QProcess::NotRunning || local.waitForFinished(scaledMs(300000)));
    QVERIFY2(local.exitStatus() == QProcess::NormalExit && local.exitCode() == 0, local.readAll().constData());
    const QStringList resumed = metricsLines(runDir), uninterrupted = metricsLines(here + QStringLiteral("/runs/0000"));
    QVERIFY(resumed.size() > 24);
    QCOMPARE(resumed, uninterrupted);
}

QTEST_GUILESS_MAIN(TestSlurmSweep)
#include "TestSlurmSweep.moc"
