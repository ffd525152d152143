#pragma once

#include <QPointF>
#include <QRectF>
#include <QSize>

namespace patrol {

// What part of the world a map shows: the world point at the centre of the view, the ground size of
// one (logical) pixel and the view size in logical pixels. World coordinates are the working CRS in
// metres (x east, y north); screen coordinates are pixels from the top-left corner (y down), so the
// map is north-up. A value type: every change returns a new viewport.
class MapViewport
{
public:
    MapViewport() = default;
    MapViewport(QPointF centre, double metresPerPixel, QSize size);

    QPointF centre() const { return m_centre; }
    double metresPerPixel() const { return m_metresPerPixel; }
    QSize size() const { return m_size; }
    bool isValid() const { return m_metresPerPixel > 0.0 && !m_size.isEmpty(); }

    QPointF worldToScreen(QPointF world) const;
    QPointF screenToWorld(QPointF screen) const;
    double worldToScreenX(double x) const { return (x - m_centre.x()) / m_metresPerPixel + m_size.width() / 2.0; }
    double worldToScreenY(double y) const { return m_size.height() / 2.0 - (y - m_centre.y()) / m_metresPerPixel; }
    // The screen rectangle of a world rectangle (left/bottom = minimum x/y), and the world extent on
    // screen.
    QRectF worldToScreen(const QRectF &world) const;
    QRectF visibleWorldRect() const;

    // Scale denominator (1 : N) on a screen of the given resolution.
    double scaleDenominator(double dotsPerInch = 96.0) const;

    MapViewport withCentre(QPointF centre) const;
    MapViewport withSize(QSize size) const;
    MapViewport withMetresPerPixel(double metresPerPixel) const;
    // Moves the map by a screen offset: the content follows the mouse (dragging right shows what is
    // to the west).
    MapViewport panned(QPointF screenDelta) const;
    // Zooms by `factor` (> 1 zooms in) keeping the world point under `screenAnchor` fixed.
    MapViewport zoomedAt(QPointF screenAnchor, double factor) const;
    // The viewport of the given size that shows the world rectangle whole, with `marginPx` around it.
    static MapViewport fitting(const QRectF &world, QSize size, double marginPx = 20.0);

    friend bool operator==(const MapViewport &, const MapViewport &) = default;

    // Bounds on the zoom so a wheel storm never reaches a degenerate transform.
    static constexpr double minMetresPerPixel = 0.01;
    static constexpr double maxMetresPerPixel = 100000.0;

private:
    QPointF m_centre;
    double m_metresPerPixel = 1.0;
    QSize m_size;
};

} // namespace patrol
