#include "PolygonCheck.h"

#include <algorithm>

namespace patrol {

namespace {
double cross(QPointF o, QPointF a, QPointF b)
{
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}
int sign(double v)
{
    return (v > 0) - (v < 0);
}
bool onSegment(QPointF p, QPointF q, QPointF r) // q collinear with p-r: inside the box?
{
    return std::min(p.x(), r.x()) <= q.x() && q.x() <= std::max(p.x(), r.x()) && std::min(p.y(), r.y()) <= q.y()
           && q.y() <= std::max(p.y(), r.y());
}
} // namespace

bool PolygonCheck::segmentsIntersect(QPointF a, QPointF b, QPointF c, QPointF d)
{
    const int d1 = sign(cross(c, d, a)), d2 = sign(cross(c, d, b)), d3 = sign(cross(a, b, c)), d4 = sign(cross(a, b, d));
    if (d1 != d2 && d3 != d4 && d1 != 0 && d2 != 0 && d3 != 0 && d4 != 0)
        return true;
    return (d1 == 0 && onSegment(c, a, d)) || (d2 == 0 && onSegment(c, b, d)) || (d3 == 0 && onSegment(a, c, b))
           || (d4 == 0 && onSegment(a, d, b));
}

std::optional<int> PolygonCheck::crossingForNewVertex(const std::vector<QPointF> &chain, QPointF next)
{
    const int n = static_cast<int>(chain.size());
    if (n == 0)
        return std::nullopt;
    const QPointF last = chain[static_cast<size_t>(n - 1)];
    if (last == next)
        return n - 1; // a zero-length edge
    // Edges 0..n-3 are not adjacent to the new edge (n-1 -> next); edge n-2 shares vertex n-1, and
    // only counts when the new edge folds back onto it.
    for (int i = 0; i + 2 < n; ++i)
        if (segmentsIntersect(chain[static_cast<size_t>(i)], chain[static_cast<size_t>(i + 1)], last, next))
            return i;
    if (n >= 2) {
        const QPointF prev = chain[static_cast<size_t>(n - 2)];
        if (cross(prev, last, next) == 0.0 && (QPointF::dotProduct(next - last, prev - last) > 0.0))
            return n - 2;
    }
    return std::nullopt;
}

std::optional<int> PolygonCheck::crossingForClosing(const std::vector<QPointF> &chain)
{
    const int n = static_cast<int>(chain.size());
    if (n < 3)
        return std::nullopt;
    const QPointF a = chain[static_cast<size_t>(n - 1)], b = chain[0];
    // Not adjacent to the closing edge: edges 1 .. n-3.
    for (int i = 1; i + 2 < n; ++i)
        if (segmentsIntersect(chain[static_cast<size_t>(i)], chain[static_cast<size_t>(i + 1)], a, b))
            return i;
    return std::nullopt;
}

std::optional<int> PolygonCheck::firstSelfIntersection(const std::vector<QPointF> &ring)
{
    const int n = static_cast<int>(ring.size());
    if (n < 4)
        return std::nullopt;
    for (int j = 2; j < n; ++j) {
        for (int i = 0; i < j - 1; ++i) {
            if (i == 0 && j == n - 1)
                continue; // adjacent through the closing vertex
            const QPointF a = ring[static_cast<size_t>(i)], b = ring[static_cast<size_t>(i + 1)];
            const QPointF c = ring[static_cast<size_t>(j)], d = ring[static_cast<size_t>((j + 1) % n)];
            if (segmentsIntersect(a, b, c, d))
                return j;
        }
    }
    return std::nullopt;
}

} // namespace patrol
