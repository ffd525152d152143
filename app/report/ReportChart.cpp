#include "ReportChart.h"

#include <QBuffer>
#include <QFontMetricsF>
#include <QPainter>
#include <QPainterPath>
#include <QSvgGenerator>

#include <algorithm>
#include <cmath>
#include <limits>

namespace patrol::studio {

namespace {

struct Range
{
    double low = std::numeric_limits<double>::infinity();
    double high = -std::numeric_limits<double>::infinity();
    void add(double v)
    {
        if (std::isfinite(v)) {
            low = std::min(low, v);
            high = std::max(high, v);
        }
    }
    bool valid() const { return low <= high; }
    // An empty or zero-width range becomes a unit interval around its value.
    std::pair<double, double> padded() const
    {
        if (!valid())
            return {0.0, 1.0};
        if (low == high)
            return {low - 0.5, high + 0.5};
        return {low, high};
    }
};

double mapTo(double v, double from0, double from1, double to0, double to1)
{
    return to0 + (v - from0) / (from1 - from0) * (to1 - to0);
}

} // namespace

std::vector<double> ReportChart::niceTicks(double low, double high, int target)
{
    std::vector<double> ticks;
    if (!std::isfinite(low) || !std::isfinite(high) || high <= low || target < 1)
        return ticks;
    const double raw = (high - low) / target;
    const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
    double step = magnitude;
    for (double m : {1.0, 2.0, 5.0, 10.0}) {
        step = m * magnitude;
        if (step >= raw)
            break;
    }
    const double first = std::floor(low / step + 1e-9) * step;
    const double last = std::ceil(high / step - 1e-9) * step;
    for (double v = first; v <= last + step * 1e-9; v += step)
        ticks.push_back(std::abs(v) < step * 1e-9 ? 0.0 : v);
    return ticks;
}

QString ReportChart::tickText(double value, double step)
{
    const double a = std::abs(value);
    if (a >= 1e6 && step >= 1e5)
        return QString::number(value / 1e6, 'g', 4) + QStringLiteral("M");
    if (a >= 1e4 && step >= 1e3)
        return QString::number(value / 1e3, 'g', 4) + QStringLiteral("k");
    const int decimals = step >= 1.0 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
    QString text = QString::number(value, 'f', std::max(0, decimals));
    return text == QLatin1String("-0") ? QStringLiteral("0") : text;
}

void ReportChart::paint(QPainter &painter, const QRectF &rect) const
{
    painter.save();
    painter.setRenderHint(QPainter::Antialiasing);
    QFont font = painter.font();
    font.setPointSizeF(8.0);
    painter.setFont(font);
    const QFontMetricsF metrics(font, painter.device());
    const double line = metrics.height();

    Range xs, ys, y2s;
    for (const ChartBand &b : bands)
        for (qsizetype i = 0; i < b.x.size(); ++i) {
            xs.add(b.x[i]);
            ys.add(b.low.value(i));
            ys.add(b.high.value(i));
        }
    bool hasSecondary = false;
    for (const ChartSeries &s : series) {
        for (qsizetype i = 0; i < s.x.size(); ++i) {
            xs.add(s.x[i]);
            (s.secondaryAxis ? y2s : ys).add(s.y.value(i));
        }
        hasSecondary = hasSecondary || s.secondaryAxis;
    }
    const auto [x0, x1] = xRange.value_or(xs.padded());
    const auto [yLow, yHigh] = yRange.value_or(ys.padded());
    const std::vector<double> xTicks = niceTicks(x0, x1, 5);
    std::vector<double> yTicks = niceTicks(yLow, yHigh, 5);
    const double ya = yRange ? yLow : (yTicks.empty() ? yLow : yTicks.front());
    const double yb = yRange ? yHigh : (yTicks.empty() ? yHigh : yTicks.back());
    // A fixed range keeps only the ticks inside it: the others would be drawn outside the plot.
    const double ySlack = (yb - ya) * 1e-9;
    std::erase_if(yTicks, [&](double v) { return v < ya - ySlack || v > yb + ySlack; });
    std::vector<double> y2Ticks;
    double y2a = 0.0, y2b = 1.0;
    if (hasSecondary) {
        const auto [l, h] = y2s.padded();
        y2Ticks = niceTicks(l, h, 5);
        y2a = y2Ticks.empty() ? l : y2Ticks.front();
        y2b = y2Ticks.empty() ? h : y2Ticks.back();
    }

    // Legend rows under the plot, four entries a row.
    struct LegendEntry
    {
        QString name;
        QPen pen;
        bool marker = false;
    };
    std::vector<LegendEntry> entries;
    for (const ChartBand &b : bands)
        entries.push_back({b.name, QPen(b.colour, 6.0)});
    for (const ChartSeries &s : series)
        entries.push_back({s.name, QPen(s.colour, 1.6, s.style), s.markers});
    const int perRow = 4;
    const int legendRows = static_cast<int>((entries.size() + perRow - 1) / perRow);

    double tickWidth = 0.0, tick2Width = 0.0;
    for (double v : yTicks)
        tickWidth = std::max(tickWidth, metrics.horizontalAdvance(tickText(v, yTicks.size() > 1 ? yTicks[1] - yTicks[0] : 1.0)));
    for (double v : y2Ticks)
        tick2Width = std::max(tick2Width, metrics.horizontalAdvance(tickText(v, y2Ticks.size() > 1 ? y2Ticks[1] - y2Ticks[0] : 1.0)));
    const QRectF plot(rect.left() + tickWidth + line * 1.8, rect.top() + line * 0.6,
                      rect.width() - tickWidth - line * 2.4 - (hasSecondary ? tick2Width + line * 1.8 : 0.0),
                      rect.height() - line * (3.4 + legendRows * 1.2));
    if (plot.width() <= 0 || plot.height() <= 0) {
        painter.restore();
        return;
    }
    const auto px = [&](double x) { return mapTo(x, x0, x1 > x0 ? x1 : x0 + 1.0, plot.left(), plot.right()); };
    const auto py = [&](double y) { return mapTo(y, ya, yb > ya ? yb : ya + 1.0, plot.bottom(), plot.top()); };
    const auto py2 = [&](double y) { return mapTo(y, y2a, y2b > y2a ? y2b : y2a + 1.0, plot.bottom(), plot.top()); };

    // Grid, axes and ticks.
    const QColor axis(0x44, 0x44, 0x44), grid(0xdd, 0xdd, 0xdd);
    painter.setPen(QPen(grid, 0.6));
    for (double v : yTicks)
        painter.drawLine(QPointF(plot.left(), py(v)), QPointF(plot.right(), py(v)));
    for (double v : xTicks)
        if (v >= x0 && v <= x1)
            painter.drawLine(QPointF(px(v), plot.top()), QPointF(px(v), plot.bottom()));
    painter.setPen(QPen(axis, 0.8));
    painter.drawRect(plot);
    const double xStep = xTicks.size() > 1 ? xTicks[1] - xTicks[0] : 1.0;
    for (double v : xTicks) {
        if (v < x0 || v > x1)
            continue;
        const QString text = tickText(v, xStep);
        painter.drawText(QRectF(px(v) - 40.0, plot.bottom() + 2.0, 80.0, line), Qt::AlignHCenter | Qt::AlignTop, text);
    }
    const double yStep = yTicks.size() > 1 ? yTicks[1] - yTicks[0] : 1.0;
    for (double v : yTicks)
        painter.drawText(QRectF(rect.left(), py(v) - line / 2, plot.left() - rect.left() - 4.0, line), Qt::AlignRight | Qt::AlignVCenter,
                         tickText(v, yStep));
    const double y2Step = y2Ticks.size() > 1 ? y2Ticks[1] - y2Ticks[0] : 1.0;
    for (double v : y2Ticks)
        painter.drawText(QRectF(plot.right() + 4.0, py2(v) - line / 2, tick2Width + 2.0, line), Qt::AlignLeft | Qt::AlignVCenter,
                         tickText(v, y2Step));
    painter.drawText(QRectF(plot.left(), plot.bottom() + line * 1.1, plot.width(), line), Qt::AlignHCenter, xLabel);
    painter.save();
    painter.translate(rect.left() + line * 0.2, plot.center().y());
    painter.rotate(-90.0);
    painter.drawText(QRectF(-plot.height() / 2, 0.0, plot.height(), line), Qt::AlignHCenter | Qt::AlignTop, yLabel);
    painter.restore();
    if (hasSecondary) {
        painter.save();
        painter.translate(rect.right() - line * 0.2, plot.center().y());
        painter.rotate(90.0);
        painter.drawText(QRectF(-plot.height() / 2, 0.0, plot.height(), line), Qt::AlignHCenter | Qt::AlignTop, y2Label);
        painter.restore();
    }

    // Data, clipped to the plot.
    painter.save();
    painter.setClipRect(plot);
    for (const ChartBand &b : bands) {
        QPainterPath path;
        bool open = false;
        QVector<QPointF> upper, lower;
        const auto flush = [&] {
            if (upper.size() > 1) {
                QPolygonF polygon(upper);
                for (qsizetype k = lower.size() - 1; k >= 0; --k)
                    polygon << lower[k];
                path.addPolygon(polygon);
                path.closeSubpath();
            }
            upper.clear();
            lower.clear();
        };
        for (qsizetype i = 0; i < b.x.size(); ++i) {
            const double lo = b.low.value(i), hi = b.high.value(i);
            if (!std::isfinite(b.x[i]) || !std::isfinite(lo) || !std::isfinite(hi)) {
                flush();
                continue;
            }
            upper << QPointF(px(b.x[i]), py(hi));
            lower << QPointF(px(b.x[i]), py(lo));
            open = true;
        }
        if (open)
            flush();
        painter.fillPath(path, b.colour);
    }
    for (const ChartSeries &s : series) {
        QPainterPath path;
        bool pen = false;
        for (qsizetype i = 0; i < s.x.size(); ++i) {
            const double y = s.y.value(i, std::numeric_limits<double>::quiet_NaN());
            if (!std::isfinite(s.x[i]) || !std::isfinite(y)) {
                pen = false;
                continue;
            }
            const QPointF p(px(s.x[i]), s.secondaryAxis ? py2(y) : py(y));
            if (pen)
                path.lineTo(p);
            else
                path.moveTo(p);
            pen = true;
        }
        painter.setPen(QPen(s.colour, 1.6, s.style, Qt::RoundCap, Qt::RoundJoin));
        painter.setBrush(Qt::NoBrush);
        if (s.style != Qt::NoPen)
            painter.drawPath(path);
        if (s.markers) {
            painter.setPen(QPen(s.colour.darker(130), 0.8));
            painter.setBrush(s.colour);
            for (qsizetype i = 0; i < s.x.size(); ++i) {
                const double y = s.y.value(i, std::numeric_limits<double>::quiet_NaN());
                if (std::isfinite(s.x[i]) && std::isfinite(y))
                    painter.drawEllipse(QPointF(px(s.x[i]), s.secondaryAxis ? py2(y) : py(y)), 3.2, 3.2);
            }
        }
    }
    painter.restore();

    // Legend.
    const double entryWidth = plot.width() / perRow;
    for (size_t k = 0; k < entries.size(); ++k) {
        const int row = static_cast<int>(k) / perRow, column = static_cast<int>(k) % perRow;
        const double x = plot.left() + column * entryWidth;
        const double y = plot.bottom() + line * (2.4 + row * 1.2);
        painter.setPen(entries[k].pen);
        if (entries[k].pen.style() != Qt::NoPen) // a dot-only series: the dot alone
            painter.drawLine(QPointF(x, y + line / 2), QPointF(x + line * 1.6, y + line / 2));
        if (entries[k].marker) {
            painter.setBrush(entries[k].pen.color());
            painter.drawEllipse(QPointF(x + line * 0.8, y + line / 2), 3.2, 3.2);
            painter.setBrush(Qt::NoBrush);
        }
        painter.setPen(axis);
        painter.drawText(QRectF(x + line * 2.0, y, entryWidth - line * 2.0, line), Qt::AlignLeft | Qt::AlignVCenter,
                         metrics.elidedText(entries[k].name, Qt::ElideRight, entryWidth - line * 2.0));
    }
    painter.restore();
}

QByteArray ReportChart::toSvg(int width, int height, int dpi) const
{
    QBuffer buffer;
    buffer.open(QIODevice::WriteOnly);
    QSvgGenerator svg;
    svg.setOutputDevice(&buffer);
    svg.setSize(QSize(width, height));
    svg.setViewBox(QRect(0, 0, width, height));
    svg.setResolution(dpi);
    QPainter painter(&svg);
    paint(painter, QRectF(0, 0, width, height));
    painter.end();
    return buffer.data();
}

} // namespace patrol::studio
