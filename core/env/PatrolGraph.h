#pragma once

#include "CellTable.h"

#include <cstdint>
#include <vector>

namespace patrol {

struct ScenarioConfig;

// The static part of an environment, built once from a kept-cell table (model-spec §1.5–1.7):
// the per-node action table and mask, zone flags, est, and a padded grid lookup.
//
// Grid lookup: the rectangle spanned by the kept nodes, padded by kGridPad cells on every side,
// stored north-up (padded row 0 is the northernmost), row-major. Each entry holds a code:
// a node id (>= 0) for a zone node, kAuxiliaryCode for an auxiliary node, kNoNodeCode where no
// kept node is. Any box of half-size L <= 20 around a node stays inside the padding, so box reads
// never branch on the edge of the map.
class PatrolGraph
{
public:
    static constexpr int kGridPad = 20;
    static constexpr int kMaxLineOfSight = 20;
    static constexpr int32_t kNoNodeCode = -2;
    static constexpr int32_t kAuxiliaryCode = -1;
    static constexpr int32_t kNoTarget = -1; // actionTarget of a masked slot
    static constexpr int kBestStartCount = 30;

    PatrolGraph() = default;
    explicit PatrolGraph(const CellTable &cells, bool skipEdgesTowardNodeZero = true);

    int nodeCount() const { return m_nodes; }                  // M
    int zoneNodeCount() const { return static_cast<int>(m_zoneNodes.size()); } // |C|
    int edgeCount() const { return m_edgeCount; }

    bool isZone(int node) const { return m_zone[static_cast<size_t>(node)] != 0; }
    double est(int node) const { return m_est[static_cast<size_t>(node)]; }
    int row(int node) const { return m_row[static_cast<size_t>(node)]; }
    int col(int node) const { return m_col[static_cast<size_t>(node)]; }

    // [M][9]: target node of direction code d (§1.7), or kNoTarget; slot 4 is the node itself.
    const int32_t *actionTargets() const { return m_targets.data(); }
    int32_t actionTarget(int node, int direction) const { return m_targets[static_cast<size_t>(node) * 9 + direction]; }
    // [M][9]: 1.0f where the direction is available, 0.0f otherwise.
    const float *actionMasks() const { return m_masks.data(); }
    const float *actionMask(int node) const { return m_masks.data() + static_cast<size_t>(node) * 9; }

    const std::vector<int> &zoneNodes() const { return m_zoneNodes; }             // C in node order
    const std::vector<int> &zoneNodesByEstDescending() const { return m_byEstDesc; } // stable
    const std::vector<int> &zoneNodesByEstAscending() const { return m_byEstAsc; }   // stable
    const std::vector<double> &estimates() const { return m_est; }

    // Rectangle spanned by the kept nodes (row = lat_idx grows north, col = lon_idx grows east).
    int rowMin() const { return m_rowMin; }
    int rowMax() const { return m_rowMax; }
    int colMin() const { return m_colMin; }
    int colMax() const { return m_colMax; }
    int height() const { return m_rowMax - m_rowMin + 1; }
    int width() const { return m_colMax - m_colMin + 1; }

    // Padded code grid, north-up: paddedRows() x paddedCols().
    int paddedRows() const { return height() + 2 * kGridPad; }
    int paddedCols() const { return width() + 2 * kGridPad; }
    const int32_t *codeGrid() const { return m_codes.data(); }
    // Index into codeGrid() of grid position (row, col); valid for positions within kGridPad of the rectangle.
    int paddedIndex(int row, int col) const { return (m_rowMax + kGridPad - row) * paddedCols() + (col - m_colMin + kGridPad); }
    int paddedIndexOfNode(int node) const { return m_paddedIndex[static_cast<size_t>(node)]; }
    int32_t codeAt(int row, int col) const; // any (row, col): kNoNodeCode outside the padded grid

    // D for a scenario on this graph (full observation included).
    int observationSize(const ScenarioConfig &config) const;

private:
    int m_nodes = 0;
    int m_edgeCount = 0;
    int m_rowMin = 0, m_rowMax = -1, m_colMin = 0, m_colMax = -1;
    std::vector<uint8_t> m_zone;
    std::vector<double> m_est;
    std::vector<int> m_row, m_col;
    std::vector<int32_t> m_targets;
    std::vector<float> m_masks;
    std::vector<int> m_zoneNodes, m_byEstDesc, m_byEstAsc;
    std::vector<int32_t> m_codes;
    std::vector<int> m_paddedIndex;
};

} // namespace patrol
