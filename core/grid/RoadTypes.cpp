#include "RoadTypes.h"

#include "PatrolError.h"

#include <QJsonArray>

namespace patrol {

const std::vector<RoadType> &RoadTypes::all()
{
    static const std::vector<RoadType> types{RoadType::Footway, RoadType::Platform, RoadType::Steps, RoadType::Cycleway, RoadType::Service};
    return types;
}

QString RoadTypes::name(RoadType type)
{
    switch (type) {
    case RoadType::Footway: return QStringLiteral("footway");
    case RoadType::Platform: return QStringLiteral("platform");
    case RoadType::Steps: return QStringLiteral("steps");
    case RoadType::Cycleway: return QStringLiteral("cycleway");
    case RoadType::Service: return QStringLiteral("service");
    }
    return {};
}

RoadType RoadTypes::fromName(const QString &name, const QString &flag)
{
    for (RoadType type : all())
        if (RoadTypes::name(type) == name)
            return type;
    throw PatrolError(QStringLiteral("%1: unknown road type \"%2\": expected footway, platform, steps, cycleway or service").arg(flag, name));
}

QStringList RoadTypes::highwayValues(RoadType type)
{
    switch (type) {
    case RoadType::Footway: return {QStringLiteral("footway"), QStringLiteral("path"), QStringLiteral("pedestrian")};
    case RoadType::Platform: return {QStringLiteral("platform")};
    case RoadType::Steps: return {QStringLiteral("steps")};
    case RoadType::Cycleway: return {QStringLiteral("cycleway")};
    case RoadType::Service: return {QStringLiteral("service")};
    }
    return {};
}

QSet<QString> RoadTypes::highwayValues(const QStringList &names)
{
    QSet<QString> values;
    for (const QString &n : names)
        for (const QString &v : highwayValues(fromName(n, QStringLiteral("road types"))))
            values.insert(v);
    return values;
}

QStringList RoadTypes::normalised(const QStringList &names, const QString &flag)
{
    std::vector<bool> chosen(all().size(), false);
    for (const QString &n : names)
        chosen[static_cast<size_t>(fromName(n.trimmed(), flag))] = true;
    QStringList out;
    for (RoadType type : all())
        if (chosen[static_cast<size_t>(type)])
            out << name(type);
    return out;
}

QStringList RoadTypes::fromJson(const QJsonValue &value, const QString &field)
{
    if (value.isUndefined() || value.isNull())
        return {};
    if (!value.isArray())
        throw PatrolError(QStringLiteral("%1: expected a list of road types (footway, platform, steps, cycleway, service)").arg(field));
    QStringList names;
    for (const QJsonValue &v : value.toArray()) {
        if (!v.isString())
            throw PatrolError(QStringLiteral("%1: expected road type names as strings").arg(field));
        names << v.toString();
    }
    return normalised(names, field);
}

} // namespace patrol
