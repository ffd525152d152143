#include "MapViewport.h"

#include <algorithm>
#include <cmath>

namespace patrol {

MapViewport::MapViewport(QPointF centre, double metresPerPixel, QSize size)
    : m_centre(centre), m_metresPerPixel(std::clamp(metresPerPixel, minMetresPerPixel, maxMetresPerPixel)), m_size(size)
{
}

QPointF MapViewport::worldToScreen(QPointF world) const
{
    return {worldToScreenX(world.x()), worldToScreenY(world.y())};
}

QPointF MapViewport::screenToWorld(QPointF screen) const
{
    return {m_centre.x() + (screen.x() - m_size.width() / 2.0) * m_metresPerPixel,
            m_centre.y() - (screen.y() - m_size.height() / 2.0) * m_metresPerPixel};
}

QRectF MapViewport::worldToScreen(const QRectF &world) const
{
    const QPointF topLeft = worldToScreen(QPointF(world.left(), world.bottom()));
    const QPointF bottomRight = worldToScreen(QPointF(world.right(), world.top()));
    return QRectF(topLeft, bottomRight).normalized();
}

QRectF MapViewport::visibleWorldRect() const
{
    const QPointF a = screenToWorld(QPointF(0, 0));
    const QPointF b = screenToWorld(QPointF(m_size.width(), m_size.height()));
    return QRectF(QPointF(a.x(), b.y()), QPointF(b.x(), a.y()));
}

double MapViewport::scaleDenominator(double dotsPerInch) const
{
    return m_metresPerPixel * dotsPerInch / 0.0254;
}

MapViewport MapViewport::withCentre(QPointF centre) const
{
    return MapViewport(centre, m_metresPerPixel, m_size);
}

MapViewport MapViewport::withSize(QSize size) const
{
    return MapViewport(m_centre, m_metresPerPixel, size);
}

MapViewport MapViewport::withMetresPerPixel(double metresPerPixel) const
{
    return MapViewport(m_centre, metresPerPixel, m_size);
}

MapViewport MapViewport::panned(QPointF screenDelta) const
{
    return withCentre(QPointF(m_centre.x() - screenDelta.x() * m_metresPerPixel,
                              m_centre.y() + screenDelta.y() * m_metresPerPixel));
}

MapViewport MapViewport::zoomedAt(QPointF screenAnchor, double factor) const
{
    if (!(factor > 0.0) || !std::isfinite(factor))
        return *this;
    const double mpp = std::clamp(m_metresPerPixel / factor, minMetresPerPixel, maxMetresPerPixel);
    const QPointF anchorWorld = screenToWorld(screenAnchor);
    // Keep anchorWorld at screenAnchor: centre = anchor - (screen offset from the middle) * mpp.
    const QPointF centre(anchorWorld.x() - (screenAnchor.x() - m_size.width() / 2.0) * mpp,
                         anchorWorld.y() + (screenAnchor.y() - m_size.height() / 2.0) * mpp);
    return MapViewport(centre, mpp, m_size);
}

MapViewport MapViewport::fitting(const QRectF &world, QSize size, double marginPx)
{
    const double w = std::max(1.0, size.width() - 2.0 * marginPx);
    const double h = std::max(1.0, size.height() - 2.0 * marginPx);
    const double mpp = std::max({world.width() / w, world.height() / h, minMetresPerPixel});
    return MapViewport(world.center(), mpp, size);
}

} // namespace patrol
