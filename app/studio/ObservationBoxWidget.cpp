#include "ObservationBoxWidget.h"

#include "MapRenderer.h"

#include <QPainter>

#include <algorithm>
#include <cmath>

namespace patrol::studio {

ObservationBoxWidget::ObservationBoxWidget(QWidget *parent)
    : QWidget(parent)
{
    setObjectName(QStringLiteral("observationBox"));
    QSizePolicy policy(QSizePolicy::Preferred, QSizePolicy::Preferred);
    policy.setHeightForWidth(true);
    setSizePolicy(policy);
    setToolTip(tr("The patrol's observation window: in each cell the remaining crimes round(σ / visits) above "
                  "and the visits below; hatched: no cell, grey: outside the zone; the centre is the patrol's own cell"));
}

void ObservationBoxWidget::setWindow(int rows, int cols, std::vector<float> crimes, std::vector<float> visits, bool southFirst)
{
    m_rows = rows;
    m_cols = cols;
    m_crimes = std::move(crimes);
    m_visits = std::move(visits);
    m_southFirst = southFirst;
    updateGeometry();
    update();
}

void ObservationBoxWidget::clear()
{
    setWindow(0, 0, {}, {});
}

int ObservationBoxWidget::valueIndex(int row, int col) const
{
    const int k = m_southFirst ? m_rows - 1 - row : row;
    return k * m_cols + col;
}

QString ObservationBoxWidget::cellText(int row, int col) const
{
    const size_t index = static_cast<size_t>(valueIndex(row, col));
    if (index >= m_crimes.size())
        return {};
    const float c = m_crimes[index];
    if (c == -2.0f)
        return QStringLiteral("—");
    if (c == -1.0f)
        return tr("aux");
    return QStringLiteral("%1\n%2").arg(static_cast<int>(c)).arg(static_cast<int>(m_visits[index]));
}

QSize ObservationBoxWidget::sizeHint() const
{
    const int side = std::clamp(28 * std::max(m_cols, 1), 160, 320);
    return {side, side};
}

int ObservationBoxWidget::heightForWidth(int width) const
{
    if (m_cols <= 0)
        return width;
    return width * std::max(m_rows, 1) / m_cols;
}

void ObservationBoxWidget::paintEvent(QPaintEvent *)
{
    QPainter painter(this);
    painter.fillRect(rect(), palette().window());
    if (m_rows <= 0 || m_cols <= 0) {
        painter.setPen(palette().color(QPalette::Disabled, QPalette::WindowText));
        painter.drawText(rect(), Qt::AlignCenter | Qt::TextWordWrap, tr("Select a patrol to see its observation window"));
        return;
    }
    const double cell = std::floor(std::min((width() - 2.0) / m_cols, (height() - 2.0) / m_rows));
    const QPointF origin((width() - cell * m_cols) / 2.0, (height() - cell * m_rows) / 2.0);
    float maxCrimes = 1.0f;
    for (float c : m_crimes)
        maxCrimes = std::max(maxCrimes, c);
    QFont font = painter.font();
    font.setPixelSize(std::clamp(static_cast<int>(cell * 0.30), 7, 14));
    painter.setFont(font);
    const bool withText = cell >= 18.0;
    for (int row = 0; row < m_rows; ++row) {
        for (int col = 0; col < m_cols; ++col) {
            const QRectF r(origin.x() + col * cell, origin.y() + row * cell, cell, cell);
            const size_t index = static_cast<size_t>(valueIndex(row, col));
            const float c = m_crimes[index];
            QColor fill;
            if (c == -2.0f) {
                fill = QColor(0xfa, 0xfa, 0xfa);
                painter.fillRect(r, fill);
                painter.fillRect(r, QBrush(QColor(0xbb, 0xbb, 0xbb), Qt::BDiagPattern));
            } else if (c == -1.0f) {
                fill = QColor(0xc8, 0xc8, 0xc8);
                painter.fillRect(r, fill);
            } else {
                fill = MapRenderer::heatColour(c, maxCrimes, false);
                painter.fillRect(r, fill);
            }
            painter.setPen(QPen(QColor(0x70, 0x70, 0x70), 0.6));
            painter.drawRect(r);
            if (withText && c != -2.0f) {
                const bool dark = 0.299 * fill.redF() + 0.587 * fill.greenF() + 0.114 * fill.blueF() < 0.55;
                painter.setPen(dark ? Qt::white : Qt::black);
                painter.drawText(r, Qt::AlignCenter, cellText(row, col));
            }
        }
    }
    // The own cell: the centre of a local box (for the full observation the centre is not the patrol).
    if (!m_southFirst && m_rows % 2 == 1 && m_cols % 2 == 1) {
        const QRectF own(origin.x() + (m_cols / 2) * cell, origin.y() + (m_rows / 2) * cell, cell, cell);
        painter.setPen(QPen(Qt::white, 4.0));
        painter.drawRect(own.adjusted(1, 1, -1, -1));
        painter.setPen(QPen(Qt::black, 2.0));
        painter.drawRect(own.adjusted(1, 1, -1, -1));
    }
}

} // namespace patrol::studio
