#include "WalkDiversifier.h"

#include "PatrolError.h"
#include "env/PatrolGraph.h"

#include <algorithm>
#include <deque>
#include <limits>

namespace patrol {

namespace {
constexpr int kFar = std::numeric_limits<int>::max() / 4;
}

WalkDiversifier::WalkDiversifier(const PatrolGraph &graph, const std::vector<int> &prizeNodes, int steps)
    : m_graph(graph)
    , m_steps(steps)
    , m_prizeOfNode(static_cast<size_t>(graph.nodeCount()), -1)
{
    const int m = graph.nodeCount();
    // The action graph is directed (the node-zero quirk): distances to a prize run on its reverse.
    std::vector<std::vector<int>> into(static_cast<size_t>(m));
    for (int v = 0; v < m; ++v)
        for (int d = 0; d < 9; ++d)
            if (graph.actionMask(v)[d] == 1.0f)
                into[static_cast<size_t>(graph.actionTarget(v, d))].push_back(v);
    for (int node : prizeNodes) {
        if (node < 0 || node >= m)
            throw PatrolError(QStringLiteral("walk diversifier: prize node %1 is not a node id 0..%2").arg(node).arg(m - 1));
        if (m_prizeOfNode[static_cast<size_t>(node)] >= 0)
            continue;
        m_prizeOfNode[static_cast<size_t>(node)] = static_cast<int>(m_distanceTo.size());
        m_prizeNode.push_back(node);
        std::vector<int> distance(static_cast<size_t>(m), kFar);
        std::deque<int> queue{node};
        distance[static_cast<size_t>(node)] = 0;
        while (!queue.empty()) {
            const int v = queue.front();
            queue.pop_front();
            for (int u : into[static_cast<size_t>(v)])
                if (distance[static_cast<size_t>(u)] == kFar) {
                    distance[static_cast<size_t>(u)] = distance[static_cast<size_t>(v)] + 1;
                    queue.push_back(u);
                }
        }
        m_distanceTo.push_back(std::move(distance));
    }
}

std::vector<int> WalkDiversifier::diversify(int start, const std::vector<int> &walk, std::mt19937_64 &rng) const
{
    if (static_cast<int>(walk.size()) != m_steps)
        throw PatrolError(QStringLiteral("walk diversifier: a walk of %1 positions, expected T = %2").arg(walk.size()).arg(m_steps));
    // The prize nodes in the order the walk first reaches them (its start counts only when reached again).
    std::vector<int> order;
    std::vector<uint8_t> seen(m_distanceTo.size(), 0);
    for (int v : walk) {
        const int p = m_prizeOfNode[static_cast<size_t>(v)];
        if (p >= 0 && !seen[static_cast<size_t>(p)]) {
            seen[static_cast<size_t>(p)] = 1;
            order.push_back(p);
        }
    }
    // tail[j]: steps from prize j to the last one along shortest paths through the later prizes.
    const size_t k = order.size();
    std::vector<int> tail(k, 0);
    for (size_t j = k; j-- > 1;)
        tail[j - 1] = tail[j] + distanceTo(order[j], m_prizeNode[static_cast<size_t>(order[j - 1])]);

    // The invariant: the next prize and all after it still fit in the steps left. It holds at the
    // start because the given walk reaches them in this order, and a shortest-path move keeps it.
    std::vector<int> out;
    out.reserve(walk.size());
    std::vector<uint8_t> reached(m_distanceTo.size(), 0);
    size_t next = 0;
    int at = start;
    int feasible[9];
    for (int t = 1; t <= m_steps; ++t) {
        int count = 0;
        for (int d = 0; d < 9; ++d) {
            if (m_graph.actionMask(at)[d] != 1.0f)
                continue;
            const int v = m_graph.actionTarget(at, d);
            if (next < k && distanceTo(order[next], v) + tail[next] > m_steps - t)
                continue;
            feasible[count++] = v;
        }
        if (count == 0)
            throw PatrolError(QStringLiteral("walk diversifier: no move from node %1 at step %2 keeps the walk's prizes in reach").arg(at).arg(t));
        at = feasible[rng() % static_cast<uint64_t>(count)];
        out.push_back(at);
        if (const int p = m_prizeOfNode[static_cast<size_t>(at)]; p >= 0)
            reached[static_cast<size_t>(p)] = 1;
        // A later prize reached early is skipped: the triangle inequality keeps the invariant.
        while (next < k && reached[static_cast<size_t>(order[next])])
            ++next;
    }
    return out;
}

std::vector<std::vector<int>> WalkDiversifier::diversify(const std::vector<int> &starts, const std::vector<std::vector<int>> &walks,
                                                         std::mt19937_64 &rng) const
{
    std::vector<std::vector<int>> out;
    out.reserve(walks.size());
    for (size_t i = 0; i < walks.size(); ++i)
        out.push_back(diversify(starts[i], walks[i], rng));
    return out;
}

} // namespace patrol
