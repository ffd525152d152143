#include "CellTable.h"
#include "InProcessCli.h"
#include "TestPaths.h"
#include "cli/CliCommand.h"
#include "env/PatrolGraph.h"
#include "eval/EpisodeReplay.h"
#include "eval/RouteExport.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <gdal_priv.h>
#include <memory>
#include <set>

using namespace patrol;

// `patrol plan` end to end through the registered commands (in process, stdout and stderr
// captured): the printed rows, the --json keys, the --runs file read back by the replay's own
// reader and written by the route export, the starts of `patrol evaluate --seed`, and bad input.
class TestPlanCli : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void initTestCase();
    void bestStartJsonAndRuns();
    void randomStartsMatchEvaluate();
    void givenStarts();
    void randomisedRunsAreAudited();
    void randomisedFromRandomStarts();
    void randomisedRejectsBadInput_data();
    void randomisedRejectsBadInput();
    void tables_data();
    void tables();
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

void TestPlanCli::initTestCase()
{
    GDALAllRegister();
    QVERIFY(m_dir.isValid());
}

TestPlanCli::Result TestPlanCli::patrol(const QStringList &args) const
{
    return patrol::test::runInProcess(m_dir.path(), args);
}

QString TestPlanCli::write(const QString &name, const QByteArray &content) const
{
    const QString path = m_dir.filePath(name);
    QFile f(path);
    if (f.open(QIODevice::WriteOnly))
        f.write(content);
    return path;
}

QJsonObject TestPlanCli::readJson(const QString &path) const
{
    return patrol::test::readJsonObject(path);
}

void TestPlanCli::bestStartJsonAndRuns()
{
    const QString json = m_dir.filePath(QStringLiteral("plan.json")), runs = m_dir.filePath(QStringLiteral("plan-runs.json"));
    const Result r = patrol({QStringLiteral("plan"), QStringLiteral("--cells"), m_cells, QStringLiteral("--agents"), QStringLiteral("5"),
                             QStringLiteral("--init"), QStringLiteral("best"), QStringLiteral("--psi"), QStringLiteral("10"),
                             QStringLiteral("--convention"), QStringLiteral("with-starts"), QStringLiteral("--seconds"), QStringLiteral("10"),
                             QStringLiteral("--json"), json, QStringLiteral("--runs"), runs});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    QVERIFY(r.out.contains(QStringLiteral("| Plan | best | 5 | n/a | n/a | ")));
    QVERIFY(r.out.contains(QStringLiteral("| Bound | best | 5 | n/a | n/a | ")));
    QVERIFY2(r.out.contains(QStringLiteral("psi 10: covered ")), qPrintable(r.out));

    const QJsonArray plans = readJson(json).value(QStringLiteral("plans")).toArray();
    QCOMPARE(plans.size(), 1);
    const QJsonObject p = plans[0].toObject();
    for (const char *key : {"psi", "convention", "objective", "top", "covered", "W", "bound", "bound_W", "bound_kind", "gap", "optimal", "seconds"})
        QVERIFY2(p.contains(QLatin1String(key)), key);
    QCOMPARE(p.value(QStringLiteral("psi")).toInt(), 10);
    QCOMPARE(p.value(QStringLiteral("convention")).toString(), QStringLiteral("with-starts"));
    QCOMPARE(p.value(QStringLiteral("objective")).toString(), QStringLiteral("top"));
    QCOMPARE(p.value(QStringLiteral("top")).toInt(), 30); // floor(308 · 10 / 100)
    const int covered = p.value(QStringLiteral("covered")).toInt();
    QCOMPARE(p.value(QStringLiteral("W")).toDouble(), covered / 30.0);
    const double bound = p.value(QStringLiteral("bound")).toDouble();
    QVERIFY(bound >= covered);
    QCOMPARE(p.value(QStringLiteral("bound_W")).toDouble(), bound / 30.0);
    QCOMPARE(p.value(QStringLiteral("gap")).toDouble(), (bound - covered) / bound);
    QCOMPARE(p.value(QStringLiteral("optimal")).toBool(), bound == covered);
    QVERIFY(p.value(QStringLiteral("bound_kind")).toString() == QLatin1String("B0") || p.value(QStringLiteral("bound_kind")).toString() == QLatin1String("B1"));

    // The runs file is read by the replay's own reader, and its routes cover what the plan says.
    const EpisodeReplay::RunsFile file = EpisodeReplay::readRunsJson(runs);
    QCOMPARE(file.policy, QStringLiteral("planner"));
    QCOMPARE(file.routes, RouteKind::StartAndPostStep);
    QCOMPARE(file.episodes.size(), size_t(1));
    auto graph = std::make_shared<const PatrolGraph>(CellTable::readJsonl(m_cells));
    const EpisodeReplay replay = EpisodeReplay::fromRunsJson(runs, graph, 0);
    const std::vector<int> &top = replay.topCells(EpisodeReplay::psiIndex(10));
    int seen = 0;
    for (int v : top)
        seen += replay.visitedBy(50, v) ? 1 : 0;
    QCOMPARE(seen, covered);

    // The route export writes it: one line per patrol, its T + 1 positions.
    RouteExportSettings settings;
    settings.epsg = 32612; // Mesa: WGS 84 / UTM 12 N
    settings.shiftStart = QDateTime(QDate(2026, 12, 17), QTime(8, 0), Qt::UTC);
    const QString geojson = m_dir.filePath(QStringLiteral("plan.geojson"));
    RouteExport::write(replay, settings, geojson);
    const QJsonArray features = readJson(geojson).value(QStringLiteral("features")).toArray();
    QCOMPARE(features.size(), 5);
    QCOMPARE(features[0].toObject().value(QStringLiteral("geometry")).toObject().value(QStringLiteral("coordinates")).toArray().size(), 51);
}

void TestPlanCli::randomStartsMatchEvaluate()
{
    const QString planRuns = m_dir.filePath(QStringLiteral("random-plan.json")), evalRuns = m_dir.filePath(QStringLiteral("random-eval.json"));
    const QString json = m_dir.filePath(QStringLiteral("random.json"));
    const Result e = patrol({QStringLiteral("evaluate"), QStringLiteral("--cells"), m_cells, QStringLiteral("--policy"), QStringLiteral("random"),
                             QStringLiteral("--agents"), QStringLiteral("3"), QStringLiteral("--init"), QStringLiteral("random"),
                             QStringLiteral("--episodes"), QStringLiteral("3"), QStringLiteral("--seed"), QStringLiteral("11"),
                             QStringLiteral("--runs"), evalRuns});
    QVERIFY2(e.code == 0, qPrintable(e.err));
    const Result r = patrol({QStringLiteral("plan"), QStringLiteral("--cells"), m_cells, QStringLiteral("--agents"), QStringLiteral("3"),
                             QStringLiteral("--init"), QStringLiteral("random"), QStringLiteral("--episodes"), QStringLiteral("3"),
                             QStringLiteral("--seed"), QStringLiteral("11"), QStringLiteral("--psi"), QStringLiteral("5"),
                             QStringLiteral("--seconds"), QStringLiteral("1"), QStringLiteral("--runs"), planRuns, QStringLiteral("--json"), json});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    const QJsonArray a = readJson(planRuns).value(QStringLiteral("episodes")).toArray(), b = readJson(evalRuns).value(QStringLiteral("episodes")).toArray();
    QCOMPARE(a.size(), 3);
    for (int k = 0; k < 3; ++k) {
        QCOMPARE(a[k].toObject().value(QStringLiteral("starts")), b[k].toObject().value(QStringLiteral("starts")));
        QCOMPARE(a[k].toObject().value(QStringLiteral("routes")).toArray()[0].toArray().size(), 50); // post-step
    }
    const QJsonObject p = readJson(json).value(QStringLiteral("plans")).toArray()[0].toObject();
    const QJsonObject per = p.value(QStringLiteral("per_episode")).toObject();
    QCOMPARE(per.value(QStringLiteral("covered")).toArray().size(), 3);
    double sum = 0.0;
    for (const QJsonValue v : per.value(QStringLiteral("covered")).toArray())
        sum += v.toDouble();
    QCOMPARE(p.value(QStringLiteral("covered")).toDouble(), sum / 3.0);
    QCOMPARE(p.value(QStringLiteral("episodes")).toInt(), 3);
}

void TestPlanCli::givenStarts()
{
    const QString starts = write(QStringLiteral("starts.json"), "[[10, 20], [30, 30]]");
    const QString runs = m_dir.filePath(QStringLiteral("given-runs.json"));
    const Result r = patrol({QStringLiteral("plan"), QStringLiteral("--cells"), m_cells, QStringLiteral("--agents"), QStringLiteral("2"),
                             QStringLiteral("--starts"), starts, QStringLiteral("--psi"), QStringLiteral("3"), QStringLiteral("--seconds"),
                             QStringLiteral("2"), QStringLiteral("--runs"), runs});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    QVERIFY(r.out.contains(QStringLiteral("| Plan | given | 2 | ")));
    const QJsonArray episodes = readJson(runs).value(QStringLiteral("episodes")).toArray();
    QCOMPARE(episodes.size(), 2);
    QCOMPARE(episodes[1].toObject().value(QStringLiteral("starts")).toArray(), (QJsonArray{30, 30}));
}

void TestPlanCli::tables_data()
{
    QTest::addColumn<QString>("format");
    QTest::addColumn<QString>("header");
    QTest::addColumn<QString>("row");
    // ComparisonTable's layouts: CSV with the method, episodes and spread; LaTeX in a tabular.
    QTest::newRow("csv") << "csv" << "Method,LoS,Init,N,Episodes,W3,W5,W10,W20,Entropy," << "Planner,Plan,best,2,1,";
    QTest::newRow("latex") << "latex" << "LoS & Init & N & $W_{3}$" << "Plan & best & 2 & ";
    QTest::newRow("md") << "md" << "| LoS | Init | N | W3" << "| Plan | best | 2 | ";
}

void TestPlanCli::tables()
{
    QFETCH(QString, format);
    QFETCH(QString, header);
    QFETCH(QString, row);
    const Result r = patrol({QStringLiteral("plan"), QStringLiteral("--cells"), m_cells, QStringLiteral("--agents"), QStringLiteral("2"),
                             QStringLiteral("--init"), QStringLiteral("best"), QStringLiteral("--psi"), QStringLiteral("3"),
                             QStringLiteral("--seconds"), QStringLiteral("2"), QStringLiteral("--table"), format});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    QVERIFY2(r.out.contains(header), qPrintable(r.out));
    QVERIFY2(r.out.contains(row), qPrintable(r.out));
}

void TestPlanCli::randomisedRunsAreAudited()
{
    const QString json = m_dir.filePath(QStringLiteral("mixed.json")), runs = m_dir.filePath(QStringLiteral("mixed-runs.json")),
                  audit = m_dir.filePath(QStringLiteral("mixed-audit.json"));
    const Result r = patrol({QStringLiteral("plan"), QStringLiteral("--randomised"), QStringLiteral("--cells"), m_cells, QStringLiteral("--agents"),
                             QStringLiteral("5"), QStringLiteral("--init"), QStringLiteral("best"), QStringLiteral("--episodes"), QStringLiteral("40"),
                             QStringLiteral("--seed"), QStringLiteral("3"), QStringLiteral("--target"), QStringLiteral("0.9"), QStringLiteral("--pool"),
                             QStringLiteral("40"), QStringLiteral("--runs"), runs, QStringLiteral("--json"), json, QStringLiteral("--trade-off"),
                             QStringLiteral("0.9,1")});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    QVERIFY2(r.out.contains(QStringLiteral("| Randomised | Mix | best | 5 | ")), qPrintable(r.out));
    QVERIFY(r.out.contains(QStringLiteral("| Planner | Bound | best | 5 | ")));
    QVERIFY(r.out.contains(QStringLiteral("positional predictability: randomised ")));
    QVERIFY(r.out.contains(QStringLiteral("): met")));

    // The runs file is the usual one: the replay reads it and `patrol audit` measures it.
    const EpisodeReplay::RunsFile file = EpisodeReplay::readRunsJson(runs);
    QCOMPARE(file.policy, QStringLiteral("randomised planner"));
    QCOMPARE(file.episodes.size(), size_t(40));
    const Result a = patrol({QStringLiteral("audit"), QStringLiteral("--cells"), m_cells, QStringLiteral("--runs"), runs, QStringLiteral("--json"), audit});
    QVERIFY2(a.code == 0, qPrintable(a.err));
    const QJsonObject measured = readJson(audit).value(QStringLiteral("policies")).toArray().first().toObject();
    const QJsonObject plan = readJson(json);
    QCOMPARE(measured.value(QStringLiteral("positional_predictability")).toDouble(), plan.value(QStringLiteral("positional_predictability")).toDouble());
    QVERIFY(plan.value(QStringLiteral("positional_predictability")).toDouble() < 1.0);
    // Each episode is the pool plan it drew: its W_ψ per the pool, so the episodes' mean is the W printed.
    const QJsonArray draws = plan.value(QStringLiteral("draws")).toArray(),
                     poolW = plan.value(QStringLiteral("start_sets")).toArray().first().toObject().value(QStringLiteral("pool_W")).toArray();
    QCOMPARE(draws.size(), 40);
    double meanW20 = 0.0;
    for (const QJsonValue &d : draws)
        meanW20 += poolW[d.toInt()].toArray()[3].toDouble() / 40.0;
    const double printed = plan.value(QStringLiteral("coverage")).toObject().value(QStringLiteral("W_raw")).toObject().value(QStringLiteral("20")).toDouble();
    QVERIFY2(std::abs(meanW20 - printed) < 1e-12, qPrintable(QStringLiteral("%1 vs %2").arg(meanW20).arg(printed)));

    // The trade-off: the deterministic plan, then the mix at 0.9 (the run itself, re-mixed on the
    // same pool: the same W and predictability) and at 1.0.
    QVERIFY(r.out.contains(QStringLiteral("| Policy | Target | W3 | W5 | W10 | W20 | Positional predictability |")));
    const QJsonArray tradeOff = plan.value(QStringLiteral("trade_off")).toArray();
    QCOMPARE(tradeOff.size(), 3);
    const QJsonObject fixed = tradeOff[0].toObject(), again = tradeOff[1].toObject(), full = tradeOff[2].toObject();
    QCOMPARE(fixed.value(QStringLiteral("policy")).toString(), QStringLiteral("planner"));
    QVERIFY(fixed.value(QStringLiteral("target")).isNull());
    QCOMPARE(fixed.value(QStringLiteral("positional_predictability")).toDouble(), 1.0);
    QCOMPARE(again.value(QStringLiteral("target")).toDouble(), 0.9);
    QCOMPARE(again.value(QStringLiteral("positional_predictability")).toDouble(), plan.value(QStringLiteral("positional_predictability")).toDouble());
    QCOMPARE(again.value(QStringLiteral("w")).toObject().value(QStringLiteral("20")).toDouble(), printed);
    QCOMPARE(full.value(QStringLiteral("target")).toDouble(), 1.0);
    QVERIFY(full.value(QStringLiteral("positional_predictability")).toDouble() <= 1.0);
}

void TestPlanCli::randomisedFromRandomStarts()
{
    // With random starts every episode starts where `patrol evaluate --init random` starts it, and
    // draws from a pool of its own; the runs file is audited as any other.
    const QString json = m_dir.filePath(QStringLiteral("mixed-random.json")), runs = m_dir.filePath(QStringLiteral("mixed-random-runs.json")),
                  greedyRuns = m_dir.filePath(QStringLiteral("greedy-random-runs.json")), audit = m_dir.filePath(QStringLiteral("mixed-random-audit.json"));
    const Result r = patrol({QStringLiteral("plan"), QStringLiteral("--randomised"), QStringLiteral("--cells"), m_cells, QStringLiteral("--agents"),
                             QStringLiteral("3"), QStringLiteral("--init"), QStringLiteral("random"), QStringLiteral("--episodes"), QStringLiteral("8"),
                             QStringLiteral("--seed"), QStringLiteral("11"), QStringLiteral("--pool"), QStringLiteral("24"), QStringLiteral("--runs"), runs,
                             QStringLiteral("--json"), json});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    QVERIFY2(r.out.contains(QStringLiteral("| Randomised | Mix | random | 3 | ")), qPrintable(r.out));
    QVERIFY(r.out.contains(QStringLiteral("mean over 8 start sets")));
    const Result g = patrol({QStringLiteral("evaluate"), QStringLiteral("--cells"), m_cells, QStringLiteral("--agents"), QStringLiteral("3"),
                             QStringLiteral("--init"), QStringLiteral("random"), QStringLiteral("--episodes"), QStringLiteral("8"), QStringLiteral("--seed"),
                             QStringLiteral("11"), QStringLiteral("--runs"), greedyRuns});
    QVERIFY2(g.code == 0, qPrintable(g.err));
    const QJsonArray mixed = readJson(runs).value(QStringLiteral("episodes")).toArray(), greedy = readJson(greedyRuns).value(QStringLiteral("episodes")).toArray();
    QCOMPARE(mixed.size(), 8);
    const QJsonObject plan = readJson(json);
    const QJsonArray sets = plan.value(QStringLiteral("start_sets")).toArray();
    QCOMPARE(sets.size(), 8);
    for (int k = 0; k < 8; ++k) {
        QCOMPARE(mixed[k].toObject().value(QStringLiteral("starts")), greedy[k].toObject().value(QStringLiteral("starts")));
        QCOMPARE(sets[k].toObject().value(QStringLiteral("starts")), mixed[k].toObject().value(QStringLiteral("starts")));
        QCOMPARE(sets[k].toObject().value(QStringLiteral("pool_size")).toInt(), 3); // 24 plans shared out among 8 sets (fewer would mean duplicates)
    }
    const Result a = patrol({QStringLiteral("audit"), QStringLiteral("--cells"), m_cells, QStringLiteral("--runs"), runs, QStringLiteral("--json"), audit});
    QVERIFY2(a.code == 0, qPrintable(a.err));
    QCOMPARE(readJson(audit).value(QStringLiteral("policies")).toArray().first().toObject().value(QStringLiteral("positional_predictability")).toDouble(),
             plan.value(QStringLiteral("positional_predictability")).toDouble());
}

void TestPlanCli::randomisedRejectsBadInput_data()
{
    QTest::addColumn<QStringList>("extra");
    QTest::addColumn<QString>("message");
    QTest::newRow("start mode") << QStringList{"--agents", "2", "--init", "centre"} << "--init: unknown start mode \"centre\": expected random, best or hybrid";
    QTest::newRow("target") << QStringList{"--agents", "2", "--init", "best", "--target", "1.5"} << "--target: expected a fraction 0..1";
    QTest::newRow("objective") << QStringList{"--agents", "2", "--init", "best", "--objective", "top"} << "--objective: expected predictability or entropy-rate";
    QTest::newRow("pool") << QStringList{"--agents", "2", "--init", "best", "--pool", "0"} << "--pool";
    QTest::newRow("unknown flag") << QStringList{"--agents", "2", "--init", "best", "--fast"} << "--fast: unknown option";
    QTest::newRow("trade-off target") << QStringList{"--agents", "2", "--init", "best", "--trade-off", "0.9,2"} << "--trade-off: expected fractions 0..1, got \"2\"";
}

void TestPlanCli::randomisedRejectsBadInput()
{
    QFETCH(QStringList, extra);
    QFETCH(QString, message);
    const QString out = m_dir.filePath(QStringLiteral("never-mixed.json"));
    QStringList args{QStringLiteral("plan"), QStringLiteral("--randomised"), QStringLiteral("--cells"), m_cells, QStringLiteral("--json"), out};
    args << extra;
    const Result r = patrol(args);
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains(message), qPrintable(r.err));
    QVERIFY(r.err.startsWith(QStringLiteral("patrol plan: ")));
    QVERIFY(!QFile::exists(out));
}

void TestPlanCli::rejectsBadInput_data()
{
    QTest::addColumn<QStringList>("extra");
    QTest::addColumn<QString>("message");
    QTest::newRow("no agents") << QStringList{"--init", "best"} << "--agents: the number of patrols is required";
    QTest::newRow("no init") << QStringList{"--agents", "2"} << "--init";
    QTest::newRow("N = 31 with best") << QStringList{"--agents", "31", "--init", "best"} << "--agents: at most 30";
    QTest::newRow("psi 0") << QStringList{"--agents", "2", "--init", "best", "--psi", "0"} << "--psi";
    QTest::newRow("psi 101") << QStringList{"--agents", "2", "--init", "best", "--psi", "3,101"} << "--psi: expected percentages 1..100";
    QTest::newRow("psi twice") << QStringList{"--agents", "2", "--init", "best", "--psi", "3,3"} << "listed twice";
    QTest::newRow("objective") << QStringList{"--agents", "2", "--init", "best", "--objective", "crimes"} << "--objective: expected top or sigma";
    QTest::newRow("convention") << QStringList{"--agents", "2", "--init", "best", "--convention", "pre"} << "--convention: expected post-step or with-starts";
    QTest::newRow("seconds") << QStringList{"--agents", "2", "--init", "best", "--seconds", "0"} << "--seconds";
    QTest::newRow("table") << QStringList{"--agents", "2", "--init", "best", "--table", "html"} << "--table";
    QTest::newRow("runs with several psi") << QStringList{"--agents", "2", "--init", "best", "--runs", "x.json"} << "--runs";
    QTest::newRow("unknown flag") << QStringList{"--agents", "2", "--init", "best", "--fast"} << "--fast: unknown option";
    QTest::newRow("starts of the wrong size") << QStringList{"--agents", "3", "--starts", "STARTS"} << "--starts";
    QTest::newRow("missing cells file") << QStringList{"--agents", "2", "--init", "best", "--cells", "/nonexistent/cells.jsonl"} << "/nonexistent/cells.jsonl";
}

void TestPlanCli::rejectsBadInput()
{
    QFETCH(QStringList, extra);
    QFETCH(QString, message);
    const QString out = m_dir.filePath(QStringLiteral("never.json"));
    QStringList args{QStringLiteral("plan"), QStringLiteral("--cells"), m_cells, QStringLiteral("--json"), out};
    const QString starts = write(QStringLiteral("bad-starts.json"), "[[1, 2]]");
    for (QString &a : extra)
        a.replace(QStringLiteral("STARTS"), starts);
    args << extra;
    const Result r = patrol(args);
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains(message), qPrintable(r.err));
    QVERIFY(r.err.startsWith(QStringLiteral("patrol plan: ")));
    QVERIFY(!QFile::exists(out));
}

QTEST_GUILESS_MAIN(TestPlanCli)
#include "TestPlanCli.moc"
