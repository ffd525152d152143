#pragma once

#include <QList>
#include <QObject>
#include <QString>

class QAction;
class QDockWidget;
class QMainWindow;
class QMenu;

namespace patrol {
class MapView;
class VertexEditTool;
class ZoneDrawTool;
class ZoneSelectTool;
}

namespace patrol::studio {

class HelpWindow;

class DataImporter;
class StudioSession;

// The studio's menus and toolbar: creates every QAction (children of the window, found by their
// object names), puts them in the menu bar and the toolbar, and connects them to the session, the
// importer and the map. What needs the window itself (asking to save first, rendering the map,
// the report, the preferences) is asked for through the *Requested signals, so that this class
// never depends on the main window.
class StudioActions : public QObject
{
    Q_OBJECT
public:
    struct Targets
    {
        QMainWindow *window = nullptr;
        StudioSession *session = nullptr;
        DataImporter *importer = nullptr;
        MapView *map = nullptr;
        ZoneDrawTool *drawTool = nullptr;
        VertexEditTool *editTool = nullptr;
        ZoneSelectTool *selectTool = nullptr;
        QList<QDockWidget *> panels; // View › Panels, in this order
        QDockWidget *teaching = nullptr; // Help › Teaching Mode
    };

    explicit StudioActions(const Targets &targets);

    QAction *buildAction() const { return m_build; }
    QAction *cancelAction() const { return m_cancel; }

Q_SIGNALS:
    void newProjectRequested();
    void syntheticCityRequested();
    void exportMapRequested(const QString &path);
    void reportRequested(const QString &path);
    void buildRequested();
    void preferencesRequested();

private:
    QAction *action(const QString &name, const QString &text, const QKeySequence &shortcut, const char *icon = nullptr);
    void createFileMenu();
    void createEditMenu();
    void createViewMenu();
    void createZoneMenu();
    void createGridMenu();
    void createHelpMenu();
    void createToolBar();
    void updateRecentMenu();

    Targets m_targets;
    QMenu *m_editMenu = nullptr;
    QMenu *m_panels = nullptr;
    QMenu *m_recentMenu = nullptr;
    QAction *m_new = nullptr, *m_open = nullptr, *m_save = nullptr, *m_undo = nullptr, *m_redo = nullptr;
    QAction *m_pan = nullptr, *m_select = nullptr, *m_draw = nullptr, *m_editVertices = nullptr;
    QAction *m_zoomIn = nullptr, *m_zoomOut = nullptr, *m_zoomFull = nullptr, *m_zoomZone = nullptr;
    QAction *m_build = nullptr;
    QAction *m_cancel = nullptr;
    HelpWindow *m_help = nullptr; // Help › User Guide, made on first use
};

} // namespace patrol::studio
