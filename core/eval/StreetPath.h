#pragma once

#include "GridCell.h"
#include "grid/GeoData.h"

#include <QPointF>

#include <map>
#include <unordered_map>
#include <utility>
#include <vector>

namespace patrol {

// The way along the streets between two neighbouring cells, for route lines that follow the
// streets instead of jumping from cell centre to cell centre. Two cells are street neighbours when
// one street feature meets both squares (grid-rules.md rule e); the way between them is the piece of
// such a feature's line from its point nearest the first cell's centre (inside that cell) to its
// point nearest the second's, along the line, taking the shortest such piece over the features.
// For a diagonal pair that is the turn through the corner cell between them. Working CRS.
class StreetPath
{
public:
    StreetPath(const std::vector<StreetFeature> &streets, double cellSize);

    // From cell a to cell b; empty when no street line has a point inside both squares (a move is
    // then drawn straight). Computed on first use and kept.
    const std::vector<QPointF> &between(CellIndex a, CellIndex b) const;

    // The street point of a cell nearest its centre, where a patrol that never moves stands; the
    // centre when no street line has a point in the cell.
    QPointF pointIn(CellIndex c) const;

    double cellSize() const { return m_cellSize; }
    QPointF centre(CellIndex c) const { return {(c.col + 0.5) * m_cellSize, (c.row + 0.5) * m_cellSize}; }

private:
    // One street part, densified so that consecutive points are at most a tenth of a cell apart,
    // with the distance along the line of each point.
    struct Line
    {
        std::vector<QPointF> points;
        std::vector<double> along;
    };
    static quint64 key(CellIndex c);
    CellIndex cellOf(QPointF p) const;
    bool inSquare(QPointF p, CellIndex c) const;

    double m_cellSize;
    std::vector<Line> m_lines;
    std::unordered_map<quint64, std::vector<int>> m_linesInCell; // cell -> lines with a point in it
    mutable std::map<std::pair<quint64, quint64>, std::vector<QPointF>> m_cache; // (a, b) -> way
};

} // namespace patrol
