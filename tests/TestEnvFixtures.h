#pragma once

// Small hand-made cell tables for the environment tests (header only, shared by TestEnv*.cpp,
// TestGreedy*.cpp, TestMetrics*.cpp and TestEvaluation*.cpp).

#include "CellTable.h"

#include <QTest>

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

// model-spec §3.7's worked observation (N = 3, L = 1, observing agent 1): the expected CRIMES and
// VISITS values of its 3×3 box, one _data() row per cell (columns lat, lon, crimes, visits).
inline void addObservationExampleRows()
{
    QTest::addColumn<int>("lat");
    QTest::addColumn<int>("lon");
    QTest::addColumn<float>("crimes");
    QTest::addColumn<float>("visits");
    QTest::newRow("(11,19) no node") << 11 << 19 << -2.0f << -2.0f;
    QTest::newRow("(11,20) est 37.4 vis 0") << 11 << 20 << 37.0f << 0.0f;
    QTest::newRow("(11,21) auxiliary") << 11 << 21 << -1.0f << -1.0f;
    QTest::newRow("(10,19) est 12.5 tie to even") << 10 << 19 << 12.0f << 0.0f;
    QTest::newRow("(10,20) own, est 8 vis 2") << 10 << 20 << 4.0f << 2.0f;
    QTest::newRow("(10,21) est 2.5 vis 1 tie to even") << 10 << 21 << 2.0f << 1.0f;
    QTest::newRow("(9,19) est 0") << 9 << 19 << 0.0f << 0.0f;
    QTest::newRow("(9,20) no node") << 9 << 20 << -2.0f << -2.0f;
    QTest::newRow("(9,21) est 7.6 vis 3") << 9 << 21 << 3.0f << 3.0f;
}

} // namespace patrol::testing
