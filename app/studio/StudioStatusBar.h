#pragma once

#include "grid/GridBuildResult.h"

#include <QPointF>
#include <QStatusBar>

#include <memory>

class QAction;
class QLabel;
class QProgressBar;
class QToolButton;

namespace patrol {
class MapView;
}

namespace patrol::studio {

class StudioSession;

// The studio's status bar: the grid statistics (or a hint while only the data is shown), the
// cursor position in the working CRS and in degrees, the map scale, and the build's progress with
// Cancel. It observes the session and the map; the session's status messages appear here too.
class StudioStatusBar : public QStatusBar
{
    Q_OBJECT
public:
    StudioStatusBar(StudioSession *session, MapView *map, QAction *cancelBuild, QWidget *parent = nullptr);

    // "M … · zone nodes … · …" of the session's grid; empty without one.
    QString statisticsText() const;
    QString cursorText() const;

private:
    void showGrid(const std::shared_ptr<const GridBuildResult> &result);
    void showCursor(QPointF world);
    void updateScale();
    void setBusy(bool busy);

    StudioSession *m_session;
    MapView *m_map;
    QAction *m_cancelBuild;
    QLabel *m_statsLabel = nullptr;
    QLabel *m_cursorLabel = nullptr;
    QLabel *m_scaleLabel = nullptr;
    QProgressBar *m_progress = nullptr;
    QToolButton *m_cancel = nullptr;
};

} // namespace patrol::studio
