#include "PatrolGraph.h"

#include "PatrolError.h"
#include "ScenarioConfig.h"

#include <algorithm>
#include <numeric>

namespace patrol {

namespace {

// §1.7: d = 3·row_offset + col_offset, row offset 0 = north (dlat > 0), column 0 = west (dlon < 0).
int directionCode(int dlat, int dlon)
{
    const int rowOffset = dlat > 0 ? 0 : (dlat == 0 ? 1 : 2);
    const int colOffset = dlon < 0 ? 0 : (dlon == 0 ? 1 : 2);
    return 3 * rowOffset + colOffset;
}

} // namespace

PatrolGraph::PatrolGraph(const CellTable &cells, bool skipEdgesTowardNodeZero)
{
    m_nodes = cells.size();
    const size_t m = static_cast<size_t>(m_nodes);
    m_zone.resize(m);
    m_est.resize(m);
    m_row.resize(m);
    m_col.resize(m);
    m_targets.assign(m * 9, kNoTarget);
    m_masks.assign(m * 9, 0.0f);
    if (m_nodes == 0)
        return;
    m_rowMin = m_rowMax = cells.cell(0).row;
    m_colMin = m_colMax = cells.cell(0).col;
    for (int v = 0; v < m_nodes; ++v) {
        const GridCell &c = cells.cell(v);
        m_zone[v] = c.zone ? 1 : 0;
        m_est[v] = c.est;
        m_row[v] = c.row;
        m_col[v] = c.col;
        m_rowMin = std::min(m_rowMin, c.row);
        m_rowMax = std::max(m_rowMax, c.row);
        m_colMin = std::min(m_colMin, c.col);
        m_colMax = std::max(m_colMax, c.col);
        m_targets[v * 9 + 4] = v;
        m_masks[v * 9 + 4] = 1.0f;
        if (c.zone)
            m_zoneNodes.push_back(v);
    }
    const auto edges = cells.edges(skipEdgesTowardNodeZero);
    m_edgeCount = static_cast<int>(edges.size());
    for (const auto &[a, b] : edges) {
        const int dab = directionCode(m_row[b] - m_row[a], m_col[b] - m_col[a]);
        const int dba = directionCode(m_row[a] - m_row[b], m_col[a] - m_col[b]);
        m_targets[static_cast<size_t>(a) * 9 + dab] = b;
        m_masks[static_cast<size_t>(a) * 9 + dab] = 1.0f;
        m_targets[static_cast<size_t>(b) * 9 + dba] = a;
        m_masks[static_cast<size_t>(b) * 9 + dba] = 1.0f;
    }
    m_byEstDesc = m_zoneNodes;
    std::stable_sort(m_byEstDesc.begin(), m_byEstDesc.end(), [this](int a, int b) { return m_est[a] > m_est[b]; });
    m_byEstAsc = m_zoneNodes;
    std::stable_sort(m_byEstAsc.begin(), m_byEstAsc.end(), [this](int a, int b) { return m_est[a] < m_est[b]; });

    m_codes.assign(static_cast<size_t>(paddedRows()) * paddedCols(), kNoNodeCode);
    m_paddedIndex.resize(m);
    for (int v = 0; v < m_nodes; ++v) {
        const int g = paddedIndex(m_row[v], m_col[v]);
        m_paddedIndex[v] = g;
        m_codes[static_cast<size_t>(g)] = m_zone[v] ? v : kAuxiliaryCode;
    }
}

int32_t PatrolGraph::codeAt(int row, int col) const
{
    if (m_nodes == 0 || row > m_rowMax + kGridPad || row < m_rowMin - kGridPad || col < m_colMin - kGridPad || col > m_colMax + kGridPad)
        return kNoNodeCode;
    return m_codes[static_cast<size_t>(paddedIndex(row, col))];
}

int PatrolGraph::observationSize(const ScenarioConfig &config) const
{
    if (config.lineOfSight >= 0)
        return config.observationSize();
    return config.agents + 2 * height() * width();
}

} // namespace patrol
