// PolicyChoice: the rules of model-spec §5 (greedy: L = 6, routes with the start node) and §6.1
// (trained and random: the asked L, the 50 post-step routes; a deterministic policy from the best
// start plays one episode), and proof that every place that plays a policy goes through it: for
// the same choice and seed, `patrol evaluate`, PolicyChoice + EvaluationRunner in-process, the
// Evaluation dock, the Replay dock, the patrol-count study and the report play the same episodes.
#include "GridCli.h"
#include "MesaSample.h"
#include "TestLearnFixtures.h"
#include "TestPaths.h"

#include "CellTable.h"
#include "studio/EvaluationDock.h"
#include "studio/ComparisonTableModel.h"
#include "MapView.h"
#include "PatrolError.h"
#include "studio/ReplayDock.h"
#include "env/CoverageMetrics.h"
#include "env/EvaluationRunner.h"
#include "env/PatrolGraph.h"
#include "eval/EpisodeReplay.h"
#include "eval/PatrolCountStudy.h"
#include "eval/PolicyChoice.h"
#include "grid/GridBuilder.h"
#include "learn/Trainer.h"
#include "report/ReportBuilder.h"

#include <QComboBox>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QLineEdit>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QTest>

#include <gdal_priv.h>

using namespace patrol;
using namespace patrol::studio;

class TestPolicyChoice : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void initTestCase();
    void rules_data();
    void rules();
    void episodesFor_data();
    void episodesFor();
    void trainedErrors();
    void sameEpisodesEverywhere_data();
    void sameEpisodesEverywhere();

private:
    PolicySpec spec(const QString &policy) const;
    static ScenarioConfig scenario(int agents, int lineOfSight, StartMode start);
    QTemporaryDir m_dir;
    QString m_cellsPath;
    QString m_runDir;
    std::shared_ptr<const GridBuildResult> m_result;
    std::shared_ptr<const CellTable> m_cells;
};

void TestPolicyChoice::initTestCase()
{
    GDALAllRegister();
    QVERIFY(m_dir.isValid());
    if (!QFile::exists(TestPaths::sampleData(u"/mesa/streets.shp")))
        QFAIL("sample data missing: run scripts/setup.sh");
    m_result = std::make_shared<const GridBuildResult>(GridBuilder::build(patrol::test::mesaSampleRequest()));
    m_cells = std::make_shared<const CellTable>(m_result->cells);
    m_cellsPath = m_dir.filePath(QStringLiteral("cells.jsonl"));
    m_result->cells.writeJsonl(m_cellsPath);
    // A tiny trained run on these cells (N = 3, L = 1), with checkpoint.pt and best.pt.
    m_runDir = m_dir.filePath(QStringLiteral("run"));
    Trainer trainer(testing::tinySettings(m_cellsPath, m_runDir, 2));
    trainer.run(nullptr);
    QVERIFY(QFile::exists(Trainer::checkpointPath(m_runDir)));
}

ScenarioConfig TestPolicyChoice::scenario(int agents, int lineOfSight, StartMode start)
{
    ScenarioConfig s;
    s.agents = agents;
    s.lineOfSight = lineOfSight;
    s.start = start;
    return s;
}

PolicySpec TestPolicyChoice::spec(const QString &policy) const
{
    if (policy == QLatin1String("greedy"))
        return PolicySpec::greedy();
    if (policy == QLatin1String("random"))
        return PolicySpec::random();
    return PolicySpec::trained(m_runDir, policy == QLatin1String("best") ? RunCheckpoint::Best : RunCheckpoint::Latest);
}

void TestPolicyChoice::rules_data()
{
    QTest::addColumn<QString>("policy");
    QTest::addColumn<int>("askedLos");
    QTest::addColumn<int>("environmentLos");
    QTest::addColumn<bool>("withStart");
    QTest::addColumn<QString>("method");
    QTest::addColumn<QString>("losLabel");
    QTest::newRow("greedy asked L=1") << "greedy" << 1 << 6 << true << "Greedy" << "Greedy";
    QTest::newRow("greedy asked L=3") << "greedy" << 3 << 6 << true << "Greedy" << "Greedy";
    QTest::newRow("random L=3") << "random" << 3 << 3 << false << "Random" << "3";
    QTest::newRow("trained latest") << "latest" << 1 << 1 << false << "VDPPO" << "1";
    QTest::newRow("trained best") << "best" << 1 << 1 << false << "VDPPO (best)" << "1";
}

void TestPolicyChoice::rules()
{
    QFETCH(QString, policy);
    QFETCH(int, askedLos);
    QFETCH(int, environmentLos);
    QFETCH(bool, withStart);
    QFETCH(QString, method);
    QFETCH(QString, losLabel);
    const PatrolGraph graph(*m_cells);
    const ScenarioConfig asked = scenario(3, askedLos, StartMode::Random);
    const PolicyChoice c = PolicyChoice::resolve(spec(policy), asked, graph);
    QCOMPARE(c.scenario.lineOfSight, environmentLos);
    QCOMPARE(c.scenario.agents, 3);
    QCOMPARE(c.routes, withStart ? RouteKind::StartAndPostStep : RouteKind::PostStep);
    QCOMPARE(c.method, method);
    QCOMPARE(c.losLabel, losLabel);
    // The recorded routes: T + 1 nodes with the start, T without.
    const EvaluationResult r = EvaluationRunner::run(graph, c.evaluationRequest(1, 1), *c.policy);
    QCOMPARE(r.runs.front().routes.front().size(), size_t(withStart ? 51 : 50));
}

void TestPolicyChoice::episodesFor_data()
{
    QTest::addColumn<QString>("policy");
    QTest::addColumn<QString>("start");
    QTest::addColumn<int>("expected");
    QTest::newRow("greedy best: deterministic, one episode") << "greedy" << "best" << 1;
    QTest::newRow("greedy random") << "greedy" << "random" << 40;
    QTest::newRow("greedy hybrid") << "greedy" << "hybrid" << 40;
    QTest::newRow("trained best: sampled") << "latest" << "best" << 40;
    QTest::newRow("random best: sampled") << "random" << "best" << 40;
}

void TestPolicyChoice::episodesFor()
{
    QFETCH(QString, policy);
    QFETCH(QString, start);
    QFETCH(int, expected);
    const PatrolGraph graph(*m_cells);
    const ScenarioConfig asked = scenario(3, 1, startModeFromName(start));
    const PolicyChoice c = PolicyChoice::resolve(spec(policy), asked, graph);
    QCOMPARE(c.episodesFor(40), expected);
    QCOMPARE(c.evaluationRequest(9, 40).episodes, expected);
    QCOMPARE(c.evaluationRequest(9, 40).seed, uint64_t(9));
}

void TestPolicyChoice::trainedErrors()
{
    const PatrolGraph graph(*m_cells);
    ScenarioConfig asked = scenario(3, 1, StartMode::Random);
    const QString missing = m_dir.filePath(QStringLiteral("no-such-run"));
    try {
        PolicyChoice::trained(PolicySpec::trained(missing), asked, graph);
        QFAIL("a missing run folder was accepted");
    } catch (const PatrolError &e) {
        QVERIFY2(e.message().contains(missing) && e.message().contains(QStringLiteral("checkpoint.pt")), qPrintable(e.message()));
    }
    // A checkpoint of N = 3 asked to play N = 4: refused, naming the field.
    asked.agents = 4;
    try {
        PolicyChoice::trained(PolicySpec::trained(m_runDir), asked, graph);
        QFAIL("a checkpoint of another N was accepted");
    } catch (const PatrolError &e) {
        QVERIFY2(e.message().contains(QStringLiteral("checkpoint.pt")), qPrintable(e.message()));
    }
}

void TestPolicyChoice::sameEpisodesEverywhere_data()
{
    QTest::addColumn<QString>("policy");
    QTest::addColumn<QString>("start");
    QTest::addColumn<int>("agents");
    QTest::addColumn<int>("los");
    QTest::newRow("greedy random N=4") << "greedy" << "random" << 4 << 3;
    QTest::newRow("greedy best N=3") << "greedy" << "best" << 3 << 1;
    QTest::newRow("trained random") << "latest" << "random" << 3 << 1;
    QTest::newRow("trained best") << "latest" << "best" << 3 << 1;
}

void TestPolicyChoice::sameEpisodesEverywhere()
{
    QFETCH(QString, policy);
    QFETCH(QString, start);
    QFETCH(int, agents);
    QFETCH(int, los);
    const bool trained = policy != QLatin1String("greedy");
    const int episodes = 6;
    const uint64_t seed = 1; // the Evaluation dock's seed
    const PatrolGraph graph(*m_cells);

    // In process.
    const ScenarioConfig asked = scenario(agents, los, startModeFromName(start));
    const PolicyChoice choice = PolicyChoice::resolve(spec(policy), asked, graph);
    const EvaluationResult reference = EvaluationRunner::run(graph, choice.evaluationRequest(seed, episodes), *choice.policy);
    const int played = static_cast<int>(reference.runs.size());
    QCOMPARE(played, choice.episodesFor(episodes));

    // `patrol evaluate`: the same metrics (all of --json) and the same routes (--runs).
    const QString json = m_dir.filePath(QStringLiteral("metrics.json")), runs = m_dir.filePath(QStringLiteral("runs.json"));
    const auto cli = patrol::test::runPatrol({QStringLiteral("evaluate"), QStringLiteral("--cells"), m_cellsPath, QStringLiteral("--policy"),
                                              trained ? m_runDir : policy, QStringLiteral("--agents"), QString::number(agents),
                                              QStringLiteral("--los"), QString::number(los), QStringLiteral("--init"), start,
                                              QStringLiteral("--seed"), QString::number(seed), QStringLiteral("--episodes"),
                                              QString::number(played), QStringLiteral("--json"), json, QStringLiteral("--runs"), runs});
    QVERIFY2(cli.exitCode == 0, qPrintable(cli.err));
    QFile metricsFile(json), runsFile(runs);
    QVERIFY(metricsFile.open(QIODevice::ReadOnly) && runsFile.open(QIODevice::ReadOnly));
    QJsonObject metrics = QJsonDocument::fromJson(metricsFile.readAll()).object();
    QCOMPARE(metrics.take(QStringLiteral("los_label")).toString(), choice.losLabel);
    metrics.remove(QStringLiteral("cells"));
    QCOMPARE(metrics, reference.toJson());
    QJsonObject runsJson = QJsonDocument::fromJson(runsFile.readAll()).object();
    runsJson.remove(QStringLiteral("cells"));
    QCOMPARE(runsJson, reference.runsJson());

    // The Evaluation dock: the row of this choice equals the reference's.
    EvaluationDock dock;
    dock.setCells(m_cells);
    dock.startCombo()->setCurrentIndex(dock.startCombo()->findData(start));
    dock.episodesSpin()->setValue(episodes);
    dock.agentsSpin()->setValue(agents);
    dock.losSpin()->setValue(los);
    dock.runEdit()->setText(trained ? m_runDir : QString());
    QSignalSpy finished(&dock, &EvaluationDock::evaluationFinished);
    dock.evaluate();
    QVERIFY(finished.wait(120000));
    const auto &rows = dock.model()->table().rows();
    const ComparisonRow expectedRow = ComparisonRow::fromEvaluation(choice.method, choice.losLabel, reference);
    const auto row = std::find_if(rows.begin(), rows.end(), [&](const ComparisonRow &r) { return r.method == choice.method; });
    QVERIFY(row != rows.end());
    QCOMPARE(row->toJson(), expectedRow.toJson());

    // The Replay dock: episode k of seed S is the reference's episode k.
    MapView view;
    view.setResult(m_result);
    ReplayDock replay;
    replay.setMapView(&view);
    replay.setResult(m_result);
    const int k = played - 1;
    QSignalSpy shown(&replay, &ReplayDock::episodeShown);
    replay.showEpisode(ReplaySource{trained ? m_runDir : QString(), k, seed, asked.start, agents});
    QVERIFY(shown.wait(60000));
    QCOMPARE(replay.replay()->run().routes, reference.runs[static_cast<size_t>(k)].routes);
    QCOMPARE(replay.replay()->run().starts, reference.runs[static_cast<size_t>(k)].starts);

    // The patrol-count study at this N: the reference's W.
    PatrolCountStudyConfig study;
    study.minAgents = study.maxAgents = agents;
    study.scenario = asked;
    study.episodes = episodes;
    study.seed = seed;
    const StudyMethod method = trained ? StudyMethod::trained(QStringLiteral("run"), m_runDir, testing::tinySettings(m_cellsPath, m_runDir, 2).scenario)
                                       : StudyMethod::greedy();
    const PatrolCountStudyResult r = PatrolCountStudy::run(graph, study, {method});
    QCOMPARE(r.curves.size(), size_t(1));
    QCOMPARE(r.curves[0].points.size(), size_t(1));
    for (size_t i = 0; i < 4; ++i)
        QVERIFY(r.curves[0].points[0].wRaw[i] == reference.coverage.find(CoverageMetrics::kPsi[i])->wRaw);

    // The report's greedy episode (a report without a run): the reference's episode 0.
    if (!trained) {
        const GridRequest sample = patrol::test::mesaSampleRequest();
        ReportRequest request;
        request.streets = sample.streets;
        request.crimes = sample.crimes;
        request.zone = sample.zone;
        request.result = m_result;
        request.scenario = asked;
        request.seed = seed;
        const ReportContent content = ReportBuilder::build(request);
        QCOMPARE(content.episode.routes, reference.runs.front().routes);
    }
}

QTEST_MAIN(TestPolicyChoice)
#include "TestPolicyChoice.moc"
