#include "BatchedPatrolEnv.h"

#include "EpisodeSeed.h"

#include "PatrolError.h"
#include "MachineLimits.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace patrol {

BatchedPatrolEnv::BatchedPatrolEnv(const PatrolGraph &graph, const ScenarioConfig &config, int episodes, uint64_t baseSeed)
    : m_graph(&graph)
    , m_config(config)
    , m_episodes(episodes)
    , m_agents(config.agents)
    , m_nodes(graph.nodeCount())
    , m_baseSeed(baseSeed)
{
    if (episodes < 1)
        throw PatrolError(QStringLiteral("--episodes: the batch must hold at least one episode, got %1").arg(episodes));
    if (graph.nodeCount() == 0)
        throw PatrolError(QStringLiteral("cells: the graph has no node"));
    config.validate(graph.zoneNodeCount());
    m_obsSize = graph.observationSize(config);
    m_alphaPlus = config.alphaPlusValue();
    m_halfNu = config.nu / 2;

    m_pad = std::max(config.lineOfSight, 0);
    m_gridRows = graph.height() + 2 * m_pad;
    m_gridCols = graph.width() + 2 * m_pad;
    m_gridSize = m_gridRows * m_gridCols;
    // Two float grids per episode over the cells' whole box: the memory follows the box's area,
    // not the cell count, so a cell far from the others is refused here with what it would take.
    const double needed = 2.0 * sizeof(float) * (static_cast<double>(episodes) + 1) * m_gridSize;
    const double available = physicalMemoryBytes();
    if (available > 0 && needed > available)
        throw PatrolError(QStringLiteral("cells: the box of %1 x %2 cells (%3 nodes) for %4 episodes at once would need about %5, more than this "
                                         "machine's %6 of memory (a cell far from the others? or use a smaller --batch)")
                              .arg(graph.height())
                              .arg(graph.width())
                              .arg(m_nodes)
                              .arg(episodes)
                              .arg(gigabytes(needed), gigabytes(available)));
    m_crimesTemplate.resize(static_cast<size_t>(m_gridSize));
    m_visitsTemplate.resize(static_cast<size_t>(m_gridSize));
    for (int k = 0; k < m_gridRows; ++k) {
        const int row = graph.rowMax() + m_pad - k;
        for (int m = 0; m < m_gridCols; ++m) {
            const int col = graph.colMin() - m_pad + m;
            const int32_t code = graph.codeAt(row, col);
            const size_t g = static_cast<size_t>(k) * m_gridCols + m;
            if (code < 0) {
                m_crimesTemplate[g] = static_cast<float>(code);
                m_visitsTemplate[g] = static_cast<float>(code);
            } else {
                // round_half_even(est / max(vis, 1)) with vis = 0
                m_crimesTemplate[g] = static_cast<float>(std::nearbyint(graph.est(code) / 1));
                m_visitsTemplate[g] = 0.0f;
            }
        }
    }
    m_nodeGridIndex.resize(static_cast<size_t>(m_nodes));
    for (int v = 0; v < m_nodes; ++v)
        m_nodeGridIndex[v] = (graph.rowMax() + m_pad - graph.row(v)) * m_gridCols + (graph.col(v) - graph.colMin() + m_pad);

    const size_t en = static_cast<size_t>(episodes) * m_agents;
    m_crimesGrid.resize(static_cast<size_t>(episodes) * m_gridSize);
    m_visitsGrid.resize(static_cast<size_t>(episodes) * m_gridSize);
    m_vis.assign(static_cast<size_t>(episodes) * m_nodes, 0);
    m_pos.assign(en, 0);
    m_moved.assign(en, 1);
    m_episodeIndex.assign(static_cast<size_t>(episodes), 0);
    m_rngs.resize(static_cast<size_t>(episodes));
    m_individual.assign(en, 0.0);
    m_ratio.assign(en, 0.0);
    m_bonus.assign(en, 0.0);
    m_penalty.assign(en, 0.0);
    m_sum.assign(static_cast<size_t>(episodes), 0.0);
    m_scratch.reserve(PatrolGraph::kBestStartCount);
}

void BatchedPatrolEnv::resetSlotState(int slot, int64_t episode)
{
    m_episodeIndex[slot] = episode;
    m_rngs[slot].seed(episodeSeed(m_baseSeed, static_cast<uint64_t>(episode)));
    std::fill_n(m_vis.data() + static_cast<size_t>(slot) * m_nodes, m_nodes, 0);
    std::memcpy(m_crimesGrid.data() + static_cast<size_t>(slot) * m_gridSize, m_crimesTemplate.data(), sizeof(float) * m_gridSize);
    std::memcpy(m_visitsGrid.data() + static_cast<size_t>(slot) * m_gridSize, m_visitsTemplate.data(), sizeof(float) * m_gridSize);
    std::fill_n(m_moved.data() + static_cast<size_t>(slot) * m_agents, m_agents, uint8_t{1});
    const size_t base = static_cast<size_t>(slot) * m_agents;
    std::fill_n(m_individual.data() + base, m_agents, 0.0);
    std::fill_n(m_ratio.data() + base, m_agents, 0.0);
    std::fill_n(m_bonus.data() + base, m_agents, 0.0);
    std::fill_n(m_penalty.data() + base, m_agents, 0.0);
    m_sum[slot] = 0.0;
}

inline void BatchedPatrolEnv::arrive(int slot, int node)
{
    int32_t &vis = m_vis[static_cast<size_t>(slot) * m_nodes + node];
    ++vis;
    if (m_graph->isZone(node)) {
        const size_t g = static_cast<size_t>(slot) * m_gridSize + m_nodeGridIndex[node];
        m_crimesGrid[g] = static_cast<float>(std::nearbyint(m_graph->est(node) / std::max(vis, 1)));
        m_visitsGrid[g] = static_cast<float>(vis);
    }
}

void BatchedPatrolEnv::placeAgents(int slot)
{
    int32_t *pos = m_pos.data() + static_cast<size_t>(slot) * m_agents;
    std::mt19937_64 &rng = m_rngs[slot];
    const auto &zone = m_graph->zoneNodes();
    switch (m_config.start) {
    case StartMode::Random: {
        std::uniform_int_distribution<int> pick(0, static_cast<int>(zone.size()) - 1);
        for (int i = 0; i < m_agents; ++i)
            pos[i] = zone[static_cast<size_t>(pick(rng))];
        break;
    }
    case StartMode::Best: {
        std::uniform_int_distribution<int> pick(0, static_cast<int>(zone.size()) - 1);
        std::uniform_real_distribution<double> u(0, 1);
        for (int i = 0; i < m_agents; ++i) {
            pos[i] = m_graph->zoneNodesByEstDescending()[static_cast<size_t>(i)];
            if (m_exploringStarts > 0 && u(rng) < m_exploringStarts)
                pos[i] = zone[static_cast<size_t>(pick(rng))];
        }
        break;
    }
    case StartMode::Hybrid: {
        const auto &asc = m_graph->zoneNodesByEstAscending();
        m_scratch.assign(asc.begin(), asc.begin() + std::min<size_t>(asc.size(), PatrolGraph::kBestStartCount));
        const int pool = static_cast<int>(m_scratch.size());
        for (int i = 0; i < m_agents; ++i) { // partial Fisher–Yates: distinct nodes
            std::uniform_int_distribution<int> pick(i, pool - 1);
            std::swap(m_scratch[static_cast<size_t>(i)], m_scratch[static_cast<size_t>(pick(rng))]);
            pos[i] = m_scratch[static_cast<size_t>(i)];
        }
        break;
    }
    }
    for (int i = 0; i < m_agents; ++i)
        arrive(slot, pos[i]);
}

void BatchedPatrolEnv::reset(int64_t firstEpisode, const EnvBuffers &out)
{
    m_t = 0;
    for (int e = 0; e < m_episodes; ++e) {
        resetSlotState(e, firstEpisode + e);
        placeAgents(e);
    }
    writeObservations(out);
}

void BatchedPatrolEnv::resetWithStarts(int64_t firstEpisode, const int32_t *startNodes, const EnvBuffers &out)
{
    const size_t en = static_cast<size_t>(m_episodes) * m_agents;
    for (size_t k = 0; k < en; ++k) {
        if (startNodes[k] < 0 || startNodes[k] >= m_nodes)
            throw PatrolError(QStringLiteral("starts: episode %1, agent %2: node %3 is not a node id 0..%4")
                                  .arg(firstEpisode + static_cast<int64_t>(k / m_agents))
                                  .arg(k % m_agents)
                                  .arg(startNodes[k])
                                  .arg(m_nodes - 1));
    }
    m_t = 0;
    for (int e = 0; e < m_episodes; ++e) {
        resetSlotState(e, firstEpisode + e);
        int32_t *pos = m_pos.data() + static_cast<size_t>(e) * m_agents;
        for (int i = 0; i < m_agents; ++i) {
            pos[i] = startNodes[static_cast<size_t>(e) * m_agents + i];
            arrive(e, pos[i]);
        }
    }
    writeObservations(out);
}

void BatchedPatrolEnv::step(const int32_t *actions, const EnvBuffers &out)
{
    if (done())
        throw PatrolError(QStringLiteral("step: the episodes are over (t = %1 = T); call reset()").arg(m_t));
    const size_t en = static_cast<size_t>(m_episodes) * m_agents;
    uint32_t bad = 0;
    for (size_t k = 0; k < en; ++k)
        bad |= static_cast<uint32_t>(actions[k]) > 8u ? 1u : 0u;
    if (bad) {
        for (size_t k = 0; k < en; ++k)
            if (static_cast<uint32_t>(actions[k]) > 8u)
                throw PatrolError(QStringLiteral("actions: episode slot %1, agent %2: action %3 is not a direction code 0..8")
                                      .arg(k / m_agents)
                                      .arg(k % m_agents)
                                      .arg(actions[k]));
    }
    const int32_t *targets = m_graph->actionTargets();
    const double nu = m_config.nu, eta = m_config.eta, alpha = m_config.alpha, phi = m_config.phi;
    for (int e = 0; e < m_episodes; ++e) {
        const size_t base = static_cast<size_t>(e) * m_agents;
        int32_t *pos = m_pos.data() + base;
        uint8_t *moved = m_moved.data() + base;
        const int32_t *act = actions + base;
        // §2.3: all moves first (they never interact), then rewards and observations.
        for (int i = 0; i < m_agents; ++i) {
            const int32_t target = targets[static_cast<size_t>(pos[i]) * 9 + act[i]];
            if (target < 0) { // masked action [QUIRK]: no move, no visit
                moved[i] = 0;
                continue;
            }
            moved[i] = 1;
            pos[i] = target;
            arrive(e, target);
        }
        // §4.1 individual rewards, §4.2 cooperative sum left to right.
        const int32_t *vis = m_vis.data() + static_cast<size_t>(e) * m_nodes;
        double sum = 0.0;
        for (int i = 0; i < m_agents; ++i) {
            const int v = pos[i];
            double r, ratio = 0.0, bonus = 0.0, penalty = 0.0;
            if (!m_graph->isZone(v)) {
                r = nu;
                penalty = nu;
            } else {
                const int n = vis[v];
                const double est = m_graph->est(v);
                double extra = 0.0;
                if (n == 1 && est > 0) {
                    extra = alpha;
                    if (est >= phi)
                        extra = m_alphaPlus;
                }
                bonus = extra;
                ratio = (est / n) / eta;
                if (ratio < 1) {
                    extra = extra + m_halfNu;
                    penalty = m_halfNu;
                }
                r = ratio + extra;
            }
            m_individual[base + i] = r;
            m_ratio[base + i] = ratio;
            m_bonus[base + i] = bonus;
            m_penalty[base + i] = penalty;
            sum += r;
        }
        m_sum[e] = sum;
        if (out.rewards) {
            for (int i = 0; i < m_agents; ++i)
                out.rewards[base + i] = m_individual[base + i] + sum;
        }
        writeSlot(e, out);
    }
    ++m_t;
}

void BatchedPatrolEnv::writeObservations(const EnvBuffers &out) const
{
    for (int e = 0; e < m_episodes; ++e)
        writeSlot(e, out);
}

namespace {

// Fixed-size rows: memcpy of a constant size compiles to a few vector moves.
template<int S>
inline void copyBox(float *__restrict dst, const float *__restrict src, int stride)
{
    for (int k = 0; k < S; ++k) {
        std::memcpy(dst, src, sizeof(float) * S);
        dst += S;
        src += stride;
    }
}

inline void copyBoxN(float *dst, const float *src, int stride, int side)
{
    for (int k = 0; k < side; ++k) {
        std::memcpy(dst, src, sizeof(float) * static_cast<size_t>(side));
        dst += side;
        src += stride;
    }
}

inline void copyBoxAny(float *dst, const float *src, int stride, int side)
{
    switch (side) {
    case 1: copyBox<1>(dst, src, stride); break;
    case 3: copyBox<3>(dst, src, stride); break;
    case 5: copyBox<5>(dst, src, stride); break;
    case 7: copyBox<7>(dst, src, stride); break;
    case 13: copyBox<13>(dst, src, stride); break;
    default: copyBoxN(dst, src, stride, side); break;
    }
}

} // namespace

void BatchedPatrolEnv::writeSlot(int e, const EnvBuffers &out) const
{
    const size_t base = static_cast<size_t>(e) * m_agents;
    const int32_t *pos = m_pos.data() + base;
    if (out.masks) {
        const float *maskTable = m_graph->actionMasks();
        float *dst = out.masks + base * 9;
        for (int i = 0; i < m_agents; ++i)
            std::memcpy(dst + static_cast<size_t>(i) * 9, maskTable + static_cast<size_t>(pos[i]) * 9, sizeof(float) * 9);
    }
    if (!out.observations)
        return;
    const float *crimes = m_crimesGrid.data() + static_cast<size_t>(e) * m_gridSize;
    const float *visits = m_visitsGrid.data() + static_cast<size_t>(e) * m_gridSize;
    const int n = m_agents;
    const int L = m_config.lineOfSight;
    for (int i = 0; i < n; ++i) {
        float *o = out.observations + (base + i) * static_cast<size_t>(m_obsSize);
        // Own id, then the others in ascending agent order (two branch-free runs).
        o[0] = static_cast<float>(pos[i]);
        for (int j = 0; j < i; ++j)
            o[1 + j] = static_cast<float>(pos[j]);
        for (int j = i + 1; j < n; ++j)
            o[j] = static_cast<float>(pos[j]);
        o += n;
        if (L >= 0) {
            const int side = 2 * L + 1;
            const int top = m_nodeGridIndex[pos[i]] - L * m_gridCols - L;
            copyBoxAny(o, crimes + top, m_gridCols, side);
            copyBoxAny(o + side * side, visits + top, m_gridCols, side);
        } else {
            // §3.4 [QUIRK]: rows south first (lat ascending), columns west to east.
            const int h = m_gridRows, w = m_gridCols;
            for (int r = 0; r < h; ++r) {
                std::memcpy(o + static_cast<size_t>(r) * w, crimes + static_cast<size_t>(h - 1 - r) * w, sizeof(float) * w);
                std::memcpy(o + static_cast<size_t>(h * w + r * w), visits + static_cast<size_t>(h - 1 - r) * w, sizeof(float) * w);
            }
        }
    }
}

} // namespace patrol
