#pragma once

#include "PlanConfig.h"

#include <cstdint>
#include <vector>

namespace patrol {

class PatrolGraph;

// The Team Orienteering view of one plan: the prize nodes (Top_ψ, less those the convention
// already counts), the shortest-path step counts between the starts and them on the directed
// action graph (model-spec §1.7; the node-zero quirk makes it directed), and the expansion of a
// sequence of prize nodes into a concrete walk of T moves.
//
// Step counts follow the convention: under post-step a patrol covers its own start only by
// arriving there again, which costs one step (a stay); under with-starts every start is covered
// at t = 0 and is no prize at all.
class PlanInstance
{
public:
    static constexpr int kUnreachable = 1 << 20;

    PlanInstance(const PatrolGraph &graph, const std::vector<int> &starts, int steps, const PlanConfig &config);

    const PatrolGraph &graph() const { return *m_graph; }
    int agents() const { return static_cast<int>(m_starts.size()); }
    int steps() const { return m_steps; }
    const std::vector<int> &starts() const { return m_starts; }
    int topSize() const { return m_topSize; }
    const std::vector<int> &topNodes() const { return m_top; }     // Top_ψ in rank order

    // Prize nodes: indices 0..K-1.
    int targetCount() const { return static_cast<int>(m_targets.size()); }
    int targetNode(int k) const { return m_targets[static_cast<size_t>(k)]; }
    double prize(int k) const { return m_prize[static_cast<size_t>(k)]; }
    // Prize already covered by the starts (with-starts only).
    double startPrize() const { return m_startPrize; }
    // [M]: the prize of every node (0 for none, for the starts' nodes under with-starts, and for
    // nodes no patrol can reach).
    const std::vector<double> &nodePrizes() const { return m_nodePrize; }
    // Prize of a node under the objective (1 or est), ignoring the convention.
    double objectivePrize(int node) const;

    // Steps patrol i needs to cover target k first (kUnreachable when it cannot).
    int fromStart(int agent, int target) const;
    // Steps from target a to target b.
    int between(int a, int b) const { return m_between[static_cast<size_t>(a) * m_targets.size() + b]; }
    // Steps from any node to any node, for nodes that are starts or targets as sources.
    int distanceFromSource(int sourceNode, int node) const;
    bool reachable(int target) const { return m_reachable[static_cast<size_t>(target)] != 0; }

    // Steps of a route (its targets in visiting order) of patrol i.
    int routeSteps(int agent, const std::vector<int> &route) const;
    // The positions at t = 1..T of patrol i visiting the route's targets along shortest paths and
    // then staying. Throws PatrolError when the route needs more than T steps.
    std::vector<int> expand(int agent, const std::vector<int> &route) const;
    // The direction codes 0..8 of a walk of positions (t = 1..T) from patrol i's start.
    std::vector<int32_t> actions(int agent, const std::vector<int> &positions) const;
    // The same from any start node (patrol `agent` names it in errors).
    static std::vector<int32_t> actionsFrom(const PatrolGraph &graph, int start, int agent, const std::vector<int> &positions);
    // The objective value of walks [N][T] under the convention (starts included where it says so).
    double coverage(const std::vector<std::vector<int>> &walks) const;

private:
    void breadthFirst(int sourceNode);

    const PatrolGraph *m_graph;
    PlanConfig m_config;
    int m_steps;
    int m_topSize = 0;
    std::vector<int> m_starts;
    std::vector<int> m_top;
    std::vector<int> m_targets;
    std::vector<double> m_prize;
    std::vector<double> m_nodePrize;
    double m_startPrize = 0.0;
    std::vector<int> m_sourceOfNode;          // [M] index into m_distance/m_parent, or -1
    std::vector<std::vector<int>> m_distance; // [sources][M]
    std::vector<std::vector<int>> m_parent;   // [sources][M] BFS tree
    std::vector<int> m_fromStart;             // [N][K]
    std::vector<int> m_between;               // [K][K]
    std::vector<uint8_t> m_reachable;         // [K]
    mutable std::vector<uint8_t> m_mark;      // [M] scratch of coverage()
};

} // namespace patrol
