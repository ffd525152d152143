// ReportChart, the report's figures painted without widgets: the 1-2-5 ticks and their text
// (hand-computed), and an SVG that names every series in its legend.
#include "ReportChart.h"

#include <QGuiApplication>
#include <QImage>
#include <QPainter>
#include <QTest>
#include <QXmlStreamReader>

#include <cmath>

using patrol::studio::ChartBand;
using patrol::studio::ChartSeries;
using patrol::studio::ReportChart;

class TestReportChart : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void niceTicks_data();
    void niceTicks();
    void tickText_data();
    void tickText();
    void svgNamesEverySeries();
    void paintsTheLineWhereTheDataIs();
    void fixedRangeDrawsNothingOutside();
};

namespace {

// The text elements of an SVG drawing, in order; empty when it is not well-formed XML.
QStringList svgTexts(const QByteArray &svg)
{
    QXmlStreamReader xml(svg);
    QStringList texts;
    while (!xml.atEnd()) {
        xml.readNext();
        if (xml.isStartElement() && xml.name() == QLatin1String("text"))
            texts << xml.readElementText(QXmlStreamReader::IncludeChildElements).trimmed();
    }
    return xml.hasError() ? QStringList() : texts;
}

} // namespace

void TestReportChart::niceTicks_data()
{
    QTest::addColumn<double>("low");
    QTest::addColumn<double>("high");
    QTest::addColumn<QList<double>>("ticks");
    // (1.05 − 0)/5 = 0.21 → step 0.5 (the first of 1, 2, 5 × 0.1 not below 0.21); 0 … 1.5.
    QTest::newRow("coverage axis") << 0.0 << 1.05 << QList<double>{0.0, 0.5, 1.0, 1.5};
    // 8e6/5 = 1.6e6 → step 2e6.
    QTest::newRow("env steps") << 0.0 << 8e6 << QList<double>{0.0, 2e6, 4e6, 6e6, 8e6};
    // (11 000 − (−450))/5 = 2 290 → step 5 000; floor(−450/5000) = −1, ceil(11000/5000) = 3.
    QTest::newRow("reward with a dip") << -450.0 << 11000.0 << QList<double>{-5000.0, 0.0, 5000.0, 10000.0, 15000.0};
    // 0.9/5 = 0.18 → step 0.2; 0.1 → 0, 1.0 → 1.0.
    QTest::newRow("within one") << 0.1 << 1.0 << QList<double>{0.0, 0.2, 0.4, 0.6, 0.8, 1.0};
    QTest::newRow("empty range") << 1.0 << 1.0 << QList<double>{};
}

void TestReportChart::niceTicks()
{
    QFETCH(double, low);
    QFETCH(double, high);
    QFETCH(QList<double>, ticks);
    const std::vector<double> got = ReportChart::niceTicks(low, high, 5);
    QCOMPARE(static_cast<qsizetype>(got.size()), ticks.size());
    for (qsizetype i = 0; i < ticks.size(); ++i)
        QVERIFY2(std::abs(got[static_cast<size_t>(i)] - ticks[i]) < 1e-9 * std::max(1.0, std::abs(ticks[i])),
                 qPrintable(QStringLiteral("tick %1: %2, expected %3").arg(i).arg(got[static_cast<size_t>(i)]).arg(ticks[i])));
}

void TestReportChart::tickText_data()
{
    QTest::addColumn<double>("value");
    QTest::addColumn<double>("step");
    QTest::addColumn<QString>("text");
    QTest::newRow("fraction") << 0.5 << 0.5 << "0.5";
    QTest::newRow("fine fraction") << 0.25 << 0.05 << "0.25";
    QTest::newRow("integer") << 5.0 << 1.0 << "5";
    QTest::newRow("millions") << 4e6 << 2e6 << "4M";
    QTest::newRow("thousands") << 15000.0 << 5000.0 << "15k";
    QTest::newRow("negative thousands") << -5000.0 << 5000.0 << "-5000";
    QTest::newRow("zero") << 0.0 << 0.2 << "0.0";
}

void TestReportChart::tickText()
{
    QFETCH(double, value);
    QFETCH(double, step);
    QFETCH(QString, text);
    QCOMPARE(ReportChart::tickText(value, step), text);
}

void TestReportChart::svgNamesEverySeries()
{
    ReportChart chart;
    chart.xLabel = QStringLiteral("env steps");
    chart.yLabel = QStringLiteral("coverage W");
    chart.bands.push_back({QStringLiteral("spread"), {0, 1, 2}, {0.1, 0.2, 0.3}, {0.3, 0.4, 0.5}, QColor(0, 0, 255, 60)});
    chart.series.push_back({QStringLiteral("W3"), {0, 1, 2}, {0.2, 0.3, 0.4}, Qt::blue});
    chart.series.push_back({QStringLiteral("W3 greedy"), {0, 2}, {0.25, 0.25}, Qt::blue, Qt::DashLine});
    const QStringList texts = svgTexts(chart.toSvg(680, 290, 96));
    for (const char *name : {"spread", "W3", "W3 greedy", "env steps", "coverage W"})
        QVERIFY2(texts.contains(QLatin1String(name)), qPrintable(texts.join(QLatin1Char('|'))));
}

void TestReportChart::paintsTheLineWhereTheDataIs()
{
    // A horizontal line at y = 0.5 on a fixed 0…1 axis lands on the plot's vertical middle: the
    // pixel halfway between the top and bottom frame lines in the plot's middle column is red.
    ReportChart chart;
    chart.series.push_back({QStringLiteral("half"), {0.0, 1.0}, {0.5, 0.5}, Qt::red});
    chart.xRange = std::make_pair(0.0, 1.0);
    chart.yRange = std::make_pair(0.0, 1.0);
    QImage image(400, 300, QImage::Format_ARGB32);
    image.fill(Qt::white);
    {
        QPainter painter(&image);
        chart.paint(painter, QRectF(0, 0, 400, 300));
    }
    const int x = 220;
    int top = -1, bottom = -1;
    for (int y = 0; y < image.height(); ++y) {
        const QColor c = image.pixelColor(x, y);
        if (c.red() < 160 && c.green() < 160 && c.blue() < 160) { // the dark frame (then tick text)
            if (top < 0)
                top = y;
            else if (bottom < 0 && y > top + 5)
                bottom = y;
        }
    }
    QVERIFY(top >= 0 && bottom > top);
    const int middle = (top + bottom) / 2;
    bool red = false;
    for (int y = middle - 2; y <= middle + 2; ++y) {
        const QColor c = image.pixelColor(x, y);
        red = red || (c.red() > 200 && c.green() < 80 && c.blue() < 80);
    }
    QVERIFY2(red, qPrintable(QStringLiteral("frame %1..%2").arg(top).arg(bottom)));
}

void TestReportChart::fixedRangeDrawsNothingOutside()
{
    // The coverage axis is fixed to 0…1.05: its 1-2-5 ticks run to 1.5, which must not be drawn
    // (it would land above the plot, on whatever the page has there). Nothing is painted above
    // the plot's top frame line in the top half of the image's left margin.
    ReportChart chart;
    chart.yLabel = QStringLiteral("coverage W");
    chart.series.push_back({QStringLiteral("W3"), {0.0, 1.0}, {0.2, 0.9}, Qt::blue});
    chart.yRange = std::make_pair(0.0, 1.05);
    const QStringList texts = svgTexts(chart.toSvg(400, 300, 96));
    QVERIFY(texts.contains(QStringLiteral("1.0")));
    QVERIFY(texts.contains(QStringLiteral("0.5")));
    QVERIFY2(!texts.contains(QStringLiteral("1.5")), qPrintable(texts.join(QLatin1Char('|'))));
}

QTEST_MAIN(TestReportChart)
#include "TestReportChart.moc"
