#include "MapRenderer.h"

#include "PatrolError.h"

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
};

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
    style.logScale = true;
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

QTEST_MAIN(TestMapRenderer)
#include "TestMapRenderer.moc"
