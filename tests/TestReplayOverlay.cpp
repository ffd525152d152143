// The replay overlay (widgets/ReplayOverlay) painted on a plain image and an SVG generator, on the
// §3.7 fixture of TestEnvWorkedExamples replayed to t = 2: cells veiled in proportion to the share
// of σ collected (1 − (σ/vis)/σ), unvisited cells untouched, the Top_ψ cell outlined, one marker per
// patrol in its colour (patrols sharing a cell spread apart), the selected patrol's (2L+1)² box,
// and hit-testing of the markers.

#include "PatrolPalette.h"
#include "MapRenderer.h"
#include "ReplayOverlay.h"
#include "TestEnvFixtures.h"
#include "env/PatrolGraph.h"
#include "eval/EpisodeReplay.h"

#include <QBuffer>
#include <QImage>
#include <QPainter>
#include <QSvgGenerator>
#include <QTest>

using namespace patrol;
using namespace patrol::testing;

class TestReplayOverlay : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void initTestCase();
    void veilFollowsCollectedShare_data();
    void veilFollowsCollectedShare();
    void markersAndHits();
    void topCellOutlined();
    void observationBox();
    void svgDevice();

private:
    QImage paint(int t, int selected = -1, bool trails = false) const;
    QPoint cellPixel(int row, int col, double fx = 0.2, double fy = 0.2) const;

    std::shared_ptr<const EpisodeReplay> m_replay;
    MapViewport m_viewport;
    static constexpr double kCell = 50.0;
};

void TestReplayOverlay::initTestCase()
{
    // Node order: 0 (11,20) est 37.4, 1 (11,21) aux, 2 (10,19) 12.5, 3 (10,20) 8, 4 (10,21) 2.5,
    // 5 (10,22) 1, 6 (9,19) 0, 7 (9,21) 7.6, 8 (9,22) 1.
    auto graph = std::make_shared<const PatrolGraph>(
        makeTable({{11, 20, true, 37.4}, {11, 21, false, 99.0}, {10, 19, true, 12.5}, {10, 20, true, 8.0},
                   {10, 21, true, 2.5}, {10, 22, true, 1.0}, {9, 19, true, 0.0}, {9, 21, true, 7.6}, {9, 22, true, 1.0}},
                  {{{10, 20}, {11, 20}}, {{10, 20}, {11, 21}}, {{10, 20}, {10, 19}}, {{10, 20}, {10, 21}},
                   {{10, 20}, {9, 19}}, {{10, 20}, {9, 21}}, {{10, 21}, {10, 22}}, {{9, 21}, {9, 22}}}));
    ScenarioConfig config;
    config.agents = 3;
    config.lineOfSight = 1;
    config.steps = 2;
    EpisodeRun run;
    run.starts = {7, 3, 7};
    run.routes = {{7, 8}, {4, 3}, {8, 8}};
    m_replay = std::make_shared<const EpisodeReplay>(graph, config, run, RouteKind::PostStep);
    // 100 px per cell, centred on the middle of the fixture (col 20.5, row 10.5 in cell units).
    m_viewport = MapViewport(QPointF(21 * kCell, 10.5 * kCell), 0.5, QSize(600, 500));
}

QImage TestReplayOverlay::paint(int t, int selected, bool trails) const
{
    ReplayOverlay overlay;
    overlay.setReplay(m_replay);
    overlay.setCellSize(kCell);
    overlay.setStep(t);
    overlay.setSelectedPatrol(selected);
    ReplayOverlayStyle style;
    style.psi = 20;
    style.showTrails = trails;
    style.showCaption = false;
    overlay.setStyle(style);
    QImage image(m_viewport.size(), QImage::Format_ARGB32);
    image.fill(Qt::white);
    QPainter painter(&image);
    overlay.paint(painter, m_viewport);
    return image;
}

QPoint TestReplayOverlay::cellPixel(int row, int col, double fx, double fy) const
{
    // A point inside cell (row, col): fx from its west edge, fy from its north edge.
    const QPointF p = m_viewport.worldToScreen(QPointF((col + fx) * kCell, (row + 1 - fy) * kCell));
    return p.toPoint();
}

void TestReplayOverlay::veilFollowsCollectedShare_data()
{
    QTest::addColumn<int>("t");
    QTest::addColumn<int>("row");
    QTest::addColumn<int>("col");
    QTest::addColumn<double>("collected"); // 1 − (σ/vis)/σ = 1 − 1/vis, 0 when unvisited or σ = 0
    QTest::newRow("(9,21) vis 3 at t = 2") << 2 << 9 << 21 << 2.0 / 3.0;
    QTest::newRow("(9,21) vis 2 at t = 0") << 0 << 9 << 21 << 0.5;
    QTest::newRow("(10,20) vis 2 at t = 2") << 2 << 10 << 20 << 0.5;
    QTest::newRow("(10,21) vis 1 at t = 2") << 2 << 10 << 21 << 0.0;
    QTest::newRow("(11,20) unvisited") << 2 << 11 << 20 << 0.0;
    QTest::newRow("(9,19) σ = 0") << 2 << 9 << 19 << 0.0;
}

void TestReplayOverlay::veilFollowsCollectedShare()
{
    QFETCH(int, t);
    QFETCH(int, row);
    QFETCH(int, col);
    QFETCH(double, collected);
    const QImage image = paint(t);
    const QColor seen = image.pixelColor(cellPixel(row, col, 0.3, 0.75));
    // The map background over white with alpha 0.82 · collected.
    const QColor veil = MapRenderer::backgroundColour();
    const double a = 0.82 * collected;
    const auto expected = [&](int over) { return a * over + (1.0 - a) * 255.0; };
    QVERIFY2(std::abs(seen.red() - expected(veil.red())) <= 1.5 && std::abs(seen.green() - expected(veil.green())) <= 1.5
                 && std::abs(seen.blue() - expected(veil.blue())) <= 1.5,
             qPrintable(seen.name()));
}

void TestReplayOverlay::markersAndHits()
{
    ReplayOverlay overlay;
    overlay.setReplay(m_replay);
    overlay.setCellSize(kCell);
    overlay.setStep(2);
    // Agent 1 alone on (10,20): its cell centre. Agents 0 and 2 share (9,22): spread apart.
    QCOMPARE(overlay.markerWorldPosition(1, 2), QPointF(20.5 * kCell, 10.5 * kCell));
    const QPointF a = overlay.markerWorldPosition(0, 2), b = overlay.markerWorldPosition(2, 2);
    QVERIFY(a != b);
    QVERIFY(QRectF(22 * kCell, 9 * kCell, kCell, kCell).contains(a));
    QVERIFY(QRectF(22 * kCell, 9 * kCell, kCell, kCell).contains(b));
    const QImage image = paint(2);
    for (int i = 0; i < 3; ++i) {
        const QPointF p = m_viewport.worldToScreen(overlay.markerWorldPosition(i, 2));
        const QPointF beside = p + QPointF(0.6 * overlay.markerRadius(m_viewport), 0.0);
        QCOMPARE(image.pixelColor(beside.toPoint()), PatrolPalette::colour(i));
        QCOMPARE(overlay.patrolAt(m_viewport, p), i);
    }
    QCOMPARE(overlay.patrolAt(m_viewport, m_viewport.worldToScreen(QPointF(19.5 * kCell, 9.5 * kCell))), -1);
    // Distinct colours for the first ten patrols.
    for (int i = 0; i < 10; ++i)
        for (int j = i + 1; j < 10; ++j)
            QVERIFY(PatrolPalette::colour(i) != PatrolPalette::colour(j));
}

void TestReplayOverlay::topCellOutlined()
{
    // |C| = 8 zone nodes: Top 20 % = floor(1.6) = 1 node, (11,20) with est 37.4, never visited:
    // outlined (magenta) along its edge, white inside.
    QCOMPARE(m_replay->topCells(EpisodeReplay::psiIndex(20)), std::vector<int>{0});
    const QImage image = paint(2);
    const QRectF cell = m_viewport.worldToScreen(QRectF(20 * kCell, 11 * kCell, kCell, kCell));
    bool outlined = false;
    for (int x = static_cast<int>(cell.left()); x < cell.right(); ++x) {
        const QColor c = image.pixelColor(x, static_cast<int>(cell.top()) + 1);
        outlined = outlined || (c.red() > 150 && c.green() < 80 && c.blue() > 60);
    }
    QVERIFY(outlined);
    QCOMPARE(image.pixelColor(cellPixel(11, 20, 0.5, 0.5)), QColor(Qt::white));
}

void TestReplayOverlay::observationBox()
{
    ReplayOverlay overlay;
    overlay.setReplay(m_replay);
    overlay.setCellSize(kCell);
    overlay.setStep(2);
    // Agent 1 on (10,20) with L = 1: cells rows 9..11, cols 19..21.
    QCOMPARE(overlay.observationBoxWorld(1), QRectF(19 * kCell, 9 * kCell, 3 * kCell, 3 * kCell));
    const QImage plain = paint(2);
    const QImage selected = paint(2, 1);
    // The box's edge is drawn only when the patrol is selected.
    const QPoint edge = m_viewport.worldToScreen(QPointF(19 * kCell, 10.5 * kCell)).toPoint();
    QCOMPARE(plain.pixelColor(edge), plain.pixelColor(edge + QPoint(-8, 0)));
    QVERIFY(selected.pixelColor(edge) != plain.pixelColor(edge));
}

void TestReplayOverlay::svgDevice()
{
    ReplayOverlay overlay;
    overlay.setReplay(m_replay);
    overlay.setCellSize(kCell);
    overlay.setStep(2);
    overlay.setSelectedPatrol(1);
    overlay.setCaption(QStringLiteral("t = 2"));
    QBuffer buffer;
    buffer.open(QIODevice::WriteOnly);
    QSvgGenerator svg;
    svg.setOutputDevice(&buffer);
    svg.setSize(m_viewport.size());
    QPainter painter(&svg);
    overlay.paint(painter, m_viewport);
    painter.end();
    const QByteArray text = buffer.data();
    QVERIFY(text.contains("<svg"));
    for (int i = 0; i < 3; ++i)
        QVERIFY(text.contains(PatrolPalette::colour(i).name().toLatin1()));
    QVERIFY(text.contains("t = 2"));
}

QTEST_MAIN(TestReplayOverlay)
#include "TestReplayOverlay.moc"
