#include "MapStyle.h"

#include "PatrolError.h"

#include <QJsonValue>

#include <algorithm>

namespace patrol {

QString mapLayerKey(MapLayer layer)
{
    switch (layer) {
    case MapLayer::HeatMap: return QStringLiteral("heatmap");
    case MapLayer::Streets: return QStringLiteral("streets");
    case MapLayer::Edges: return QStringLiteral("edges");
    case MapLayer::Crimes: return QStringLiteral("crimes");
    case MapLayer::TopCells: return QStringLiteral("topCells");
    case MapLayer::Zones: return QStringLiteral("zones");
    case MapLayer::Dosage: return QStringLiteral("dosage");
    case MapLayer::Exposure: return QStringLiteral("exposure");
    }
    return {};
}

std::array<LayerStyle, mapLayerCount> MapStyle::defaultLayers()
{
    std::array<LayerStyle, mapLayerCount> l;
    l[static_cast<size_t>(MapLayer::HeatMap)] = {true, 0.6, QColor(), 0.0}; // the streets show through
    l[static_cast<size_t>(MapLayer::Streets)] = {true, 1.0, QColor(0x6b, 0x74, 0x7c), 1.4};
    l[static_cast<size_t>(MapLayer::Edges)] = {false, 0.8, QColor(255, 255, 255), 1.0};
    l[static_cast<size_t>(MapLayer::Crimes)] = {true, 1.0, QColor(0xe4, 0x57, 0x2e), 3.0};
    l[static_cast<size_t>(MapLayer::TopCells)] = {false, 1.0, QColor(0xff, 0xff, 0xff), 2.0};
    l[static_cast<size_t>(MapLayer::Zones)] = {true, 1.0, QColor(0xd6, 0x27, 0x7f), 2.5};
    // Opaque: the σ heat map under them would tint their colours.
    l[static_cast<size_t>(MapLayer::Dosage)] = {false, 1.0, QColor(), 0.0};
    l[static_cast<size_t>(MapLayer::Exposure)] = {false, 1.0, QColor(), 0.0};
    return l;
}

QJsonObject LayerStyle::toJson() const
{
    QJsonObject o;
    o[QStringLiteral("visible")] = visible;
    o[QStringLiteral("opacity")] = opacity;
    if (colour.isValid())
        o[QStringLiteral("colour")] = colour.name(QColor::HexArgb);
    o[QStringLiteral("width")] = width;
    return o;
}

LayerStyle LayerStyle::fromJson(const QJsonObject &object, const LayerStyle &defaults)
{
    LayerStyle s = defaults;
    const auto number = [&](const char *key, double &target) {
        const QJsonValue v = object.value(QLatin1String(key));
        if (v.isUndefined())
            return;
        if (!v.isDouble())
            throw PatrolError(QStringLiteral("layer style: field \"%1\" must be a number").arg(QLatin1String(key)));
        target = v.toDouble();
    };
    if (const QJsonValue v = object.value(QStringLiteral("visible")); !v.isUndefined()) {
        if (!v.isBool())
            throw PatrolError(QStringLiteral("layer style: field \"visible\" must be true or false"));
        s.visible = v.toBool();
    }
    number("opacity", s.opacity);
    s.opacity = std::clamp(s.opacity, 0.0, 1.0);
    number("width", s.width);
    if (const QJsonValue v = object.value(QStringLiteral("colour")); !v.isUndefined()) {
        const QColor c = QColor::fromString(v.toString());
        if (!v.isString() || !c.isValid())
            throw PatrolError(QStringLiteral("layer style: field \"colour\" must be a colour such as \"#ff4a5560\""));
        s.colour = c;
    }
    return s;
}

QJsonObject MapStyle::toJson() const
{
    QJsonObject layersObject;
    for (int i = 0; i < mapLayerCount; ++i)
        layersObject[mapLayerKey(static_cast<MapLayer>(i))] = layers[static_cast<size_t>(i)].toJson();
    QJsonObject o;
    o[QStringLiteral("layers")] = layersObject;
    o[QStringLiteral("logScale")] = logScale;
    o[QStringLiteral("topPsi")] = topPsi;
    o[QStringLiteral("crimesByType")] = crimesByType;
    o[QStringLiteral("crimesOverGrid")] = crimesOverGrid;
    o[QStringLiteral("showLegend")] = showLegend;
    o[QStringLiteral("showScaleBar")] = showScaleBar;
    o[QStringLiteral("showNorthArrow")] = showNorthArrow;
    return o;
}

MapStyle MapStyle::fromJson(const QJsonObject &object)
{
    MapStyle s;
    const QJsonObject layersObject = object.value(QStringLiteral("layers")).toObject();
    for (int i = 0; i < mapLayerCount; ++i) {
        const QString key = mapLayerKey(static_cast<MapLayer>(i));
        if (layersObject.contains(key))
            s.layers[static_cast<size_t>(i)] = LayerStyle::fromJson(layersObject.value(key).toObject(), s.layers[static_cast<size_t>(i)]);
    }
    const auto flag = [&](const char *key, bool &target) {
        const QJsonValue v = object.value(QLatin1String(key));
        if (v.isUndefined())
            return;
        if (!v.isBool())
            throw PatrolError(QStringLiteral("map style: field \"%1\" must be true or false").arg(QLatin1String(key)));
        target = v.toBool();
    };
    flag("logScale", s.logScale);
    flag("crimesByType", s.crimesByType);
    flag("crimesOverGrid", s.crimesOverGrid);
    flag("showLegend", s.showLegend);
    flag("showScaleBar", s.showScaleBar);
    flag("showNorthArrow", s.showNorthArrow);
    if (const QJsonValue v = object.value(QStringLiteral("topPsi")); !v.isUndefined()) {
        if (!v.isDouble() || v.toDouble() < 0)
            throw PatrolError(QStringLiteral("map style: field \"topPsi\" must be a whole number ≥ 0"));
        s.topPsi = v.toInt();
    }
    return s;
}

} // namespace patrol
