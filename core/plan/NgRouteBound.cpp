#include "NgRouteBound.h"

#include "Feedback.h"
#include "MachineLimits.h"
#include "PatrolError.h"
#include "PlanInstance.h"
#include "env/PatrolGraph.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace patrol {

double NgRouteBound::bytesNeeded(int nodes, int steps, int ngSize)
{
    return static_cast<double>(steps + 1) * nodes * std::ldexp(1.0, ngSize) * sizeof(double)
           + 9.0 * nodes * std::ldexp(1.0, ngSize) * sizeof(uint16_t);
}

NgRouteBound::NgRouteBound(const PlanInstance &instance, int ngSize)
    : m_instance(instance), m_nodes(instance.graph().nodeCount()), m_steps(instance.steps())
{
    const PatrolGraph &graph = instance.graph();
    const auto &prizes = instance.nodePrizes();
    for (int v = 0; v < m_nodes; ++v)
        if (prizes[static_cast<size_t>(v)] > 0.0)
            m_prizeNodes.push_back(v);
    // Keep the programme within a quarter of the machine: a smaller memory is a weaker but valid bound.
    const double memory = physicalMemoryBytes();
    m_ng = std::min<int>(ngSize, static_cast<int>(m_prizeNodes.size()));
    while (m_ng > 0 && memory > 0 && bytesNeeded(m_nodes, m_steps, m_ng) > memory / 4)
        --m_ng;
    if (memory > 0 && bytesNeeded(m_nodes, m_steps, m_ng) > memory / 4)
        throw PatrolError(QStringLiteral("plan: the bound needs %1 of memory, more than a quarter of this machine's %2")
                              .arg(gigabytes(bytesNeeded(m_nodes, m_steps, m_ng)), gigabytes(memory)));
    m_masks = 1 << m_ng;

    // ng(u): the m_ng prize nodes nearest to u (by steps from them to u; ties by node id).
    std::vector<std::vector<int>> ng(static_cast<size_t>(m_nodes));
    std::vector<std::pair<int, int>> near;
    for (int u = 0; u < m_nodes; ++u) {
        near.clear();
        for (int p : m_prizeNodes) {
            const int d = instance.distanceFromSource(p, u);
            if (d < PlanInstance::kUnreachable)
                near.emplace_back(d, p);
        }
        const size_t keep = std::min(near.size(), static_cast<size_t>(m_ng));
        std::partial_sort(near.begin(), near.begin() + static_cast<ptrdiff_t>(keep), near.end());
        for (size_t j = 0; j < keep; ++j)
            ng[static_cast<size_t>(u)].push_back(near[j].second);
    }
    const auto bitOf = [&](int u, int v) {
        const auto &set = ng[static_cast<size_t>(u)];
        const auto it = std::find(set.begin(), set.end(), v);
        return it == set.end() ? -1 : static_cast<int>(it - set.begin());
    };

    m_edgeBegin.assign(static_cast<size_t>(m_nodes) + 1, 0);
    for (int u = 0; u < m_nodes; ++u) {
        m_edgeBegin[static_cast<size_t>(u)] = static_cast<int>(m_edgeTarget.size());
        for (int d = 0; d < 9; ++d) {
            const int w = graph.actionTarget(u, d);
            if (w < 0 || graph.actionMask(u)[d] == 0.0f)
                continue;
            m_edgeTarget.push_back(w);
            const bool prize = prizes[static_cast<size_t>(w)] > 0.0;
            m_collectBit.push_back(static_cast<int8_t>(prize ? bitOf(u, w) : -2));
            // Memory after arriving at w: what u remembered of ng(w), plus w itself.
            const auto &to = ng[static_cast<size_t>(w)];
            std::vector<int> source(to.size());
            for (size_t j = 0; j < to.size(); ++j)
                source[j] = bitOf(u, to[j]);
            const int self = prize ? bitOf(w, w) : -1;
            for (int m = 0; m < m_masks; ++m) {
                int next = self >= 0 ? 1 << self : 0;
                for (size_t j = 0; j < to.size(); ++j)
                    if (source[j] >= 0 && ((m >> source[j]) & 1))
                        next |= 1 << j;
                m_nextMask.push_back(static_cast<uint16_t>(next));
            }
        }
    }
    m_edgeBegin[static_cast<size_t>(m_nodes)] = static_cast<int>(m_edgeTarget.size());
    m_value.assign(static_cast<size_t>(m_steps + 1) * m_nodes * m_masks, 0.0);
}

double NgRouteBound::price(const std::vector<double> &lambda, std::vector<int> &counts)
{
    const size_t layer = static_cast<size_t>(m_nodes) * m_masks;
    for (int t = m_steps - 1; t >= 0; --t) {
        double *cur = m_value.data() + static_cast<size_t>(t) * layer;
        const double *next = cur + layer;
        for (int u = 0; u < m_nodes; ++u) {
            double *row = cur + static_cast<size_t>(u) * m_masks;
            std::fill(row, row + m_masks, -std::numeric_limits<double>::infinity());
            for (int e = m_edgeBegin[static_cast<size_t>(u)]; e < m_edgeBegin[static_cast<size_t>(u) + 1]; ++e) {
                const int w = m_edgeTarget[static_cast<size_t>(e)];
                const int bit = m_collectBit[static_cast<size_t>(e)];
                const double gain = bit == -2 ? 0.0 : lambda[static_cast<size_t>(w)];
                const double *to = next + static_cast<size_t>(w) * m_masks;
                const uint16_t *nm = m_nextMask.data() + static_cast<size_t>(e) * m_masks;
                if (bit < 0) {
                    for (int m = 0; m < m_masks; ++m)
                        row[m] = std::max(row[m], gain + to[nm[m]]);
                } else {
                    for (int m = 0; m < m_masks; ++m)
                        row[m] = std::max(row[m], (((m >> bit) & 1) ? 0.0 : gain) + to[nm[m]]);
                }
            }
        }
    }
    // Each patrol's best walk, traced forward (first best edge), for the subgradient.
    double total = 0.0;
    for (int s : m_instance.starts()) {
        total += m_value[static_cast<size_t>(s) * m_masks];
        int u = s, m = 0;
        for (int t = 0; t < m_steps; ++t) {
            const double *next = m_value.data() + static_cast<size_t>(t + 1) * layer;
            double best = -std::numeric_limits<double>::infinity();
            int bestEdge = -1, bestMask = 0;
            for (int e = m_edgeBegin[static_cast<size_t>(u)]; e < m_edgeBegin[static_cast<size_t>(u) + 1]; ++e) {
                const int w = m_edgeTarget[static_cast<size_t>(e)];
                const int bit = m_collectBit[static_cast<size_t>(e)];
                const bool collects = bit == -1 || (bit >= 0 && !((m >> bit) & 1));
                const int nm = m_nextMask[static_cast<size_t>(e) * m_masks + m];
                const double v = (collects ? lambda[static_cast<size_t>(w)] : 0.0) + next[static_cast<size_t>(w) * m_masks + nm];
                if (v > best) {
                    best = v;
                    bestEdge = e;
                    bestMask = nm;
                }
            }
            const int w = m_edgeTarget[static_cast<size_t>(bestEdge)];
            const int bit = m_collectBit[static_cast<size_t>(bestEdge)];
            if (bit == -1 || (bit >= 0 && !((m >> bit) & 1)))
                ++counts[static_cast<size_t>(w)];
            u = w;
            m = bestMask;
        }
    }
    return total;
}

NgRouteBound::Outcome NgRouteBound::run(double lowerBound, int iterations, bool integral, const QElapsedTimer &clock, double secondsLimit,
                                        Feedback *feedback)
{
    Outcome out;
    out.ngSize = m_ng;
    const auto &prizes = m_instance.nodePrizes();
    double total = 0.0;
    for (int v : m_prizeNodes)
        total += prizes[static_cast<size_t>(v)];
    out.bound = total; // λ = 0: every prize once
    const auto rounded = [&](double l) { return integral ? std::floor(l + 1e-7) : l; };
    if (m_prizeNodes.empty())
        return out;

    std::vector<double> lambda(static_cast<size_t>(m_nodes), 0.0);
    for (int v : m_prizeNodes)
        lambda[static_cast<size_t>(v)] = prizes[static_cast<size_t>(v)];
    std::vector<int> counts(static_cast<size_t>(m_nodes), 0);
    std::vector<double> g(static_cast<size_t>(m_nodes), 0.0);
    double theta = 1.0;
    double bestIterate = std::numeric_limits<double>::infinity();
    int sinceImproved = 0;
    for (int it = 0; it < iterations; ++it) {
        if (rounded(out.bound) <= lowerBound + (integral ? 1e-9 : kRelativeTolerance * std::max(1.0, lowerBound)))
            break;
        if (canceled(feedback))
            throw PatrolError(QStringLiteral("plan: cancelled"));
        if (clock.elapsed() > secondsLimit * 1000.0) {
            out.timeLimited = true;
            break;
        }
        if (feedback)
            feedback->setProgress(100.0 * std::max(static_cast<double>(it) / iterations, clock.elapsed() / (secondsLimit * 1000.0)));
        std::fill(counts.begin(), counts.end(), 0);
        double l = price(lambda, counts);
        for (int v : m_prizeNodes)
            l += prizes[static_cast<size_t>(v)] - lambda[static_cast<size_t>(v)];
        out.iterations = it + 1;
        out.bound = std::min(out.bound, l);
        // The step shrinks when the iterates stop improving on their own best (not on λ = 0's).
        if (l < bestIterate - 1e-9) {
            bestIterate = l;
            sinceImproved = 0;
        } else if (++sinceImproved >= 10) {
            theta *= 0.5;
            sinceImproved = 0;
            if (theta < 1e-4)
                break;
        }
        double norm = 0.0;
        for (int v : m_prizeNodes) {
            const size_t k = static_cast<size_t>(v);
            g[k] = counts[k] - (prizes[k] > lambda[k] ? 1.0 : 0.0);
            norm += g[k] * g[k];
        }
        if (norm == 0.0)
            break; // λ minimises L
        const double step = theta * std::max(l - lowerBound, 1e-3) / norm;
        for (int v : m_prizeNodes) {
            const size_t k = static_cast<size_t>(v);
            lambda[k] = std::clamp(lambda[k] - step * g[k], 0.0, prizes[k]);
        }
    }
    out.bound = rounded(out.bound);
    return out;
}

} // namespace patrol
