#include "CellTable.h"
#include "cli/CliCommand.h"
#include "TestEnvFixtures.h"
#include "InProcessCli.h"
#include "TestPaths.h"

#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

using namespace patrol;
using namespace patrol::testing;

// `patrol evaluate` and `patrol trace` end to end through the registered commands (in process,
// stdout and stderr captured), bad input included.
class TestEvaluationCli : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void initTestCase();
    void evaluateGreedyBest();
    void evaluateReplaysStarts();
    void evaluateTables_data();
    void evaluateTables();
    void smallZonePrintsNotAvailable();
    void dashMeansStandardOutput();
    void normalisedEntropyBesideThePapers();
    void traceMatchesReference();
    void rejectsBadInput_data();
    void rejectsBadInput();

private:
    using Result = patrol::test::InProcessRun;
    Result patrol(const QStringList &args) const;
    QString write(const QString &name, const QByteArray &content) const;
    QJsonObject readJson(const QString &path) const;

    QTemporaryDir m_dir;
    QString m_cells = TestPaths::testData(u"/mesa-reference/cells.jsonl");
};

void TestEvaluationCli::initTestCase()
{
    QVERIFY(m_dir.isValid());
}

TestEvaluationCli::Result TestEvaluationCli::patrol(const QStringList &args) const
{
    return patrol::test::runInProcess(m_dir.path(), args);
}

QString TestEvaluationCli::write(const QString &name, const QByteArray &content) const
{
    const QString path = m_dir.filePath(name);
    QFile f(path);
    if (f.open(QIODevice::WriteOnly))
        f.write(content);
    return path;
}

QJsonObject TestEvaluationCli::readJson(const QString &path) const
{
    return patrol::test::readJsonObject(path);
}

void TestEvaluationCli::evaluateGreedyBest()
{
    const QString json = m_dir.filePath(QStringLiteral("greedy.json"));
    const QString runs = m_dir.filePath(QStringLiteral("runs.json"));
    const Result r = patrol({QStringLiteral("evaluate"), QStringLiteral("--cells"), m_cells, QStringLiteral("--policy"), QStringLiteral("greedy"),
                             QStringLiteral("--agents"), QStringLiteral("2"), QStringLiteral("--init"), QStringLiteral("best"),
                             QStringLiteral("--json"), json, QStringLiteral("--runs"), runs});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    QVERIFY(r.out.contains(QStringLiteral("| LoS | Init | N | W3 | W5 | W10 | W20 | Entropy |")));
    QVERIFY(r.out.contains(QStringLiteral("| Greedy | best | 2 |")));
    // Deterministic single run: the paper's entropy prints 0.00; the normalised one follows it.
    QVERIFY2(r.out.trimmed().contains(QRegularExpression(QStringLiteral("\\| 0\\.00 \\| [01]\\.\\d{3} \\|$"))), qPrintable(r.out));
    const QJsonObject m = readJson(json);
    const QJsonObject w = m.value(QStringLiteral("W")).toObject(), raw = m.value(QStringLiteral("W_raw")).toObject();
    for (const char *key : {"3", "5", "10", "20"}) {
        QVERIFY(w.contains(QLatin1String(key)));
        QVERIFY(raw.value(QLatin1String(key)).isDouble());
        // W is W_raw rounded to 3 decimals
        QVERIFY(std::abs(w.value(QLatin1String(key)).toDouble() - raw.value(QLatin1String(key)).toDouble()) <= 0.0005 + 1e-12);
    }
    QCOMPARE(m.value(QStringLiteral("top_sizes")).toObject().value(QStringLiteral("3")).toInt(), 9); // 308 zone nodes
    QVERIFY(m.value(QStringLiteral("entropy_formula")).toDouble() > 0);
    QCOMPARE(m.value(QStringLiteral("entropy")).toDouble(), 0.0);
    QVERIFY(m.contains(QStringLiteral("crimes_surveilled")));
    QVERIFY(m.value(QStringLiteral("PAI_star")).toObject().value(QStringLiteral("3")).toDouble() > 1.0);
    const QJsonArray episodes = readJson(runs).value(QStringLiteral("episodes")).toArray();
    QCOMPARE(episodes.size(), 1);
    const QJsonObject e0 = episodes[0].toObject();
    const QJsonArray routes = e0.value(QStringLiteral("routes")).toArray();
    QCOMPARE(routes.size(), 2);
    QCOMPARE(routes[0].toArray().size(), 51); // greedy kind: start + 50
    // The best start of the reference table (trace N2_L6): 189 and 6.
    QCOMPARE(e0.value(QStringLiteral("starts")).toArray()[0].toInt(), 189);
    QCOMPARE(routes[0].toArray()[0].toInt(), 189);
    QCOMPARE(e0.value(QStringLiteral("starts")).toArray()[1].toInt(), 6);
}

void TestEvaluationCli::evaluateReplaysStarts()
{
    const QString starts = write(QStringLiteral("starts.json"), "[[10, 20, 30], [40, 50, 60]]");
    const QString runs = m_dir.filePath(QStringLiteral("runs-starts.json"));
    const Result r = patrol({QStringLiteral("evaluate"), QStringLiteral("--cells"), m_cells, QStringLiteral("--policy"), QStringLiteral("random"),
                             QStringLiteral("--agents"), QStringLiteral("3"), QStringLiteral("--los"), QStringLiteral("1"),
                             QStringLiteral("--starts"), starts, QStringLiteral("--runs"), runs});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    const QJsonArray episodes = readJson(runs).value(QStringLiteral("episodes")).toArray();
    QCOMPARE(episodes.size(), 2);
    QCOMPARE(episodes[1].toObject().value(QStringLiteral("starts")).toArray(), (QJsonArray{40, 50, 60}));
    const QJsonArray route = episodes[1].toObject().value(QStringLiteral("routes")).toArray()[0].toArray();
    QCOMPARE(route.size(), 50); // MARL kind: post-step nodes only
}

void TestEvaluationCli::evaluateTables_data()
{
    QTest::addColumn<QString>("format");
    QTest::addColumn<QString>("header");
    QTest::addColumn<QString>("rowStart");
    QTest::newRow("csv") << "csv" << "LoS,Init,N,W3,W5,W10,W20,Entropy" << "Greedy,random,5,";
    QTest::newRow("latex") << "latex" << "LoS & Init & N & W3 & W5 & W10 & W20 & Entropy & Norm. entropy \\\\" << "Greedy & random & 5 & ";
    QTest::newRow("md") << "md" << "| LoS | Init | N |" << "| Greedy | random | 5 | ";
}

void TestEvaluationCli::evaluateTables()
{
    QFETCH(QString, format);
    QFETCH(QString, header);
    QFETCH(QString, rowStart);
    const Result r = patrol({QStringLiteral("evaluate"), QStringLiteral("--cells"), m_cells, QStringLiteral("--policy"), QStringLiteral("greedy"),
                             QStringLiteral("--init"), QStringLiteral("random"), QStringLiteral("--episodes"), QStringLiteral("10"),
                             QStringLiteral("--table"), format});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    const QStringList lines = r.out.split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    QVERIFY(lines.first().startsWith(header));
    QVERIFY2(lines.last().startsWith(rowStart), qPrintable(lines.last()));
    QVERIFY(!lines.last().contains(QStringLiteral("0.00 ")) || format != QLatin1String("csv"));
}

void TestEvaluationCli::smallZonePrintsNotAvailable()
{
    // A zone of 20 nodes: |Top_3| = floor(0.6) = 0 -> "n/a", W5 defined.
    const QString cells = m_dir.filePath(QStringLiteral("small.jsonl"));
    makeLine(20).writeJsonl(cells);
    const QString json = m_dir.filePath(QStringLiteral("small.json"));
    const Result r = patrol({QStringLiteral("evaluate"), QStringLiteral("--cells"), cells, QStringLiteral("--policy"), QStringLiteral("greedy"),
                             QStringLiteral("--agents"), QStringLiteral("2"), QStringLiteral("--init"), QStringLiteral("best"),
                             QStringLiteral("--json"), json});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    QVERIFY2(r.out.contains(QStringLiteral("| Greedy | best | 2 | n/a | 1.000 |")), qPrintable(r.out));
    QVERIFY(readJson(json).value(QStringLiteral("W")).toObject().value(QStringLiteral("3")).isNull());
}

void TestEvaluationCli::dashMeansStandardOutput()
{
    // --json - : the metrics are the whole standard output (the table row goes to stderr), equal to
    // those written to a file by the same run; no file named "-" appears.
    const QString cells = m_dir.filePath(QStringLiteral("dash.jsonl"));
    makeLine(20).writeJsonl(cells);
    const QString json = m_dir.filePath(QStringLiteral("dash.json"));
    const QStringList common{QStringLiteral("evaluate"), QStringLiteral("--cells"), cells, QStringLiteral("--policy"), QStringLiteral("greedy"),
                             QStringLiteral("--agents"), QStringLiteral("2"), QStringLiteral("--init"), QStringLiteral("best")};
    const Result toStdout = patrol(common + QStringList{QStringLiteral("--json"), QStringLiteral("-")});
    QVERIFY2(toStdout.code == 0, qPrintable(toStdout.err));
    QJsonParseError error;
    const QJsonObject printed = QJsonDocument::fromJson(toStdout.out.toUtf8(), &error).object();
    QVERIFY2(error.error == QJsonParseError::NoError, qPrintable(toStdout.out));
    QVERIFY2(toStdout.err.contains(QStringLiteral("| Greedy | best | 2 |")), qPrintable(toStdout.err));
    QVERIFY(!QFileInfo::exists(QStringLiteral("-")) && !QFileInfo::exists(m_dir.filePath(QStringLiteral("-"))));
    const Result toFile = patrol(common + QStringList{QStringLiteral("--json"), json});
    QVERIFY2(toFile.code == 0, qPrintable(toFile.err));
    QCOMPARE(printed, readJson(json));
    // Both --json and --runs on the standard output cannot be told apart: refused.
    const Result both = patrol(common + QStringList{QStringLiteral("--json"), QStringLiteral("-"), QStringLiteral("--runs"), QStringLiteral("-")});
    QCOMPARE(both.code, 1);
    QVERIFY2(both.err.contains(QStringLiteral("--runs -: cannot write: - is named by two outputs of the same command")), qPrintable(both.err));
}

void TestEvaluationCli::normalisedEntropyBesideThePapers()
{
    // The paper's entropy divides by 100 episodes: with 300 random-start episodes it exceeds
    // ln |C|, the most any entropy over |C| zone nodes can be. The normalised one stays in [0, 1]
    // and a note says which to read; with 100 episodes there is no note.
    const QString cells = m_dir.filePath(QStringLiteral("entropy.jsonl"));
    makeLine(20).writeJsonl(cells);
    const int zoneNodes = CellTable::readJsonl(cells).zoneNodeCount();
    for (const int episodes : {300, 100}) {
        const QString json = m_dir.filePath(QStringLiteral("entropy-%1.json").arg(episodes));
        const Result r = patrol({QStringLiteral("evaluate"), QStringLiteral("--cells"), cells, QStringLiteral("--policy"), QStringLiteral("random"),
                                 QStringLiteral("--agents"), QStringLiteral("2"), QStringLiteral("--init"), QStringLiteral("random"),
                                 QStringLiteral("--episodes"), QString::number(episodes), QStringLiteral("--table"), QStringLiteral("csv"),
                                 QStringLiteral("--json"), json});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const QStringList lines = r.out.split(QLatin1Char('\n'), Qt::SkipEmptyParts);
        QCOMPARE(lines.first(), QStringLiteral("LoS,Init,N,W3,W5,W10,W20,Entropy,Norm. entropy"));
        const QStringList row = lines.last().split(QLatin1Char(','));
        const double paper = row[7].toDouble(), normalised = row[8].toDouble();
        QVERIFY(normalised > 0.0 && normalised <= 1.0);
        QCOMPARE(row[8], QString::number(readJson(json).value(QStringLiteral("entropy_normalised")).toDouble(), 'f', 3));
        if (episodes == 300) {
            QVERIFY2(paper > std::log(double(zoneNodes)), qPrintable(lines.last()));
            QVERIFY2(r.err.contains(QStringLiteral("note: Entropy is the paper's value, which divides by 100 episodes")), qPrintable(r.err));
        } else {
            QVERIFY2(paper <= std::log(double(zoneNodes)), qPrintable(lines.last()));
            QVERIFY2(!r.err.contains(QStringLiteral("note:")), qPrintable(r.err));
        }
    }
}

void TestEvaluationCli::traceMatchesReference()
{
    QFile file(TestPaths::testData(u"/mesa-reference/traces.json"));
    QVERIFY(file.open(QIODevice::ReadOnly));
    const QJsonArray cases = QJsonDocument::fromJson(file.readAll()).object().value(QStringLiteral("cases")).toArray();
    const QJsonObject ref = cases[3].toObject(); // N5 L1 with masked actions
    const QString actions = write(QStringLiteral("actions.json"), QJsonDocument(ref.value(QStringLiteral("actions")).toArray()).toJson());
    const QString out = m_dir.filePath(QStringLiteral("trace.json"));
    const Result r = patrol({QStringLiteral("trace"), QStringLiteral("--cells"), m_cells, QStringLiteral("--agents"), QStringLiteral("5"),
                             QStringLiteral("--los"), QStringLiteral("1"), QStringLiteral("--init"), QStringLiteral("best"),
                             QStringLiteral("--actions"), actions, QStringLiteral("--out"), out});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    const QJsonObject mine = readJson(out).value(QStringLiteral("cases")).toArray()[0].toObject();
    QCOMPARE(mine.value(QStringLiteral("start")), ref.value(QStringLiteral("start")));
    const QJsonArray a = mine.value(QStringLiteral("steps")).toArray(), b = ref.value(QStringLiteral("steps")).toArray();
    QCOMPARE(a.size(), 50);
    for (int t = 0; t < 50; ++t) {
        const QJsonObject x = a[t].toObject(), y = b[t].toObject();
        for (const char *key : {"positions", "obs", "mask"})
            QCOMPARE(x.value(QLatin1String(key)), y.value(QLatin1String(key)));
        const QJsonArray rx = x.value(QStringLiteral("reward")).toArray(), ry = y.value(QStringLiteral("reward")).toArray();
        for (int i = 0; i < 5; ++i)
            QVERIFY(rx[i].toDouble() == ry[i].toDouble()); // through JSON text, still exact
        QCOMPARE(x.value(QStringLiteral("individual_reward")).toArray().size(), 5);
        QCOMPARE(x.value(QStringLiteral("done")).toArray()[0].toBool(), t == 49);
    }
}

void TestEvaluationCli::rejectsBadInput_data()
{
    QTest::addColumn<QString>("command");
    QTest::addColumn<QStringList>("extra");
    QTest::addColumn<QString>("cellsText"); // empty: the reference table
    QTest::addColumn<QString>("actionsText");
    QTest::addColumn<QString>("message");
    const QString good = QStringLiteral(
        "{\"node\":0,\"row\":5,\"col\":0,\"zone\":true,\"walkable\":true,\"street_neighbours\":[[5,1]],\"crimes\":0,\"est\":1.0}\n");
    const QString actions = QStringLiteral("[[4,4],[4,4]]");
    QTest::newRow("N = 0") << "evaluate" << QStringList{"--agents", "0"} << "" << "" << "--agents";
    QTest::newRow("N = 31 with best") << "evaluate" << QStringList{"--agents", "31", "--init", "best"} << "" << "" << "--agents: at most 30";
    QTest::newRow("N larger than the zone") << "evaluate" << QStringList{"--agents", "2"} << good << "" << "the zone has only 1 nodes";
    QTest::newRow("L = 21") << "evaluate" << QStringList{"--los", "21", "--policy", "random"} << "" << "" << "--los";
    QTest::newRow("malformed cells line") << "evaluate" << QStringList{} << good + "{\"node\":1,\n" << "" << "line 2";
    QTest::newRow("non-contiguous node id") << "evaluate" << QStringList{} << QString(good).replace("\"node\":0", "\"node\":3") << ""
                                            << "contiguous";
    QTest::newRow("non-adjacent neighbour") << "evaluate" << QStringList{} << QString(good).replace("[[5,1]]", "[[5,3]]") << ""
                                            << "is not one of the 8 cells adjacent";
    QTest::newRow("bad table") << "evaluate" << QStringList{"--table", "html"} << "" << "" << "--table";
    QTest::newRow("unknown policy") << "evaluate" << QStringList{"--policy", "smart"} << "" << "" << "--policy";
    QTest::newRow("actions not a list") << "trace" << QStringList{"--agents", "2", "--los", "1"} << "" << "{\"a\":1}" << "expected a non-empty list";
    QTest::newRow("actions row too short") << "trace" << QStringList{"--agents", "2", "--los", "1"} << "" << "[[4,4],[4]]"
                                           << "step 1 must be a list of 2 actions";
    QTest::newRow("action code 9") << "trace" << QStringList{"--agents", "2", "--los", "1"} << "" << "[[4,9]]"
                                   << "step 0, agent 1: expected a direction code 0..8";
    QString tooMany = QStringLiteral("[");
    for (int t = 0; t < 51; ++t)
        tooMany += (t ? "," : "") + actions.mid(1, 5);
    tooMany += "]";
    QTest::newRow("51 steps") << "trace" << QStringList{"--agents", "2", "--los", "1"} << "" << tooMany << "at most T = 50";
    QTest::newRow("actions not JSON") << "trace" << QStringList{"--agents", "2", "--los", "1"} << "" << "[[4,4]" << "not JSON";
}

void TestEvaluationCli::rejectsBadInput()
{
    QFETCH(QString, command);
    QFETCH(QStringList, extra);
    QFETCH(QString, cellsText);
    QFETCH(QString, actionsText);
    QFETCH(QString, message);
    const QString cells = cellsText.isEmpty() ? m_cells : write(QStringLiteral("bad.jsonl"), cellsText.toUtf8());
    const QString out = m_dir.filePath(QStringLiteral("never.json"));
    QStringList args{command, QStringLiteral("--cells"), cells};
    if (command == QLatin1String("trace"))
        args << QStringLiteral("--actions") << write(QStringLiteral("bad-actions.json"), actionsText.toUtf8()) << QStringLiteral("--out") << out;
    else
        args << QStringLiteral("--json") << out;
    args << extra;
    const Result r = patrol(args);
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains(message), qPrintable(r.err));
    QVERIFY(r.err.startsWith(QStringLiteral("patrol ") + command + QStringLiteral(": ")));
    QVERIFY(!QFile::exists(out)); // nothing half-written
}

QTEST_GUILESS_MAIN(TestEvaluationCli)
#include "TestEvaluationCli.moc"
