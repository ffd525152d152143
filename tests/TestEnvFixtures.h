#pragma once

// Small hand-made cell tables for the environment tests (header only, shared by TestEnv*.cpp,
// TestGreedy*.cpp, TestMetrics*.cpp and TestEvaluation*.cpp).

#include "CellTable.h"

#include <algorithm>
#include <vector>

namespace patrol::testing {

struct FixtureCell
{
    int row = 0;
    int col = 0;
    bool zone = true;
    double est = 0.0;
};

struct FixtureEdge
{
    CellIndex a;
    CellIndex b;
};

// Numbers the cells in node order (row descending, col ascending) and lists every edge in the
// street_neighbours of both ends (symmetric, as grid-rules.md builds them).
inline CellTable makeTable(std::vector<FixtureCell> cells, const std::vector<FixtureEdge> &edges = {})
{
    std::sort(cells.begin(), cells.end(), [](const FixtureCell &a, const FixtureCell &b) {
        return nodeOrderLess(CellIndex{a.row, a.col}, CellIndex{b.row, b.col});
    });
    std::vector<GridCell> out;
    for (size_t k = 0; k < cells.size(); ++k) {
        GridCell c;
        c.node = static_cast<int>(k);
        c.row = cells[k].row;
        c.col = cells[k].col;
        c.zone = cells[k].zone;
        c.est = cells[k].est;
        for (const FixtureEdge &e : edges) {
            if (e.a == c.index())
                c.streetNeighbours.push_back(e.b);
            if (e.b == c.index())
                c.streetNeighbours.push_back(e.a);
        }
        std::sort(c.streetNeighbours.begin(), c.streetNeighbours.end(), [](const CellIndex &x, const CellIndex &y) { return nodeOrderLess(x, y); });
        out.push_back(std::move(c));
    }
    return CellTable(std::move(out));
}

// A row of `count` zone cells (row 0, cols 0..count-1), each joined to the next, est = k + 1.
inline CellTable makeLine(int count)
{
    std::vector<FixtureCell> cells;
    std::vector<FixtureEdge> edges;
    for (int k = 0; k < count; ++k) {
        cells.push_back({0, k, true, static_cast<double>(k + 1)});
        if (k > 0)
            edges.push_back({{0, k - 1}, {0, k}});
    }
    return makeTable(cells, edges);
}

} // namespace patrol::testing
