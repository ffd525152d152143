#include "GridRequest.h"

#include "PatrolError.h"
#include "RoadTypes.h"

#include <QJsonArray>

#include <cmath>

namespace patrol {

namespace {

QString text(const QJsonObject &o, const char *key)
{
    return o.value(QLatin1String(key)).toString();
}

} // namespace

QJsonObject GridParameters::toJson() const
{
    return {{QStringLiteral("cell_size"), cellSize},
            {QStringLiteral("steps"), steps},
            {QStringLiteral("snap_distance"), snapDistance}};
}

GridParameters GridParameters::fromJson(const QJsonObject &object)
{
    GridParameters p;
    p.cellSize = object.value(QLatin1String("cell_size")).toDouble(p.cellSize);
    p.steps = object.value(QLatin1String("steps")).toInt(p.steps);
    p.snapDistance = object.value(QLatin1String("snap_distance")).toDouble(p.snapDistance);
    return p;
}

QJsonObject GridRequest::toJson() const
{
    QJsonObject s{{QStringLiteral("path"), streets.path}, {QStringLiteral("layer"), streets.layer},
                  {QStringLiteral("crs"), streets.crs}};
    if (!streets.excludedRoadTypes.isEmpty())
        s.insert(QStringLiteral("exclude_road_types"), QJsonArray::fromStringList(streets.excludedRoadTypes));
    QJsonObject c{{QStringLiteral("path"), crimes.path},           {QStringLiteral("layer"), crimes.layer},
                  {QStringLiteral("x_column"), crimes.xColumn},    {QStringLiteral("y_column"), crimes.yColumn},
                  {QStringLiteral("crs"), crimes.crs},             {QStringLiteral("type_field"), crimes.typeField},
                  {QStringLiteral("date_field"), crimes.dateField}};
    QJsonObject z{{QStringLiteral("path"), zone.path},           {QStringLiteral("layer"), zone.layer},
                  {QStringLiteral("attribute"), zone.attribute}, {QStringLiteral("value"), zone.value},
                  {QStringLiteral("wkt"), zone.wkt},             {QStringLiteral("crs"), zone.crs}};
    return {{QStringLiteral("streets"), s},
            {QStringLiteral("crimes"), c},
            {QStringLiteral("filter"), filter.toJson()},
            {QStringLiteral("zone"), z},
            {QStringLiteral("parameters"), parameters.toJson()}};
}

GridRequest GridRequest::fromJson(const QJsonObject &object)
{
    GridRequest r;
    const QJsonObject s = object.value(QLatin1String("streets")).toObject();
    r.streets.path = text(s, "path");
    r.streets.layer = text(s, "layer");
    r.streets.crs = text(s, "crs");
    r.streets.excludedRoadTypes = RoadTypes::fromJson(s.value(QLatin1String("exclude_road_types")), QStringLiteral("grid request: field \"streets.exclude_road_types\""));
    const QJsonObject c = object.value(QLatin1String("crimes")).toObject();
    r.crimes.path = text(c, "path");
    r.crimes.layer = text(c, "layer");
    r.crimes.xColumn = text(c, "x_column");
    r.crimes.yColumn = text(c, "y_column");
    r.crimes.crs = text(c, "crs");
    r.crimes.typeField = text(c, "type_field");
    r.crimes.dateField = text(c, "date_field");
    r.filter = CrimeFilter::fromJson(object.value(QLatin1String("filter")).toObject());
    const QJsonObject z = object.value(QLatin1String("zone")).toObject();
    r.zone.path = text(z, "path");
    r.zone.layer = text(z, "layer");
    r.zone.attribute = text(z, "attribute");
    r.zone.value = text(z, "value");
    r.zone.wkt = text(z, "wkt");
    r.zone.crs = text(z, "crs");
    r.parameters = GridParameters::fromJson(object.value(QLatin1String("parameters")).toObject());
    return r;
}

void GridParameters::validate(const QString &cellLabel, const QString &stepsLabel, const QString &snapLabel) const
{
    if (!(cellSize > 0.0))
        throw PatrolError(QStringLiteral("%1 %2: the cell size must be positive (expected 5 to 1000 m)").arg(cellLabel).arg(cellSize));
    if (cellSize < 5.0)
        throw PatrolError(QStringLiteral("%1 %2: the cell size is absurdly small (expected 5 to 1000 m)").arg(cellLabel).arg(cellSize));
    if (cellSize > 1000.0)
        throw PatrolError(QStringLiteral("%1 %2: the cell size is absurdly large (expected 5 to 1000 m)").arg(cellLabel).arg(cellSize));
    if (steps <= 0)
        throw PatrolError(QStringLiteral("%1 %2: the shift length must be a positive number of steps").arg(stepsLabel).arg(steps));
    if (!(snapDistance >= 0.0) || !std::isfinite(snapDistance))
        throw PatrolError(QStringLiteral("%1 %2: the snap distance must be 0 (no snapping) or a positive distance in metres").arg(snapLabel).arg(snapDistance));
}

} // namespace patrol
