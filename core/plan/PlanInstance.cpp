#include "PlanInstance.h"

#include "MachineLimits.h"
#include "PatrolError.h"
#include "env/CoverageMetrics.h"
#include "env/PatrolGraph.h"

#include <algorithm>
#include <deque>

namespace patrol {

PlanInstance::PlanInstance(const PatrolGraph &graph, const std::vector<int> &starts, int steps, const PlanConfig &config)
    : m_graph(&graph), m_config(config), m_steps(steps), m_starts(starts)
{
    const int m = graph.nodeCount();
    if (starts.empty())
        throw PatrolError(QStringLiteral("plan: at least one patrol is needed"));
    for (size_t i = 0; i < starts.size(); ++i)
        if (starts[i] < 0 || starts[i] >= m)
            throw PatrolError(QStringLiteral("plan: start of patrol %1 is node %2, expected a node id 0..%3").arg(i).arg(starts[i]).arg(m - 1));
    if (steps < 1)
        throw PatrolError(QStringLiteral("plan: expected at least one step, got %1").arg(steps));

    m_topSize = CoverageMetrics::topSize(graph.zoneNodeCount(), config.psi);
    const auto &ranked = graph.zoneNodesByEstDescending();
    m_top.assign(ranked.begin(), ranked.begin() + m_topSize);
    m_nodePrize.assign(static_cast<size_t>(m), 0.0);

    std::vector<uint8_t> isStart(static_cast<size_t>(m), 0);
    for (int s : starts)
        isStart[static_cast<size_t>(s)] = 1;
    for (int v : m_top) {
        if (config.convention == PlanConvention::WithStarts && isStart[static_cast<size_t>(v)]) {
            m_startPrize += objectivePrize(v);
            continue;
        }
        m_targets.push_back(v);
        m_prize.push_back(objectivePrize(v));
    }

    // Shortest paths from every start and target to every node, and between targets.
    const double sources = static_cast<double>(starts.size() + m_targets.size());
    const double bytes = sources * m * 2 * sizeof(int) + static_cast<double>(m_targets.size()) * m_targets.size() * sizeof(int);
    const double memory = physicalMemoryBytes();
    if (memory > 0 && bytes > memory / 4)
        throw PatrolError(QStringLiteral("plan: %1 Top_psi nodes on %2 nodes need %3 of shortest paths, more than a quarter of this machine's %4; "
                                         "plan a smaller psi or zone")
                              .arg(m_targets.size())
                              .arg(m)
                              .arg(gigabytes(bytes), gigabytes(memory)));
    m_sourceOfNode.assign(static_cast<size_t>(m), -1);
    for (int s : starts)
        breadthFirst(s);
    for (int v : m_targets)
        breadthFirst(v);

    const size_t k = m_targets.size();
    m_fromStart.assign(starts.size() * k, kUnreachable);
    m_between.assign(k * k, kUnreachable);
    m_reachable.assign(k, 0);
    for (size_t i = 0; i < starts.size(); ++i) {
        for (size_t t = 0; t < k; ++t) {
            int d = distanceFromSource(starts[i], m_targets[t]);
            if (m_targets[t] == starts[i])
                d = 1; // post-step: covered again by one stay
            m_fromStart[i * k + t] = d;
            if (d <= steps)
                m_reachable[t] = 1;
        }
    }
    for (size_t a = 0; a < k; ++a)
        for (size_t b = 0; b < k; ++b)
            m_between[a * k + b] = distanceFromSource(m_targets[a], m_targets[b]);
    for (size_t t = 0; t < k; ++t)
        if (m_reachable[t])
            m_nodePrize[static_cast<size_t>(m_targets[t])] = m_prize[t];
    m_mark.assign(static_cast<size_t>(m), 0);
}

double PlanInstance::objectivePrize(int node) const
{
    return m_config.objective == PlanObjective::Top ? 1.0 : m_graph->est(node);
}

void PlanInstance::breadthFirst(int sourceNode)
{
    if (m_sourceOfNode[static_cast<size_t>(sourceNode)] >= 0)
        return;
    const int m = m_graph->nodeCount();
    m_sourceOfNode[static_cast<size_t>(sourceNode)] = static_cast<int>(m_distance.size());
    std::vector<int> distance(static_cast<size_t>(m), kUnreachable), parent(static_cast<size_t>(m), -1);
    std::deque<int> queue{sourceNode};
    distance[static_cast<size_t>(sourceNode)] = 0;
    while (!queue.empty()) {
        const int u = queue.front();
        queue.pop_front();
        for (int d = 0; d < 9; ++d) {
            const int w = m_graph->actionTarget(u, d);
            if (w < 0 || w == u || distance[static_cast<size_t>(w)] != kUnreachable)
                continue;
            distance[static_cast<size_t>(w)] = distance[static_cast<size_t>(u)] + 1;
            parent[static_cast<size_t>(w)] = u;
            queue.push_back(w);
        }
    }
    m_distance.push_back(std::move(distance));
    m_parent.push_back(std::move(parent));
}

int PlanInstance::fromStart(int agent, int target) const
{
    return m_fromStart[static_cast<size_t>(agent) * m_targets.size() + target];
}

int PlanInstance::distanceFromSource(int sourceNode, int node) const
{
    const int s = m_sourceOfNode[static_cast<size_t>(sourceNode)];
    if (s < 0)
        throw PatrolError(QStringLiteral("plan: node %1 is no start or target").arg(sourceNode));
    return m_distance[static_cast<size_t>(s)][static_cast<size_t>(node)];
}

int PlanInstance::routeSteps(int agent, const std::vector<int> &route) const
{
    if (route.empty())
        return 0;
    int total = fromStart(agent, route.front());
    for (size_t j = 1; j < route.size() && total < kUnreachable; ++j)
        total += between(route[j - 1], route[j]);
    return std::min(total, kUnreachable);
}

std::vector<int> PlanInstance::expand(int agent, const std::vector<int> &route) const
{
    std::vector<int> positions;
    positions.reserve(static_cast<size_t>(m_steps));
    int at = m_starts[static_cast<size_t>(agent)];
    std::vector<int> path;
    for (int target : route) {
        const int node = m_targets[static_cast<size_t>(target)];
        if (node == at) {
            positions.push_back(at); // a stay
            continue;
        }
        const int s = m_sourceOfNode[static_cast<size_t>(at)];
        if (m_distance[static_cast<size_t>(s)][static_cast<size_t>(node)] >= kUnreachable)
            throw PatrolError(QStringLiteral("plan: node %1 cannot be reached from node %2").arg(node).arg(at));
        path.clear();
        for (int v = node; v != at; v = m_parent[static_cast<size_t>(s)][static_cast<size_t>(v)])
            path.push_back(v);
        positions.insert(positions.end(), path.rbegin(), path.rend());
        at = node;
    }
    if (static_cast<int>(positions.size()) > m_steps)
        throw PatrolError(QStringLiteral("plan: the route of patrol %1 needs %2 steps, more than T = %3").arg(agent).arg(positions.size()).arg(m_steps));
    while (static_cast<int>(positions.size()) < m_steps)
        positions.push_back(at);
    return positions;
}

std::vector<int32_t> PlanInstance::actions(int agent, const std::vector<int> &positions) const
{
    return actionsFrom(*m_graph, m_starts[static_cast<size_t>(agent)], agent, positions);
}

std::vector<int32_t> PlanInstance::actionsFrom(const PatrolGraph &graph, int start, int agent, const std::vector<int> &positions)
{
    std::vector<int32_t> codes;
    codes.reserve(positions.size());
    int at = start;
    for (size_t t = 0; t < positions.size(); ++t) {
        int code = -1;
        for (int d = 0; d < 9 && code < 0; ++d)
            if (graph.actionTarget(at, d) == positions[t])
                code = d;
        if (code < 0)
            throw PatrolError(QStringLiteral("plan: patrol %1 cannot move from node %2 to node %3 at step %4").arg(agent).arg(at).arg(positions[t]).arg(t + 1));
        codes.push_back(code);
        at = positions[t];
    }
    return codes;
}

double PlanInstance::coverage(const std::vector<std::vector<int>> &walks) const
{
    double value = 0.0;
    std::vector<int> marked;
    const auto visit = [&](int v) {
        if (!m_mark[static_cast<size_t>(v)]) {
            m_mark[static_cast<size_t>(v)] = 1;
            marked.push_back(v);
        }
    };
    if (m_config.convention == PlanConvention::WithStarts)
        for (int s : m_starts)
            visit(s);
    for (const auto &walk : walks)
        for (int v : walk)
            visit(v);
    for (int v : m_top)
        if (m_mark[static_cast<size_t>(v)])
            value += objectivePrize(v);
    for (int v : marked)
        m_mark[static_cast<size_t>(v)] = 0;
    return value;
}

} // namespace patrol
