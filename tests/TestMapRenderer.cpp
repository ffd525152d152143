#include "MapRenderer.h"
#include "TestPaths.h"

#include "MesaSample.h"
#include "PatrolError.h"
#include "grid/GridBuilder.h"

#include <QBuffer>
#include <QImage>
#include <QJsonDocument>
#include <QPainter>
#include <QSvgGenerator>
#include <QTest>

using namespace patrol;

// The fixture: four 50 m cells in a 2 x 2 block, rows 9-10 and cols 0-1, so the block covers
// x in [0, 100) and y in [450, 550). The viewport centres (50, 500) at 0.5 m/px in 200 x 200 px: one
// cell is 100 x 100 px and screen y = 100 - (y - 500) / 0.5.
//   node 0: row 10 col 0, est 0    -> screen [0,100) x [0,100)
//   node 1: row 10 col 1, est 12.5 -> screen [100,200) x [0,100)
//   node 2: row 9  col 0, est 50   -> screen [0,100) x [100,200)
//   node 3: row 9  col 1, est 25   -> screen [100,200) x [100,200)
static std::shared_ptr<GridBuildResult> fixtureResult()
{
    auto r = std::make_shared<GridBuildResult>();
    r->epsg = 32612;
    r->cellSize = 50.0;
    std::vector<GridCell> cells(4);
    const int rows[] = {10, 10, 9, 9}, cols[] = {0, 1, 0, 1};
    const double est[] = {0.0, 12.5, 50.0, 25.0};
    for (int i = 0; i < 4; ++i) {
        cells[i].node = i;
        cells[i].row = rows[i];
        cells[i].col = cols[i];
        cells[i].zone = true;
        cells[i].est = est[i];
    }
    r->cells = CellTable(std::move(cells));
    return r;
}

static const MapViewport fixtureViewport(QPointF(50, 500), 0.5, QSize(200, 200));

static MapStyle layersOnly(std::initializer_list<MapLayer> shown)
{
    MapStyle style;
    for (auto &l : style.layers)
        l.visible = false;
    for (MapLayer l : shown) {
        style.layer(l).visible = true;
        style.layer(l).opacity = 1.0;
    }
    style.showLegend = style.showScaleBar = style.showNorthArrow = false;
    style.logScale = false; // the fixtures' colours below are on the linear scale
    style.crimesOverGrid = true;
    return style;
}

static QImage renderFixture(const MapRenderer &renderer)
{
    QImage image(fixtureViewport.size(), QImage::Format_ARGB32);
    image.fill(Qt::transparent);
    QPainter painter(&image);
    renderer.render(painter, fixtureViewport);
    return image;
}

class TestMapRenderer : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void heatColours_data();
    void heatColours();
    void heatColoursOnALogScale();
    void heatColoursWhenCellsAreTiny_data();
    void heatColoursWhenCellsAreTiny();
    void streetZoneAndCrimePixels();
    void dropsNothingOutsideTheView();
    void rendersToSvg();
    void overlaysDrawLegendAndScaleBar();
    void topCellsAreTheHighestEst();
    void crimeTypesByCount();
    void styleRoundTripsThroughJson();
    void styleRejectsWrongTypes();
    void paddingCellsAreDimmed_data();
    void paddingCellsAreDimmed();
    void legendNamesThePaddingCells();
    void newProjectMapDefaults();
    void legendTicksAreRound_data();
    void legendTicksAreRound();
    void legendTicksOfMesaAreRound_data();
    void legendTicksOfMesaAreRound();
    void legendTexts_data();
    void legendTexts();
    void rasterBackgroundUnderTheHeatMap();
    void vectorBackgroundOverTheHeatMap();
    void hiddenBackgroundsAreNotDrawn();
    void legendCornersAndCollapse_data();
    void legendCornersAndCollapse();

private:
    std::shared_ptr<const GridBuildResult> mesa();
    std::shared_ptr<const GridBuildResult> m_mesa;
};

// The bundled Mesa sample at its default parameters, built once for the tests that need real data.
std::shared_ptr<const GridBuildResult> TestMapRenderer::mesa()
{
    if (!m_mesa)
        m_mesa = std::make_shared<GridBuildResult>(GridBuilder::build(patrol::test::mesaSampleRequest()));
    return m_mesa;
}

// Colour of the most common pixel inside `rect` (a cell's pixels, of which a hatch covers a few),
// and the share of the pixels that have it.
static std::pair<QColor, double> dominantColour(const QImage &image, const QRect &rect)
{
    QHash<QRgb, int> counts;
    for (int y = rect.top(); y <= rect.bottom(); ++y)
        for (int x = rect.left(); x <= rect.right(); ++x)
            ++counts[image.pixel(x, y)];
    QRgb best = 0;
    int bestCount = 0;
    for (auto it = counts.constBegin(); it != counts.constEnd(); ++it)
        if (it.value() > bestCount) {
            best = it.key();
            bestCount = it.value();
        }
    return {QColor::fromRgba(best), double(bestCount) / (rect.width() * rect.height())};
}

void TestMapRenderer::heatColours_data()
{
    QTest::addColumn<QPoint>("pixel");
    QTest::addColumn<QColor>("expected");
    // viridis has 9 stops, so t = est / 50 falls on a stop for these est values: t * 8 = 0, 2, 8, 4.
    QTest::newRow("node 0, est 0, t 0: stop 0") << QPoint(50, 50) << QColor(68, 1, 84);
    QTest::newRow("node 1, est 12.5, t 0.25: stop 2") << QPoint(150, 50) << QColor(59, 81, 139);
    QTest::newRow("node 2, est 50, t 1: stop 8") << QPoint(50, 150) << QColor(253, 231, 37);
    QTest::newRow("node 3, est 25, t 0.5: stop 4") << QPoint(150, 150) << QColor(33, 144, 141);
    // Edges of the squares: the first and last pixel of a cell still belong to it.
    QTest::newRow("node 0 corner") << QPoint(0, 0) << QColor(68, 1, 84);
    QTest::newRow("node 0 last pixel") << QPoint(99, 99) << QColor(68, 1, 84);
    QTest::newRow("node 3 first pixel") << QPoint(100, 100) << QColor(33, 144, 141);
}

void TestMapRenderer::heatColours()
{
    QFETCH(QPoint, pixel);
    QFETCH(QColor, expected);
    MapRenderer renderer;
    renderer.setResult(fixtureResult());
    renderer.setStyle(layersOnly({MapLayer::HeatMap}));
    const QImage image = renderFixture(renderer);
    QCOMPARE(image.pixelColor(pixel), expected);
}

void TestMapRenderer::heatColoursWhenCellsAreTiny_data()
{
    QTest::addColumn<bool>("logScale");
    QTest::newRow("linear") << false;
    QTest::newRow("log") << true;
}

void TestMapRenderer::heatColoursWhenCellsAreTiny()
{
    // At 25 m/px a cell is 2 px (the one-pixel-per-cell image path): the block x [0,100),
    // y [450,550) lands on screen x [98,102), y [98,102), one 2 x 2 px square per cell.
    QFETCH(bool, logScale);
    MapRenderer renderer;
    renderer.setResult(fixtureResult());
    MapStyle style = layersOnly({MapLayer::HeatMap});
    style.logScale = logScale;
    renderer.setStyle(style);
    QImage image(QSize(200, 200), QImage::Format_ARGB32);
    {
        QPainter painter(&image);
        renderer.render(painter, MapViewport(QPointF(50, 500), 25.0, QSize(200, 200)));
    }
    QCOMPARE(image.pixelColor(98, 98), QColor(68, 1, 84));    // node 0, est 0
    QCOMPARE(image.pixelColor(99, 99), QColor(68, 1, 84));
    QCOMPARE(image.pixelColor(98, 101), QColor(253, 231, 37)); // node 2, est max
    // node 3, est 25: stop 4 (linear) or (141, 213, 68) (log, see heatColoursOnALogScale).
    QCOMPARE(image.pixelColor(101, 101), logScale ? QColor(141, 213, 68) : QColor(33, 144, 141));
    QCOMPARE(image.pixelColor(100, 98), logScale ? MapRenderer::heatColour(12.5, 50, true) : QColor(59, 81, 139));
    QCOMPARE(image.pixelColor(97, 97), MapRenderer::backgroundColour());
    QCOMPARE(image.pixelColor(102, 102), MapRenderer::backgroundColour());
}

void TestMapRenderer::heatColoursOnALogScale()
{
    MapRenderer renderer;
    renderer.setResult(fixtureResult());
    MapStyle style = layersOnly({MapLayer::HeatMap});
    style.logScale = true;
    renderer.setStyle(style);
    const QImage image = renderFixture(renderer);
    // node 3: t = ln(26) / ln(51) = 0.828647..., t * 8 = 6.62918: between stop 6 (92,200,99) and
    // stop 7 (170,220,50) at f = 0.62918: 92 + 0.62918*78 = 141.08, 200 + 0.62918*20 = 212.58,
    // 99 - 0.62918*49 = 68.17 -> (141, 213, 68).
    QCOMPARE(image.pixelColor(150, 150), QColor(141, 213, 68));
    // The extremes do not move: est 0 -> t 0, est max -> t 1.
    QCOMPARE(image.pixelColor(50, 50), QColor(68, 1, 84));
    QCOMPARE(image.pixelColor(50, 150), QColor(253, 231, 37));
}

void TestMapRenderer::streetZoneAndCrimePixels()
{
    auto result = fixtureResult();
    // A horizontal street at y = 475 (screen y 150) from x 0 to 100.
    result->streets.push_back({{{QPointF(0, 475), QPointF(100, 475)}}, QStringLiteral("Main St")});
    // A crime at (50, 525): screen (100, 50).
    result->crimes.push_back({QPointF(50, 525), QString(), QString()});
    result->snappedCrimes.push_back({QPointF(50, 525), 0.0, CrimeFate::Kept, 0});
    MapRenderer renderer;
    renderer.setResult(result);
    // A zone square from (10, 460) to (90, 540): screen x 20..180, y 20..180.
    ZonePolygon zone;
    zone.name = QStringLiteral("A");
    zone.rings = {{QPointF(10, 460), QPointF(90, 460), QPointF(90, 540), QPointF(10, 540)}};
    renderer.setZones({zone});
    MapStyle style = layersOnly({MapLayer::Streets, MapLayer::Zones, MapLayer::Crimes});
    style.layer(MapLayer::Streets).width = 3.0;
    style.layer(MapLayer::Streets).colour = QColor(10, 20, 30);
    style.layer(MapLayer::Zones).width = 3.0;
    style.layer(MapLayer::Zones).colour = QColor(200, 0, 100);
    style.layer(MapLayer::Crimes).colour = QColor(250, 100, 0);
    style.layer(MapLayer::Crimes).width = 4.0;
    style.crimesByType = false;
    renderer.setStyle(style);
    const QImage image = renderFixture(renderer);
    // A 3 px line centred on y = 150 covers pixel rows 149 and 150 completely.
    QCOMPARE(image.pixelColor(60, 150), QColor(10, 20, 30));
    QCOMPARE(image.pixelColor(60, 149), QColor(10, 20, 30));
    // The zone's west edge at x = 20 covers pixel columns 19 and 20; its north edge rows 19 and 20.
    QCOMPARE(image.pixelColor(20, 100), QColor(200, 0, 100));
    QCOMPARE(image.pixelColor(100, 19), QColor(200, 0, 100));
    // The crime's centre pixel has the crime colour; far from everything is the background.
    QCOMPARE(image.pixelColor(100, 50), QColor(250, 100, 0));
    QCOMPARE(image.pixelColor(60, 100), MapRenderer::backgroundColour());
    QCOMPARE(image.pixelColor(5, 5), MapRenderer::backgroundColour());
}

void TestMapRenderer::dropsNothingOutsideTheView()
{
    // Cull test: panned so that only node 3 (est 25) is in view; its colour is still right, and a
    // viewport far away draws only the background.
    MapRenderer renderer;
    renderer.setResult(fixtureResult());
    renderer.setStyle(layersOnly({MapLayer::HeatMap}));
    QImage image(QSize(20, 20), QImage::Format_ARGB32);
    {
        QPainter painter(&image);
        renderer.render(painter, MapViewport(QPointF(75, 475), 1.0, QSize(20, 20)));
    }
    QCOMPARE(image.pixelColor(10, 10), QColor(33, 144, 141));
    {
        QPainter painter(&image);
        renderer.render(painter, MapViewport(QPointF(1e6, 1e6), 1.0, QSize(20, 20)));
    }
    QCOMPARE(image.pixelColor(10, 10), MapRenderer::backgroundColour());
}

void TestMapRenderer::rendersToSvg()
{
    MapRenderer renderer;
    renderer.setResult(fixtureResult());
    renderer.setStyle(layersOnly({MapLayer::HeatMap}));
    QBuffer buffer;
    buffer.open(QIODevice::WriteOnly);
    QSvgGenerator svg;
    svg.setOutputDevice(&buffer);
    svg.setSize(fixtureViewport.size());
    svg.setViewBox(QRect(QPoint(0, 0), fixtureViewport.size()));
    {
        QPainter painter(&svg);
        renderer.render(painter, fixtureViewport);
    }
    const QByteArray text = buffer.data();
    QVERIFY(text.contains("<svg"));
    // The four heat colours of the fixture appear as fills (viridis stops 0, 2, 4 and 8).
    for (const char *colour : {"#440154", "#3b518b", "#21908d", "#fde725"})
        QVERIFY2(text.contains(colour), colour);
}

void TestMapRenderer::overlaysDrawLegendAndScaleBar()
{
    MapRenderer renderer;
    renderer.setResult(fixtureResult());
    MapStyle style = layersOnly({});
    style.showLegend = style.showScaleBar = style.showNorthArrow = true;
    renderer.setStyle(style);
    QImage image(QSize(600, 400), QImage::Format_ARGB32);
    {
        QPainter painter(&image);
        renderer.render(painter, MapViewport(QPointF(50, 500), 0.5, image.size()));
    }
    // The legend's colour bar (bottom-right) runs from viridis(0) to viridis(1); the pixel rows just
    // inside its frame are within a few percent of the ends (t ~ 0.01 and 0.99), hence the tolerance.
    bool top = false, bottom = false;
    for (int y = 0; y < image.height(); ++y)
        for (int x = image.width() / 2; x < image.width(); ++x) {
            const QColor c = image.pixelColor(x, y);
            top = top || (std::abs(c.red() - 253) <= 12 && std::abs(c.green() - 231) <= 12 && std::abs(c.blue() - 37) <= 12);
            bottom = bottom || (std::abs(c.red() - 68) <= 12 && std::abs(c.green() - 1) <= 12 && std::abs(c.blue() - 84) <= 12);
        }
    QVERIFY(top);
    QVERIFY(bottom);
    // The scale bar: at 0.5 m/px the nice length below 140 px * 0.5 = 70 m is 50 m = 100 px, drawn
    // from x = 16 as a black half (16..66) and a white half, 6 px tall ending at y = height - 18.
    QCOMPARE(image.pixelColor(40, image.height() - 21), QColor(Qt::black));
    QCOMPARE(image.pixelColor(90, image.height() - 21), QColor(Qt::white));
}

void TestMapRenderer::topCellsAreTheHighestEst()
{
    MapRenderer renderer;
    renderer.setResult(fixtureResult());
    MapStyle style;
    style.topPsi = 2;
    renderer.setStyle(style);
    // est: node 2 = 50, node 3 = 25, node 1 = 12.5, node 0 = 0.
    QCOMPARE(renderer.topCells(), (std::vector<int>{2, 3}));
    style.topPsi = 10;
    renderer.setStyle(style);
    QCOMPARE(renderer.topCells(), (std::vector<int>{2, 3, 1, 0}));
}

void TestMapRenderer::crimeTypesByCount()
{
    auto result = fixtureResult();
    const char *types[] = {"burglary", "theft", "theft", "", "assault", "theft", "burglary"};
    for (const char *t : types)
        result->crimes.push_back({QPointF(10, 510), QString::fromLatin1(t), QString()});
    MapRenderer renderer;
    renderer.setResult(result);
    const auto &entries = renderer.crimeTypes();
    // theft 3, burglary 2, assault 1, then "other" for the one crime without a type.
    QCOMPARE(entries.size(), size_t(4));
    QCOMPARE(entries[0].type, QStringLiteral("theft"));
    QCOMPARE(entries[0].count, 3);
    QCOMPARE(entries[1].type, QStringLiteral("burglary"));
    QCOMPARE(entries[2].type, QStringLiteral("assault"));
    QCOMPARE(entries[3].type, QString());
    QCOMPARE(entries[3].count, 1);
    QCOMPARE(renderer.crimeColour(1), entries[0].colour);
    QCOMPARE(renderer.crimeColour(3), entries[3].colour);
}

void TestMapRenderer::styleRoundTripsThroughJson()
{
    MapStyle style;
    style.layer(MapLayer::Streets).colour = QColor(1, 2, 3, 4);
    style.layer(MapLayer::Crimes).visible = false;
    style.layer(MapLayer::HeatMap).opacity = 0.25;
    style.logScale = false; // not the default
    style.crimesOverGrid = true;
    style.topPsi = 30;
    const QByteArray json = QJsonDocument(style.toJson()).toJson();
    const MapStyle back = MapStyle::fromJson(QJsonDocument::fromJson(json).object());
    QVERIFY(back == style);
    QCOMPARE(back.layer(MapLayer::Streets).colour, QColor(1, 2, 3, 4));
    // Missing fields keep their defaults.
    QVERIFY(MapStyle::fromJson(QJsonObject()) == MapStyle());
}

void TestMapRenderer::styleRejectsWrongTypes()
{
    const QJsonObject bad = QJsonDocument::fromJson(R"({"layers":{"streets":{"opacity":"high"}}})").object();
    try {
        MapStyle::fromJson(bad);
        QFAIL("expected PatrolError");
    } catch (const PatrolError &e) {
        QVERIFY2(e.message().contains(QStringLiteral("opacity")), qPrintable(e.message()));
    }
}

void TestMapRenderer::paddingCellsAreDimmed_data()
{
    QTest::addColumn<bool>("logScale");
    QTest::newRow("linear") << false;
    QTest::newRow("log") << true;
}

void TestMapRenderer::paddingCellsAreDimmed()
{
    // The Mesa grid holds zone cells and padding cells (the rest of the zone's bounding rectangle).
    // At 1 m/px a 50 m cell is 50 x 50 px: a zone cell is its plain heat colour, a padding cell the
    // heat colour mixed a third over the background (plus a sparse hatch), never the plain colour.
    QFETCH(bool, logScale);
    const auto result = mesa();
    const auto &cells = result->cells.cells();
    QVERIFY(result->cells.auxiliaryNodeCount() > 0);
    QVERIFY(result->cells.zoneNodeCount() > 0);
    double maxEst = 0.0;
    for (const GridCell &c : cells)
        maxEst = std::max(maxEst, c.est);
    // The padding cell and the zone cell of highest est (the most saturated colours).
    const GridCell *padding = nullptr, *zone = nullptr;
    for (const GridCell &c : cells) {
        const GridCell *&best = c.zone ? zone : padding;
        if (!best || c.est > best->est)
            best = &c;
    }
    QVERIFY(padding && zone);
    QVERIFY(padding->est > 0.0);
    MapRenderer renderer;
    renderer.setResult(result);
    MapStyle style = layersOnly({MapLayer::HeatMap});
    style.logScale = logScale;
    renderer.setStyle(style);
    const auto renderCell = [&](const GridCell &cell) {
        const QPointF centre((cell.col + 0.5) * result->cellSize, (cell.row + 0.5) * result->cellSize);
        QImage image(QSize(100, 100), QImage::Format_ARGB32);
        QPainter painter(&image);
        renderer.render(painter, MapViewport(centre, 1.0, image.size()));
        painter.end();
        return dominantColour(image, QRect(30, 30, 40, 40)); // well inside the 50 px cell at the centre
    };
    const QColor bg = MapRenderer::backgroundColour();
    const auto dim = [&](const QColor &c) {
        return QColor(qRound(0.35 * c.red() + 0.65 * bg.red()), qRound(0.35 * c.green() + 0.65 * bg.green()),
                      qRound(0.35 * c.blue() + 0.65 * bg.blue()));
    };
    const auto [zoneColour, zoneShare] = renderCell(*zone);
    QCOMPARE(zoneColour, MapRenderer::heatColour(zone->est, maxEst, logScale));
    QCOMPARE(zoneShare, 1.0); // no hatch on a zone cell
    const QColor plain = MapRenderer::heatColour(padding->est, maxEst, logScale);
    const auto [paddingColour, paddingShare] = renderCell(*padding);
    QCOMPARE(paddingColour, dim(plain));
    QVERIFY(paddingColour != plain);
    QVERIFY2(paddingShare > 0.6 && paddingShare < 1.0, qPrintable(QString::number(paddingShare))); // hatched
}

void TestMapRenderer::legendNamesThePaddingCells()
{
    // The legend's hatched square: its fill is the dimmed middle of the ramp.
    MapRenderer renderer;
    renderer.setResult(mesa());
    MapStyle style = layersOnly({MapLayer::HeatMap});
    style.showLegend = true;
    renderer.setStyle(style);
    QImage image(QSize(700, 500), QImage::Format_ARGB32);
    {
        QPainter painter(&image);
        renderer.render(painter, MapViewport(renderer.extent().center(), 1e6, image.size())); // nothing but the legend
    }
    const QColor fill = MapRenderer::paddingColour(MapRenderer::heatColour(0.5, 1.0, false));
    int found = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
            found += image.pixelColor(x, y) == fill;
    QVERIFY2(found >= 40, qPrintable(QString::number(found))); // most of a 12 x 12 px square
}

void TestMapRenderer::newProjectMapDefaults()
{
    const MapStyle style;
    QVERIFY(style.logScale);
    QCOMPARE(style.layer(MapLayer::HeatMap).opacity, 0.6);
    QVERIFY(!style.crimesOverGrid);
    QVERIFY(style.layer(MapLayer::Crimes).visible);
    // With a grid the crimes are hidden until asked for; without one (a data preview) they show.
    MapRenderer renderer;
    renderer.setResult(mesa());
    QVERIFY(!renderer.result()->crimes.empty());
    QVERIFY(!renderer.crimesDrawn());
    MapStyle over = style;
    over.crimesOverGrid = true;
    renderer.setStyle(over);
    QVERIFY(renderer.crimesDrawn());
    MapRenderer preview;
    preview.setResult(std::make_shared<GridBuildResult>(GridBuilder::loadData(patrol::test::mesaSampleRequest())));
    QCOMPARE(preview.result()->cells.size(), 0);
    QVERIFY(preview.crimesDrawn());
    // The crime pixels of the fixture: drawn only with crimesOverGrid.
    auto result = fixtureResult();
    result->crimes.push_back({QPointF(50, 525), QString(), QString()});
    MapRenderer fixture;
    fixture.setResult(result);
    MapStyle crimes = layersOnly({MapLayer::Crimes});
    crimes.crimesByType = false;
    crimes.layer(MapLayer::Crimes).colour = QColor(250, 100, 0);
    fixture.setStyle(crimes);
    QCOMPARE(renderFixture(fixture).pixelColor(100, 50), QColor(250, 100, 0));
    crimes.crimesOverGrid = false;
    fixture.setStyle(crimes);
    QCOMPARE(renderFixture(fixture).pixelColor(100, 50), MapRenderer::backgroundColour());
}

void TestMapRenderer::legendTicksAreRound_data()
{
    QTest::addColumn<double>("maxEst");
    QTest::addColumn<bool>("logScale");
    QTest::addColumn<std::vector<double>>("ticks");
    // Linear: the 1-2-5 step at or above a quarter of the maximum, its multiples up to it.
    QTest::newRow("50 linear: step 20") << 50.0 << false << std::vector<double>{0, 20, 40};
    QTest::newRow("3.2 linear: step 1") << 3.2 << false << std::vector<double>{0, 1, 2, 3};
    QTest::newRow("0.37 linear: step 0.1") << 0.37 << false << std::vector<double>{0, 0.1, 0.2, 0.3};
    // Log: t = ln(1 + v) / ln(51) is 0.176 (1), 0.279 (2), 0.456 (5), 0.610 (10), 0.774 (20), 1 (50);
    // 2 is within an eighth of the bar of 1 and left out.
    QTest::newRow("50 log") << 50.0 << true << std::vector<double>{0, 1, 5, 10, 20, 50};
    QTest::newRow("nothing") << 0.0 << true << std::vector<double>{0};
}

void TestMapRenderer::legendTicksAreRound()
{
    QFETCH(double, maxEst);
    QFETCH(bool, logScale);
    QFETCH(std::vector<double>, ticks);
    const std::vector<double> got = MapRenderer::legendTicks(maxEst, logScale);
    QCOMPARE(got.size(), ticks.size());
    for (size_t i = 0; i < got.size(); ++i)
        QVERIFY2(std::abs(got[i] - ticks[i]) < 1e-9, qPrintable(QStringLiteral("tick %1: %2").arg(i).arg(got[i])));
}

void TestMapRenderer::legendTicksOfMesaAreRound_data()
{
    QTest::addColumn<bool>("logScale");
    QTest::newRow("linear") << false;
    QTest::newRow("log") << true;
}

void TestMapRenderer::legendTicksOfMesaAreRound()
{
    // Every tick of the real sample's bar is 0 or m * 10^k with m in {1, 2, 5} (linear: a multiple
    // of such a step), at most the maximum, and there are at least three of them.
    QFETCH(bool, logScale);
    double maxEst = 0.0;
    for (const GridCell &c : mesa()->cells.cells())
        maxEst = std::max(maxEst, c.est);
    QVERIFY(maxEst > 0.0);
    const std::vector<double> ticks = MapRenderer::legendTicks(maxEst, logScale);
    QVERIFY2(ticks.size() >= 3, qPrintable(QString::number(ticks.size())));
    QCOMPARE(ticks.front(), 0.0);
    const double step = ticks[1];
    for (size_t i = 1; i < ticks.size(); ++i) {
        const double v = logScale ? ticks[i] : step;
        const double mantissa = v / std::pow(10.0, std::floor(std::log10(v) + 1e-12));
        QVERIFY2(std::abs(mantissa - 1) < 1e-9 || std::abs(mantissa - 2) < 1e-9 || std::abs(mantissa - 5) < 1e-9, qPrintable(QString::number(v)));
        if (!logScale)
            QVERIFY(std::abs(ticks[i] - i * step) < 1e-9 * maxEst);
        QVERIFY(ticks[i] <= maxEst);
    }
}

void TestMapRenderer::legendTexts_data()
{
    QTest::addColumn<bool>("grid");
    QTest::addColumn<bool>("crimesOverGrid");
    QTest::addColumn<QString>("title");
    QTest::newRow("grid, crimes hidden") << true << false << QStringLiteral("σ: expected crime weight per shift (log scale)");
    QTest::newRow("grid, crimes shown") << true << true << QStringLiteral("σ: expected crime weight per shift (log scale)");
    QTest::newRow("no grid yet") << false << false << QStringLiteral("Data (no grid yet)");
}

void TestMapRenderer::legendTexts()
{
    QFETCH(bool, grid);
    QFETCH(bool, crimesOverGrid);
    QFETCH(QString, title);
    const auto full = mesa();
    MapRenderer renderer;
    renderer.setResult(grid ? full : std::make_shared<GridBuildResult>(GridBuilder::loadData(patrol::test::mesaSampleRequest())));
    MapStyle style;
    style.crimesOverGrid = crimesOverGrid;
    style.crimesByType = false;
    renderer.setStyle(style);
    QCOMPARE(renderer.legendTitle(), title);
    QStringList texts;
    for (const MapRenderer::LegendEntry &e : renderer.legendEntries())
        texts << e.text;
    const GridStatistics &st = full->statistics;
    QVERIFY(st.crimePoints > 0);
    QVERIFY(st.crimesKept > 0);
    QStringList expected;
    if (grid)
        expected << QStringLiteral("Padding cell, outside the zone (%1)").arg(full->cells.auxiliaryNodeCount());
    if (grid && crimesOverGrid)
        expected << QStringLiteral("Crime, kept (%1)").arg(st.crimesKept)
                 << QStringLiteral("Crime, dropped (%1)").arg(st.crimePoints - st.crimesKept - st.crimesFilteredOut);
    if (!grid) // every loaded crime (the build counts the same file's points), none "kept" yet
        expected << QStringLiteral("Crime (%1)").arg(st.crimePoints);
    QCOMPARE(texts, expected);
}

namespace {

// A raster over the fixture's block, x [0, 100) and y [450, 550): its west half red, east half blue.
std::shared_ptr<BackgroundLayer> halfAndHalfRaster()
{
    auto layer = std::make_shared<BackgroundLayer>();
    layer->kind = BackgroundLayer::Kind::Raster;
    layer->width = 2;
    layer->height = 1;
    layer->argb = {0xffff0000u, 0xff0000ffu};
    layer->world = QRectF(QPointF(0, 450), QPointF(100, 550));
    return layer;
}

MapBackground background(std::shared_ptr<const BackgroundLayer> layer, double opacity, const QString &colour = QStringLiteral("#00ff00"))
{
    MapBackground b;
    b.source.path = QStringLiteral("test");
    b.source.opacity = opacity;
    b.source.colour = colour;
    b.layer = std::move(layer);
    return b;
}

} // namespace

void TestMapRenderer::rasterBackgroundUnderTheHeatMap()
{
    MapRenderer renderer;
    renderer.setResult(fixtureResult());
    renderer.setStyle(layersOnly({}));
    renderer.setBackgrounds({background(halfAndHalfRaster(), 1.0)});
    const QImage image = renderFixture(renderer);
    // Screen x 0..100 is the west half, 100..200 the east half (well inside each, no smoothing).
    QCOMPARE(image.pixelColor(30, 100), QColor(255, 0, 0));
    QCOMPARE(image.pixelColor(170, 100), QColor(0, 0, 255));
    // At half opacity over the background colour (242, 241, 237): (255 + 242) / 2, 241 / 2, 237 / 2.
    renderer.setBackgrounds({background(halfAndHalfRaster(), 0.5)});
    const QColor half = renderFixture(renderer).pixelColor(30, 100);
    QVERIFY2(std::abs(half.red() - 248) <= 1 && std::abs(half.green() - 120) <= 1 && std::abs(half.blue() - 118) <= 1, qPrintable(half.name()));
    // Zoomed in across the halves' border at x = 50 (0.1 m/px: x 40..60 on screen), only the
    // visible part of the image is drawn, and still where it belongs. (One pixel per metre, so
    // smoothing mixes the colours only right at the border.)
    {
        auto fine = std::make_shared<BackgroundLayer>(*halfAndHalfRaster());
        fine->width = 100;
        fine->argb.assign(100, 0xffff0000u);
        std::fill(fine->argb.begin() + 50, fine->argb.end(), 0xff0000ffu);
        renderer.setBackgrounds({background(fine, 1.0)});
        QImage zoomed(QSize(200, 200), QImage::Format_ARGB32);
        QPainter painter(&zoomed);
        renderer.render(painter, MapViewport(QPointF(50, 500), 0.1, zoomed.size()));
        painter.end();
        QCOMPARE(zoomed.pixelColor(20, 100), QColor(255, 0, 0));
        QCOMPARE(zoomed.pixelColor(180, 100), QColor(0, 0, 255));
    }
    // The heat map covers it: node 2 (est 50, the maximum) is viridis(1) = (253, 231, 37).
    renderer.setStyle(layersOnly({MapLayer::HeatMap}));
    renderer.setBackgrounds({background(halfAndHalfRaster(), 1.0)});
    QCOMPARE(renderFixture(renderer).pixelColor(30, 150), QColor(253, 231, 37));
}

void TestMapRenderer::vectorBackgroundOverTheHeatMap()
{
    auto layer = std::make_shared<BackgroundLayer>();
    layer->kind = BackgroundLayer::Kind::Vector;
    layer->points = {QPointF(25, 475)}; // node 2's centre: screen (50, 150)
    layer->lines = {{QPointF(0, 525), QPointF(100, 525)}}; // screen y 50
    MapRenderer renderer;
    renderer.setResult(fixtureResult());
    renderer.setStyle(layersOnly({MapLayer::HeatMap}));
    renderer.setBackgrounds({background(layer, 1.0, QStringLiteral("#00ff00"))});
    const QImage image = renderFixture(renderer);
    QCOMPARE(image.pixelColor(50, 150), QColor(0, 255, 0)); // the landmark's square, over the cell
    QCOMPARE(image.pixelColor(50, 140), QColor(253, 231, 37)); // 10 px up: past its 10 px square and rim, the cell
    // The line, 1.5 px wide on y = 50, covers 3/4 of pixel row 50 over node 1's heat colour.
    const QColor heat = MapRenderer::heatColour(12.5, 50.0, false), line = image.pixelColor(150, 50);
    QVERIFY2(std::abs(line.red() - 0.25 * heat.red()) <= 1.5 && std::abs(line.green() - (0.75 * 255 + 0.25 * heat.green())) <= 1.5
                 && std::abs(line.blue() - 0.25 * heat.blue()) <= 1.5,
             qPrintable(line.name()));
    // The legend names the layer with its colour.
    const auto entries = renderer.legendEntries();
    QVERIFY(std::any_of(entries.begin(), entries.end(), [](const MapRenderer::LegendEntry &e) {
        return e.text == QLatin1String("test") && e.colour == QColor(0, 255, 0) && e.kind == MapRenderer::LegendEntry::Square;
    }));
}

void TestMapRenderer::hiddenBackgroundsAreNotDrawn()
{
    MapRenderer renderer;
    renderer.setResult(fixtureResult());
    renderer.setStyle(layersOnly({}));
    MapBackground hidden = background(halfAndHalfRaster(), 1.0);
    hidden.source.visible = false;
    MapBackground unread = background(nullptr, 1.0);
    unread.error = QStringLiteral("background layer test: the file does not exist");
    renderer.setBackgrounds({hidden, unread});
    const QImage image = renderFixture(renderer);
    QCOMPARE(image.pixelColor(30, 100), MapRenderer::backgroundColour());
    QVERIFY(renderer.legendEntries().empty());
}

void TestMapRenderer::legendCornersAndCollapse_data()
{
    QTest::addColumn<int>("corner");
    QTest::addColumn<bool>("left");
    QTest::addColumn<bool>("top");
    QTest::newRow("bottom right") << int(Qt::BottomRightCorner) << false << false;
    QTest::newRow("top left") << int(Qt::TopLeftCorner) << true << true;
    QTest::newRow("top right") << int(Qt::TopRightCorner) << false << true;
    QTest::newRow("bottom left") << int(Qt::BottomLeftCorner) << true << false;
}

void TestMapRenderer::legendCornersAndCollapse()
{
    QFETCH(int, corner);
    QFETCH(bool, left);
    QFETCH(bool, top);
    MapRenderer renderer;
    renderer.setResult(fixtureResult());
    MapStyle style = layersOnly({MapLayer::HeatMap});
    style.showLegend = true;
    renderer.setStyle(style);
    renderer.setLegendCorner(static_cast<Qt::Corner>(corner));
    const QSizeF view(800, 600);
    const QFont font;
    const QRectF open = renderer.legendBox(font, view);
    QVERIFY(!open.isEmpty());
    // 12 px from the edges; 76 px from the top on the right (the north arrow), 44 px from the
    // bottom on the left (the scale bar).
    QCOMPARE(open.left(), left ? 12.0 : view.width() - 12.0 - open.width());
    QCOMPARE(open.top(), top ? (left ? 12.0 : 76.0) : view.height() - (left ? 44.0 : 12.0) - open.height());
    renderer.setLegendCollapsed(true);
    const QRectF folded = renderer.legendBox(font, view);
    // One title line (the font's height + 3) and the padding: far less than the colour bar's 130 px.
    QCOMPARE(folded.height(), QFontMetricsF(QFont(font.family(), 9)).height() + 3.0 + 20.0);
    QVERIFY(folded.height() < open.height() - 130.0);
    // The image shows the box where legendBox says: its white fill inside, the map outside.
    QImage image(view.toSize(), QImage::Format_ARGB32);
    {
        QPainter painter(&image);
        renderer.render(painter, MapViewport(QPointF(1e7, 1e7), 1.0, view.toSize()));
    }
    // (3 px inside its right edge: the padding beside the title.)
    QVERIFY(image.pixelColor(QPointF(folded.right() - 3, folded.center().y()).toPoint()).lightness() > 240);
    const QPoint outside = (top ? folded.bottomLeft() + QPointF(folded.width() / 2, 10) : folded.topLeft() + QPointF(folded.width() / 2, -10)).toPoint();
    QCOMPARE(image.pixelColor(outside), MapRenderer::backgroundColour());
}

QTEST_MAIN(TestMapRenderer)
#include "TestMapRenderer.moc"
