#pragma once

#include "MapViewport.h"

#include <QColor>
#include <QCoreApplication>
#include <QPointF>
#include <QRectF>
#include <QString>

#include <memory>

class QPainter;

namespace patrol {

class EpisodeReplay;

// How the replay is drawn over the map.
struct ReplayOverlayStyle
{
    int trailSteps = 8;       // k: the trail shows the last k moves, fading out
    int psi = 5;              // the Top_ψ outlined: 3, 5, 10 or 20
    bool dimCells = true;     // cells dim as their remaining value σ/vis falls
    bool showTop = true;      // Top_ψ outlines (solid once visited, dashed before)
    bool showTrails = true;
    bool showObservationBox = true; // the selected patrol's (2L+1)² window
    bool showCaption = true;  // "t = 12 · 02:00" in the top-left corner

    friend bool operator==(const ReplayOverlayStyle &, const ReplayOverlayStyle &) = default;
};

// Paints one frame of an EpisodeReplay on any QPainter (a widget, a QImage, an SVG generator), in
// the map's world coordinates (the grid's working CRS, cell (row, col) = [col·s, (col+1)·s) ×
// [row·s, (row+1)·s)), on top of what MapRenderer drew: dimmed cells, Top_ψ outlines, fading
// trails, one marker per patrol in its own colour, and the selected patrol highlighted with its
// observation box. Holds no widget and knows nothing of events.
class ReplayOverlay
{
    Q_DECLARE_TR_FUNCTIONS(patrol::ReplayOverlay)
public:
    void setReplay(std::shared_ptr<const EpisodeReplay> replay);
    const EpisodeReplay *replay() const { return m_replay.get(); }
    std::shared_ptr<const EpisodeReplay> sharedReplay() const { return m_replay; }
    void setCellSize(double metres) { m_cellSize = metres; }
    double cellSize() const { return m_cellSize; }
    void setStep(int t) { m_step = t; }  // clamped to 0..T when painting
    int step() const { return m_step; }
    void setSelectedPatrol(int patrol) { m_selected = patrol; } // -1: none
    int selectedPatrol() const { return m_selected; }
    void setStyle(const ReplayOverlayStyle &style) { m_style = style; }
    const ReplayOverlayStyle &style() const { return m_style; }
    void setCaption(const QString &caption) { m_caption = caption; }
    const QString &caption() const { return m_caption; }


    void paint(QPainter &painter, const MapViewport &viewport) const;

    // Where a patrol's marker is drawn at step t (its cell's centre, spread when patrols share a
    // cell), in world coordinates; and the patrol whose marker is under a screen point (-1: none).
    QPointF markerWorldPosition(int patrol, int t) const;
    int patrolAt(const MapViewport &viewport, QPointF screen) const;
    // World rectangle of the selected patrol's observation window at the current step.
    QRectF observationBoxWorld(int patrol) const;
    QRectF cellWorldRect(int node) const;
    double markerRadius(const MapViewport &viewport) const;

private:
    int clampedStep() const;

    std::shared_ptr<const EpisodeReplay> m_replay;
    double m_cellSize = 50.0;
    int m_step = 0;
    int m_selected = -1;
    ReplayOverlayStyle m_style;
    QString m_caption;
};

} // namespace patrol
