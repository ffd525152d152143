#include "MapBench.h"

#include "MapRenderer.h"
#include "MapStyle.h"

#include <QElapsedTimer>
#include <QImage>
#include <QJsonDocument>
#include <QJsonObject>
#include <QPainter>
#include <QTextStream>

#include <algorithm>
#include <random>

namespace patrol::studio {

namespace {

// A synthetic city like the grid benchmark's: a 250 x 240 block of 50 m cells (60,000 cells,
// 12.5 x 12 km) with random sigma, streets along every other row and column of cells (split into
// ~20,000 segments), and 5,000 crimes.
std::shared_ptr<GridBuildResult> syntheticCity()
{
    auto r = std::make_shared<GridBuildResult>();
    r->cellSize = 50.0;
    std::mt19937_64 rng(42);
    std::exponential_distribution<double> est(0.05);
    const int rows = 240, cols = 250, row0 = 70000, col0 = 8000;
    std::vector<GridCell> cells;
    cells.reserve(static_cast<size_t>(rows * cols));
    for (int i = 0; i < rows; ++i)
        for (int j = 0; j < cols; ++j) {
            GridCell c;
            c.node = static_cast<int>(cells.size());
            c.row = row0 + rows - 1 - i;
            c.col = col0 + j;
            c.zone = true;
            c.est = est(rng);
            cells.push_back(c);
        }
    r->cells = CellTable(std::move(cells));
    const double x0 = col0 * 50.0, y0 = row0 * 50.0, w = cols * 50.0, h = rows * 50.0;
    // 120 east-west and 125 north-south streets, each cut into ~80 segments of 150 m.
    for (int i = 0; i < rows; i += 2) {
        StreetFeature s;
        std::vector<QPointF> part;
        for (double x = x0; x <= x0 + w; x += 150.0)
            part.emplace_back(x, y0 + (i + 0.5) * 50.0);
        s.parts.push_back(part);
        r->streets.push_back(s);
    }
    for (int j = 0; j < cols; j += 2) {
        StreetFeature s;
        std::vector<QPointF> part;
        for (double y = y0; y <= y0 + h; y += 150.0)
            part.emplace_back(x0 + (j + 0.5) * 50.0, y);
        s.parts.push_back(part);
        r->streets.push_back(s);
    }
    std::uniform_real_distribution<double> ux(x0, x0 + w), uy(y0, y0 + h);
    for (int k = 0; k < 5000; ++k)
        r->crimes.push_back({QPointF(ux(rng), uy(rng)), QString(), QString()});
    return r;
}

template<typename F>
double medianMs(int repeats, F &&f)
{
    std::vector<double> t;
    for (int i = 0; i < repeats; ++i) {
        QElapsedTimer timer;
        timer.start();
        f();
        t.push_back(timer.nsecsElapsed() / 1e6);
    }
    std::sort(t.begin(), t.end());
    return t[t.size() / 2];
}

int runMapBench(const QStringList &arguments)
{
    QTextStream out(stdout);
    if (arguments.contains(QLatin1String("--help"))) {
        out << "Usage: patrol bench map [--json]\n\n"
               "Frame times of the map renderer on a synthetic 60,000-cell city at 1600 x 1000 px:\n"
               "a full render of the layers (what the view does once a zoom settles or a style changes)\n"
               "with the whole city and zoomed in, a cached pan frame (what it does while dragging) and\n"
               "a scaled zoom-preview frame (what it does while the wheel turns).\n"
               "Overlays (legend, scale bar) are drawn by the GUI and need a display; not timed here.\n";
        return 0;
    }
    const bool json = arguments.contains(QLatin1String("--json"));
    const auto city = syntheticCity();
    MapRenderer renderer;
    renderer.setResult(city);
    const QSize size(1600, 1000);
    const MapViewport whole = MapViewport::fitting(renderer.extent(), size);
    const MapViewport close = whole.withMetresPerPixel(2.0);
    QImage cache(size, QImage::Format_ARGB32_Premultiplied);
    QImage screen(size, QImage::Format_ARGB32_Premultiplied);
    const auto renderLayers = [&](const MapViewport &v) {
        QPainter p(&cache);
        renderer.renderBackground(p, v);
        renderer.renderLayers(p, v);
    };
    renderLayers(whole); // warm-up
    const double fullWhole = medianMs(9, [&] { renderLayers(whole); });
    const double fullClose = medianMs(15, [&] { renderLayers(close); });
    int step = 0;
    const double pan = medianMs(51, [&] {
        QPainter p(&screen);
        renderer.renderBackground(p, whole);
        ++step;
        p.drawImage(QPointF(step % 50, step % 30), cache);
    });
    const double zoomPreview = medianMs(51, [&] {
        QPainter p(&screen);
        renderer.renderBackground(p, whole);
        p.setRenderHint(QPainter::SmoothPixmapTransform, true);
        const double f = 1.0 + (++step % 10) * 0.05;
        p.drawImage(QRectF(-800 * (f - 1), -500 * (f - 1), 1600 * f, 1000 * f), cache);
    });
    // Per layer, the whole city: each layer alone.
    QJsonObject perLayer;
    for (MapLayer layer : {MapLayer::HeatMap, MapLayer::Streets, MapLayer::Crimes}) {
        MapStyle style;
        for (auto &l : style.layers)
            l.visible = false;
        style.layer(layer).visible = true;
        renderer.setStyle(style);
        perLayer[mapLayerKey(layer)] = medianMs(5, [&] { renderLayers(whole); });
    }
    renderer.setStyle(MapStyle());
    QJsonObject figures{{QStringLiteral("whole_city_per_layer_ms"), perLayer},{QStringLiteral("cells"), city->cells.size()},
                        {QStringLiteral("streets"), static_cast<int>(city->streets.size())},
                        {QStringLiteral("crimes"), static_cast<int>(city->crimes.size())},
                        {QStringLiteral("full_render_whole_city_ms"), fullWhole},
                        {QStringLiteral("full_render_2m_per_px_ms"), fullClose},
                        {QStringLiteral("cached_pan_frame_ms"), pan},
                        {QStringLiteral("scaled_zoom_preview_frame_ms"), zoomPreview}};
    if (json) {
        out << QJsonDocument(figures).toJson(QJsonDocument::Compact) << "\n";
    } else {
        out << QStringLiteral("synthetic city: %1 cells, %2 streets, %3 crimes, 1600 x 1000 px\n")
                   .arg(city->cells.size()).arg(city->streets.size()).arg(city->crimes.size());
        out << QStringLiteral("full render, whole city   %1 ms (%2 fps)\n").arg(fullWhole, 0, 'f', 1).arg(1000.0 / fullWhole, 0, 'f', 0);
        out << QStringLiteral("full render, 2 m/px       %1 ms (%2 fps)\n").arg(fullClose, 0, 'f', 1).arg(1000.0 / fullClose, 0, 'f', 0);
        out << QStringLiteral("  of which (alone): heat map %1 ms, streets %2 ms, crimes %3 ms\n")
                   .arg(perLayer[QStringLiteral("heatmap")].toDouble(), 0, 'f', 1)
                   .arg(perLayer[QStringLiteral("streets")].toDouble(), 0, 'f', 1)
                   .arg(perLayer[QStringLiteral("crimes")].toDouble(), 0, 'f', 1);
        out << QStringLiteral("cached pan frame          %1 ms (%2 fps)\n").arg(pan, 0, 'f', 2).arg(1000.0 / pan, 0, 'f', 0);
        out << QStringLiteral("zoom preview frame        %1 ms (%2 fps)\n").arg(zoomPreview, 0, 'f', 2).arg(1000.0 / zoomPreview, 0, 'f', 0);
    }
    return 0;
}

} // namespace

cli::BenchmarkEntry mapBenchmark()
{
    return {QStringLiteral("map"), QStringLiteral("Map frame times on a synthetic 60,000-cell city"), runMapBench};
}

} // namespace patrol::studio
