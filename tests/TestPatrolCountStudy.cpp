// The patrol-count study: the knee rule on hand-made curves, the greedy values on Mesa
// against tests/data/mesa-reference/expected.md, methods that only run with some N, episodes,
// errors and cancellation.

#include "MesaSample.h"
#include "CellTable.h"
#include "Feedback.h"
#include "GridCli.h"
#include "PatrolError.h"
#include "env/GreedyPolicy.h"
#include "env/PatrolGraph.h"
#include "eval/PatrolCountStudy.h"
#include "grid/GridBuilder.h"
#include "TestPaths.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QTemporaryDir>
#include <QTest>

#include <gdal_priv.h>

#include <cmath>

using namespace patrol;

class TestPatrolCountStudy : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void initTestCase();
    void knee_data();
    void knee();
    void mesaGreedyBest_data();
    void mesaGreedyBest();
    void mesaCurveAndOutputs();
    void agentList();
    void methodsWithFixedN();
    void randomStartEpisodes();
    void errors_data();
    void errors();
    void cancel();
    void cli();

private:
    CellTable m_mesa;       // snapped Mesa table, built from the sample (as TestGreedyMesa)
    CellTable m_reference;  // the committed reference table (no sample needed)
};

void TestPatrolCountStudy::initTestCase()
{
    GDALAllRegister();
    m_reference = CellTable::readJsonl(TestPaths::testData(u"/mesa-reference/cells.jsonl"));
    QVERIFY(m_reference.size() > 100);
    if (!QFile::exists(TestPaths::sampleData(u"/mesa/streets.shp")))
        QFAIL("sample data missing: run scripts/setup.sh");
    GridRequest request = patrol::test::mesaSampleRequest();
    m_mesa = GridBuilder::build(request).cells;
    QCOMPARE(m_mesa.size(), 311);
}

void TestPatrolCountStudy::knee_data()
{
    QTest::addColumn<std::vector<int>>("x");
    QTest::addColumn<std::vector<double>>("y");
    QTest::addColumn<int>("knee"); // 0: none
    QTest::addColumn<double>("distance");
    // y' − x' = 0, .35, .30, .15, 0 -> N = 2.
    QTest::newRow("diminishing returns") << std::vector<int>{1, 2, 3, 4, 5} << std::vector<double>{0.0, 0.6, 0.8, 0.9, 1.0} << 2 << 0.35;
    // y = 1 − 2^−N, N = 1..10: y' − x' = 0, .390, .529, .543, .495, ... -> N = 4.
    std::vector<double> halving;
    for (int n = 1; n <= 10; ++n)
        halving.push_back(1.0 - std::pow(0.5, n));
    QTest::newRow("1 - 2^-N") << std::vector<int>{1, 2, 3, 4, 5, 6, 7, 8, 9, 10} << halving << 4 << (0.4375 / (0.5 - std::pow(0.5, 10))) - 1.0 / 3.0;
    // Equal distances at N = 2 and 3 (.25 each, exact in binary): the smaller N.
    QTest::newRow("tie") << std::vector<int>{1, 2, 3, 4, 5} << std::vector<double>{0.0, 0.5, 0.75, 0.9, 1.0} << 2 << 0.25;
    // A late jump: y' − x' = 0, −.05, −.10, .20, 0 -> N = 4.
    QTest::newRow("late") << std::vector<int>{1, 2, 3, 4, 5} << std::vector<double>{0.0, 0.2, 0.4, 0.95, 1.0} << 4 << 0.2;
    // Uneven N: x' = 0, 1/9, 4/9, 1; y' − x' = 0, .389, .356, 0 -> N = 2.
    QTest::newRow("uneven N") << std::vector<int>{1, 2, 5, 10} << std::vector<double>{0.0, 0.5, 0.8, 1.0} << 2 << 0.5 - 1.0 / 9.0;
    // Scale does not matter: the first row times 0.3, plus 0.2.
    QTest::newRow("scaled") << std::vector<int>{1, 2, 3, 4, 5} << std::vector<double>{0.2, 0.38, 0.44, 0.47, 0.5} << 2 << 0.35;
    QTest::newRow("straight line") << std::vector<int>{1, 2, 3, 4} << std::vector<double>{0.25, 0.5, 0.75, 1.0} << 0 << 0.0;
    QTest::newRow("convex") << std::vector<int>{1, 2, 3, 4} << std::vector<double>{1.0, 4.0, 9.0, 16.0} << 0 << 0.0;
    QTest::newRow("flat") << std::vector<int>{1, 2, 3} << std::vector<double>{0.5, 0.5, 0.5} << 0 << 0.0;
    QTest::newRow("decreasing") << std::vector<int>{1, 2, 3} << std::vector<double>{0.9, 0.8, 0.1} << 0 << 0.0;
    QTest::newRow("two points") << std::vector<int>{1, 2} << std::vector<double>{0.0, 1.0} << 0 << 0.0;
}

void TestPatrolCountStudy::knee()
{
    QFETCH(std::vector<int>, x);
    QFETCH(std::vector<double>, y);
    QFETCH(int, knee);
    QFETCH(double, distance);
    double d = -1.0;
    const std::optional<int> k = PatrolCountStudy::knee(x, y, &d);
    QCOMPARE(k.value_or(0), knee);
    QVERIFY2(std::abs(d - distance) < 1e-12, qPrintable(QStringLiteral("%1 vs %2").arg(d, 0, 'g', 17).arg(distance, 0, 'g', 17)));
}

void TestPatrolCountStudy::mesaGreedyBest_data()
{
    // tests/data/mesa-reference/expected.md, "Greedy baseline from the best start".
    QTest::addColumn<int>("agents");
    QTest::addColumn<QList<double>>("w");
    QTest::addColumn<QList<double>>("wRaw");
    QTest::newRow("N = 2") << 2 << QList<double>{0.222, 0.133, 0.067, 0.049}
                           << QList<double>{0.2222222222222222, 0.13333333333333333, 0.06666666666666667, 0.04918032786885246};
    QTest::newRow("N = 5") << 5 << QList<double>{0.667, 0.400, 0.200, 0.115}
                           << QList<double>{0.6666666666666666, 0.4, 0.2, 0.11475409836065574};
    QTest::newRow("N = 10") << 10 << QList<double>{1.000, 0.667, 0.367, 0.213}
                            << QList<double>{1.0, 0.6666666666666666, 0.36666666666666664, 0.21311475409836064};
}

void TestPatrolCountStudy::mesaGreedyBest()
{
    QFETCH(int, agents);
    QFETCH(QList<double>, w);
    QFETCH(QList<double>, wRaw);
    const PatrolGraph graph(m_mesa);
    PatrolCountStudyConfig config;
    config.scenario.start = StartMode::Best; // ν = −25, α = 5, η = 10 are the defaults
    const PatrolCountStudyResult r = PatrolCountStudy::run(graph, config, {StudyMethod::greedy()});
    QCOMPARE(r.curves.size(), size_t(1));
    const StudyCurve &c = r.curves[0];
    QCOMPARE(c.method, QStringLiteral("Greedy"));
    QCOMPARE(c.points.size(), size_t(10));
    const StudyPoint &p = c.points[static_cast<size_t>(agents - 1)];
    QCOMPARE(p.agents, agents);
    QCOMPARE(p.episodes, 1); // deterministic from the best start
    for (int k = 0; k < 4; ++k) {
        QVERIFY2(*p.w[k] == w[k], qPrintable(QString::number(*p.w[k], 'g', 17)));
        QVERIFY2(*p.wRaw[k] == wRaw[k], qPrintable(QString::number(*p.wRaw[k], 'g', 17)));
    }
    QCOMPARE(p.entropy, 0.0);
}

void TestPatrolCountStudy::mesaCurveAndOutputs()
{
    const PatrolGraph graph(m_mesa);
    PatrolCountStudyConfig config;
    config.scenario.start = StartMode::Best;
    config.minAgents = 2;
    config.maxAgents = 5;
    const PatrolCountStudyResult r = PatrolCountStudy::run(graph, config, {StudyMethod::greedy()});
    const StudyCurve &c = r.curves[0];
    QCOMPARE(c.points.size(), size_t(4));
    QCOMPARE(c.points.front().agents, 2);
    // The knee is the rule applied to the curve's own raw values.
    for (int k = 0; k < 4; ++k) {
        std::vector<int> xs;
        std::vector<double> ys;
        for (const StudyPoint &p : c.points) {
            xs.push_back(p.agents);
            ys.push_back(*p.wRaw[k]);
        }
        QCOMPARE(c.knee[k], PatrolCountStudy::knee(xs, ys));
    }
    const QStringList lines = r.toCsv().split(QLatin1Char('\n'));
    QCOMPARE(lines[0], QStringLiteral("Method,Init,N,Episodes,W3,W5,W10,W20,Entropy,W3_raw,W5_raw,W10_raw,W20_raw,Knee"));
    QVERIFY2(lines[1].startsWith(QStringLiteral("Greedy,best,2,1,0.222,0.133,0.067,0.049,0.00,0.2222222222222222,0.13333333333333333,"
                                                "0.06666666666666667,0.04918032786885246,")),
             qPrintable(lines[1]));
    QVERIFY2(lines[4].startsWith(QStringLiteral("Greedy,best,5,1,0.667,0.400,0.200,0.115,0.00,0.6666666666666666,0.4,0.2,0.11475409836065574,")),
             qPrintable(lines[4]));
    QCOMPARE(lines.size(), 6); // header, 4 points, final empty line
    QVERIFY(!r.toCsv(false).startsWith(QLatin1String("Method")));
    // As comparison-table rows: N = 2..5 from the best start, W3 best at N = 5 (0.667).
    ComparisonTable table;
    r.appendTo(table);
    QCOMPARE(table.rows().size(), size_t(4));
    QCOMPARE(table.bestRows(0), std::vector<int>{3});
    QCOMPARE(table.toMarkdown().split(QLatin1Char('\n'))[2], QStringLiteral("| Greedy | best | 2 | 0.222 | 0.133 | 0.067 | 0.049 | 0.00 |"));
    QCOMPARE(table.spreadText(0, 0), QStringLiteral("mean 0.222, sd 0.000, min 0.222, max 0.222 over 1 episode"));
    const QJsonObject json = r.toJson();
    const QJsonObject first = json.value(QStringLiteral("curves")).toArray().at(0).toObject();
    QCOMPARE(first.value(QStringLiteral("method")).toString(), QStringLiteral("Greedy"));
    QCOMPARE(first.value(QStringLiteral("points")).toArray().at(3).toObject().value(QStringLiteral("W_raw")).toObject().value(QStringLiteral("20")).toDouble(),
             0.11475409836065574);
    QCOMPARE(json.value(QStringLiteral("config")).toObject().value(QStringLiteral("max_agents")).toInt(), 5);
}

void TestPatrolCountStudy::agentList()
{
    // The paper's N = 2, 5, 10 only; W3 from expected.md; the knee rule on uneven N: with
    // W3 = 2/9, 6/9, 1 at N = 2, 5, 10, y' − x' at N = 5 is (4/9)/(7/9) − 3/8 = 4/7 − 3/8 > 0.
    const PatrolGraph graph(m_mesa);
    PatrolCountStudyConfig config;
    config.scenario.start = StartMode::Best;
    config.agentList = {2, 5, 10};
    const PatrolCountStudyResult r = PatrolCountStudy::run(graph, config, {StudyMethod::greedy()});
    const StudyCurve &c = r.curves[0];
    QCOMPARE(c.points.size(), size_t(3));
    QCOMPARE(c.points[1].agents, 5);
    QCOMPARE(*c.points[0].wRaw[0], 0.2222222222222222);
    QCOMPARE(*c.points[1].wRaw[0], 0.6666666666666666);
    QCOMPARE(*c.points[2].wRaw[0], 1.0);
    QCOMPARE(c.knee[0], std::optional<int>(5));
    QCOMPARE(r.config.toJson().value(QStringLiteral("agents")).toArray(), (QJsonArray{2, 5, 10}));
    config.agentList = {5, 2};
    QVERIFY_THROWS_EXCEPTION(PatrolError, PatrolCountStudy::run(graph, config, {StudyMethod::greedy()}));
    config.agentList = {2, 31};
    QVERIFY_THROWS_EXCEPTION(PatrolError, PatrolCountStudy::run(graph, config, {StudyMethod::greedy()}));
}

void TestPatrolCountStudy::methodsWithFixedN()
{
    // A method that only runs with N = 3 (a trained network's input fixes its N).
    const PatrolGraph graph(m_reference);
    StudyMethod fixed = StudyMethod::greedy();
    fixed.name = QStringLiteral("only N = 3");
    const auto inner = fixed.make;
    fixed.make = [inner](const ScenarioConfig &s, const PatrolGraph &g) -> std::optional<PolicyChoice> {
        if (s.agents != 3)
            return std::nullopt;
        return inner(s, g);
    };
    PatrolCountStudyConfig config;
    config.scenario.start = StartMode::Best;
    config.maxAgents = 4;
    const PatrolCountStudyResult r = PatrolCountStudy::run(graph, config, {StudyMethod::greedy(), fixed});
    QCOMPARE(r.curves.size(), size_t(2));
    QCOMPARE(r.curves[0].points.size(), size_t(4));
    QCOMPARE(r.curves[1].points.size(), size_t(1));
    QCOMPARE(r.curves[1].points[0].agents, 3);
    QVERIFY(!r.curves[1].knee[0]); // one point: no knee
    QCOMPARE(*r.curves[1].points[0].wRaw[2], *r.curves[0].points[2].wRaw[2]); // the same greedy run
}

void TestPatrolCountStudy::randomStartEpisodes()
{
    const PatrolGraph graph(m_reference);
    PatrolCountStudyConfig config;
    config.scenario.start = StartMode::Random;
    config.minAgents = 2;
    config.maxAgents = 3;
    config.episodes = 4;
    const PatrolCountStudyResult r = PatrolCountStudy::run(graph, config, {StudyMethod::greedy()});
    QCOMPARE(r.curves[0].points.size(), size_t(2));
    for (const StudyPoint &p : r.curves[0].points) {
        QCOMPARE(p.episodes, 4);
        QVERIFY(p.entropy > 0.0); // several random starts: not a single deterministic run
    }
    // Same seed, same values.
    const PatrolCountStudyResult again = PatrolCountStudy::run(graph, config, {StudyMethod::greedy()});
    QCOMPARE(*again.curves[0].points[1].wRaw[3], *r.curves[0].points[1].wRaw[3]);
}

void TestPatrolCountStudy::errors_data()
{
    QTest::addColumn<int>("minAgents");
    QTest::addColumn<int>("maxAgents");
    QTest::addColumn<int>("episodes");
    QTest::addColumn<int>("start");
    QTest::addColumn<QString>("message");
    QTest::newRow("min 0") << 0 << 10 << 100 << int(StartMode::Best) << "--agents: expected a range MIN..MAX with 1 <= MIN <= MAX, got 0..10";
    QTest::newRow("max < min") << 5 << 4 << 100 << int(StartMode::Best) << "--agents: expected a range MIN..MAX with 1 <= MIN <= MAX, got 5..4";
    QTest::newRow("best start > 30") << 1 << 31 << 100 << int(StartMode::Best) << "--agents: at most 30 patrols with --init best, got 31";
    QTest::newRow("episodes 0") << 1 << 10 << 0 << int(StartMode::Random) << "--episodes: expected an integer >= 1, got 0";
}

void TestPatrolCountStudy::errors()
{
    QFETCH(int, minAgents);
    QFETCH(int, maxAgents);
    QFETCH(int, episodes);
    QFETCH(int, start);
    QFETCH(QString, message);
    const PatrolGraph graph(m_reference);
    PatrolCountStudyConfig config;
    config.minAgents = minAgents;
    config.maxAgents = maxAgents;
    config.episodes = episodes;
    config.scenario.start = static_cast<StartMode>(start);
    try {
        PatrolCountStudy::run(graph, config, {StudyMethod::greedy()});
        QFAIL("no error");
    } catch (const PatrolError &e) {
        QCOMPARE(e.message(), message);
    }
    config = PatrolCountStudyConfig{};
    QVERIFY_THROWS_EXCEPTION(PatrolError, PatrolCountStudy::run(graph, config, {}));
}

void TestPatrolCountStudy::cancel()
{
    const PatrolGraph graph(m_reference);
    Feedback feedback;
    feedback.cancel();
    try {
        PatrolCountStudy::run(graph, PatrolCountStudyConfig{}, {StudyMethod::greedy()}, &feedback);
        QFAIL("no error");
    } catch (const PatrolError &e) {
        QCOMPARE(e.message(), QStringLiteral("canceled"));
    }
    // Canceled while the last point is set up: its evaluation stops (it does not run to the end).
    Feedback late;
    StudyMethod cancelling = StudyMethod::greedy();
    const auto inner = cancelling.make;
    cancelling.make = [inner, &late](const ScenarioConfig &s, const PatrolGraph &g) {
        if (s.agents == 3)
            late.cancel();
        return inner(s, g);
    };
    PatrolCountStudyConfig config;
    config.maxAgents = 3;
    config.episodes = 50;
    std::vector<double> progress;
    late.setProgressIntervalMs(0);
    late.setProgressCallback([&progress](double p) { progress.push_back(p); });
    try {
        PatrolCountStudy::run(graph, config, {cancelling}, &late);
        QFAIL("no error");
    } catch (const PatrolError &e) {
        QCOMPARE(e.message(), QStringLiteral("canceled"));
    }
    // Progress went through the first two points (each ending at 100·k/3) and stopped in the third.
    QVERIFY(!progress.empty());
    QVERIFY(std::find(progress.begin(), progress.end(), 200.0 / 3.0) != progress.end());
    QVERIFY(*std::max_element(progress.begin(), progress.end()) < 100.0);
}

void TestPatrolCountStudy::cli()
{
    // `patrol study` writes what PatrolCountStudy::run computes for the same seed.
    QTemporaryDir dir;
    const QString cells = TestPaths::testData(u"/mesa-reference/cells.jsonl");
    const QString json = dir.filePath(QStringLiteral("study.json"));
    const QString table = dir.filePath(QStringLiteral("table.md"));
    const test::CliRun run = test::runPatrol({QStringLiteral("study"), QStringLiteral("--cells"), cells, QStringLiteral("--agents"), QStringLiteral("2,4"),
                                              QStringLiteral("--init"), QStringLiteral("best,random"), QStringLiteral("--episodes"), QStringLiteral("5"),
                                              QStringLiteral("--seed"), QStringLiteral("3"), QStringLiteral("--json"), json, QStringLiteral("--table"), table});
    QVERIFY2(run.exitCode == 0, qPrintable(run.err));
    QFile file(json);
    QVERIFY(file.open(QIODevice::ReadOnly));
    const QJsonArray studies = QJsonDocument::fromJson(file.readAll()).object().value(QStringLiteral("studies")).toArray();
    QCOMPARE(studies.size(), 2);
    const PatrolGraph graph(m_reference);
    PatrolCountStudyConfig config;
    config.agentList = {2, 4};
    config.episodes = 5;
    config.seed = 3;
    config.scenario.start = StartMode::Random;
    const PatrolCountStudyResult r = PatrolCountStudy::run(graph, config, {StudyMethod::greedy()});
    const QJsonArray points = studies[1].toObject().value(QStringLiteral("curves")).toArray()[0].toObject().value(QStringLiteral("points")).toArray();
    QCOMPARE(points.size(), 2);
    for (int p = 0; p < 2; ++p) {
        const QJsonObject raw = points[p].toObject().value(QStringLiteral("W_raw")).toObject();
        QCOMPARE(points[p].toObject().value(QStringLiteral("episodes")).toInt(), 5);
        for (int k = 0; k < 4; ++k)
            QCOMPARE(raw.value(QString::number(CoverageMetrics::kPsi[k])).toDouble(), *r.curves[0].points[p].wRaw[k]);
    }
    QFile md(table);
    QVERIFY(md.open(QIODevice::ReadOnly));
    const QStringList lines = QString::fromUtf8(md.readAll()).split(QLatin1Char('\n'));
    QCOMPARE(lines[0], QStringLiteral("| LoS | Init | N | W3 | W5 | W10 | W20 | Entropy |"));
    QCOMPARE(lines.size(), 7); // header, rule, 2 best rows, 2 random rows, final empty line
    QVERIFY(lines[2].startsWith(QLatin1String("| Greedy | random | 2 | "))); // the paper's order: random first
    QVERIFY(lines[4].startsWith(QLatin1String("| Greedy | best | 2 | ")));
    // Errors name the flag.
    const test::CliRun bad = test::runPatrol({QStringLiteral("study"), QStringLiteral("--cells"), cells, QStringLiteral("--table"), dir.filePath(QStringLiteral("t.txt"))});
    QCOMPARE(bad.exitCode, 1);
    QVERIFY2(bad.err.contains(QLatin1String("expected .csv, .md or .tex")), qPrintable(bad.err));
    const test::CliRun los = test::runPatrol({QStringLiteral("study"), QStringLiteral("--cells"), cells, QStringLiteral("--los"), QStringLiteral("3")});
    QCOMPARE(los.exitCode, 1);
    QVERIFY2(los.err.startsWith(QLatin1String("patrol study: --los:")), qPrintable(los.err));
}

QTEST_GUILESS_MAIN(TestPatrolCountStudy)
#include "TestPatrolCountStudy.moc"
