#pragma once

#include "MapBackground.h"
#include "MapStyle.h"
#include "MapViewport.h"

#include "audit/PolicyAudit.h"
#include "grid/GridBuildResult.h"

#include <QColor>
#include <QCoreApplication>
#include <QFont>
#include <QImage>
#include <QRectF>

#include <memory>
#include <vector>

class QPainter;

namespace patrol {

// Paints the map onto any QPainter (a widget, a QImage, an SVG or PDF generator), after Marble's
// MarbleMap: it owns no widget and knows nothing of events. The data are a grid build result (its
// streets, crimes, zone and cells, all in the working CRS) and the editable zones; the look is a
// MapStyle; where to look is a MapViewport. Coordinates are transformed in double precision before
// they reach the painter (UTM northings in the millions would lose precision as painter floats).
class MapRenderer
{
    Q_DECLARE_TR_FUNCTIONS(patrol::MapRenderer)
public:
    struct CrimeTypeEntry
    {
        QString type;  // empty for "other"
        int count = 0;
        QColor colour;
    };

    // One line of the map legend below the colour bar, with its symbol.
    struct LegendEntry
    {
        enum Kind { Dot, HollowDot, Line, Box, SmallDot, Hatched, Filled, Square };
        QString text;
        QColor colour;
        Kind kind = Dot;
    };

    // The colour bar of the legend: the values it spans, where its ticks go, its ramp.
    struct ColourBar
    {
        QString title;
        double minValue = 0.0;
        double maxValue = 0.0;
        bool logScale = false;
        std::vector<double> ticks;
        QColor (*ramp)(double) = nullptr;
        // Where v lies on the bar, 0 at the bottom and 1 at the top (clamped).
        double position(double v) const;
    };

    MapRenderer();

    void setResult(std::shared_ptr<const GridBuildResult> result);
    const GridBuildResult *result() const { return m_result.get(); }
    std::shared_ptr<const GridBuildResult> sharedResult() const { return m_result; }

    // The zones drawn by the Zones layer (a project may hold several); the selected one is drawn
    // thicker, with its vertices.
    void setZones(std::vector<ZonePolygon> zones);
    const std::vector<ZonePolygon> &zones() const { return m_zones; }
    void setSelectedZone(int index) { m_selectedZone = index; }
    int selectedZone() const { return m_selectedZone; }

    void setStyle(const MapStyle &style);
    const MapStyle &style() const { return m_style; }

    // The background layers, drawn in this order (the first at the bottom) under the heat map.
    void setBackgrounds(std::vector<MapBackground> backgrounds);
    const std::vector<MapBackground> &backgrounds() const { return m_backgrounds; }

    // World extent of everything there is to draw, or of one layer; empty when there is nothing.
    QRectF extent() const;
    QRectF layerExtent(MapLayer layer) const;

    // Background, layers, then overlays (legend, scale bar, north arrow).
    void render(QPainter &painter, const MapViewport &viewport) const;
    // The parts of render(), for a widget that caches the layers and draws overlays on top.
    void renderBackground(QPainter &painter, const MapViewport &viewport) const;
    void renderLayers(QPainter &painter, const MapViewport &viewport) const;
    void renderOverlays(QPainter &painter, const MapViewport &viewport) const;

    double maxEst() const { return m_maxEst; }
    // Heat colour of a cell: viridis at t = est / maxEst, or log(1 + est) / log(1 + maxEst) on a log
    // scale (t = 0 when maxEst is 0).
    static QColor heatColour(double est, double maxEst, bool logScale);
    static QColor backgroundColour() { return QColor(0xf2, 0xf1, 0xed); }
    // Padding cells (outside the zone outline, there only to fill its bounding rectangle) are
    // dimmed: their heat colour at this strength over the background, and hatched when large.
    static constexpr double paddingStrength = 0.35;
    static QColor paddingColour(const QColor &heat);
    static QColor paddingHatchColour() { return QColor(0x66, 0x66, 0x66); }

    // Crime types by decreasing count (the first few coloured, the rest grouped as "other"); empty
    // when the crimes carry no type.
    const std::vector<CrimeTypeEntry> &crimeTypes() const { return m_crimeTypes; }
    QColor crimeColour(int crimeIndex) const;

    // The legend's title, its entries and the values labelled on its colour bar (round numbers:
    // 1, 2 or 5 times a power of ten, or multiples of one such step on a linear scale).
    QString legendTitle() const;
    std::vector<LegendEntry> legendEntries() const;
    // A collapsed legend is its title alone (a click on the legend toggles it in the map view), for
    // when it covers data the analyst wants to see.
    void setLegendCollapsed(bool collapsed) { m_legendCollapsed = collapsed; }
    bool legendCollapsed() const { return m_legendCollapsed; }
    // The corner the legend sits in (bottom right by default); the map view moves it by dragging.
    void setLegendCorner(Qt::Corner corner) { m_legendCorner = corner; }
    Qt::Corner legendCorner() const { return m_legendCorner; }
    // Where the legend is drawn on a view of `viewSize` whose painter has `font`; empty without one.
    QRectF legendBox(const QFont &font, QSizeF viewSize) const;
    // The viewport of `size` that shows `world` whole: beside the legend or above it (whichever
    // is larger) when the data still show at least `minScale` times as large there, so the
    // legend covers none of them; otherwise MapViewport::fitting.
    MapViewport fittingBesideLegend(const QRectF &world, QSize size, const QFont &font, double minScale, double marginPx = 20.0) const;
    static std::vector<double> legendTicks(double maxEst, bool logScale);

    // The audited policy drawn by the Dosage and Exposure layers (its per-node shares must be of
    // this grid's cells; otherwise, or when null, those layers draw nothing).
    void setAudit(std::shared_ptr<const PolicyAudit> audit);
    const PolicyAudit *audit() const { return hasAudit() ? m_audit.get() : nullptr; }
    // The value a cell of an audit layer shows: p / q (none where q = 0) or q·(1 − cov); none off
    // the zone, for another layer or without an audit.
    std::optional<double> auditValue(MapLayer layer, int node) const;
    // The audit layer the legend describes: the topmost one drawn (Exposure over Dosage), or the
    // heat map when neither is.
    MapLayer legendLayer() const;
    ColourBar colourBar() const;
    static QColor noCrimeColour() { return QColor(0xc8, 0xc8, 0xc8); }

    // Whether the crime points are drawn: the Crimes layer is on and there are crimes, and either
    // no grid exists yet or the style asks for them over the grid.
    bool crimesDrawn() const;

    // Nodes outlined by the TopCells layer: the style's topPsi nodes of highest est (ties: lower node).
    const std::vector<int> &topCells() const { return m_topCells; }

private:
    void drawHeatMap(QPainter &painter, const MapViewport &viewport) const;
    void drawDosage(QPainter &painter, const MapViewport &viewport) const;
    void drawExposure(QPainter &painter, const MapViewport &viewport) const;
    void drawAuditLayer(QPainter &painter, const MapViewport &viewport, MapLayer layer) const;
    bool hasAudit() const;
    ColourBar auditBar(MapLayer layer) const;
    // Rasters go under the heat map; vector layers (landmarks such as schools or pumps) over the
    // heat map and the streets, so that the cells do not hide them.
    void drawBackgrounds(QPainter &painter, const MapViewport &viewport, BackgroundLayer::Kind kind) const;
    struct LegendLayout
    {
        static constexpr double pad = 10.0, barW = 14.0, barH = 130.0;
        QRectF box; // empty: no legend
        QFont font;
        bool heat = false;
        double line = 0.0, labelWidth = 0.0, barHeight = 0.0, width = 0.0;
        std::vector<LegendEntry> entries;
        ColourBar colours;
    };
    LegendLayout legendLayout(const QFont &baseFont, QSizeF viewSize) const;
    void drawStreets(QPainter &painter, const MapViewport &viewport) const;
    void drawEdges(QPainter &painter, const MapViewport &viewport) const;
    void drawCrimes(QPainter &painter, const MapViewport &viewport) const;
    void drawTopCells(QPainter &painter, const MapViewport &viewport) const;
    void drawZones(QPainter &painter, const MapViewport &viewport) const;
    void drawLegend(QPainter &painter, const MapViewport &viewport) const;
    void drawScaleBar(QPainter &painter, const MapViewport &viewport) const;
    void drawNorthArrow(QPainter &painter, const MapViewport &viewport) const;
    QRectF cellRect(const GridCell &cell) const;
    QColor cellColour(const GridCell &cell) const;
    void updateTopCells();
    void updateHeatImage();

    std::shared_ptr<const GridBuildResult> m_result;
    std::vector<ZonePolygon> m_zones;
    std::shared_ptr<const PolicyAudit> m_audit;
    int m_selectedZone = -1;
    MapStyle m_style;

    bool m_legendCollapsed = false;
    Qt::Corner m_legendCorner = Qt::BottomRightCorner;
    std::vector<MapBackground> m_backgrounds;
    std::vector<QImage> m_backgroundImages; // per background: its raster as an image, or null

    std::vector<QRectF> m_streetBounds;
    std::vector<std::pair<int, int>> m_edges;
    std::vector<int> m_crimeTypeIndex; // per crime: index into m_crimeTypes
    std::vector<CrimeTypeEntry> m_crimeTypes;
    std::vector<int> m_topCells;
    double m_maxEst = 0.0;
    // The heat map at one pixel per cell over the cells' bounding box (transparent where no cell
    // is kept), for views where a cell is only a few pixels wide.
    QImage m_heatImage;
    int m_heatRowMin = 0, m_heatColMin = 0;
};

} // namespace patrol
