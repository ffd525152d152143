#pragma once

#include <QObject>

#include <initializer_list>

class QDockWidget;
class QMainWindow;

namespace patrol::studio {

// Where the studio window and its docks go on the screen: dock contents that scroll, the saved
// geometry and dock state (or, at the first start, most of the screen), the first dock widths, and
// tab bars that scroll instead of eliding their titles. The window calls it at construction, on
// show and on close.
class WindowPlacement : public QObject
{
    Q_OBJECT
public:
    // After the window's docks exist: a dock moved later keeps its tab bar's titles whole.
    explicit WindowPlacement(QMainWindow *window);

    // Each dock's content in a scroll area, so that it never sets the window's minimum size.
    void scrollContents(std::initializer_list<QDockWidget *> docks);
    // The saved geometry and state when `restoreSaved` (and present), fitted to this screen;
    // otherwise 90 % of the screen, centred.
    void restoreOrFit(bool restoreSaved);
    // On every show: the tab bars; on the first show of a first start: the left and right docks'
    // widths.
    void shown(QDockWidget *left, QDockWidget *right);
    void save() const;
    // The docks' tab bars scroll instead of eliding: seven titles elided on a laptop ("E…",
    // "E…") cannot be told apart. A tab bar the layout creates later (a dock moved) gets the same.
    void keepTabTitlesWhole();

private:
    QMainWindow *m_window;
    bool m_firstStart = false; // no saved window state: the docks get their first widths on show
};

} // namespace patrol::studio
