#pragma once

#include <QByteArray>
#include <QColor>
#include <QRectF>
#include <QString>
#include <QVector>

#include <optional>
#include <utility>
#include <vector>

class QPainter;

namespace patrol::studio {

// One line of a chart.
struct ChartSeries
{
    QString name;
    QVector<double> x, y;
    QColor colour;
    Qt::PenStyle style = Qt::SolidLine;
    bool secondaryAxis = false; // against the right-hand axis (a quantity of another scale)
    bool markers = false;       // a dot at each point (a lone point has no line to show it)
};

// A filled band between two lines (the min–max spread of the episode reward).
struct ChartBand
{
    QString name;
    QVector<double> x, low, high;
    QColor colour;
};

// A line chart painted with QPainter on any paint device, so the report draws its figures on
// any thread and without widgets: axes with 1-2-5 ticks, optional right-hand axis, a legend
// under the plot, series and bands. Non-finite points break a line.
class ReportChart
{
public:
    QString xLabel;
    QString yLabel;
    QString y2Label;
    std::vector<ChartBand> bands;
    std::vector<ChartSeries> series;
    std::optional<std::pair<double, double>> xRange; // default: the data's
    std::optional<std::pair<double, double>> yRange;

    bool isEmpty() const { return series.empty() && bands.empty(); }
    void paint(QPainter &painter, const QRectF &rect) const;
    // An SVG drawing of width × height logical pixels at `dpi`.
    QByteArray toSvg(int width, int height, int dpi) const;

    // Round tick values covering [low, high]: steps of 1, 2 or 5 × 10^k, about `target` of them,
    // from the first multiple of the step at or below `low` to the first at or above `high`.
    static std::vector<double> niceTicks(double low, double high, int target = 5);
    // Tick text: no trailing zeros; thousands as k and millions as M above 10^4.
    static QString tickText(double value, double step);
};

} // namespace patrol::studio
