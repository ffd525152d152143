#pragma once

#include <QPointF>

#include <memory>
#include <optional>
#include <vector>

namespace patrol {

// Reprojects points between two EPSG coordinate reference systems with GDAL/PROJ, in the
// traditional GIS axis order (x = easting or longitude). Used by the studio for the cursor's lon/lat
// and for drawn zones. Throws PatrolError when a code is not a known CRS. Not thread-safe: one
// transformer per thread.
class PointTransformer
{
public:
    PointTransformer(int fromEpsg, int toEpsg);
    ~PointTransformer();
    PointTransformer(PointTransformer &&) noexcept;
    PointTransformer &operator=(PointTransformer &&) noexcept;

    int fromEpsg() const { return m_from; }
    int toEpsg() const { return m_to; }

    // Empty when the point cannot be transformed (outside the CRS's area of use).
    std::optional<QPointF> transform(QPointF point) const;
    // All or nothing: empty when any point fails.
    std::optional<std::vector<QPointF>> transform(const std::vector<QPointF> &points) const;

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
    int m_from = 0;
    int m_to = 0;
};

} // namespace patrol
