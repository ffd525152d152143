#include "PointTransformer.h"

#include "PatrolError.h"

#include <ogr_spatialref.h>

namespace patrol {

struct PointTransformer::Impl
{
    OGRSpatialReference from;
    OGRSpatialReference to;
    std::unique_ptr<OGRCoordinateTransformation, void (*)(OGRCoordinateTransformation *)> ct{nullptr, &OGRCoordinateTransformation::DestroyCT};
};

PointTransformer::PointTransformer(int fromEpsg, int toEpsg)
    : m_impl(std::make_unique<Impl>()), m_from(fromEpsg), m_to(toEpsg)
{
    for (auto [srs, code] : {std::pair{&m_impl->from, fromEpsg}, std::pair{&m_impl->to, toEpsg}}) {
        if (srs->importFromEPSG(code) != OGRERR_NONE)
            throw PatrolError(QStringLiteral("EPSG:%1 is not a known coordinate reference system").arg(code));
        srs->SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    }
    m_impl->ct.reset(OGRCreateCoordinateTransformation(&m_impl->from, &m_impl->to));
    if (!m_impl->ct)
        throw PatrolError(QStringLiteral("no coordinate transformation from EPSG:%1 to EPSG:%2").arg(fromEpsg).arg(toEpsg));
}

PointTransformer::~PointTransformer() = default;
PointTransformer::PointTransformer(PointTransformer &&) noexcept = default;
PointTransformer &PointTransformer::operator=(PointTransformer &&) noexcept = default;

std::optional<QPointF> PointTransformer::transform(QPointF point) const
{
    double x = point.x(), y = point.y();
    int ok = 0;
    if (!m_impl->ct->Transform(1, &x, &y, nullptr, &ok) || !ok)
        return std::nullopt;
    return QPointF(x, y);
}

std::optional<std::vector<QPointF>> PointTransformer::transform(const std::vector<QPointF> &points) const
{
    std::vector<QPointF> out;
    out.reserve(points.size());
    for (const QPointF &p : points) {
        const auto q = transform(p);
        if (!q)
            return std::nullopt;
        out.push_back(*q);
    }
    return out;
}

} // namespace patrol
