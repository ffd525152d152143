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
    m_maxCrimes = 1.0f;
    for (float c : m_crimes)
        m_maxCrimes = std::max(m_maxCrimes, c);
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

QString ObservationBoxWidget::captionText() const
{
    return tr("Top: crimes left, round(σ / visits) · bottom: visits so far");
}

int ObservationBoxWidget::captionHeight() const
{
    return fontMetrics().lineSpacing() * 2 + 4; // room for the caption wrapped on two lines
}

ObservationBoxWidget::Layout ObservationBoxWidget::layout() const
{
    Layout l;
    if (m_rows <= 0 || m_cols <= 0)
        return l;
    const double gridHeight = height() - captionHeight() - 2.0;
    l.cell = std::floor(std::min((width() - 2.0) / m_cols, gridHeight / m_rows));
    l.origin = QPointF((width() - l.cell * m_cols) / 2.0, 1.0 + (gridHeight - l.cell * m_rows) / 2.0);
    return l;
}

QRectF ObservationBoxWidget::cellRect(int row, int col) const
{
    const Layout l = layout();
    return {l.origin.x() + col * l.cell, l.origin.y() + row * l.cell, l.cell, l.cell};
}

QRectF ObservationBoxWidget::captionRect() const
{
    return {2.0, static_cast<double>(height() - captionHeight()), width() - 4.0, static_cast<double>(captionHeight())};
}

QFont ObservationBoxWidget::cellFont() const
{
    // Two lines of digits must fit inside the entry, clear of the own cell's outline.
    QFont f = font();
    const double room = layout().cell - 2.0 * kTextInset;
    f.setPixelSize(std::clamp(static_cast<int>(room / 2.4), 6, 14));
    return f;
}

QColor ObservationBoxWidget::fillColour(int row, int col) const
{
    const float c = m_crimes[static_cast<size_t>(valueIndex(row, col))];
    if (c == -2.0f)
        return {0xfa, 0xfa, 0xfa};
    if (c == -1.0f)
        return {0xc8, 0xc8, 0xc8};
    return MapRenderer::heatColour(c, m_maxCrimes, false);
}

QColor ObservationBoxWidget::textColour(int row, int col) const
{
    // WCAG relative luminance; the contrast with black is (L + 0.05) / 0.05, with white 1.05 / (L + 0.05).
    const QColor fill = fillColour(row, col);
    const auto channel = [](double c) { return c <= 0.03928 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); };
    const double l = 0.2126 * channel(fill.redF()) + 0.7152 * channel(fill.greenF()) + 0.0722 * channel(fill.blueF());
    return (l + 0.05) / 0.05 >= 1.05 / (l + 0.05) ? QColor(Qt::black) : QColor(Qt::white);
}

QSize ObservationBoxWidget::sizeHint() const
{
    const int side = std::clamp(28 * std::max(m_cols, 1), 160, 320);
    return {side, side + captionHeight()};
}

int ObservationBoxWidget::heightForWidth(int width) const
{
    if (m_cols <= 0)
        return width;
    return width * std::max(m_rows, 1) / m_cols + captionHeight();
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
    const double cell = layout().cell;
    const bool ownOutlined = !m_southFirst && m_rows % 2 == 1 && m_cols % 2 == 1;
    const bool withText = cell >= 16.0;
    for (int row = 0; row < m_rows; ++row) {
        for (int col = 0; col < m_cols; ++col) {
            const QRectF r = cellRect(row, col);
            const float c = m_crimes[static_cast<size_t>(valueIndex(row, col))];
            painter.fillRect(r, fillColour(row, col));
            if (c == -2.0f)
                painter.fillRect(r, QBrush(QColor(0xbb, 0xbb, 0xbb), Qt::BDiagPattern));
            painter.setPen(QPen(QColor(0x70, 0x70, 0x70), 0.6));
            painter.drawRect(r);
        }
    }
    // The own cell: the centre of a local box (for the full observation the centre is not the
    // patrol). Outlined inside its border, before the text, so the outline never covers a digit.
    if (ownOutlined) {
        const QRectF own = cellRect(m_rows / 2, m_cols / 2);
        painter.setPen(QPen(Qt::black, 2.0));
        painter.drawRect(own.adjusted(1, 1, -1, -1));
        painter.setPen(QPen(Qt::white, 1.0));
        painter.drawRect(own.adjusted(2.5, 2.5, -2.5, -2.5));
    }
    if (withText) {
        painter.setFont(cellFont());
        for (int row = 0; row < m_rows; ++row)
            for (int col = 0; col < m_cols; ++col) {
                if (m_crimes[static_cast<size_t>(valueIndex(row, col))] == -2.0f)
                    continue;
                painter.setPen(textColour(row, col));
                painter.drawText(cellRect(row, col).adjusted(kTextInset, kTextInset, -kTextInset, -kTextInset), Qt::AlignCenter, cellText(row, col));
            }
    }
    painter.setFont(font());
    painter.setPen(palette().color(QPalette::WindowText));
    painter.drawText(captionRect(), Qt::AlignHCenter | Qt::AlignTop | Qt::TextWordWrap, captionText());
}

} // namespace patrol::studio
