#pragma once

#include <QPointF>

#include <optional>
#include <vector>

namespace patrol {

// Simple-polygon checks for zone drawing and editing.
class PolygonCheck
{
public:
    // Whether the closed segments ab and cd share a point (touching and collinear overlap count).
    static bool segmentsIntersect(QPointF a, QPointF b, QPointF c, QPointF d);

    // For an open chain of vertices, whether appending `next` makes the new edge (last -> next)
    // cross an earlier, non-adjacent edge; returns the index i of the first such edge (i -> i+1).
    static std::optional<int> crossingForNewVertex(const std::vector<QPointF> &chain, QPointF next);
    // Whether closing the ring (last -> first) crosses an edge; returns that edge's first index.
    static std::optional<int> crossingForClosing(const std::vector<QPointF> &chain);
    // The first pair of non-adjacent crossing edges of a closed ring, as the index of the later
    // edge's start vertex (the vertex that causes the crossing), if any.
    static std::optional<int> firstSelfIntersection(const std::vector<QPointF> &ring);
};

} // namespace patrol
