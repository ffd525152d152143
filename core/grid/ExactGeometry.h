#pragma once

#include <QPointF>

namespace patrol::exact {

// Sign (-1, 0, +1) of the orientation determinant (b - a) x (c - a), computed exactly for any
// doubles (a fast floating-point filter, then exact expansion arithmetic when the filter is unsure).
int orientation(double ax, double ay, double bx, double by, double cx, double cy);

// Whether the segment a-b intersects the closed axis-aligned box [x0, x1] x [y0, y1], exactly
// (separating axes: the box axes, then the segment's normal against the four corners).
bool segmentIntersectsClosedBox(const QPointF &a, const QPointF &b, double x0, double y0, double x1, double y1);

} // namespace patrol::exact
