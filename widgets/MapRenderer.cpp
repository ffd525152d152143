#include "MapRenderer.h"

#include "ColorRamp.h"

#include <QFontMetricsF>
#include <QHash>
#include <QLinearGradient>
#include <QPainter>
#include <QPainterPath>

#include <optional>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace patrol {

namespace {

QRectF unite(const QRectF &a, const QRectF &b)
{
    if (a.isNull())
        return b;
    if (b.isNull())
        return a;
    return a.united(b);
}

QRectF boundsOf(const std::vector<QPointF> &points)
{
    if (points.empty())
        return {};
    double x0 = points[0].x(), x1 = x0, y0 = points[0].y(), y1 = y0;
    for (const QPointF &p : points) {
        x0 = std::min(x0, p.x());
        x1 = std::max(x1, p.x());
        y0 = std::min(y0, p.y());
        y1 = std::max(y1, p.y());
    }
    // A degenerate (zero-width) rectangle would count as null: give it a hair of size.
    return QRectF(QPointF(x0, y0), QPointF(std::max(x1, x0 + 1e-6), std::max(y1, y0 + 1e-6)));
}

QPolygonF toScreen(const std::vector<QPointF> &points, const MapViewport &viewport)
{
    QPolygonF polygon;
    polygon.reserve(static_cast<qsizetype>(points.size()));
    for (const QPointF &p : points)
        polygon.append(viewport.worldToScreen(p));
    return polygon;
}

// Crimes left out by the crime filter: faint, so the analyst still sees where they were.
QColor filteredCrimeColour()
{
    return QColor(0x99, 0x99, 0x99, 0xb0);
}

// Category colours (Tableau 10 without red, which the kept-crime default uses).
const std::array<QColor, 8> &typePalette()
{
    static const std::array<QColor, 8> palette{QColor(0xe4, 0x57, 0x2e), QColor(0x1f, 0x77, 0xb4), QColor(0xff, 0x7f, 0x0e),
                                               QColor(0x2c, 0xa0, 0x2c), QColor(0x94, 0x67, 0xbd), QColor(0x8c, 0x56, 0x4b),
                                               QColor(0xe3, 0x77, 0xc2), QColor(0x17, 0xbe, 0xcf)};
    return palette;
}

// 1, 2 or 5 times a power of ten, not above `value`.
double niceBelow(double value)
{
    if (!(value > 0.0))
        return 0.0;
    const double p = std::pow(10.0, std::floor(std::log10(value)));
    for (double m : {5.0, 2.0, 1.0})
        if (m * p <= value)
            return m * p;
    return p;
}

QString formatNumber(double v)
{
    if (v == 0.0)
        return QStringLiteral("0");
    if (v == std::round(v) || std::abs(v) >= 100)
        return QString::number(v, 'f', 0);
    if (std::abs(v) >= 10)
        return QString::number(v, 'f', 1);
    return QString::number(v, 'g', 3);
}

QFont overlayFont(const QPainter &painter, double pointSize = 9.0)
{
    QFont font = painter.font();
    font.setPointSizeF(pointSize);
    return font;
}

} // namespace

MapRenderer::MapRenderer() = default;

void MapRenderer::setResult(std::shared_ptr<const GridBuildResult> result)
{
    m_result = std::move(result);
    m_streetBounds.clear();
    m_edges.clear();
    m_crimeTypeIndex.clear();
    m_crimeTypes.clear();
    m_maxEst = 0.0;
    if (!m_result) {
        m_topCells.clear();
        return;
    }
    const GridBuildResult &r = *m_result;
    m_streetBounds.reserve(r.streets.size());
    for (const StreetFeature &street : r.streets) {
        QRectF b;
        for (const auto &part : street.parts)
            b = unite(b, boundsOf(part));
        m_streetBounds.push_back(b);
    }
    for (const GridCell &cell : r.cells.cells())
        m_maxEst = std::max(m_maxEst, cell.est);
    m_edges = r.cells.edges(false);
    updateHeatImage();

    // Crime types by decreasing count; the palette's last colour slot becomes "other" when needed.
    QHash<QString, int> counts;
    for (const CrimeRecord &crime : r.crimes)
        if (!crime.type.isEmpty())
            ++counts[crime.type];
    if (!counts.isEmpty()) {
        std::vector<std::pair<QString, int>> sorted;
        for (auto it = counts.constBegin(); it != counts.constEnd(); ++it)
            sorted.emplace_back(it.key(), it.value());
        std::sort(sorted.begin(), sorted.end(), [](const auto &a, const auto &b) { return a.second != b.second ? a.second > b.second : a.first < b.first; });
        const auto &palette = typePalette();
        const size_t named = sorted.size() <= palette.size() ? sorted.size() : palette.size() - 1;
        QHash<QString, int> index;
        for (size_t i = 0; i < named; ++i) {
            m_crimeTypes.push_back({sorted[i].first, sorted[i].second, palette[i]});
            index.insert(sorted[i].first, static_cast<int>(i));
        }
        // Every crime whose type is not named (a rare type, or none) counts as "other".
        const int otherIndex = static_cast<int>(m_crimeTypes.size());
        int other = 0;
        m_crimeTypeIndex.reserve(r.crimes.size());
        for (const CrimeRecord &crime : r.crimes) {
            const auto it = index.constFind(crime.type);
            if (it != index.constEnd()) {
                m_crimeTypeIndex.push_back(*it);
            } else {
                m_crimeTypeIndex.push_back(otherIndex);
                ++other;
            }
        }
        if (other > 0)
            m_crimeTypes.push_back({QString(), other, QColor(0x7f, 0x7f, 0x7f)});
    }
    updateTopCells();
}

void MapRenderer::setAudit(std::shared_ptr<const PolicyAudit> audit)
{
    m_audit = std::move(audit);
}

bool MapRenderer::hasAudit() const
{
    return m_audit && m_result && m_audit->patrolShare.size() == m_result->cells.size() && m_audit->crimeShare.size() == m_result->cells.size()
        && m_audit->coverage.size() == m_result->cells.size();
}

std::optional<double> MapRenderer::auditValue(MapLayer layer, int node) const
{
    if (!hasAudit() || node < 0 || node >= static_cast<int>(m_result->cells.size()) || !m_result->cells.cells()[static_cast<size_t>(node)].zone)
        return std::nullopt;
    if (layer == MapLayer::Dosage)
        return m_audit->dosage(node);
    if (layer == MapLayer::Exposure)
        return m_audit->exposure(node);
    return std::nullopt;
}

MapLayer MapRenderer::legendLayer() const
{
    if (hasAudit()) {
        for (MapLayer layer : {MapLayer::Exposure, MapLayer::Dosage})
            if (m_style.layer(layer).visible && m_style.layer(layer).opacity > 0.0)
                return layer;
    }
    return MapLayer::HeatMap;
}

double MapRenderer::ColourBar::position(double v) const
{
    if (!(maxValue > minValue))
        return 0.0;
    const double t = logScale ? (std::log(std::max(v, minValue)) - std::log(minValue)) / (std::log(maxValue) - std::log(minValue))
                              : (v - minValue) / (maxValue - minValue);
    return std::clamp(t, 0.0, 1.0);
}

MapRenderer::ColourBar MapRenderer::auditBar(MapLayer layer) const
{
    ColourBar bar;
    const size_t m = m_result->cells.size();
    if (layer == MapLayer::Exposure) {
        double maxExposure = 0.0;
        for (size_t v = 0; v < m; ++v)
            if (const auto e = auditValue(layer, static_cast<int>(v)))
                maxExposure = std::max(maxExposure, *e);
        bar.title = tr("Observer exposure, %1: crime share × (1 − coverage)").arg(m_audit->name);
        bar.maxValue = maxExposure;
        bar.ticks = legendTicks(maxExposure, false);
        bar.ramp = &ColorRamp::exposure;
        return bar;
    }
    // Dosage: a log scale symmetric about 1, spanning the farthest ratio from 1 either way (at
    // least 1/2..2); a cell with crime but no patrol time sits at the bottom.
    double reach = 2.0;
    for (size_t v = 0; v < m; ++v)
        if (const auto r = auditValue(layer, static_cast<int>(v)); r && *r > 0.0)
            reach = std::max({reach, *r, 1.0 / *r});
    bar.title = tr("Dosage, %1: patrol share / crime share (log scale)").arg(m_audit->name);
    bar.minValue = 1.0 / reach;
    bar.maxValue = reach;
    bar.logScale = true;
    bar.ramp = &ColorRamp::diverging;
    bar.ticks = {bar.minValue};
    for (int k = static_cast<int>(std::ceil(std::log10(bar.minValue))); std::pow(10.0, k) <= reach * (1.0 + 1e-9); ++k) {
        const double v = std::pow(10.0, k);
        // A power of ten too close to an end would overprint the end's label.
        if (std::abs(std::log10(v) - std::log10(bar.minValue)) > 0.2 && std::abs(std::log10(v) - std::log10(reach)) > 0.2)
            bar.ticks.push_back(v);
    }
    if (std::find(bar.ticks.begin(), bar.ticks.end(), 1.0) == bar.ticks.end())
        bar.ticks.push_back(1.0);
    bar.ticks.push_back(reach);
    std::sort(bar.ticks.begin(), bar.ticks.end());
    return bar;
}

MapRenderer::ColourBar MapRenderer::colourBar() const
{
    if (!m_result)
        return {};
    const MapLayer layer = legendLayer();
    if (layer != MapLayer::HeatMap)
        return auditBar(layer);
    ColourBar bar;
    bar.title = legendTitle();
    bar.maxValue = m_maxEst;
    bar.ticks = legendTicks(m_maxEst, m_style.logScale);
    bar.ramp = &ColorRamp::viridis;
    return bar;
}

void MapRenderer::setZones(std::vector<ZonePolygon> zones)
{
    m_zones = std::move(zones);
    if (m_selectedZone >= static_cast<int>(m_zones.size()))
        m_selectedZone = -1;
}

void MapRenderer::setBackgrounds(std::vector<MapBackground> backgrounds)
{
    std::vector<QImage> images;
    images.reserve(backgrounds.size());
    for (const MapBackground &b : backgrounds) {
        // An unchanged layer keeps its image (QImage shares it), so a new opacity costs nothing.
        QImage image;
        for (size_t i = 0; i < m_backgrounds.size() && image.isNull(); ++i)
            if (m_backgrounds[i].layer == b.layer)
                image = m_backgroundImages[i];
        if (image.isNull() && b.layer)
            image = MapBackground::image(*b.layer);
        images.push_back(image);
    }
    m_backgrounds = std::move(backgrounds);
    m_backgroundImages = std::move(images);
}

void MapRenderer::setStyle(const MapStyle &style)
{
    const bool psiChanged = style.topPsi != m_style.topPsi;
    const bool scaleChanged = style.logScale != m_style.logScale;
    m_style = style;
    if (psiChanged)
        updateTopCells();
    if (scaleChanged)
        updateHeatImage();
}

QColor MapRenderer::paddingColour(const QColor &heat)
{
    // A third of the heat colour over the background: the value still shows, but a padding cell
    // cannot be mistaken for a patrolled one next to it.
    const QColor bg = backgroundColour();
    const auto mix = [](int h, int b) { return qRound(paddingStrength * h + (1.0 - paddingStrength) * b); };
    return QColor(mix(heat.red(), bg.red()), mix(heat.green(), bg.green()), mix(heat.blue(), bg.blue()));
}

QColor MapRenderer::cellColour(const GridCell &cell) const
{
    const QColor heat = heatColour(cell.est, m_maxEst, m_style.logScale);
    return cell.zone ? heat : paddingColour(heat);
}

void MapRenderer::updateHeatImage()
{
    m_heatImage = QImage();
    if (!m_result || m_result->cells.size() == 0)
        return;
    const auto &cells = m_result->cells.cells();
    int r0 = cells[0].row, r1 = r0, c0 = cells[0].col, c1 = c0;
    for (const GridCell &c : cells) {
        r0 = std::min(r0, c.row);
        r1 = std::max(r1, c.row);
        c0 = std::min(c0, c.col);
        c1 = std::max(c1, c.col);
    }
    const long long w = c1 - c0 + 1, h = r1 - r0 + 1;
    if (w * h > 64LL * 1024 * 1024)
        return; // absurdly sparse: draw the squares one by one instead
    m_heatImage = QImage(static_cast<int>(w), static_cast<int>(h), QImage::Format_ARGB32);
    m_heatImage.fill(Qt::transparent);
    m_heatRowMin = r0;
    m_heatColMin = c0;
    for (const GridCell &c : cells) // image row 0 is the northernmost cell row
        m_heatImage.setPixelColor(c.col - c0, r1 - c.row, cellColour(c));
}

void MapRenderer::updateTopCells()
{
    m_topCells.clear();
    if (!m_result)
        return;
    const auto &cells = m_result->cells.cells();
    std::vector<int> order(cells.size());
    std::iota(order.begin(), order.end(), 0);
    const size_t n = std::min(order.size(), static_cast<size_t>(std::max(0, m_style.topPsi)));
    std::partial_sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(n), order.end(), [&](int a, int b) {
        const double ea = cells[static_cast<size_t>(a)].est, eb = cells[static_cast<size_t>(b)].est;
        return ea != eb ? ea > eb : a < b;
    });
    m_topCells.assign(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(n));
}

QRectF MapRenderer::layerExtent(MapLayer layer) const
{
    QRectF e;
    switch (layer) {
    case MapLayer::HeatMap:
    case MapLayer::TopCells:
    case MapLayer::Edges:
    case MapLayer::Dosage:
    case MapLayer::Exposure:
        if (m_result)
            for (const GridCell &cell : m_result->cells.cells())
                e = unite(e, cellRect(cell));
        break;
    case MapLayer::Streets:
        for (const QRectF &b : m_streetBounds)
            e = unite(e, b);
        break;
    case MapLayer::Crimes:
        if (m_result) {
            std::vector<QPointF> points;
            points.reserve(m_result->crimes.size());
            for (const CrimeRecord &c : m_result->crimes)
                points.push_back(c.position);
            e = boundsOf(points);
        }
        break;
    case MapLayer::Zones:
        for (const ZonePolygon &zone : m_zones)
            for (const auto &ring : zone.rings)
                e = unite(e, boundsOf(ring));
        break;
    }
    return e;
}

QRectF MapRenderer::extent() const
{
    QRectF e;
    for (int i = 0; i < mapLayerCount; ++i)
        e = unite(e, layerExtent(static_cast<MapLayer>(i)));
    return e;
}

QColor MapRenderer::heatColour(double est, double maxEst, bool logScale)
{
    double t = 0.0;
    if (maxEst > 0.0)
        t = logScale ? std::log1p(std::max(0.0, est)) / std::log1p(maxEst) : est / maxEst;
    return ColorRamp::viridis(t);
}

QColor MapRenderer::crimeColour(int crimeIndex) const
{
    if (m_style.crimesByType && crimeIndex >= 0 && crimeIndex < static_cast<int>(m_crimeTypeIndex.size()))
        return m_crimeTypes[static_cast<size_t>(m_crimeTypeIndex[static_cast<size_t>(crimeIndex)])].colour;
    return m_style.layer(MapLayer::Crimes).colour;
}

bool MapRenderer::crimesDrawn() const
{
    if (!m_result || m_result->crimes.empty() || !m_style.layer(MapLayer::Crimes).visible)
        return false;
    return m_result->cells.size() == 0 || m_style.crimesOverGrid;
}

QRectF MapRenderer::cellRect(const GridCell &cell) const
{
    const double s = m_result ? m_result->cellSize : 50.0;
    return QRectF(cell.col * s, cell.row * s, s, s);
}

void MapRenderer::render(QPainter &painter, const MapViewport &viewport) const
{
    renderBackground(painter, viewport);
    renderLayers(painter, viewport);
    renderOverlays(painter, viewport);
}

void MapRenderer::renderBackground(QPainter &painter, const MapViewport &viewport) const
{
    painter.fillRect(QRectF(QPointF(0, 0), viewport.size()), backgroundColour());
}

void MapRenderer::renderLayers(QPainter &painter, const MapViewport &viewport) const
{
    if (!viewport.isValid())
        return;
    painter.save();
    drawBackgrounds(painter, viewport, BackgroundLayer::Kind::Raster);
    const auto draw = [&](MapLayer layer, void (MapRenderer::*fn)(QPainter &, const MapViewport &) const) {
        const LayerStyle &style = m_style.layer(layer);
        if (!style.visible || style.opacity <= 0.0)
            return;
        painter.setOpacity(style.opacity);
        (this->*fn)(painter, viewport);
    };
    if (m_result) {
        draw(MapLayer::HeatMap, &MapRenderer::drawHeatMap);
        if (hasAudit()) {
            draw(MapLayer::Dosage, &MapRenderer::drawDosage);
            draw(MapLayer::Exposure, &MapRenderer::drawExposure);
        }
        draw(MapLayer::Streets, &MapRenderer::drawStreets);
        drawBackgrounds(painter, viewport, BackgroundLayer::Kind::Vector);
        draw(MapLayer::Edges, &MapRenderer::drawEdges);
        if (crimesDrawn())
            draw(MapLayer::Crimes, &MapRenderer::drawCrimes);
        draw(MapLayer::TopCells, &MapRenderer::drawTopCells);
    }
    draw(MapLayer::Zones, &MapRenderer::drawZones);
    painter.restore();
}

void MapRenderer::renderOverlays(QPainter &painter, const MapViewport &viewport) const
{
    if (!viewport.isValid())
        return;
    painter.save();
    painter.setOpacity(1.0);
    painter.setRenderHint(QPainter::Antialiasing, true);
    painter.setRenderHint(QPainter::TextAntialiasing, true);
    if (m_style.showScaleBar)
        drawScaleBar(painter, viewport);
    if (m_style.showNorthArrow)
        drawNorthArrow(painter, viewport);
    if (m_style.showLegend)
        drawLegend(painter, viewport);
    painter.restore();
}

void MapRenderer::drawHeatMap(QPainter &painter, const MapViewport &viewport) const
{
    // Axis-aligned squares without antialiasing: exact colours, no seams between neighbours.
    painter.setRenderHint(QPainter::Antialiasing, false);
    const QRectF visible = viewport.visibleWorldRect();
    const double s = m_result->cellSize;
    if (s / viewport.metresPerPixel() < 4.0 && !m_heatImage.isNull()) {
        // Cells of a few pixels: scale the one-pixel-per-cell image (nearest neighbour, exact colours).
        const QRectF world(m_heatColMin * s, m_heatRowMin * s, m_heatImage.width() * s, m_heatImage.height() * s);
        painter.setRenderHint(QPainter::SmoothPixmapTransform, false);
        painter.drawImage(viewport.worldToScreen(world), m_heatImage);
        return;
    }
    const int colMin = static_cast<int>(std::floor(visible.left() / s)) - 1;
    const int colMax = static_cast<int>(std::floor(visible.right() / s)) + 1;
    const int rowMin = static_cast<int>(std::floor(visible.top() / s)) - 1;
    const int rowMax = static_cast<int>(std::floor(visible.bottom() / s)) + 1;
    std::vector<QRectF> padding;
    for (const GridCell &cell : m_result->cells.cells()) {
        if (cell.col < colMin || cell.col > colMax || cell.row < rowMin || cell.row > rowMax)
            continue;
        const QRectF rect = viewport.worldToScreen(cellRect(cell));
        painter.fillRect(rect, cellColour(cell));
        if (!cell.zone)
            padding.push_back(rect);
    }
    // Padding cells (kept only to fill the zone's bounding rectangle, never patrolled) are also
    // hatched once they are large enough for the lines to read as a pattern.
    if (s / viewport.metresPerPixel() >= 8.0)
        for (const QRectF &rect : padding)
            painter.fillRect(rect, QBrush(paddingHatchColour(), Qt::BDiagPattern));
}

void MapRenderer::drawDosage(QPainter &painter, const MapViewport &viewport) const
{
    drawAuditLayer(painter, viewport, MapLayer::Dosage);
}

void MapRenderer::drawExposure(QPainter &painter, const MapViewport &viewport) const
{
    drawAuditLayer(painter, viewport, MapLayer::Exposure);
}

void MapRenderer::drawAuditLayer(QPainter &painter, const MapViewport &viewport, MapLayer layer) const
{
    painter.setRenderHint(QPainter::Antialiasing, false);
    const ColourBar bar = auditBar(layer);
    const QRectF visible = viewport.visibleWorldRect().adjusted(-m_result->cellSize, -m_result->cellSize, m_result->cellSize, m_result->cellSize);
    const auto &cells = m_result->cells.cells();
    for (size_t v = 0; v < cells.size(); ++v) {
        const GridCell &cell = cells[v];
        if (!cell.zone)
            continue;
        const QRectF world = cellRect(cell);
        if (!visible.intersects(world))
            continue;
        const std::optional<double> value = auditValue(layer, static_cast<int>(v));
        // Exposure: a value for every zone cell. Dosage: none where the cell has no crime weight.
        QColor colour = noCrimeColour();
        if (value)
            colour = bar.ramp(layer == MapLayer::Dosage && *value <= 0.0 ? 0.0 : bar.position(*value));
        painter.fillRect(viewport.worldToScreen(world), colour);
    }
}

void MapRenderer::drawBackgrounds(QPainter &painter, const MapViewport &viewport, BackgroundLayer::Kind kind) const
{
    const QRectF visible = viewport.visibleWorldRect();
    for (size_t i = 0; i < m_backgrounds.size(); ++i) {
        const MapBackground &b = m_backgrounds[i];
        if (!b.layer || b.layer->kind != kind || !b.source.visible || b.source.opacity <= 0.0)
            continue;
        painter.setOpacity(b.source.opacity);
        const BackgroundLayer &layer = *b.layer;
        if (!m_backgroundImages[i].isNull()) {
            // Only the visible part of the image: zoomed in on a street, the whole image would map to
            // a screen rectangle millions of pixels wide.
            const QRectF shown = layer.world.intersected(visible);
            if (shown.isEmpty())
                continue;
            const QImage &image = m_backgroundImages[i];
            const double sx = image.width() / layer.world.width(), sy = image.height() / layer.world.height();
            // Image rows run from the north (world bottom()) down.
            const QRectF source((shown.left() - layer.world.left()) * sx, (layer.world.bottom() - shown.bottom()) * sy, shown.width() * sx, shown.height() * sy);
            painter.setRenderHint(QPainter::SmoothPixmapTransform, true);
            painter.drawImage(viewport.worldToScreen(shown), image, source);
            continue;
        }
        painter.setRenderHint(QPainter::Antialiasing, true);
        const QColor colour(b.source.colour);
        QColor fill = colour;
        fill.setAlphaF(0.25);
        painter.setPen(QPen(colour, 1.2));
        painter.setBrush(fill);
        for (const auto &rings : layer.polygons) {
            QPainterPath path;
            path.setFillRule(Qt::OddEvenFill);
            for (const auto &ring : rings)
                if (ring.size() >= 3)
                    path.addPolygon(toScreen(ring, viewport));
            painter.drawPath(path);
        }
        painter.setBrush(Qt::NoBrush);
        painter.setPen(QPen(colour, 1.5, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
        for (const auto &line : layer.lines)
            if (line.size() >= 2)
                painter.drawPolyline(toScreen(line, viewport));
        // Points as filled squares with a white rim: they read as landmarks, apart from the crimes' dots.
        painter.setPen(QPen(Qt::white, 1.5));
        painter.setBrush(colour);
        const double r = 5.0;
        for (const QPointF &p : layer.points) {
            if (!visible.contains(p))
                continue;
            const QPointF s = viewport.worldToScreen(p);
            painter.drawRect(QRectF(s.x() - r, s.y() - r, 2 * r, 2 * r));
        }
    }
}

void MapRenderer::drawStreets(QPainter &painter, const MapViewport &viewport) const
{
    painter.setRenderHint(QPainter::Antialiasing, true);
    const LayerStyle &style = m_style.layer(MapLayer::Streets);
    QPen pen(style.colour, style.width);
    pen.setCapStyle(Qt::RoundCap);
    pen.setJoinStyle(Qt::RoundJoin);
    painter.setPen(pen);
    painter.setBrush(Qt::NoBrush);
    const QRectF visible = viewport.visibleWorldRect();
    const auto &streets = m_result->streets;
    for (size_t i = 0; i < streets.size(); ++i) {
        if (!m_streetBounds[i].intersects(visible))
            continue;
        for (const auto &part : streets[i].parts)
            if (part.size() >= 2)
                painter.drawPolyline(toScreen(part, viewport));
    }
}

void MapRenderer::drawEdges(QPainter &painter, const MapViewport &viewport) const
{
    painter.setRenderHint(QPainter::Antialiasing, true);
    const LayerStyle &style = m_style.layer(MapLayer::Edges);
    painter.setPen(QPen(style.colour, style.width));
    const auto &cells = m_result->cells;
    const QRectF visible = viewport.visibleWorldRect();
    std::vector<QLineF> lines;
    lines.reserve(m_edges.size());
    for (const auto &[a, b] : m_edges) {
        const QPointF pa = cellRect(cells.cell(a)).center();
        const QPointF pb = cellRect(cells.cell(b)).center();
        if (!visible.contains(pa) && !visible.contains(pb))
            continue;
        lines.emplace_back(viewport.worldToScreen(pa), viewport.worldToScreen(pb));
    }
    painter.drawLines(lines.data(), static_cast<int>(lines.size()));
}

void MapRenderer::drawCrimes(QPainter &painter, const MapViewport &viewport) const
{
    painter.setRenderHint(QPainter::Antialiasing, true);
    const LayerStyle &style = m_style.layer(MapLayer::Crimes);
    const double r = style.width;
    const QRectF visible = viewport.visibleWorldRect().adjusted(-r * viewport.metresPerPixel(), -r * viewport.metresPerPixel(),
                                                                r * viewport.metresPerPixel(), r * viewport.metresPerPixel());
    const auto &crimes = m_result->crimes;
    const auto &snapped = m_result->snappedCrimes;
    const bool haveFates = snapped.size() == crimes.size();
    // Filtered-out crimes first (small, faint), then dropped ones (hollow, grey), so the kept ones
    // stay on top.
    const auto passOf = [&](size_t i) {
        if (!haveFates)
            return 2;
        switch (snapped[i].fate) {
        case CrimeFate::FilteredOut: return 0;
        case CrimeFate::Kept: return 2;
        default: return 1;
        }
    };
    for (int pass = 0; pass < 3; ++pass) {
        for (size_t i = 0; i < crimes.size(); ++i) {
            if (passOf(i) != pass || !visible.contains(crimes[i].position))
                continue;
            const QPointF p = viewport.worldToScreen(crimes[i].position);
            if (pass == 2) {
                painter.setPen(QPen(Qt::white, 1.0));
                painter.setBrush(crimeColour(static_cast<int>(i)));
                painter.drawEllipse(p, r, r);
            } else if (pass == 1) {
                painter.setPen(QPen(QColor(0x55, 0x55, 0x55), 1.2));
                painter.setBrush(Qt::NoBrush);
                painter.drawEllipse(p, r, r);
            } else {
                painter.setPen(Qt::NoPen);
                painter.setBrush(filteredCrimeColour());
                painter.drawEllipse(p, 0.5 * r, 0.5 * r);
            }
        }
    }
}

void MapRenderer::drawTopCells(QPainter &painter, const MapViewport &viewport) const
{
    painter.setRenderHint(QPainter::Antialiasing, false);
    const LayerStyle &style = m_style.layer(MapLayer::TopCells);
    painter.setPen(QPen(style.colour, style.width));
    painter.setBrush(Qt::NoBrush);
    for (int node : m_topCells)
        painter.drawRect(viewport.worldToScreen(cellRect(m_result->cells.cell(node))));
}

void MapRenderer::drawZones(QPainter &painter, const MapViewport &viewport) const
{
    painter.setRenderHint(QPainter::Antialiasing, true);
    const LayerStyle &style = m_style.layer(MapLayer::Zones);
    for (size_t z = 0; z < m_zones.size(); ++z) {
        const bool selected = static_cast<int>(z) == m_selectedZone;
        QPainterPath path;
        for (const auto &ring : m_zones[z].rings) {
            if (ring.size() < 2)
                continue;
            path.addPolygon(toScreen(ring, viewport));
            path.closeSubpath();
        }
        painter.setBrush(Qt::NoBrush);
        painter.setPen(QPen(style.colour, selected ? style.width + 1.0 : style.width));
        painter.drawPath(path);
        if (selected) {
            painter.setPen(QPen(style.colour, 1.0));
            painter.setBrush(Qt::white);
            for (const auto &ring : m_zones[z].rings)
                for (const QPointF &p : ring)
                    painter.drawRect(QRectF(viewport.worldToScreen(p) - QPointF(3, 3), QSizeF(6, 6)));
        }
    }
}

void MapRenderer::drawScaleBar(QPainter &painter, const MapViewport &viewport) const
{
    const double mpp = viewport.metresPerPixel();
    const double metres = niceBelow(140.0 * mpp);
    if (metres <= 0.0)
        return;
    const double px = metres / mpp;
    const QString label = metres >= 1000.0 ? tr("%1 km").arg(metres / 1000.0) : tr("%1 m").arg(metres);
    painter.setFont(overlayFont(painter));
    const QFontMetricsF fm(painter.font());
    const QPointF origin(16.0, viewport.size().height() - 18.0);
    const QRectF box(origin.x() - 8, origin.y() - fm.height() - 14, std::max(px, fm.horizontalAdvance(label)) + 16, fm.height() + 24);
    painter.setPen(Qt::NoPen);
    painter.setBrush(QColor(255, 255, 255, 215));
    painter.drawRoundedRect(box, 4, 4);
    // Two halves, black and white, with a black frame.
    painter.setPen(QPen(Qt::black, 1.0));
    painter.setBrush(Qt::black);
    painter.drawRect(QRectF(origin.x(), origin.y() - 6, px / 2, 6));
    painter.setBrush(Qt::white);
    painter.drawRect(QRectF(origin.x() + px / 2, origin.y() - 6, px / 2, 6));
    painter.setPen(Qt::black);
    painter.drawText(QPointF(origin.x(), origin.y() - 10), label);
}

void MapRenderer::drawNorthArrow(QPainter &painter, const MapViewport &viewport) const
{
    const QPointF tip(viewport.size().width() - 32.0, 16.0);
    painter.setPen(Qt::NoPen);
    painter.setBrush(QColor(255, 255, 255, 215));
    painter.drawRoundedRect(QRectF(tip.x() - 18, tip.y() - 8, 36, 62), 4, 4);
    QPolygonF left, right;
    left << tip << QPointF(tip.x() - 9, tip.y() + 30) << QPointF(tip.x(), tip.y() + 23);
    right << tip << QPointF(tip.x() + 9, tip.y() + 30) << QPointF(tip.x(), tip.y() + 23);
    painter.setPen(QPen(Qt::black, 1.0));
    painter.setBrush(Qt::black);
    painter.drawPolygon(left);
    painter.setBrush(Qt::white);
    painter.drawPolygon(right);
    QFont font = overlayFont(painter, 10.0);
    font.setBold(true);
    painter.setFont(font);
    painter.setPen(Qt::black);
    painter.drawText(QRectF(tip.x() - 16, tip.y() + 30, 32, 22), Qt::AlignCenter, tr("N"));
}

std::vector<double> MapRenderer::legendTicks(double maxEst, bool logScale)
{
    if (!(maxEst > 0.0))
        return {0.0};
    std::vector<double> ticks{0.0};
    if (!logScale) {
        // A 1-2-5 step giving at most five ticks; every tick a multiple of it.
        const double quarter = maxEst / 4.0;
        const double p = std::pow(10.0, std::floor(std::log10(quarter)));
        double step = 10.0 * p;
        for (double m : {1.0, 2.0, 5.0})
            if (m * p >= quarter * (1.0 - 1e-12)) {
                step = m * p;
                break;
            }
        for (int k = 1; k * step <= maxEst * (1.0 + 1e-12); ++k)
            ticks.push_back(k * step);
        return ticks;
    }
    // 1, 2 and 5 times the powers of ten up to the maximum, each at least an eighth of the bar
    // above the one below it so that the labels do not overlap.
    const auto t = [&](double v) { return std::log1p(v) / std::log1p(maxEst); };
    for (int e = static_cast<int>(std::floor(std::log10(maxEst))) - 3; e <= static_cast<int>(std::floor(std::log10(maxEst))); ++e)
        for (double m : {1.0, 2.0, 5.0}) {
            const double v = m * std::pow(10.0, e);
            if (v <= maxEst * (1.0 + 1e-12) && t(v) - t(ticks.back()) >= 0.125)
                ticks.push_back(v);
        }
    return ticks;
}

QString MapRenderer::legendTitle() const
{
    if (!m_result)
        return {};
    if (m_result->cells.size() == 0)
        return tr("Data (no grid yet)");
    // σ in words (model-spec §1): what a cell's colour means to someone who has not read the spec.
    return m_style.logScale ? tr("σ: expected crime weight per shift (log scale)") : tr("σ: expected crime weight per shift");
}

std::vector<MapRenderer::LegendEntry> MapRenderer::legendEntries() const
{
    std::vector<LegendEntry> entries;
    if (!m_result)
        return entries;
    const bool heat = m_result->cells.size() > 0;
    if (heat && m_style.layer(MapLayer::HeatMap).visible && m_result->cells.auxiliaryNodeCount() > 0)
        entries.push_back({tr("Padding cell, outside the zone (%1)").arg(m_result->cells.auxiliaryNodeCount()),
                           paddingColour(ColorRamp::viridis(0.5)), LegendEntry::Hatched});
    if (crimesDrawn()) {
        const GridStatistics &st = m_result->statistics;
        if (m_style.crimesByType && !m_crimeTypes.empty()) {
            for (const CrimeTypeEntry &t : m_crimeTypes)
                entries.push_back({t.type.isEmpty() ? tr("Other (%1)").arg(t.count) : tr("%1 (%2)").arg(t.type).arg(t.count), t.colour, LegendEntry::Dot});
        } else if (heat) {
            entries.push_back({tr("Crime, kept (%1)").arg(st.crimesKept), m_style.layer(MapLayer::Crimes).colour, LegendEntry::Dot});
        } else {
            // No grid yet: nothing has been kept or dropped, every loaded crime is simply shown.
            entries.push_back({tr("Crime (%1)").arg(m_result->crimes.size()), m_style.layer(MapLayer::Crimes).colour, LegendEntry::Dot});
        }
        if (heat && m_result->snappedCrimes.size() == m_result->crimes.size())
            entries.push_back({tr("Crime, dropped (%1)").arg(st.crimePoints - st.crimesKept - st.crimesFilteredOut), QColor(0x55, 0x55, 0x55),
                               LegendEntry::HollowDot});
        if (st.crimesFilteredOut > 0)
            entries.push_back({tr("Crime, filtered out (%1)").arg(st.crimesFilteredOut), filteredCrimeColour(), LegendEntry::SmallDot});
    }
    if (legendLayer() == MapLayer::Dosage)
        entries.push_back({tr("No crime weight (no dosage)"), noCrimeColour(), LegendEntry::Filled});
    if (m_style.layer(MapLayer::Zones).visible && !m_zones.empty())
        entries.push_back({tr("Zone"), m_style.layer(MapLayer::Zones).colour, LegendEntry::Line});
    for (const MapBackground &b : m_backgrounds) {
        if (!b.layer || !b.source.visible || b.layer->kind != BackgroundLayer::Kind::Vector || b.layer->isEmpty())
            continue;
        const LegendEntry::Kind kind = !b.layer->points.empty() ? LegendEntry::Square : !b.layer->polygons.empty() ? LegendEntry::Filled : LegendEntry::Line;
        entries.push_back({b.source.displayName(), QColor(b.source.colour), kind});
    }
    if (m_style.layer(MapLayer::TopCells).visible && !m_topCells.empty())
        entries.push_back({tr("Top %1 cells").arg(m_topCells.size()), m_style.layer(MapLayer::TopCells).colour, LegendEntry::Box});
    return entries;
}

MapRenderer::LegendLayout MapRenderer::legendLayout(const QFont &baseFont, QSizeF viewSize) const
{
    LegendLayout l;
    if (!m_result || !m_style.showLegend)
        return l;
    // Before a grid is built (a data preview) there is no heat map: only the crime and zone entries.
    l.heat = m_result->cells.size() > 0;
    l.font = baseFont;
    l.font.setPointSizeF(9.0);
    const QFontMetricsF fm(l.font);
    l.line = fm.height() + 3.0;
    l.entries = legendEntries();
    if (!l.heat && l.entries.empty())
        return l;
    l.colours = colourBar();
    if (m_legendCollapsed) {
        l.heat = false;
        l.entries.clear();
    }
    for (double v : l.colours.ticks)
        l.labelWidth = std::max(l.labelWidth, fm.horizontalAdvance(formatNumber(v)));
    l.barHeight = l.heat ? LegendLayout::barH : 0.0;
    QFont bold = l.font;
    bold.setBold(true);
    l.width = std::max(QFontMetricsF(bold).horizontalAdvance(l.colours.title), l.heat ? LegendLayout::barW + 6 + l.labelWidth : 0.0);
    for (const LegendEntry &e : l.entries)
        l.width = std::max(l.width, 18.0 + fm.horizontalAdvance(e.text));
    const double pad = LegendLayout::pad;
    const double height = (m_legendCollapsed ? l.line : l.line + 6 + l.barHeight) + (l.entries.empty() ? 0.0 : 8.0 + l.entries.size() * l.line);
    // Clear of the north arrow (top right) and the scale bar (bottom left).
    const bool left = m_legendCorner == Qt::TopLeftCorner || m_legendCorner == Qt::BottomLeftCorner;
    const bool top = m_legendCorner == Qt::TopLeftCorner || m_legendCorner == Qt::TopRightCorner;
    const double boxW = l.width + 2 * pad, boxH = height + 2 * pad;
    const double x = left ? 12.0 : viewSize.width() - boxW - 12;
    const double y = top ? (left ? 12.0 : 76.0) : viewSize.height() - boxH - (left ? 44.0 : 12.0);
    l.box = QRectF(x, y, boxW, boxH);
    return l;
}

QRectF MapRenderer::legendBox(const QFont &font, QSizeF viewSize) const
{
    return legendLayout(font, viewSize).box;
}

MapViewport MapRenderer::fittingBesideLegend(const QRectF &world, QSize size, const QFont &font, double minScale, double marginPx) const
{
    const MapViewport whole = MapViewport::fitting(world, size, marginPx);
    const QRectF legend = legendBox(font, size);
    if (legend.isEmpty())
        return whole;
    // The part of the view left of the legend or above it (a legend in a left or top corner
    // leaves the part right of it or under it).
    const bool left = m_legendCorner == Qt::TopLeftCorner || m_legendCorner == Qt::BottomLeftCorner;
    const bool top = m_legendCorner == Qt::TopLeftCorner || m_legendCorner == Qt::TopRightCorner;
    const int besideWidth = left ? size.width() - int(std::ceil(legend.right())) - 8 : int(legend.left()) - 8;
    const int besideHeight = top ? size.height() - int(std::ceil(legend.bottom())) - 8 : int(legend.top()) - 8;
    std::optional<MapViewport> best;
    for (const QRect part : {QRect(left ? size.width() - besideWidth : 0, 0, besideWidth, size.height()),
                             QRect(0, top ? size.height() - besideHeight : 0, size.width(), besideHeight)}) {
        if (part.width() < 100 || part.height() < 100)
            continue;
        const MapViewport inPart = MapViewport::fitting(world, part.size(), marginPx);
        if (inPart.metresPerPixel() * minScale > whole.metresPerPixel())
            continue;
        if (best && best->metresPerPixel() <= inPart.metresPerPixel())
            continue;
        // The same scale, with the data centred on that part of the view.
        const double mpp = inPart.metresPerPixel();
        const QPointF centre = QRectF(part).center();
        const QPointF shift((size.width() / 2.0 - centre.x()) * mpp, (centre.y() - size.height() / 2.0) * mpp);
        best = MapViewport(inPart.centre() + shift, mpp, size);
    }
    return best.value_or(whole);
}

void MapRenderer::drawLegend(QPainter &painter, const MapViewport &viewport) const
{
    const LegendLayout layout = legendLayout(painter.font(), viewport.size());
    if (layout.box.isEmpty())
        return;
    painter.setFont(layout.font);
    const double pad = LegendLayout::pad, barW = LegendLayout::barW, barH = LegendLayout::barH, line = layout.line;
    const bool heat = layout.heat;
    const std::vector<LegendEntry> &entries = layout.entries;
    const QString &title = layout.colours.title;
    const std::vector<double> &ticks = layout.colours.ticks;
    const ColourBar &colours = layout.colours;
    const double labelW = layout.labelWidth, barHeight = layout.barHeight, width = layout.width;
    const QRectF &box = layout.box;
    painter.setPen(QPen(QColor(0, 0, 0, 60), 1.0));
    painter.setBrush(QColor(255, 255, 255, 225));
    painter.drawRoundedRect(box, 4, 4);

    double y = box.top() + pad;
    painter.setPen(Qt::black);
    QFont bold = painter.font();
    bold.setBold(true);
    painter.setFont(bold);
    painter.drawText(QRectF(box.left() + pad, y, width, line), Qt::AlignLeft | Qt::AlignVCenter, title);
    painter.setFont(layout.font);
    y += line + 6;
    const QRectF bar(box.left() + pad, y, barW, barH);
    if (heat) {
        QLinearGradient gradient(bar.bottomLeft(), bar.topLeft());
        for (int i = 0; i <= 16; ++i)
            gradient.setColorAt(i / 16.0, colours.ramp(i / 16.0));
        painter.setPen(QPen(QColor(0, 0, 0, 120), 1.0));
        painter.setBrush(gradient);
        painter.drawRect(bar);
        for (double v : ticks) {
            double t = colours.position(v);
            if (legendLayer() == MapLayer::HeatMap)
                t = m_maxEst > 0.0 ? (m_style.logScale ? std::log1p(v) / std::log1p(m_maxEst) : v / m_maxEst) : 0.0;
            const double ty = bar.bottom() - t * barH;
            painter.setPen(Qt::black);
            painter.drawLine(QPointF(bar.right(), ty), QPointF(bar.right() + 3, ty));
            painter.drawText(QRectF(bar.right() + 6, ty - line / 2, labelW + 2, line), Qt::AlignLeft | Qt::AlignVCenter, formatNumber(v));
        }
    }
    y += barHeight + 8;
    for (const LegendEntry &e : entries) {
        const QPointF c(box.left() + pad + 6, y + line / 2);
        if (e.kind == LegendEntry::Dot) {
            painter.setPen(QPen(Qt::white, 1.0));
            painter.setBrush(e.colour);
            painter.drawEllipse(c, 4, 4);
        } else if (e.kind == LegendEntry::HollowDot) {
            painter.setPen(QPen(e.colour, 1.2));
            painter.setBrush(Qt::NoBrush);
            painter.drawEllipse(c, 4, 4);
        } else if (e.kind == LegendEntry::SmallDot) {
            painter.setPen(Qt::NoPen);
            painter.setBrush(e.colour);
            painter.drawEllipse(c, 2.5, 2.5);
        } else if (e.kind == LegendEntry::Hatched) {
            const QRectF square(c - QPointF(6, 6), QSizeF(12, 12));
            painter.fillRect(square, e.colour);
            painter.fillRect(square, QBrush(paddingHatchColour(), Qt::BDiagPattern));
        } else if (e.kind == LegendEntry::Filled) {
            painter.fillRect(QRectF(c - QPointF(6, 6), QSizeF(12, 12)), e.colour);
        } else if (e.kind == LegendEntry::Square) {
            painter.setPen(QPen(Qt::white, 1.5));
            painter.setBrush(e.colour);
            painter.drawRect(QRectF(c - QPointF(5, 5), QSizeF(10, 10)));
        } else if (e.kind == LegendEntry::Line) {
            painter.setPen(QPen(e.colour, 2.5));
            painter.drawLine(c - QPointF(6, 0), c + QPointF(6, 0));
        } else {
            painter.setPen(QPen(QColor(0x33, 0x33, 0x33), 2.0));
            painter.setBrush(Qt::NoBrush);
            painter.drawRect(QRectF(c - QPointF(5, 5), QSizeF(10, 10)));
        }
        painter.setPen(Qt::black);
        painter.drawText(QRectF(box.left() + pad + 18, y, width - 18, line), Qt::AlignLeft | Qt::AlignVCenter, e.text);
        y += line;
    }
}

} // namespace patrol
