#pragma once

#include <vector>

namespace patrol {

// Row/column of a cell in the global grid (row grows north, col grows east).
struct CellIndex
{
    int row = 0;
    int col = 0;

    friend bool operator==(const CellIndex &, const CellIndex &) = default;
    // Node order of grid-rules.md rule i: row descending, then col ascending.
    friend bool nodeOrderLess(const CellIndex &a, const CellIndex &b)
    {
        return a.row != b.row ? a.row > b.row : a.col < b.col;
    }
};

// One kept cell of the table: one line of cells.jsonl.
struct GridCell
{
    int node = 0;
    int row = 0;
    int col = 0;
    bool zone = false;
    bool walkable = true;
    std::vector<CellIndex> streetNeighbours; // sorted in node order, may name cells not kept
    int crimes = 0;
    double est = 0.0; // sigma, the target value

    CellIndex index() const { return {row, col}; }
    friend bool operator==(const GridCell &, const GridCell &) = default;
};

} // namespace patrol
