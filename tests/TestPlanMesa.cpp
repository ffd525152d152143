#include "CellTable.h"
#include "Feedback.h"
#include "PatrolError.h"
#include "TestPaths.h"
#include "env/EvaluationRunner.h"
#include "env/PatrolGraph.h"
#include "eval/PolicyChoice.h"
#include "plan/PatrolPlanner.h"

#include <QTest>

#include <algorithm>
#include <deque>
#include <set>

using namespace patrol;

// The planner on the Mesa reference table (308 zone nodes), N = 5 and 2, from the best start: every
// walk legal step by step, its coverage and B0 recounted here from scratch, the bound above the
// value, and the plan at least as good as the greedy's own walks (which are one feasible plan).
// Random starts are those `patrol evaluate` draws.
class TestPlanMesa : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void initTestCase();
    void bestStart_data();
    void bestStart();
    void randomStartsAreTheEvaluationsStarts();
    void sameSeedSamePlan();
    void cancelStops();

private:
    CellTable m_cells;
};

namespace {

std::vector<int> topNodes(const PatrolGraph &graph, int psi)
{
    std::vector<int> zone;
    for (int v = 0; v < graph.nodeCount(); ++v)
        if (graph.isZone(v))
            zone.push_back(v);
    std::stable_sort(zone.begin(), zone.end(), [&](int a, int b) { return graph.est(a) > graph.est(b); });
    zone.resize(static_cast<size_t>(zone.size() * psi / 100));
    return zone;
}

// Steps from `from` to every node over the action table (moves only; a stay goes nowhere).
std::vector<int> stepsFrom(const PatrolGraph &graph, int from)
{
    std::vector<int> d(static_cast<size_t>(graph.nodeCount()), -1);
    std::deque<int> queue{from};
    d[static_cast<size_t>(from)] = 0;
    while (!queue.empty()) {
        const int u = queue.front();
        queue.pop_front();
        for (int a = 0; a < 9; ++a) {
            const int w = graph.actionTarget(u, a);
            if (w >= 0 && graph.actionMask(u)[a] == 1.0f && d[static_cast<size_t>(w)] < 0) {
                d[static_cast<size_t>(w)] = d[static_cast<size_t>(u)] + 1;
                queue.push_back(w);
            }
        }
    }
    return d;
}

} // namespace

void TestPlanMesa::initTestCase()
{
    m_cells = CellTable::readJsonl(TestPaths::testData(u"/mesa-reference/cells.jsonl"));
    QCOMPARE(m_cells.zoneNodeCount(), 308);
}

void TestPlanMesa::bestStart_data()
{
    QTest::addColumn<int>("agents");
    QTest::addColumn<int>("psi");
    QTest::addColumn<bool>("withStarts");
    for (int psi : {3, 5, 10, 20}) {
        QTest::addRow("N = 5, psi %d, post-step", psi) << 5 << psi << false;
        QTest::addRow("N = 5, psi %d, with starts", psi) << 5 << psi << true;
    }
    // Two patrols: at ψ = 10 the plan falls short of B0 and the Lagrangian bound B1 is computed.
    for (int psi : {5, 10}) {
        QTest::addRow("N = 2, psi %d, post-step", psi) << 2 << psi << false;
        QTest::addRow("N = 2, psi %d, with starts", psi) << 2 << psi << true;
    }
}

void TestPlanMesa::bestStart()
{
    QFETCH(int, agents);
    QFETCH(int, psi);
    QFETCH(bool, withStarts);
    const PatrolGraph graph(m_cells);
    const int n = agents, steps = 50;
    PlanRequest request;
    request.scenario.agents = n;
    request.scenario.start = StartMode::Best;
    request.plan.psi = psi;
    request.plan.convention = withStarts ? PlanConvention::WithStarts : PlanConvention::PostStep;
    request.plan.seconds = 20;
    const PlanReport report = PatrolPlanner::plan(graph, request);
    const PlanResult &r = report.plans.front();
    qInfo("covered %d of %d, B0 %g, B1 %g, bound %g, %.3f s, %d search iterations, %d bound iterations", r.covered, r.topSize, r.b0, r.b1 ? *r.b1 : -1.0, r.bound, r.seconds, r.searchIterations, r.boundIterations);

    // The best start of §2.2: the five zone nodes of highest est.
    const std::vector<int> best = topNodes(graph, 100);
    QVERIFY(r.starts == std::vector<int>(best.begin(), best.begin() + n));

    // Legal walks, and the coverage recounted from them.
    std::set<int> visited;
    if (withStarts)
        visited.insert(r.starts.begin(), r.starts.end());
    for (int i = 0; i < n; ++i) {
        QCOMPARE(static_cast<int>(r.walks[static_cast<size_t>(i)].size()), steps);
        int at = r.starts[static_cast<size_t>(i)];
        for (int t = 0; t < steps; ++t) {
            const int next = r.walks[static_cast<size_t>(i)][static_cast<size_t>(t)];
            bool legal = false;
            for (int a = 0; a < 9; ++a)
                legal = legal || (graph.actionMask(at)[a] == 1.0f && graph.actionTarget(at, a) == next);
            QVERIFY2(legal, qPrintable(QStringLiteral("patrol %1, step %2: %3 -> %4").arg(i).arg(t + 1).arg(at).arg(next)));
            at = next;
            visited.insert(next);
        }
    }
    const std::vector<int> top = topNodes(graph, psi);
    int covered = 0;
    for (int v : top)
        covered += static_cast<int>(visited.count(v));
    QCOMPARE(r.topSize, static_cast<int>(top.size()));
    QCOMPARE(r.covered, covered);
    QCOMPARE(r.value, static_cast<double>(covered));
    QCOMPARE(report.meanW(), static_cast<double>(covered) / top.size());
    QCOMPARE(*report.evaluation.coverage.find(psi)->wRaw, static_cast<double>(covered) / top.size());

    // B0 from scratch: Top nodes some patrol reaches in T steps (its own start: one stay; with
    // starts: at once), at most one new node per step.
    int reachable = 0;
    std::vector<std::vector<int>> d;
    for (int s : r.starts)
        d.push_back(stepsFrom(graph, s));
    for (int v : top) {
        bool reach = false;
        for (int i = 0; i < n; ++i) {
            const int s = r.starts[static_cast<size_t>(i)];
            const int k = d[static_cast<size_t>(i)][static_cast<size_t>(v)];
            reach = reach || (v == s) || (k >= 0 && k <= steps);
        }
        reachable += reach;
    }
    const int b0 = std::min(reachable, withStarts ? n * (steps + 1) : n * steps);
    QCOMPARE(r.b0, static_cast<double>(b0));
    QVERIFY(r.bound <= r.b0);
    QVERIFY(r.bound >= r.value);
    if (r.b1)
        QVERIFY(*r.b1 <= r.b0 && *r.b1 >= r.value);
    QCOMPARE(r.optimal, r.bound == r.value);

    // The greedy's walks are one feasible plan under with-starts (its own counting, §6.1).
    if (withStarts) {
        ScenarioConfig scenario;
        scenario.agents = n;
        scenario.start = StartMode::Best;
        PolicyChoice greedy = PolicyChoice::greedy(scenario);
        const EvaluationResult g = EvaluationRunner::run(graph, greedy.evaluationRequest(1, 1), *greedy.policy);
        const double greedyCovered = *g.coverage.find(psi)->wRaw * top.size();
        QVERIFY2(r.value >= greedyCovered - 1e-9, qPrintable(QStringLiteral("plan %1 < greedy %2").arg(r.value).arg(greedyCovered)));
    }
}

void TestPlanMesa::randomStartsAreTheEvaluationsStarts()
{
    const PatrolGraph graph(m_cells);
    ScenarioConfig scenario;
    scenario.agents = 4;
    scenario.start = StartMode::Random;
    PolicyChoice random = PolicyChoice::random(scenario);
    const EvaluationResult e = EvaluationRunner::run(graph, random.evaluationRequest(7, 5), *random.policy);
    PlanRequest request;
    request.scenario = scenario;
    request.episodes = 5;
    request.seed = 7;
    request.plan.psi = 5;
    request.plan.seconds = 1;
    request.plan.searchIterations = 50;
    request.plan.boundIterations = 5;
    const PlanReport report = PatrolPlanner::plan(graph, request);
    QCOMPARE(report.plans.size(), size_t(5));
    for (int k = 0; k < 5; ++k) {
        QVERIFY(report.plans[static_cast<size_t>(k)].starts == e.runs[static_cast<size_t>(k)].starts);
        QVERIFY(report.evaluation.runs[static_cast<size_t>(k)].starts == e.runs[static_cast<size_t>(k)].starts);
        QVERIFY(report.plans[static_cast<size_t>(k)].bound >= report.plans[static_cast<size_t>(k)].value);
    }
    // The mean W of the plans is the evaluation's unrounded W_ψ of the replayed walks.
    QCOMPARE(report.meanW(), *report.evaluation.coverage.find(5)->wRaw);
}

void TestPlanMesa::sameSeedSamePlan()
{
    const PatrolGraph graph(m_cells);
    const std::vector<int> starts{10, 100, 200};
    PlanConfig config;
    config.psi = 10;
    config.seconds = 120; // far above what it needs: the iteration counts stop it
    config.searchIterations = 150;
    config.boundIterations = 20;
    const PlanResult a = PatrolPlanner::planStarts(graph, starts, 50, config);
    const PlanResult b = PatrolPlanner::planStarts(graph, starts, 50, config);
    QVERIFY(!a.timeLimited);
    QVERIFY(a.walks == b.walks);
    QCOMPARE(a.bound, b.bound);
}

void TestPlanMesa::cancelStops()
{
    const PatrolGraph graph(m_cells);
    PlanRequest request;
    request.scenario.agents = 2;
    request.scenario.start = StartMode::Best;
    request.plan.psi = 10; // two patrols fall short of B0 here, so the search runs its rounds
    Feedback feedback;
    feedback.cancel();
    try {
        PatrolPlanner::plan(graph, request, &feedback);
        QFAIL("a cancelled plan returned");
    } catch (const PatrolError &e) {
        QCOMPARE(e.message(), QStringLiteral("plan: cancelled"));
    }
}

QTEST_GUILESS_MAIN(TestPlanMesa)
#include "TestPlanMesa.moc"
