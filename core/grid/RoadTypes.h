#pragma once

#include <QJsonValue>
#include <QSet>
#include <QString>
#include <QStringList>

#include <vector>

namespace patrol {

// The kinds of OpenStreetMap way a patrol may not want as streets: a footway or a tram platform
// is mapped as a line like any street, and a car patrol cannot drive it. Each kind is a set of
// `highway` values; an analyst leaves a kind out of the streets (patrol grid --exclude-roads,
// the studio's Road types), and the choice is kept with the streets source.
enum class RoadType { Footway, Platform, Steps, Cycleway, Service };

class RoadTypes
{
public:
    static const std::vector<RoadType> &all();
    static QString name(RoadType type);                 // "footway", "platform", "steps", "cycleway", "service"
    // Throws PatrolError "<flag>: unknown road type "x": expected footway, platform, steps, cycleway or service".
    static RoadType fromName(const QString &name, const QString &flag);
    // The `highway` values of a kind: footway also takes path and pedestrian ways.
    static QStringList highwayValues(RoadType type);
    // The `highway` values of the kinds named (as name() gives them), for a test per feature.
    static QSet<QString> highwayValues(const QStringList &names);
    // Checks names (fromName on each) and returns them in the order of all(), once each.
    static QStringList normalised(const QStringList &names, const QString &flag);
    // A streets object's "exclude_road_types" (absent or null: none); throws PatrolError
    // "<field>: expected …" for anything but a list of road type names.
    static QStringList fromJson(const QJsonValue &value, const QString &field);
};

} // namespace patrol
