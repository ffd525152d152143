#pragma once

#include <cstdint>
#include <random>
#include <vector>

namespace patrol {

class PatrolGraph;

// Another walk with at least the coverage of a given one: the same prize nodes, first reached in
// the same order, but the spare steps spent at random along the way instead of on shortest paths
// followed by a stay at the last prize. A plan that finishes its prizes early otherwise parks its
// patrols for the rest of the shift, and every plan of a pool then agrees on where they stand.
//
// At each step the patrol takes a move (a stay included) drawn uniformly from those that still
// leave time to reach the next prize and, along shortest paths, every later one; once the last
// prize is reached it moves at random. So every prize node the given walk reaches is reached
// again, and coverage under either convention can only grow.
class WalkDiversifier
{
public:
    // prizeNodes: the nodes whose coverage must be kept (Top_ψ of the largest ψ planned).
    WalkDiversifier(const PatrolGraph &graph, const std::vector<int> &prizeNodes, int steps);

    // walk: positions at t = 1..T from `start`; the result has the same length.
    std::vector<int> diversify(int start, const std::vector<int> &walk, std::mt19937_64 &rng) const;
    std::vector<std::vector<int>> diversify(const std::vector<int> &starts, const std::vector<std::vector<int>> &walks, std::mt19937_64 &rng) const;

private:
    int distanceTo(int prize, int node) const { return m_distanceTo[static_cast<size_t>(prize)][static_cast<size_t>(node)]; }

    const PatrolGraph &m_graph;
    int m_steps;
    std::vector<int> m_prizeOfNode;               // [M] index into the prize nodes, or -1
    std::vector<int> m_prizeNode;                 // [prize] its node
    std::vector<std::vector<int>> m_distanceTo;   // [prize][M] steps from a node to the prize (directed graph)
};

} // namespace patrol
