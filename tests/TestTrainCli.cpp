// `patrol train` and `patrol evaluate --policy RUN_DIR` end to end on the 40-node hotspot grid
// (TestLearnFixtures.h): the run's best checkpoint as the CLI reports it and reads it back.

#include "GridCli.h"
#include "TestLearnFixtures.h"
#include "TestPaths.h"

#include "env/EvaluationRunner.h"
#include "env/PatrolGraph.h"
#include "learn/Checkpoint.h"
#include "learn/RunFolder.h"
#include "learn/RunSummary.h"
#include "learn/TrainedPolicy.h"
#include "learn/Trainer.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QScopeGuard>
#include <QTemporaryDir>
#include <QTest>

#include <csignal>
#include <sys/types.h>

class TestTrainCli : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void initTestCase();
    void trainReportsTheBestCheckpoint();
    void trainWritesItsStatus();
    void resumeKeepsTheRunsBudget();
    void interruptedTrainIsCanceledThenResumed_data();
    void interruptedTrainIsCanceledThenResumed();
    void badInputIsOneLine_data();
    void badInputIsOneLine();
    void evaluateBestReadsBestPt();
    void evaluateBestErrors_data();
    void evaluateBestErrors();
    void secondTrainOnOneFolderFails_data();
    void secondTrainOnOneFolderFails();
    void evaluateChecksTheCells_data();
    void evaluateChecksTheCells();

private:
    QStringList scenarioArgs() const;
    QJsonObject evaluateJson(const QStringList &policyArgs, const QString &name);
    QTemporaryDir m_dir;
    QString m_cells;
    QString m_run;
    QString m_strayCells;  // Mesa and one cell 3,800,000 rows away: a box of 98,800,702 cells
    QString m_farCells;    // Mesa and one cell at row 2,147,483,000
};

QStringList TestTrainCli::scenarioArgs() const
{
    return {QStringLiteral("--cells"), m_cells, QStringLiteral("--agents"), QStringLiteral("3"), QStringLiteral("--los"),
            QStringLiteral("1"), QStringLiteral("--init"), QStringLiteral("random")};
}

void TestTrainCli::initTestCase()
{
    QVERIFY(m_dir.isValid());
    m_cells = m_dir.filePath(QStringLiteral("cells.jsonl"));
    patrol::testing::hotspotGrid().writeJsonl(m_cells);
    m_run = m_dir.filePath(QStringLiteral("run"));

    // Mesa's 311 cells (rows 73939..73965, cols 8441..8466) and one stray non-zone cell.
    QFile mesa(TestPaths::testData(u"/mesa-reference/cells.jsonl"));
    QVERIFY(mesa.open(QIODevice::ReadOnly));
    const QByteArray cells = mesa.readAll();
    const auto writeStray = [&](const QString &path, long long row) {
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(cells + "{\"node\":311,\"row\":" + QByteArray::number(row)
                + R"(,"col":8441,"zone":false,"walkable":true,"street_neighbours":[],"crimes":0,"est":0.0})" + "\n");
    };
    m_strayCells = m_dir.filePath(QStringLiteral("stray.jsonl"));
    writeStray(m_strayCells, 73965 - 3800026);
    m_farCells = m_dir.filePath(QStringLiteral("far.jsonl"));
    writeStray(m_farCells, 2147483000LL);
}

void TestTrainCli::trainReportsTheBestCheckpoint()
{
    // Six iterations of 32 episodes, an evaluation of 20 episodes after each.
    QStringList args{QStringLiteral("train")};
    args << scenarioArgs()
         << QStringList{QStringLiteral("--env-steps"), QString::number(6 * 32 * 50), QStringLiteral("--eval-every"), QStringLiteral("1"),
                        QStringLiteral("--set"), QStringLiteral("episodes_per_iteration=32"), QStringLiteral("--set"), QStringLiteral("epochs=2"),
                        QStringLiteral("--set"), QStringLiteral("minibatch_steps=800"), QStringLiteral("--set"), QStringLiteral("evaluation_episodes=20"),
                        QStringLiteral("--set"), QStringLiteral("learning_rate=3e-3"), QStringLiteral("--out"), m_run};
    const auto run = patrol::test::runPatrol(args);
    QVERIFY2(run.exitCode == 0, qPrintable(run.err));
    QVERIFY(QFile::exists(patrol::Trainer::bestCheckpointPath(m_run)));

    // The best evaluation of metrics.jsonl (W3 first; ties are not expected on 20 episodes but are
    // resolved by W5 as the trainer does).
    QFile metrics(m_run + QStringLiteral("/metrics.jsonl"));
    QVERIFY(metrics.open(QIODevice::ReadOnly));
    QJsonObject best;
    for (const QByteArray &line : metrics.readAll().split('\n')) {
        const auto o = QJsonDocument::fromJson(line).object();
        if (o.value(QStringLiteral("type")).toString() != QLatin1String("evaluation"))
            continue;
        const double w3 = o.value(QStringLiteral("w3")).toDouble(), bestW3 = best.value(QStringLiteral("w3")).toDouble();
        if (best.isEmpty() || w3 > bestW3 || (w3 == bestW3 && o.value(QStringLiteral("w5")).toDouble() > best.value(QStringLiteral("w5")).toDouble()))
            best = o;
    }
    QVERIFY(!best.isEmpty());
    const QRegularExpression line(QStringLiteral("best evaluation: W3 ([0-9.]+) .* at iteration (\\d+)\\n  checkpoint (\\S+best\\.pt)"));
    const auto match = line.match(run.out);
    QVERIFY2(match.hasMatch(), qPrintable(run.out));
    QCOMPARE(match.captured(2).toInt(), best.value(QStringLiteral("iteration")).toInt());
    QCOMPARE(match.captured(1).toDouble(), QString::number(best.value(QStringLiteral("w3")).toDouble()).toDouble());
    QCOMPARE(patrol::Checkpoint::readState(match.captured(3)).iteration, best.value(QStringLiteral("iteration")).toInt());
}

void TestTrainCli::trainWritesItsStatus()
{
    // The run of trainReportsTheBestCheckpoint: one session from iteration 0, finished.
    const std::optional<patrol::RunStatusMarker> marker = patrol::RunFolder(m_run).readStatus();
    QVERIFY(marker);
    QCOMPARE(marker->status, patrol::RunStatus::Finished);
    QCOMPARE(marker->segments, QVector<int>{0});
    QVERIFY(marker->message.isEmpty());
    QVERIFY(!marker->updated.isEmpty());
    const patrol::RunSummary summary = patrol::RunSummary::read(m_run);
    QCOMPARE(summary.status, patrol::RunStatus::Finished);
    QCOMPARE(summary.iterations, 6);
}

void TestTrainCli::resumeKeepsTheRunsBudget()
{
    // The finished six-iteration run, copied, resumed without --env-steps: it keeps its own budget
    // of 6 x 32 x 50 = 9600 env steps (not the lean preset's 8,000,000) and has nothing left to do.
    const QString copy = m_dir.filePath(QStringLiteral("finished-copy"));
    QVERIFY(QDir().mkpath(copy));
    for (const QString &name : QDir(m_run).entryList(QDir::Files))
        QVERIFY(QFile::copy(QDir(m_run).filePath(name), QDir(copy).filePath(name)));
    QStringList args{QStringLiteral("train")};
    args << scenarioArgs() << QStringList{QStringLiteral("--out"), copy, QStringLiteral("--resume")};
    const auto run = patrol::test::runPatrol(args);
    QVERIFY2(run.exitCode == 0, qPrintable(run.err + run.out));
    QVERIFY2(run.out.contains(QLatin1String("9600 env steps (6 iterations)")), qPrintable(run.out));
    QVERIFY2(run.out.contains(QLatin1String("resumed at iteration 6 with the run's own budget")), qPrintable(run.out));
    QCOMPARE(patrol::RunSummary::read(copy).iterations, 6);
    QCOMPARE(patrol::Checkpoint::readState(patrol::Trainer::checkpointPath(copy)).envSteps, 9600LL);
}

void TestTrainCli::interruptedTrainIsCanceledThenResumed_data()
{
    QTest::addColumn<int>("signal");
    QTest::newRow("SIGINT (Ctrl-C)") << int(SIGINT);
    QTest::newRow("SIGTERM (a scheduler)") << int(SIGTERM);
    QTest::newRow("SIGHUP (a closed terminal)") << int(SIGHUP);
}

void TestTrainCli::interruptedTrainIsCanceledThenResumed()
{
    // A stop signal after the first iteration: a checkpoint, status "canceled", exit code 130;
    // --resume continues in a second session that starts at the checkpoint's iteration and ends
    // "finished".
    QFETCH(int, signal);
    const QString runDir = m_dir.filePath(QStringLiteral("interrupted-%1").arg(signal));
    QStringList args{QStringLiteral("train")};
    args << scenarioArgs()
         << QStringList{QStringLiteral("--env-steps"), QString::number(40 * 32 * 50), QStringLiteral("--eval-every"), QStringLiteral("1000"),
                        QStringLiteral("--set"), QStringLiteral("episodes_per_iteration=32"), QStringLiteral("--set"), QStringLiteral("epochs=1"),
                        QStringLiteral("--set"), QStringLiteral("minibatch_steps=800"), QStringLiteral("--set"), QStringLiteral("evaluation_episodes=4"),
                        QStringLiteral("--out"), runDir};
    QProcess train;
    train.start(TestPaths::binaryDir(u"/patrol"), args);
    QVERIFY(train.waitForStarted());
    const QString timing = runDir + QStringLiteral("/timing.jsonl");
    QTRY_VERIFY_WITH_TIMEOUT(QFile(timing).size() > 0, 60000);
    QCOMPARE(patrol::RunFolder(runDir).readStatus()->status, patrol::RunStatus::Running);
    ::kill(static_cast<pid_t>(train.processId()), signal);
    QVERIFY(train.waitForFinished(60000));
    QCOMPARE(train.exitStatus(), QProcess::NormalExit);
    QCOMPARE(train.exitCode(), 130);
    QVERIFY(QString::fromUtf8(train.readAllStandardOutput()).contains(QLatin1String("interrupted: checkpoint of iteration")));
    const std::optional<patrol::RunStatusMarker> canceled = patrol::RunFolder(runDir).readStatus();
    QCOMPARE(canceled->status, patrol::RunStatus::Canceled);
    QCOMPARE(canceled->segments, QVector<int>{0});
    const int checkpointIteration = patrol::Checkpoint::readState(patrol::Trainer::checkpointPath(runDir)).iteration;
    QVERIFY(checkpointIteration >= 1 && checkpointIteration < 40);

    QStringList resume = args;
    resume[resume.indexOf(QString::number(40 * 32 * 50))] = QString::number((checkpointIteration + 1) * 32 * 50);
    resume << QStringLiteral("--resume");
    const auto resumed = patrol::test::runPatrol(resume);
    QVERIFY2(resumed.exitCode == 0, qPrintable(resumed.err));
    const std::optional<patrol::RunStatusMarker> finished = patrol::RunFolder(runDir).readStatus();
    QCOMPARE(finished->status, patrol::RunStatus::Finished);
    QCOMPARE(finished->segments, (QVector<int>{0, checkpointIteration}));
    QCOMPARE(patrol::RunSummary::read(runDir).iterations, checkpointIteration + 1);
}

void TestTrainCli::badInputIsOneLine_data()
{
    // Every row was a libtorch stack trace, an abort (exit 134), a run that tried tens of GB, or
    // an accepted overflow. Now: exit 1 and one line naming the input. %CELLS% is the hotspot grid,
    // %STRAY% and %FAR% the Mesa cells with one stray cell.
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<QString>("message");
    const QStringList train{"train", "--cells", "%CELLS%", "--agents", "3", "--los", "1", "--init", "random", "--out", "%OUT%"};
    const QStringList evaluate{"evaluate", "--policy", "greedy", "--agents", "2", "--episodes", "100"};
    QTest::newRow("--lr nan") << (train + QStringList{"--lr", "nan"}) << "--lr: expected a finite number, got \"nan\"";
    QTest::newRow("--lr -1") << (train + QStringList{"--lr", "-1"}) << "--lr: expected a learning rate > 0, got \"-1\"";
    QTest::newRow("--set learning_rate=-1") << (train + QStringList{"--set", "learning_rate=-1"})
                                            << "key \"learning_rate\": expected a finite number > 0, got -1";
    QTest::newRow("--nu nan") << (train + QStringList{"--nu", "nan"}) << "--nu: expected a finite number, got \"nan\"";
    QTest::newRow("--env-steps 9e18") << (train + QStringList{"--env-steps", "9e18"})
                                      << "--env-steps: expected a whole number of env steps from 1 to 1000000000000000, got \"9e18\"";
    QTest::newRow("huge encoder_layers") << (train + QStringList{"--set", "encoder_layers=[200000,200000]"}) << "training would need about";
    QTest::newRow("train --los -1 on a stray cell") << QStringList{"train", "--cells", "%STRAY%", "--agents", "2", "--los", "-1", "--out", "%OUT%"}
                                                   << "training would need about";
    QTest::newRow("evaluate on a stray cell") << (evaluate + QStringList{"--cells", "%STRAY%"})
                                             << "cells: the box of 3800027 x 26 cells (312 nodes) for 100 episodes at once would need about";
    QTest::newRow("evaluate on row 2147483000") << (evaluate + QStringList{"--cells", "%FAR%"})
                                                << "line 312: field \"row\" is 2147483000, expected a cell index between";
    QTest::newRow("train on row 2147483000") << QStringList{"train", "--cells", "%FAR%", "--agents", "2", "--out", "%OUT%"}
                                             << "line 312: field \"row\" is 2147483000, expected a cell index between";
}

void TestTrainCli::badInputIsOneLine()
{
    QFETCH(QStringList, args);
    QFETCH(QString, message);
    const QString out = m_dir.filePath(QStringLiteral("refused-%1").arg(QTest::currentDataTag()).replace(QLatin1Char(' '), QLatin1Char('_')));
    for (QString &a : args)
        a.replace(QLatin1String("%CELLS%"), m_cells).replace(QLatin1String("%STRAY%"), m_strayCells).replace(QLatin1String("%FAR%"), m_farCells)
            .replace(QLatin1String("%OUT%"), out);
    const auto run = patrol::test::runPatrol(args);
    QCOMPARE(run.exitCode, 1);
    const QString err = run.err.trimmed();
    QVERIFY2(!err.contains(QLatin1Char('\n')), qPrintable(err));
    QVERIFY2(err.startsWith(QStringLiteral("patrol %1: ").arg(args.first())), qPrintable(err));
    QVERIFY2(err.contains(message), qPrintable(err));
    QVERIFY(!QFile::exists(patrol::Trainer::checkpointPath(out)));
}

QJsonObject TestTrainCli::evaluateJson(const QStringList &policyArgs, const QString &name)
{
    const QString out = m_dir.filePath(name);
    QStringList args{QStringLiteral("evaluate")};
    args << scenarioArgs() << QStringLiteral("--policy") << m_run << policyArgs
         << QStringList{QStringLiteral("--episodes"), QStringLiteral("10"), QStringLiteral("--seed"), QStringLiteral("5"), QStringLiteral("--json"), out};
    const auto run = patrol::test::runPatrol(args);
    if (run.exitCode != 0)
        qWarning("%s", qPrintable(run.err));
    QFile f(out);
    return f.open(QIODevice::ReadOnly) ? QJsonDocument::fromJson(f.readAll()).object() : QJsonObject();
}

void TestTrainCli::evaluateBestReadsBestPt()
{
    const QString bestPath = patrol::Trainer::bestCheckpointPath(m_run);
    QVERIFY(QFile::exists(bestPath));
    const QJsonObject viaBest = evaluateJson({QStringLiteral("--best")}, QStringLiteral("best.json"));
    QVERIFY(!viaBest.isEmpty());

    // The same episodes played in-process with best.pt's weights.
    const auto direct = patrol::testing::evaluateTinyRun(patrol::CellTable::readJsonl(m_cells), m_run, bestPath, patrol::StartMode::Random, 10, 5);
    const QJsonObject raw = viaBest.value(QStringLiteral("W_raw")).toObject();
    const QJsonObject rounded = viaBest.value(QStringLiteral("W")).toObject();
    const QStringList psi{QStringLiteral("3"), QStringLiteral("5"), QStringLiteral("10"), QStringLiteral("20")};
    for (int k = 0; k < 4; ++k) {
        const auto &metrics = direct.coverage.psi[size_t(k)];
        QVERIFY(metrics.wRaw && metrics.w);
        QCOMPARE(raw.value(psi[k]).toDouble(), *metrics.wRaw);
        QCOMPARE(rounded.value(psi[k]).toDouble(), *metrics.w);
    }

    // --checkpoint RUN/best.pt reads the same file.
    QCOMPARE(evaluateJson({QStringLiteral("--checkpoint"), bestPath}, QStringLiteral("checkpoint.json")).value(QStringLiteral("W_raw")), viaBest.value(QStringLiteral("W_raw")));
}

void TestTrainCli::evaluateBestErrors_data()
{
    QTest::addColumn<QString>("policy");
    QTest::addColumn<QStringList>("extra");
    QTest::addColumn<QString>("message");
    QTest::newRow("greedy") << "greedy" << QStringList{"--best"} << "--checkpoint, --best and --argmax need a trained run folder";
    QTest::newRow("both") << "run" << QStringList{"--best", "--checkpoint", "x.pt"} << "--best: give either --best or --checkpoint FILE, not both";
    QTest::newRow("no best.pt") << "nobest" << QStringList{"--best"} << "has no best.pt";
}

void TestTrainCli::evaluateBestErrors()
{
    QFETCH(QString, policy);
    QFETCH(QStringList, extra);
    QFETCH(QString, message);
    QString policyArg = policy;
    if (policy == QLatin1String("run"))
        policyArg = m_run;
    if (policy == QLatin1String("nobest")) {
        // A run folder with a checkpoint but no evaluation yet (no best.pt).
        policyArg = m_dir.filePath(QStringLiteral("nobest"));
        auto s = patrol::testing::tinySettings(m_cells, policyArg, 1);
        s.learn.evaluationEvery = 1000; // the end of the run still evaluates; remove best.pt below
        patrol::Trainer(s).run(nullptr);
        QVERIFY(QFile::remove(patrol::Trainer::bestCheckpointPath(policyArg)));
    }
    QStringList args{QStringLiteral("evaluate")};
    args << scenarioArgs() << QStringLiteral("--policy") << policyArg << extra;
    const auto run = patrol::test::runPatrol(args);
    QCOMPARE(run.exitCode, 1);
    QVERIFY2(run.err.contains(message), qPrintable(run.err));
}

void TestTrainCli::secondTrainOnOneFolderFails_data()
{
    // Two trainings on one --out both exited 0 and interleaved their records.
    QTest::addColumn<bool>("resume");
    QTest::newRow("fresh") << false;
    QTest::newRow("--resume") << true;
}

void TestTrainCli::secondTrainOnOneFolderFails()
{
    QFETCH(bool, resume);
    const QString runDir = m_dir.filePath(QStringLiteral("locked-%1").arg(resume ? QStringLiteral("resume") : QStringLiteral("fresh")));
    QVERIFY(QDir().mkpath(runDir));
    // What a killed earlier session left: removed when the first training starts.
    const QStringList stale{QStringLiteral("checkpoint.pt.tmp"), QStringLiteral(".metrics.jsonl.4242.partial.jsonl")};
    for (const QString &name : stale) {
        QFile f(QDir(runDir).filePath(name));
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("half");
    }
    QStringList args{QStringLiteral("train")};
    args << scenarioArgs()
         << QStringList{QStringLiteral("--env-steps"), QString::number(400 * 32 * 50), QStringLiteral("--eval-every"), QStringLiteral("1000"),
                        QStringLiteral("--set"), QStringLiteral("episodes_per_iteration=32"), QStringLiteral("--set"), QStringLiteral("epochs=1"),
                        QStringLiteral("--set"), QStringLiteral("minibatch_steps=800"), QStringLiteral("--set"), QStringLiteral("evaluation_episodes=4"),
                        QStringLiteral("--checkpoint-every"), QStringLiteral("1"), QStringLiteral("--out"), runDir};
    QProcess first;
    // Killed however the test ends: a failed check returns early.
    const auto stop = qScopeGuard([&] {
        if (first.state() != QProcess::NotRunning) {
            first.kill();
            first.waitForFinished(30000);
        }
    });
    first.start(TestPaths::binaryDir(u"/patrol"), args);
    QVERIFY(first.waitForStarted());
    // Running, with a checkpoint a --resume could take.
    QTRY_VERIFY_WITH_TIMEOUT(QFile(runDir + QStringLiteral("/timing.jsonl")).size() > 0 && QFile::exists(patrol::Trainer::checkpointPath(runDir)), 60000);
    QCOMPARE(patrol::RunFolder(runDir).readStatus()->status, patrol::RunStatus::Running);
    for (const QString &name : stale)
        QVERIFY2(!QFile::exists(QDir(runDir).filePath(name)), qPrintable(name));

    QStringList second = args;
    second << QStringLiteral("--seed") << QStringLiteral("2");
    if (resume)
        second << QStringLiteral("--resume");
    QElapsedTimer timer;
    timer.start();
    const auto run = patrol::test::runPatrol(second);
    QCOMPARE(run.exitCode, 1);
    QVERIFY2(timer.elapsed() < 30000, "the second training waited for the lock instead of failing at once");
    const QString expected = QStringLiteral("patrol train: --out %1: the run folder is in use by another training (pid %2, lock %3)")
                                 .arg(runDir)
                                 .arg(first.processId())
                                 .arg(patrol::RunFolderLock::lockPath(runDir));
    QVERIFY2(run.err.startsWith(expected), qPrintable(run.err));
    // The first one's run is untouched: its config keeps its seed, its status stays "running".
    QCOMPARE(patrol::RunFolder(runDir).readConfig().value(QStringLiteral("seed")).toString(), QStringLiteral("1"));
    QCOMPARE(patrol::RunFolder(runDir).readStatus()->status, patrol::RunStatus::Running);

    // Once the first has ended (a stop signal), the folder can be resumed.
    ::kill(static_cast<pid_t>(first.processId()), SIGINT);
    QVERIFY(first.waitForFinished(60000));
    QCOMPARE(first.exitCode(), 130);
    QStringList after = args;
    after[after.indexOf(QString::number(400 * 32 * 50))] = QString::number(1 * 32 * 50);
    after << QStringLiteral("--resume");
    const auto resumed = patrol::test::runPatrol(after);
    QVERIFY2(resumed.exitCode == 0, qPrintable(resumed.err));
}

void TestTrainCli::evaluateChecksTheCells_data()
{
    // The run of trainReportsTheBestCheckpoint evaluated on cells of the same shape (N, L, D and T
    // all fit) but other crime estimates: it was accepted without a word before.
    QTest::addColumn<bool>("force");
    QTest::newRow("refused") << false;
    QTest::newRow("--force warns") << true;
}

void TestTrainCli::evaluateChecksTheCells()
{
    QFETCH(bool, force);
    std::vector<patrol::GridCell> cells = patrol::testing::hotspotGrid().cells();
    cells[0].est = 75.0;
    cells[0].crimes = 7;
    const QString other = m_dir.filePath(QStringLiteral("other-cells.jsonl"));
    patrol::CellTable(std::move(cells)).writeJsonl(other);
    const QString trainedOn = patrol::Checkpoint::readState(patrol::Trainer::checkpointPath(m_run)).extra.value(QStringLiteral("cells_sha256")).toString();
    QCOMPARE(trainedOn, patrol::Trainer::cellsSha256(m_cells));
    const QString given = patrol::Trainer::cellsSha256(other);
    QVERIFY(given != trainedOn);

    QStringList args{QStringLiteral("evaluate"), QStringLiteral("--cells"), other, QStringLiteral("--agents"), QStringLiteral("3"),
                     QStringLiteral("--los"), QStringLiteral("1"), QStringLiteral("--policy"), m_run, QStringLiteral("--episodes"), QStringLiteral("4")};
    if (force)
        args << QStringLiteral("--force");
    const auto run = patrol::test::runPatrol(args);
    const QString expected = QStringLiteral("--policy %1: the checkpoint's field \"cells_sha256\" is %2 but --cells %3 has %4 (trained on other cells")
                                 .arg(m_run, trainedOn, other, given);
    QVERIFY2(run.err.contains(expected), qPrintable(run.err));
    if (force) {
        QCOMPARE(run.exitCode, 0);
        QVERIFY2(run.err.startsWith(QLatin1String("patrol evaluate: warning: ")), qPrintable(run.err));
        QVERIFY2(run.out.contains(QLatin1Char('|')), qPrintable(run.out)); // the result row
    } else {
        QCOMPARE(run.exitCode, 1);
        QCOMPARE(run.err.trimmed().count(QLatin1Char('\n')), 0);
        QVERIFY(run.out.isEmpty());
    }
}

QTEST_GUILESS_MAIN(TestTrainCli)
#include "TestTrainCli.moc"
