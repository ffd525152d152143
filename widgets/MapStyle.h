#pragma once

#include <QColor>
#include <QJsonObject>
#include <QString>

#include <array>

namespace patrol {

// The map's layers, in drawing order (first is at the bottom).
enum class MapLayer
{
    HeatMap,  // cell squares coloured by sigma (est)
    Streets,  // street polylines
    Edges,    // graph edges between cell centres
    Crimes,   // crime points (filled when kept, hollow when dropped)
    TopCells, // the psi cells of highest sigma, outlined
    Zones,    // zone outlines
    // The audit of a policy (off until asked for; cells without an audit are not drawn):
    Dosage,   // cells coloured by p / q on a diverging log ramp centred on 1
    Exposure, // cells coloured by the observer exposure q·(1 − cov)
};
inline constexpr int mapLayerCount = 8;

// Stable key of a layer in project files ("heatmap", "streets", ...).
QString mapLayerKey(MapLayer layer);

struct LayerStyle
{
    bool visible = true;
    double opacity = 1.0; // 0..1
    QColor colour;
    double width = 1.0;   // line width or point radius, logical pixels

    QJsonObject toJson() const;
    // Missing fields keep the value of `defaults`; throws PatrolError for wrong types.
    static LayerStyle fromJson(const QJsonObject &object, const LayerStyle &defaults);
    friend bool operator==(const LayerStyle &, const LayerStyle &) = default;
};

// Everything that decides how a map looks, apart from the data and the viewport.
struct MapStyle
{
    std::array<LayerStyle, mapLayerCount> layers = defaultLayers();
    // A new project's heat map is on a log scale: on real data a few hot cells would otherwise
    // push every other cell into the same dark colour.
    bool logScale = true;      // heat map: colour by log(1 + est) instead of est
    int topPsi = 10;           // TopCells: how many cells to outline
    bool crimesByType = true;  // colour crimes by their type field when there is one
    // Crime points cover the heat map they were counted into, so once a grid exists they are
    // drawn only when asked for; before (a data preview) they are the map's main content.
    bool crimesOverGrid = false;
    bool showLegend = true;
    bool showScaleBar = true;
    bool showNorthArrow = true;

    LayerStyle &layer(MapLayer l) { return layers[static_cast<size_t>(l)]; }
    const LayerStyle &layer(MapLayer l) const { return layers[static_cast<size_t>(l)]; }

    static std::array<LayerStyle, mapLayerCount> defaultLayers();

    QJsonObject toJson() const;
    static MapStyle fromJson(const QJsonObject &object);
    friend bool operator==(const MapStyle &, const MapStyle &) = default;
};

} // namespace patrol
