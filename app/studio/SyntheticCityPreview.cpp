#include "SyntheticCityPreview.h"

#include <QPainter>
#include <QPainterPath>

#include <algorithm>

namespace patrol::studio {

SyntheticCityPreview::SyntheticCityPreview(QWidget *parent)
    : QWidget(parent)
{
    setObjectName(QStringLiteral("SyntheticCityPreview"));
    setMinimumSize(240, 200);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

void SyntheticCityPreview::setData(std::shared_ptr<const SyntheticCityData> data)
{
    m_data = std::move(data);
    update();
}

void SyntheticCityPreview::paintEvent(QPaintEvent *)
{
    QPainter p(this);
    p.fillRect(rect(), QColor(0xf7, 0xf5, 0xef));
    if (!m_data || m_data->extent.isEmpty()) {
        p.setPen(palette().color(QPalette::PlaceholderText));
        p.drawText(rect(), Qt::AlignCenter, tr("Generating the preview…"));
        return;
    }
    const QRectF extent = m_data->extent.adjusted(-20, -20, 20, 20);
    const double margin = 8.0;
    const double scale = std::min((width() - 2 * margin) / extent.width(), (height() - 2 * margin) / extent.height());
    const double ox = (width() - extent.width() * scale) / 2.0, oy = (height() - extent.height() * scale) / 2.0;
    // World (x east, y north) to the widget (y down).
    const auto map = [&](const QPointF &w) { return QPointF(ox + (w.x() - extent.left()) * scale, oy + (extent.bottom() - w.y()) * scale); };
    p.setRenderHint(QPainter::Antialiasing);
    // The zone.
    const QRectF zone(map(m_data->zoneRect.topLeft()), map(m_data->zoneRect.bottomRight()));
    p.setPen(QPen(QColor(0x1f, 0x77, 0xb4), 1.5, Qt::DashLine));
    p.setBrush(QColor(0x1f, 0x77, 0xb4, 20));
    p.drawRect(zone.normalized());
    // The streets.
    QPainterPath streets;
    for (const SyntheticStreet &s : m_data->streets) {
        if (s.points.empty())
            continue;
        streets.moveTo(map(s.points.front()));
        for (size_t k = 1; k < s.points.size(); ++k)
            streets.lineTo(map(s.points[k]));
    }
    p.setBrush(Qt::NoBrush);
    p.setPen(QPen(QColor(0x70, 0x70, 0x70), 1.2));
    p.drawPath(streets);
    // The crimes, then the hotspot centres.
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(0xd6, 0x27, 0x28, m_data->crimes.size() > 5000 ? 40 : 110));
    const double r = m_data->crimes.size() > 5000 ? 1.0 : 1.8;
    for (const SyntheticCrime &c : m_data->crimes)
        p.drawEllipse(map(c.position), r, r);
    p.setBrush(Qt::NoBrush);
    p.setPen(QPen(Qt::black, 1.5));
    for (const QPointF &h : m_data->hotspots)
        p.drawEllipse(map(h), 5.0, 5.0);
}

} // namespace patrol::studio
