#include "WindowPlacement.h"

#include <QDockWidget>
#include <QFrame>
#include <QLayout>
#include <QMainWindow>
#include <QScreen>
#include <QScrollArea>
#include <QSettings>
#include <QTabBar>
#include <QTimer>

#include <algorithm>
#include <utility>

namespace patrol::studio {

WindowPlacement::WindowPlacement(QMainWindow *window)
    : QObject(window), m_window(window)
{
    for (QDockWidget *dock : m_window->findChildren<QDockWidget *>(Qt::FindDirectChildrenOnly))
        connect(dock, &QDockWidget::dockLocationChanged, this, [this] { QTimer::singleShot(0, this, &WindowPlacement::keepTabTitlesWhole); });
}

void WindowPlacement::scrollContents(std::initializer_list<QDockWidget *> docks)
{
    // Dock contents scroll rather than set the window's minimum size: the tallest column of docks
    // then fits a 1366 x 768 screen, and showing a dock (teaching mode) never grows the window
    // past the screen.
    for (QDockWidget *dock : docks) {
        QWidget *content = dock->widget();
        auto *scroll = new QScrollArea(dock);
        scroll->setObjectName(dock->objectName() + QStringLiteral("Scroll"));
        scroll->setFrameShape(QFrame::NoFrame);
        scroll->setWidgetResizable(true);
        dock->setWidget(scroll);
        scroll->setWidget(content);
    }
}

void WindowPlacement::restoreOrFit(bool restoreSaved)
{
    bool restored = false;
    if (restoreSaved) {
        QSettings settings;
        restored = m_window->restoreGeometry(settings.value(QStringLiteral("mainWindow/geometry")).toByteArray());
        m_window->restoreState(settings.value(QStringLiteral("mainWindow/state")).toByteArray());
    }
    // The minimum size the window is held to is the layout's, from before the docks scrolled.
    m_window->layout()->invalidate();
    m_window->layout()->activate();
    const QRect available = m_window->screen()->availableGeometry();
    if (!restored) {
        // A laptop's 1366 x 768 or a projector's 1280 x 720 leave little room around the map:
        // most of the screen, not the docks' preferred sizes (910 x 637 with a 120 px map).
        m_firstStart = true;
        m_window->resize(qRound(available.width() * 0.9), qRound(available.height() * 0.9));
        m_window->move(available.center() - QPoint(m_window->width() / 2, m_window->height() / 2));
        return;
    }
    // Saved on a larger screen: shrunk to this one.
    if (m_window->width() > available.width() || m_window->height() > available.height())
        m_window->resize(std::min(m_window->width(), available.width()), std::min(m_window->height(), available.height()));
}

void WindowPlacement::shown(QDockWidget *left, QDockWidget *right)
{
    keepTabTitlesWhole();
    if (!std::exchange(m_firstStart, false))
        return;
    // The docks' preferred widths (the Training dock's 505 px) would leave the map a strip: at
    // the first start the map gets over half the width, the docks a fifth and a quarter of it.
    const int width = m_window->width();
    m_window->resizeDocks({left, right}, {width / 5, width * 7 / 25}, Qt::Horizontal);
}

void WindowPlacement::save() const
{
    QSettings settings;
    settings.setValue(QStringLiteral("mainWindow/geometry"), m_window->saveGeometry());
    settings.setValue(QStringLiteral("mainWindow/state"), m_window->saveState());
}

void WindowPlacement::keepTabTitlesWhole()
{
    for (QTabBar *bar : m_window->findChildren<QTabBar *>(Qt::FindDirectChildrenOnly)) {
        bar->setElideMode(Qt::ElideNone);
        bar->setUsesScrollButtons(true);
    }
}

} // namespace patrol::studio
