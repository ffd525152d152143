// The route replay on a real greedy evaluation of the Mesa sample: the runs file written
// as `patrol evaluate --runs` writes it is read back, and the replay places every patrol at the
// recorded node for every t; its visit counts, observation windows, masks and reward terms equal
// those of an independent live run of the environment with the greedy policy; its Top_ψ counters
// at t = T equal CoverageMetrics' per-episode coverage for both route kinds; broken runs files are
// refused with messages naming the file and the field.

#include "MesaSample.h"
#include "PatrolError.h"
#include "env/BatchedPatrolEnv.h"
#include "env/CoverageMetrics.h"
#include "env/EvaluationRunner.h"
#include "env/GreedyPolicy.h"
#include "env/PatrolGraph.h"
#include "eval/EpisodeReplay.h"
#include "grid/GridBuilder.h"
#include "TestPaths.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

#include <gdal_priv.h>

using namespace patrol;

class TestEpisodeReplay : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void initTestCase();
    void timelineMatchesRunsFile_data();
    void timelineMatchesRunsFile();
    void framesMatchLiveEnvironment();
    void topCountersMatchCoverage_data();
    void topCountersMatchCoverage();
    void postStepRunReplays();
    void brokenRunsFiles_data();
    void brokenRunsFiles();

private:
    QJsonObject runsObject() const;
    QString writeRuns(const QJsonObject &o, const QString &name) const;

    std::shared_ptr<const PatrolGraph> m_graph;
    EvaluationResult m_result;
    QTemporaryDir m_dir;
    QString m_runsPath;
    static constexpr uint64_t kSeed = 11;
    static constexpr int kEpisodes = 3;
};

void TestEpisodeReplay::initTestCase()
{
    GDALAllRegister();
    if (!QFile::exists(TestPaths::sampleData(u"/mesa/streets.shp")))
        QFAIL("sample data missing: run scripts/setup.sh");
    GridRequest request = patrol::test::mesaSampleRequest();
    const CellTable cells = GridBuilder::build(request).cells;
    QCOMPARE(cells.size(), 311);
    m_graph = std::make_shared<const PatrolGraph>(cells);

    // The greedy from random starts, as the Evaluation dock and `patrol evaluate` run it.
    EvaluationRequest eval;
    eval.scenario.agents = 5;
    eval.scenario.lineOfSight = GreedyPolicy::kGreedyLineOfSight;
    eval.scenario.start = StartMode::Random;
    eval.episodes = kEpisodes;
    eval.seed = kSeed;
    eval.routes = RouteKind::StartAndPostStep;
    GreedyPolicy greedy;
    m_result = EvaluationRunner::run(*m_graph, eval, greedy);
    QVERIFY(m_dir.isValid());
    m_runsPath = writeRuns(runsObject(), QStringLiteral("runs.json"));
}

QJsonObject TestEpisodeReplay::runsObject() const
{
    QJsonObject o = m_result.runsJson();
    o.insert(QStringLiteral("cells"), QStringLiteral("mesa.jsonl")); // as patrol evaluate adds it
    return o;
}

QString TestEpisodeReplay::writeRuns(const QJsonObject &o, const QString &name) const
{
    const QString path = m_dir.filePath(name);
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly))
        return {};
    f.write(QJsonDocument(o).toJson());
    return path;
}

void TestEpisodeReplay::timelineMatchesRunsFile_data()
{
    QTest::addColumn<int>("episode");
    for (int k = 0; k < kEpisodes; ++k)
        QTest::addRow("episode %d", k) << k;
}

void TestEpisodeReplay::timelineMatchesRunsFile()
{
    QFETCH(int, episode);
    const EpisodeReplay replay = EpisodeReplay::fromRunsJson(m_runsPath, m_graph, episode);
    QCOMPARE(replay.frameCount(), 51);
    QCOMPARE(replay.agents(), 5);
    QCOMPARE(replay.routeKind(), RouteKind::StartAndPostStep);
    // The runs file itself, parsed here independently of the reader.
    QFile f(m_runsPath);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QJsonObject run = QJsonDocument::fromJson(f.readAll()).object().value(QStringLiteral("episodes")).toArray()[episode].toObject();
    const QJsonArray routes = run.value(QStringLiteral("routes")).toArray();
    QCOMPARE(routes.size(), 5);
    for (int i = 0; i < 5; ++i) {
        const QJsonArray route = routes[i].toArray();
        QCOMPARE(route.size(), 51);
        QCOMPARE(replay.node(0, i), run.value(QStringLiteral("starts")).toArray()[i].toInt());
        for (int t = 0; t <= 50; ++t)
            QCOMPARE(replay.node(t, i), route[t].toInt());
        QCOMPARE(replay.route(i).size(), size_t(51));
    }
    // Visited at the end (greedy: vis > 0) equals the file's visited set.
    std::vector<int> visited;
    for (int v = 0; v < m_graph->nodeCount(); ++v)
        if (replay.frame(50).visits[static_cast<size_t>(v)] > 0)
            visited.push_back(v);
    std::vector<int> expected;
    for (const QJsonValue &v : run.value(QStringLiteral("visited")).toArray())
        expected.push_back(v.toInt());
    QCOMPARE(visited, expected);
    // The clock: 10 minutes a step, 8 h 20 min at t = 50.
    QCOMPARE(EpisodeReplay::minutesIntoShift(12), 120);
    QCOMPARE(EpisodeReplay::minutesIntoShift(50), 500);
}

void TestEpisodeReplay::framesMatchLiveEnvironment()
{
    // Episode 1 played live: E = 1, episode index 1 (generator episodeSeed(seed, 1)), greedy actions.
    const EpisodeReplay replay = EpisodeReplay::fromRunsJson(m_runsPath, m_graph, 1);
    const ScenarioConfig &config = m_result.scenario;
    BatchedPatrolEnv env(*m_graph, config, 1, kSeed);
    const int n = config.agents, d = env.observationSize(), box = 13 * 13;
    QCOMPARE(replay.windowRows(), 13);
    QCOMPARE(replay.windowCols(), 13);
    std::vector<float> obs(static_cast<size_t>(n * d)), masks(static_cast<size_t>(n * 9));
    std::vector<double> rewards(static_cast<size_t>(n));
    std::vector<int32_t> actions(static_cast<size_t>(n));
    const EnvBuffers out{obs.data(), masks.data(), rewards.data()};
    env.reset(1, out);
    GreedyPolicy greedy;
    const PolicyInput input = PolicyInput::fromEnv(env, obs.data(), masks.data());
    for (int t = 0;; ++t) {
        const ReplayFrame &f = replay.frame(t);
        QCOMPARE(f.t, t);
        for (int v = 0; v < m_graph->nodeCount(); ++v) {
            QCOMPARE(f.visits[static_cast<size_t>(v)], env.visits(0)[v]);
            QVERIFY(f.remaining[static_cast<size_t>(v)] == m_graph->est(v) / std::max(env.visits(0)[v], 1));
        }
        for (int i = 0; i < n; ++i) {
            const ReplayPatrol &p = f.patrols[static_cast<size_t>(i)];
            QCOMPARE(p.node, env.positions()[i]);
            const float *o = obs.data() + static_cast<size_t>(i) * d + n;
            QCOMPARE(p.crimes, std::vector<float>(o, o + box));
            QCOMPARE(p.visits, std::vector<float>(o + box, o + 2 * box));
            QCOMPARE(std::vector<float>(p.mask.begin(), p.mask.end()), std::vector<float>(masks.begin() + i * 9, masks.begin() + i * 9 + 9));
            // The centre of the window is the patrol's own node: CRIMES round(est/vis), VISITS vis.
            QCOMPARE(p.visits[static_cast<size_t>(6 * 13 + 6)], static_cast<float>(env.visits(0)[p.node]));
            if (t == 0) {
                QCOMPARE(p.action, -1);
                QVERIFY(p.reward.total == 0.0);
            } else {
                QCOMPARE(p.action, actions[static_cast<size_t>(i)]);
                QVERIFY(p.reward.ratio == env.rewardRatios()[i]);
                QVERIFY(p.reward.explorationBonus == env.explorationBonuses()[i]);
                QVERIFY(p.reward.lowInterestPenalty == env.lowInterestPenalties()[i]);
                QVERIFY(p.reward.individual == env.individualRewards()[i]);
                QVERIFY(p.reward.cooperativeSum == env.cooperativeSums()[0]);
                QVERIFY(p.reward.total == rewards[static_cast<size_t>(i)]);
                QVERIFY(p.reward.individual == p.reward.ratio + p.reward.explorationBonus + p.reward.lowInterestPenalty);
            }
        }
        if (env.done())
            break;
        greedy.act(input, actions.data());
        env.step(actions.data(), out);
    }
    QCOMPARE(env.stepCount(), 50);
}

void TestEpisodeReplay::topCountersMatchCoverage_data()
{
    QTest::addColumn<int>("episode");
    for (int k = 0; k < kEpisodes; ++k)
        QTest::addRow("episode %d", k) << k;
}

void TestEpisodeReplay::topCountersMatchCoverage()
{
    QFETCH(int, episode);
    const EpisodeReplay replay = EpisodeReplay::fromRunsJson(m_runsPath, m_graph, episode);
    const EpisodeRun &run = m_result.runs[static_cast<size_t>(episode)];
    const CoverageResult single = CoverageMetrics::compute(*m_graph, {run}, 5, 50, false);
    for (size_t q = 0; q < CoverageMetrics::kPsi.size(); ++q) {
        const PsiCoverage &c = single.psi[q];
        QCOMPARE(static_cast<int>(replay.topCells(static_cast<int>(q)).size()), c.topSize);
        QCOMPARE(c.topSize, CoverageMetrics::topSize(308, CoverageMetrics::kPsi[q]));
        // At t = T the counter is the episode's coverage of Top_ψ.
        QCOMPARE(static_cast<double>(replay.frame(50).topVisited[q]) / c.topSize, c.perEpisode->mean);
        // Counters never decrease and equal a count of the visited set at t.
        for (int t = 0; t <= 50; ++t) {
            int count = 0;
            for (int v : replay.topCells(static_cast<int>(q)))
                count += replay.frame(t).visits[static_cast<size_t>(v)] > 0 ? 1 : 0;
            QCOMPARE(replay.frame(t).topVisited[q], count);
            if (t > 0)
                QVERIFY(replay.frame(t).topVisited[q] >= replay.frame(t - 1).topVisited[q]);
        }
    }
    // Top_ψ is the head of the est ranking.
    const auto &ranked = m_graph->zoneNodesByEstDescending();
    const auto &top3 = replay.topCells(EpisodeReplay::psiIndex(3));
    QCOMPARE(top3, std::vector<int>(ranked.begin(), ranked.begin() + 9)); // floor(308·3/100) = 9
}

void TestEpisodeReplay::postStepRunReplays()
{
    // The same episode recorded the MARL way (50 post-step nodes): the same timeline; visited
    // counts a start node only when a patrol comes back to it (CoverageMetrics' PostStep rule).
    EpisodeRun run = m_result.runs[0];
    for (auto &route : run.routes)
        route.erase(route.begin());
    run.counts.assign(static_cast<size_t>(m_graph->nodeCount()), 0);
    run.visited.clear();
    for (const auto &route : run.routes)
        for (int v : route)
            ++run.counts[static_cast<size_t>(v)];
    for (int v = 0; v < m_graph->nodeCount(); ++v)
        if (run.counts[static_cast<size_t>(v)] > 0)
            run.visited.push_back(v);
    const EpisodeReplay postStep(m_graph, m_result.scenario, run, RouteKind::PostStep);
    const EpisodeReplay greedyKind(m_graph, m_result.scenario, m_result.runs[0], RouteKind::StartAndPostStep);
    for (int t = 0; t <= 50; ++t)
        for (int i = 0; i < 5; ++i)
            QCOMPARE(postStep.node(t, i), greedyKind.node(t, i));
    QCOMPARE(postStep.frame(50).visits, greedyKind.frame(50).visits);
    const CoverageResult c = CoverageMetrics::compute(*m_graph, {run}, 5, 50, false);
    for (size_t q = 0; q < CoverageMetrics::kPsi.size(); ++q)
        QCOMPARE(static_cast<double>(postStep.frame(50).topVisited[q]) / c.psi[q].topSize, c.psi[q].perEpisode->mean);
    for (int i = 0; i < 5; ++i) {
        const int start = run.starts[static_cast<size_t>(i)];
        const auto &route = run.routes[static_cast<size_t>(i)];
        bool again = false;
        for (const auto &r : run.routes)
            again = again || std::find(r.begin(), r.end(), start) != r.end();
        QCOMPARE(postStep.visitedBy(50, start), again);
        QVERIFY(!postStep.visitedBy(0, start));
        QVERIFY(greedyKind.visitedBy(0, start));
        QVERIFY(postStep.visitedBy(1, route[0]));
    }
}

void TestEpisodeReplay::brokenRunsFiles_data()
{
    QTest::addColumn<QString>("change");
    QTest::addColumn<QString>("expected"); // part of the message, after the file name
    QTest::newRow("no episodes") << "drop episodes" << "field \"episodes\" is missing";
    QTest::newRow("bad route kind") << "routes=zigzag" << "field \"routes\": expected \"post_step\" or \"start_and_post_step\"";
    QTest::newRow("episode out of range") << "episode 7" << "field \"episodes\": no episode 7 (the file holds 3)";
    QTest::newRow("short route") << "shorten route 2" << "episodes[0].routes[2]: 50 nodes, expected 51";
    QTest::newRow("node out of range") << "node 99999" << "episodes[0].routes[1][10]: node 99999 is out of range 0..310";
    QTest::newRow("jump") << "jump" << "episodes[0].routes[0][20]: node";
    QTest::newRow("no starts") << "drop starts" << "episodes[0]: field \"starts\" is missing";
    QTest::newRow("not a number") << "node text" << "episodes[0].routes[0][3]: expected an integer node id";
}

void TestEpisodeReplay::brokenRunsFiles()
{
    QFETCH(QString, change);
    QFETCH(QString, expected);
    QJsonObject o = runsObject();
    QJsonArray episodes = o.value(QStringLiteral("episodes")).toArray();
    QJsonObject e0 = episodes[0].toObject();
    QJsonArray routes = e0.value(QStringLiteral("routes")).toArray();
    int episode = 0;
    const auto setNode = [&](int i, int k, const QJsonValue &v) {
        QJsonArray r = routes[i].toArray();
        r[k] = v;
        routes[i] = r;
    };
    if (change == QLatin1String("drop episodes"))
        o.remove(QStringLiteral("episodes"));
    else if (change == QLatin1String("routes=zigzag"))
        o.insert(QStringLiteral("routes"), QStringLiteral("zigzag"));
    else if (change == QLatin1String("episode 7"))
        episode = 7;
    else if (change == QLatin1String("shorten route 2")) {
        QJsonArray r = routes[2].toArray();
        r.removeLast();
        routes[2] = r;
    } else if (change == QLatin1String("node 99999"))
        setNode(1, 10, 99999);
    else if (change == QLatin1String("jump")) {
        // A node far from where the patrol is at step 19 (more than one cell away).
        const int from = routes[0].toArray()[19].toInt();
        int far = 0;
        for (int v = 0; v < m_graph->nodeCount(); ++v)
            if (std::abs(m_graph->row(v) - m_graph->row(from)) > 2)
                far = v;
        setNode(0, 20, far);
    } else if (change == QLatin1String("drop starts"))
        e0.remove(QStringLiteral("starts"));
    else if (change == QLatin1String("node text"))
        setNode(0, 3, QStringLiteral("x"));
    e0.insert(QStringLiteral("routes"), routes);
    episodes[0] = e0;
    if (o.contains(QStringLiteral("episodes")))
        o.insert(QStringLiteral("episodes"), episodes);
    const QString path = writeRuns(o, QStringLiteral("broken.json"));
    try {
        EpisodeReplay::fromRunsJson(path, m_graph, episode);
        QFAIL("a broken runs file was accepted");
    } catch (const PatrolError &err) {
        QVERIFY2(err.message().startsWith(path + QLatin1Char(':')), qPrintable(err.message()));
        QVERIFY2(err.message().contains(expected), qPrintable(err.message()));
    }
}

QTEST_GUILESS_MAIN(TestEpisodeReplay)
#include "TestEpisodeReplay.moc"
