#include "ReplayOverlay.h"

#include "PatrolPalette.h"

#include "MapRenderer.h"
#include "env/PatrolGraph.h"
#include "eval/EpisodeReplay.h"

#include <QFontMetricsF>
#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>

namespace patrol {

void ReplayOverlay::setReplay(std::shared_ptr<const EpisodeReplay> replay)
{
    m_replay = std::move(replay);
    if (!m_replay || m_selected >= m_replay->agents())
        m_selected = -1;
}

int ReplayOverlay::clampedStep() const
{
    return m_replay ? std::clamp(m_step, 0, m_replay->frameCount() - 1) : 0;
}

QRectF ReplayOverlay::cellWorldRect(int node) const
{
    const PatrolGraph &g = m_replay->graph();
    return QRectF(g.col(node) * m_cellSize, g.row(node) * m_cellSize, m_cellSize, m_cellSize);
}

QPointF ReplayOverlay::markerWorldPosition(int patrol, int t) const
{
    const ReplayFrame &f = m_replay->frame(std::clamp(t, 0, m_replay->frameCount() - 1));
    const int node = f.patrols[static_cast<size_t>(patrol)].node;
    const QPointF centre = cellWorldRect(node).center();
    // Patrols on the same cell are spread on a small circle, in patrol order.
    int rank = 0, sharing = 0;
    for (int j = 0; j < static_cast<int>(f.patrols.size()); ++j) {
        if (f.patrols[static_cast<size_t>(j)].node != node)
            continue;
        if (j < patrol)
            ++rank;
        ++sharing;
    }
    if (sharing < 2)
        return centre;
    const double angle = 2.0 * M_PI * rank / sharing - M_PI / 2;
    const double r = 0.25 * m_cellSize;
    return centre + QPointF(r * std::cos(angle), -r * std::sin(angle));
}

double ReplayOverlay::markerRadius(const MapViewport &viewport) const
{
    const double cellPx = m_cellSize / viewport.metresPerPixel();
    return std::clamp(0.32 * cellPx, 5.0, 14.0);
}

int ReplayOverlay::patrolAt(const MapViewport &viewport, QPointF screen) const
{
    if (!m_replay)
        return -1;
    const int t = clampedStep();
    const double r = markerRadius(viewport) + 3.0;
    int best = -1;
    double bestDistance = r;
    for (int i = 0; i < m_replay->agents(); ++i) {
        const QPointF p = viewport.worldToScreen(markerWorldPosition(i, t));
        const double d = std::hypot(p.x() - screen.x(), p.y() - screen.y());
        if (d <= bestDistance) {
            best = i;
            bestDistance = d;
        }
    }
    return best;
}

QRectF ReplayOverlay::observationBoxWorld(int patrol) const
{
    if (!m_replay || patrol < 0 || patrol >= m_replay->agents())
        return {};
    const int node = m_replay->node(clampedStep(), patrol);
    const int rows = m_replay->windowRows(), cols = m_replay->windowCols();
    // Corners of the window: entry (0, 0) and (rows − 1, cols − 1), whichever orientation.
    const auto a = m_replay->windowCell(node, 0, 0);
    const auto b = m_replay->windowCell(node, rows - 1, cols - 1);
    const int rowMin = std::min(a.first, b.first), rowMax = std::max(a.first, b.first);
    const int colMin = std::min(a.second, b.second), colMax = std::max(a.second, b.second);
    return QRectF(colMin * m_cellSize, rowMin * m_cellSize, (colMax - colMin + 1) * m_cellSize, (rowMax - rowMin + 1) * m_cellSize);
}

void ReplayOverlay::paint(QPainter &painter, const MapViewport &viewport) const
{
    if (!m_replay || !viewport.isValid())
        return;
    const EpisodeReplay &r = *m_replay;
    const PatrolGraph &g = r.graph();
    const int t = clampedStep();
    const ReplayFrame &f = r.frame(t);
    painter.save();
    const QRectF visible = viewport.visibleWorldRect().adjusted(-m_cellSize, -m_cellSize, m_cellSize, m_cellSize);

    // Cells dim as σ/vis falls: a veil of the map background, as opaque as the share collected.
    if (m_style.dimCells) {
        painter.setRenderHint(QPainter::Antialiasing, false);
        painter.setPen(Qt::NoPen);
        QColor veil = MapRenderer::backgroundColour();
        for (int v = 0; v < g.nodeCount(); ++v) {
            const double est = g.est(v);
            if (est <= 0.0 || f.visits[static_cast<size_t>(v)] == 0)
                continue;
            const QRectF cell = cellWorldRect(v);
            if (!visible.intersects(cell))
                continue;
            const double collected = 1.0 - f.remaining[static_cast<size_t>(v)] / est; // 0 .. 1
            veil.setAlphaF(std::clamp(0.82 * collected, 0.0, 0.82));
            painter.setBrush(veil);
            painter.drawRect(viewport.worldToScreen(cell));
        }
    }

    // Top_ψ: solid once visited, dashed until then.
    const int q = EpisodeReplay::psiIndex(m_style.psi);
    if (m_style.showTop && q >= 0) {
        painter.setRenderHint(QPainter::Antialiasing, false);
        painter.setBrush(Qt::NoBrush);
        const QColor outline(0xd6, 0x00, 0x6e); // magenta: apart from viridis and the patrols
        QPen visitedPen(outline, 2.5);
        QPen pendingPen(outline, 1.6, Qt::DashLine);
        for (int v : r.topCells(q)) {
            painter.setPen(r.visitedBy(t, v) ? visitedPen : pendingPen);
            painter.drawRect(viewport.worldToScreen(cellWorldRect(v)).adjusted(1, 1, -1, -1));
        }
    }

    painter.setRenderHint(QPainter::Antialiasing, true);
    // The selected patrol's observation box.
    if (m_style.showObservationBox && m_selected >= 0 && m_selected < r.agents()) {
        const QRectF box = viewport.worldToScreen(observationBoxWorld(m_selected));
        QColor fill = PatrolPalette::colour(m_selected);
        fill.setAlphaF(0.10);
        painter.setBrush(fill);
        painter.setPen(QPen(Qt::white, 5.0));
        painter.drawRect(box);
        painter.setPen(QPen(PatrolPalette::colour(m_selected).darker(130), 2.5, Qt::DashLine));
        painter.setBrush(Qt::NoBrush);
        painter.drawRect(box);
    }

    // Fading trails: the last k moves, older segments more transparent.
    const double radius = markerRadius(viewport);
    if (m_style.showTrails && m_style.trailSteps > 0) {
        for (int i = 0; i < r.agents(); ++i) {
            const int first = std::max(0, t - m_style.trailSteps);
            for (int s = first + 1; s <= t; ++s) {
                const QPointF a = viewport.worldToScreen(markerWorldPosition(i, s - 1));
                const QPointF b = viewport.worldToScreen(markerWorldPosition(i, s));
                if (a == b)
                    continue;
                QColor c = PatrolPalette::colour(i);
                const double age = static_cast<double>(t - s) / m_style.trailSteps; // 0 newest .. <1
                c.setAlphaF(std::clamp(1.0 - age, 0.12, 1.0));
                const double width = (i == m_selected ? 1.6 : 1.0) * std::max(2.0, 0.45 * radius) * (1.0 - 0.5 * age);
                painter.setPen(QPen(c, width, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
                painter.drawLine(a, b);
            }
        }
    }

    // Markers, the selected one last (on top) and ringed.
    QFont font = painter.font();
    font.setPixelSize(std::max(8, static_cast<int>(radius * 1.1)));
    font.setBold(true);
    painter.setFont(font);
    std::vector<int> order;
    for (int i = 0; i < r.agents(); ++i)
        if (i != m_selected)
            order.push_back(i);
    if (m_selected >= 0 && m_selected < r.agents())
        order.push_back(m_selected);
    for (int i : order) {
        const QPointF p = viewport.worldToScreen(markerWorldPosition(i, t));
        const bool selected = i == m_selected;
        const double rr = selected ? radius * 1.25 : radius;
        if (selected) {
            painter.setPen(QPen(Qt::black, 3.0));
            painter.setBrush(Qt::NoBrush);
            painter.drawEllipse(p, rr + 3.5, rr + 3.5);
        }
        painter.setPen(QPen(Qt::white, 1.8));
        painter.setBrush(PatrolPalette::colour(i));
        painter.drawEllipse(p, rr, rr);
        if (rr >= 6.0) {
            const QColor c = PatrolPalette::colour(i);
            painter.setPen(0.299 * c.redF() + 0.587 * c.greenF() + 0.114 * c.blueF() > 0.6 ? Qt::black : Qt::white);
            painter.drawText(QRectF(p.x() - rr, p.y() - rr, 2 * rr, 2 * rr), Qt::AlignCenter, QString::number(i + 1)); // numbered from 1, as in the lists
        }
    }

    // Caption: the step and the time in the shift.
    if (m_style.showCaption && !m_caption.isEmpty()) {
        QFont cf = painter.font();
        cf.setPixelSize(13);
        cf.setBold(true);
        painter.setFont(cf);
        const QFontMetricsF fm(cf);
        const QRectF text(QPointF(10, 10), QSizeF(fm.horizontalAdvance(m_caption) + 16, fm.height() + 8));
        painter.setPen(Qt::NoPen);
        painter.setBrush(QColor(255, 255, 255, 225));
        painter.drawRoundedRect(text, 4, 4);
        painter.setPen(Qt::black);
        painter.drawText(text, Qt::AlignCenter, m_caption);
    }
    painter.restore();
}

} // namespace patrol
