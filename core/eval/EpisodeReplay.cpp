#include "EpisodeReplay.h"

#include "PatrolError.h"
#include "env/BatchedPatrolEnv.h"
#include "env/CoverageMetrics.h"
#include "env/GreedyPolicy.h"
#include "env/PatrolGraph.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>

namespace patrol {

namespace {

QJsonValue required(const QJsonObject &o, const QString &key, const QString &where)
{
    const QJsonValue v = o.value(key);
    if (v.isUndefined())
        throw PatrolError(QStringLiteral("%1: field \"%2\" is missing").arg(where, key));
    return v;
}

int toNode(const QJsonValue &v, const QString &where)
{
    const double d = v.toDouble(-1.5);
    if (!v.isDouble() || d != static_cast<double>(static_cast<int>(d)))
        throw PatrolError(QStringLiteral("%1: expected an integer node id").arg(where));
    return static_cast<int>(d);
}

std::vector<int> toNodes(const QJsonValue &v, const QString &where)
{
    if (!v.isArray())
        throw PatrolError(QStringLiteral("%1: expected an array of node ids").arg(where));
    std::vector<int> out;
    const QJsonArray a = v.toArray();
    out.reserve(static_cast<size_t>(a.size()));
    for (qsizetype k = 0; k < a.size(); ++k)
        out.push_back(toNode(a[k], QStringLiteral("%1[%2]").arg(where).arg(k)));
    return out;
}

// The direction code that moves `from` to `to` (4 when they are equal), or -1.
int directionBetween(const PatrolGraph &graph, int from, int to)
{
    if (from == to)
        return 4;
    for (int d = 0; d < 9; ++d)
        if (graph.actionTarget(from, d) == to)
            return d;
    return -1;
}

} // namespace

EpisodeReplay::RunsFile EpisodeReplay::readRunsJson(const QString &file)
{
    QFile f(file);
    if (!f.open(QIODevice::ReadOnly))
        throw PatrolError(QStringLiteral("%1: cannot read the runs file (%2)").arg(file, f.errorString()));
    QJsonParseError error;
    const QJsonDocument doc = QJsonDocument::fromJson(f.readAll(), &error);
    if (error.error != QJsonParseError::NoError)
        throw PatrolError(QStringLiteral("%1: not a JSON runs file: %2 at offset %3").arg(file, error.errorString()).arg(error.offset));
    if (!doc.isObject())
        throw PatrolError(QStringLiteral("%1: expected a JSON object (patrol evaluate --runs)").arg(file));
    const QJsonObject o = doc.object();

    RunsFile r;
    r.path = file;
    r.policy = o.value(QStringLiteral("policy")).toString();
    const QJsonValue scenario = required(o, QStringLiteral("scenario"), file);
    if (!scenario.isObject())
        throw PatrolError(QStringLiteral("%1: field \"scenario\": expected an object").arg(file));
    try {
        r.scenario = ScenarioConfig::fromJson(scenario.toObject());
    } catch (const PatrolError &e) {
        throw PatrolError(QStringLiteral("%1: %2").arg(file, e.message()));
    }
    const QString kind = required(o, QStringLiteral("routes"), file).toString();
    if (kind == routeKindName(RouteKind::PostStep))
        r.routes = RouteKind::PostStep;
    else if (kind == routeKindName(RouteKind::StartAndPostStep))
        r.routes = RouteKind::StartAndPostStep;
    else
        throw PatrolError(QStringLiteral("%1: field \"routes\": expected \"post_step\" or \"start_and_post_step\", got \"%2\"").arg(file, kind));
    const QJsonValue seed = o.value(QStringLiteral("seed"));
    if (!seed.isUndefined()) {
        bool ok = seed.isDouble();
        r.seed = ok ? static_cast<uint64_t>(seed.toDouble()) : seed.toString().toULongLong(&ok);
        if (!ok)
            throw PatrolError(QStringLiteral("%1: field \"seed\": expected an unsigned integer").arg(file));
    }
    r.deterministicSingleRun = o.value(QStringLiteral("deterministic_single_run")).toBool(false);
    const QJsonValue episodes = required(o, QStringLiteral("episodes"), file);
    if (!episodes.isArray())
        throw PatrolError(QStringLiteral("%1: field \"episodes\": expected an array").arg(file));
    const QJsonArray list = episodes.toArray();
    for (qsizetype k = 0; k < list.size(); ++k) {
        const QString where = QStringLiteral("%1: episodes[%2]").arg(file).arg(k);
        if (!list[k].isObject())
            throw PatrolError(QStringLiteral("%1: expected an object").arg(where));
        const QJsonObject e = list[k].toObject();
        EpisodeRun run;
        run.episode = static_cast<int64_t>(e.value(QStringLiteral("episode")).toDouble(static_cast<double>(k)));
        run.starts = toNodes(required(e, QStringLiteral("starts"), where), where + QStringLiteral(".starts"));
        const QJsonValue routes = required(e, QStringLiteral("routes"), where);
        if (!routes.isArray())
            throw PatrolError(QStringLiteral("%1.routes: expected an array of routes, one per patrol").arg(where));
        const QJsonArray ra = routes.toArray();
        for (qsizetype i = 0; i < ra.size(); ++i)
            run.routes.push_back(toNodes(ra[i], QStringLiteral("%1.routes[%2]").arg(where).arg(i)));
        if (e.contains(QStringLiteral("visited")))
            run.visited = toNodes(e.value(QStringLiteral("visited")), where + QStringLiteral(".visited"));
        r.episodes.push_back(std::move(run));
    }
    return r;
}

EpisodeReplay EpisodeReplay::fromRunsJson(const QString &file, std::shared_ptr<const PatrolGraph> graph, int episode)
{
    const RunsFile runs = readRunsJson(file);
    if (episode < 0 || episode >= static_cast<int>(runs.episodes.size()))
        throw PatrolError(QStringLiteral("%1: field \"episodes\": no episode %2 (the file holds %3)").arg(file).arg(episode).arg(runs.episodes.size()));
    return EpisodeReplay(std::move(graph), runs.scenario, runs.episodes[static_cast<size_t>(episode)], runs.routes,
                         QStringLiteral("%1: episodes[%2]").arg(file).arg(episode), runs.policy);
}

int EpisodeReplay::psiIndex(int psi)
{
    for (size_t k = 0; k < CoverageMetrics::kPsi.size(); ++k)
        if (CoverageMetrics::kPsi[k] == psi)
            return static_cast<int>(k);
    return -1;
}

void EpisodeReplay::checkRun(const PatrolGraph &g, const ScenarioConfig &scenario, const EpisodeRun &run, RouteKind kind, const QString &context)
{
    try {
        scenario.validate(g.zoneNodeCount());
    } catch (const PatrolError &e) {
        throw PatrolError(QStringLiteral("%1: scenario: %2").arg(context, e.message()));
    }
    const int n = scenario.agents;
    const int steps = scenario.steps;
    const int m = g.nodeCount();
    const bool withStart = kind == RouteKind::StartAndPostStep;
    const int length = steps + (withStart ? 1 : 0);
    if (static_cast<int>(run.starts.size()) != n)
        throw PatrolError(QStringLiteral("%1.starts: %2 start nodes, expected %3 (one per patrol)").arg(context).arg(run.starts.size()).arg(n));
    if (static_cast<int>(run.routes.size()) != n)
        throw PatrolError(QStringLiteral("%1.routes: %2 routes, expected %3 (one per patrol)").arg(context).arg(run.routes.size()).arg(n));
    for (int i = 0; i < n; ++i) {
        const int s = run.starts[static_cast<size_t>(i)];
        if (s < 0 || s >= m)
            throw PatrolError(QStringLiteral("%1.starts[%2]: node %3 is out of range 0..%4").arg(context).arg(i).arg(s).arg(m - 1));
        const auto &route = run.routes[static_cast<size_t>(i)];
        if (static_cast<int>(route.size()) != length)
            throw PatrolError(QStringLiteral("%1.routes[%2]: %3 nodes, expected %4 (%5 route of %6 steps)")
                                  .arg(context)
                                  .arg(i)
                                  .arg(route.size())
                                  .arg(length)
                                  .arg(routeKindName(kind))
                                  .arg(steps));
        for (int k = 0; k < length; ++k)
            if (route[static_cast<size_t>(k)] < 0 || route[static_cast<size_t>(k)] >= m)
                throw PatrolError(QStringLiteral("%1.routes[%2][%3]: node %4 is out of range 0..%5").arg(context).arg(i).arg(k).arg(route[static_cast<size_t>(k)]).arg(m - 1));
        if (withStart && route.front() != s)
            throw PatrolError(QStringLiteral("%1.routes[%2][0]: node %3, expected the start node %4 (start_and_post_step route)").arg(context).arg(i).arg(route.front()).arg(s));
        int from = s;
        for (int k = withStart ? 1 : 0; k < length; ++k) {
            const int to = route[static_cast<size_t>(k)];
            if (directionBetween(g, from, to) < 0)
                throw PatrolError(QStringLiteral("%1.routes[%2][%3]: node %4 cannot be reached from node %5 in one step (no action leads there)")
                                      .arg(context)
                                      .arg(i)
                                      .arg(k)
                                      .arg(to)
                                      .arg(from));
            from = to;
        }
    }
    for (int v : run.visited)
        if (v < 0 || v >= m)
            throw PatrolError(QStringLiteral("%1.visited: node %2 is out of range 0..%3").arg(context).arg(v).arg(m - 1));
}

EpisodeReplay::EpisodeReplay(std::shared_ptr<const PatrolGraph> graph, const ScenarioConfig &scenario, const EpisodeRun &run, RouteKind kind,
                             const QString &context, const QString &policy)
    : m_graph(std::move(graph)), m_scenario(scenario), m_run(run), m_kind(kind)
{
    if (!m_graph)
        throw PatrolError(QStringLiteral("%1: no graph to replay on").arg(context));
    const PatrolGraph &g = *m_graph;
    checkRun(g, scenario, run, kind, context);
    const int n = m_scenario.agents;
    const int steps = m_scenario.steps;
    const int m = g.nodeCount();
    const bool withStart = kind == RouteKind::StartAndPostStep;

    // Window geometry.
    if (m_scenario.fullObservation()) {
        m_windowRows = g.height();
        m_windowCols = g.width();
    } else {
        m_windowRows = m_windowCols = m_scenario.boxSide();
    }
    const int box = m_windowRows * m_windowCols;

    // Top_ψ as CoverageMetrics ranks them.
    const auto &ranked = g.zoneNodesByEstDescending();
    for (size_t p = 0; p < CoverageMetrics::kPsi.size(); ++p) {
        const int size = std::min(CoverageMetrics::topSize(g.zoneNodeCount(), CoverageMetrics::kPsi[p]), static_cast<int>(ranked.size()));
        m_top[p].assign(ranked.begin(), ranked.begin() + size);
    }

    BatchedPatrolEnv env(g, m_scenario, 1, 1);
    const int d = env.observationSize();
    std::vector<float> obs(static_cast<size_t>(n) * d), masks(static_cast<size_t>(n) * 9);
    std::vector<double> rewards(static_cast<size_t>(n));
    const EnvBuffers out{obs.data(), masks.data(), rewards.data()};
    std::vector<int32_t> starts(run.starts.begin(), run.starts.end());
    env.resetWithStarts(0, starts.data(), out);

    m_firstVisit.assign(static_cast<size_t>(m), -1);
    const auto capture = [&](int t, const int32_t *actions) {
        ReplayFrame f;
        f.t = t;
        f.visits.assign(env.visits(0), env.visits(0) + m);
        f.remaining.resize(static_cast<size_t>(m));
        for (int v = 0; v < m; ++v)
            f.remaining[static_cast<size_t>(v)] = g.est(v) / std::max(f.visits[static_cast<size_t>(v)], 1);
        f.patrols.resize(static_cast<size_t>(n));
        for (int i = 0; i < n; ++i) {
            ReplayPatrol &p = f.patrols[static_cast<size_t>(i)];
            p.node = env.positions()[i];
            p.action = actions ? actions[i] : -1;
            std::copy(masks.begin() + i * 9, masks.begin() + (i + 1) * 9, p.mask.begin());
            const float *o = obs.data() + static_cast<size_t>(i) * d + n;
            p.crimes.assign(o, o + box);
            p.visits.assign(o + box, o + 2 * box);
            if (actions) {
                p.reward.ratio = env.rewardRatios()[i];
                p.reward.explorationBonus = env.explorationBonuses()[i];
                p.reward.lowInterestPenalty = env.lowInterestPenalties()[i];
                p.reward.individual = env.individualRewards()[i];
                p.reward.cooperativeSum = env.cooperativeSums()[0];
                p.reward.total = rewards[static_cast<size_t>(i)];
            }
        }
        // Visited so far (§6.1, per route kind).
        if (withStart) {
            for (int v = 0; v < m; ++v)
                if (f.visits[static_cast<size_t>(v)] > 0 && m_firstVisit[static_cast<size_t>(v)] < 0)
                    m_firstVisit[static_cast<size_t>(v)] = t;
        } else if (t > 0) {
            for (const ReplayPatrol &p : f.patrols)
                if (m_firstVisit[static_cast<size_t>(p.node)] < 0)
                    m_firstVisit[static_cast<size_t>(p.node)] = t;
        }
        for (size_t q = 0; q < m_top.size(); ++q)
            f.topVisited[q] = static_cast<int>(std::count_if(m_top[q].begin(), m_top[q].end(), [&](int v) { return m_firstVisit[static_cast<size_t>(v)] >= 0; }));
        m_frames.push_back(std::move(f));
    };
    m_frames.reserve(static_cast<size_t>(steps) + 1);
    capture(0, nullptr);

    std::vector<int32_t> actions(static_cast<size_t>(n));
    const int offset = withStart ? 1 : 0;
    // A greedy run: its masked choices left agents in place without a visit (§5 [QUIRK]).
    std::unique_ptr<GreedyPolicy> greedy;
    if (policy == QLatin1String("greedy") && m_scenario.lineOfSight >= 1)
        greedy = std::make_unique<GreedyPolicy>(m_scenario.lineOfSight);
    for (int t = 1; t <= steps; ++t) {
        for (int i = 0; i < n; ++i) {
            const int from = env.positions()[i];
            const int to = run.routes[static_cast<size_t>(i)][static_cast<size_t>(t - 1 + offset)];
            int a = directionBetween(g, from, to);
            if (a == 4 && greedy) {
                const int32_t choice = greedy->choose(obs.data() + static_cast<size_t>(i) * d, masks.data() + static_cast<size_t>(i) * 9, n);
                if (g.actionTarget(from, choice) == PatrolGraph::kNoTarget)
                    a = choice;
            }
            if (a < 0)
                throw PatrolError(QStringLiteral("%1.routes[%2][%3]: node %4 cannot be reached from node %5 in one step (no action leads there)")
                                      .arg(context)
                                      .arg(i)
                                      .arg(t - 1 + offset)
                                      .arg(to)
                                      .arg(from));
            actions[static_cast<size_t>(i)] = a;
        }
        env.step(actions.data(), out);
        capture(t, actions.data());
    }
}

std::vector<int> EpisodeReplay::route(int patrol) const
{
    std::vector<int> r;
    r.reserve(m_frames.size());
    for (const ReplayFrame &f : m_frames)
        r.push_back(f.patrols.at(static_cast<size_t>(patrol)).node);
    return r;
}

std::pair<int, int> EpisodeReplay::windowCell(int node, int k, int m) const
{
    if (m_scenario.fullObservation())
        return {m_graph->rowMin() + k, m_graph->colMin() + m};
    const int l = m_scenario.lineOfSight;
    return {m_graph->row(node) + l - k, m_graph->col(node) - l + m};
}

} // namespace patrol
