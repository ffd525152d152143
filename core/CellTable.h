#pragma once

#include "GridCell.h"

#include <QString>
#include <QStringList>

#include <optional>
#include <unordered_map>
#include <vector>

namespace patrol {

// The kept-cell table the environment runs on (grid-rules.md, "The kept-cell table"). Cells are
// stored in node order: cells()[k].node == k.
class CellTable
{
public:
    CellTable() = default;
    explicit CellTable(std::vector<GridCell> cells);

    const std::vector<GridCell> &cells() const { return m_cells; }
    int size() const { return static_cast<int>(m_cells.size()); }
    const GridCell &cell(int node) const { return m_cells[static_cast<size_t>(node)]; }

    // Node id of the kept cell at (row, col), if any.
    std::optional<int> nodeAt(CellIndex index) const;

    int zoneNodeCount() const;
    int auxiliaryNodeCount() const { return size() - zoneNodeCount(); }

    // Undirected simple edges between kept cells, each as (low node, high node), sorted.
    // skipEdgesTowardNodeZero reproduces model-spec §1.6's [QUIRK] (an edge *towards* node 0 is
    // skipped; it still appears when node 0 lists the other cell).
    std::vector<std::pair<int, int>> edges(bool skipEdgesTowardNodeZero = true) const;

    // Limits readJsonl enforces: |row|, |col| <= kMaxCoordinate, and the box the cells span at most
    // kMaxBoxCells (the environment allocates per box cell and episode).
    static constexpr int kMaxCoordinate = 100000000;
    static constexpr long long kMaxBoxCells = 100000000;

    // Reads cells.jsonl; throws PatrolError naming the file, the line and the field. The header's
    // cell count and checksum are checked; a file written before the header reads with a notice.
    // `notes` (if given) receives those notices and warnings ("every est is 0") as one-line texts.
    static CellTable readJsonl(const QString &path, QStringList *notes = nullptr);
    // Writes cells.jsonl atomically (flushed, fsync'ed, renamed); throws PatrolError on failure.
    void writeJsonl(const QString &path) const;
    // The whole file: the header line, then one line per cell.
    QByteArray toJsonl() const;
    // The cell lines alone (what the header's checksum covers).
    QByteArray bodyJsonl() const;
    // One line of cells.jsonl, without the newline.
    static QByteArray toJsonLine(const GridCell &cell);
    // SHA-256 (hex) of a cells file's cell lines, the header left out: the identity of the table a
    // run was trained on, the same for a file with or without the header.
    static QString contentSha256(const QString &path);
    // The header line's key; its value is the format version.
    static constexpr const char *kHeaderKey = "patrol_cells";

    friend bool operator==(const CellTable &a, const CellTable &b) { return a.m_cells == b.m_cells; }

private:
    static long long key(CellIndex index)
    {
        return (static_cast<long long>(index.row) << 32) ^ static_cast<unsigned int>(index.col);
    }

    std::vector<GridCell> m_cells;
    std::unordered_map<long long, int> m_nodeByIndex;
};

// Shortest decimal text that reads back as the same double (std::to_chars).
QByteArray shortestDouble(double value);

} // namespace patrol
