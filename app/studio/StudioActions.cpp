#include "StudioActions.h"

#include "HelpWindow.h"

#include "DataImporter.h"
#include "MapView.h"
#include "PanZoomTool.h"
#include "StudioSession.h"
#include "VertexEditTool.h"
#include "ZoneDrawTool.h"
#include "ZoneEditor.h"
#include "ZoneListModel.h"
#include "ZoneSelectTool.h"

#include <QAction>
#include <QActionGroup>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QMainWindow>
#include <QMenuBar>
#include <QMessageBox>
#include <QToolBar>
#include <QUndoStack>

namespace patrol::studio {

StudioActions::StudioActions(const Targets &targets)
    : QObject(targets.window), m_targets(targets)
{
    createFileMenu();
    createEditMenu();
    createViewMenu();
    createZoneMenu();
    createGridMenu();
    createHelpMenu();
    createToolBar();
    connect(m_targets.session, &StudioSession::recentProjectsChanged, this, &StudioActions::updateRecentMenu);
    updateRecentMenu();
}

QAction *StudioActions::action(const QString &name, const QString &text, const QKeySequence &shortcut, const char *icon)
{
    auto *a = new QAction(text, m_targets.window);
    a->setObjectName(name);
    if (!shortcut.isEmpty())
        a->setShortcut(shortcut);
    if (icon)
        a->setIcon(QIcon::fromTheme(QLatin1String(icon)));
    return a;
}

QString StudioActions::projectFolder() const
{
    return QFileInfo(m_targets.session->projectPath()).absolutePath();
}

void StudioActions::createFileMenu()
{
    QMainWindow *window = m_targets.window;
    StudioSession *session = m_targets.session;
    QMenu *file = window->menuBar()->addMenu(tr("&File"));
    m_new = action(QStringLiteral("actionNewProject"), tr("&New Project"), QKeySequence::New, "document-new");
    m_new->setToolTip(tr("Start an empty project: then open streets and crimes, draw a zone and build the grid"));
    connect(m_new, &QAction::triggered, this, &StudioActions::newProjectRequested);
    QAction *newSynthetic = action(QStringLiteral("actionNewSyntheticCity"), tr("New S&ynthetic City…"), QKeySequence());
    newSynthetic->setToolTip(tr("Generate a seeded street grid with hotspot crimes (for a class, no data files needed) and build its grid"));
    connect(newSynthetic, &QAction::triggered, this, &StudioActions::syntheticCityRequested);
    m_open = action(QStringLiteral("actionOpenProject"), tr("&Open Project…"), QKeySequence::Open, "document-open");
    connect(m_open, &QAction::triggered, this, [this, window, session] {
        const QString path = QFileDialog::getOpenFileName(window, tr("Open Project"), projectFolder(), tr("PatrolStudio projects (*.patrolproj)"));
        if (!path.isEmpty())
            session->openProject(path);
    });
    m_save = action(QStringLiteral("actionSaveProject"), tr("&Save Project"), QKeySequence::Save, "document-save");
    connect(m_save, &QAction::triggered, this, [window, session] {
        QString path = session->projectPath();
        if (path.isEmpty())
            path = QFileDialog::getSaveFileName(window, tr("Save Project"), QString(), tr("PatrolStudio projects (*.patrolproj)"));
        if (!path.isEmpty())
            session->saveProject(path);
    });
    QAction *saveAs = action(QStringLiteral("actionSaveProjectAs"), tr("Save Project &As…"), QKeySequence::SaveAs, "document-save-as");
    connect(saveAs, &QAction::triggered, this, [window, session] {
        const QString path = QFileDialog::getSaveFileName(window, tr("Save Project As"), session->projectPath(),
                                                          tr("PatrolStudio projects (*.patrolproj)"));
        if (!path.isEmpty())
            session->saveProject(path);
    });
    QAction *exportMap = action(QStringLiteral("actionExportMap"), tr("&Export Map…"), QKeySequence(tr("Ctrl+E")), "document-export");
    connect(exportMap, &QAction::triggered, this, [this, window] {
        const QString path = QFileDialog::getSaveFileName(window, tr("Export Map"), QString(), tr("PNG image (*.png);;SVG drawing (*.svg)"));
        if (!path.isEmpty())
            Q_EMIT exportMapRequested(path);
    });
    QAction *report = action(QStringLiteral("actionReport"), tr("&Report…"), QKeySequence(tr("Ctrl+Shift+P")), "document-print");
    report->setToolTip(tr("Write the report for a commander or a class: a PDF and an HTML version beside it"));
    connect(report, &QAction::triggered, this, [this, window, session] {
        const QString path = QFileDialog::getSaveFileName(window, tr("Report"), QFileInfo(session->projectPath()).absoluteDir().filePath(tr("report.pdf")),
                                                          tr("PDF and HTML report (*.pdf)"));
        if (!path.isEmpty())
            Q_EMIT reportRequested(path);
    });
    QAction *quit = action(QStringLiteral("actionQuit"), tr("&Quit"), QKeySequence::Quit, "application-exit");
    connect(quit, &QAction::triggered, window, &QWidget::close);
    QAction *openStreets = action(QStringLiteral("actionOpenStreets"), tr("Open S&treets…"), QKeySequence(tr("Ctrl+Alt+S")));
    connect(openStreets, &QAction::triggered, m_targets.importer, &DataImporter::askStreets);
    QAction *openCrimes = action(QStringLiteral("actionOpenCrimes"), tr("Open &Crimes…"), QKeySequence(tr("Ctrl+Alt+C")));
    connect(openCrimes, &QAction::triggered, m_targets.importer, &DataImporter::askCrimes);
    QAction *roadTypes = action(QStringLiteral("actionRoadTypes"), tr("Road &Types…"), QKeySequence());
    roadTypes->setStatusTip(tr("Which kinds of OpenStreetMap way count as streets (footways, steps, platforms, cycleways, service roads)"));
    connect(roadTypes, &QAction::triggered, m_targets.importer, &DataImporter::askRoadTypes);
    m_recentMenu = new QMenu(tr("Open &Recent"), window);
    m_recentMenu->setObjectName(QStringLiteral("recentMenu"));
    file->addActions({m_new, newSynthetic, m_open});
    file->addMenu(m_recentMenu);
    file->addActions({m_save, saveAs});
    file->addSeparator();
    file->addActions({openStreets, openCrimes, roadTypes});
    file->addSeparator();
    file->addActions({exportMap, report});
    file->addSeparator();
    file->addAction(quit);
}

void StudioActions::createEditMenu()
{
    QUndoStack *undo = m_targets.session->undoStack();
    m_editMenu = m_targets.window->menuBar()->addMenu(tr("&Edit"));
    m_undo = undo->createUndoAction(m_targets.window, tr("&Undo"));
    m_undo->setObjectName(QStringLiteral("actionUndo"));
    m_undo->setShortcut(QKeySequence::Undo);
    m_undo->setIcon(QIcon::fromTheme(QStringLiteral("edit-undo")));
    m_redo = undo->createRedoAction(m_targets.window, tr("&Redo"));
    m_redo->setObjectName(QStringLiteral("actionRedo"));
    m_redo->setShortcuts({QKeySequence(tr("Ctrl+Shift+Z")), QKeySequence::Redo});
    m_redo->setIcon(QIcon::fromTheme(QStringLiteral("edit-redo")));
    m_editMenu->addActions({m_undo, m_redo});
    m_editMenu->addSeparator();
    QAction *preferences = action(QStringLiteral("actionPreferences"), tr("&Preferences…"), QKeySequence::Preferences, "preferences-system");
    connect(preferences, &QAction::triggered, this, &StudioActions::preferencesRequested);
    m_editMenu->addAction(preferences);
}

void StudioActions::createViewMenu()
{
    MapView *map = m_targets.map;
    QMenu *view = m_targets.window->menuBar()->addMenu(tr("&View"));
    m_zoomIn = action(QStringLiteral("actionZoomIn"), tr("Zoom &In"), QKeySequence::ZoomIn, "zoom-in");
    connect(m_zoomIn, &QAction::triggered, map, &MapView::zoomIn);
    m_zoomOut = action(QStringLiteral("actionZoomOut"), tr("Zoom &Out"), QKeySequence::ZoomOut, "zoom-out");
    connect(m_zoomOut, &QAction::triggered, map, &MapView::zoomOut);
    m_zoomFull = action(QStringLiteral("actionZoomFull"), tr("Zoom to &Extent"), QKeySequence(tr("Ctrl+Shift+F")), "zoom-fit-best");
    connect(m_zoomFull, &QAction::triggered, map, &MapView::zoomToExtent);
    // Ctrl+Shift+Z is Redo's: the zone zoom takes J.
    m_zoomZone = action(QStringLiteral("actionZoomZone"), tr("Zoom to &Zone"), QKeySequence(tr("Ctrl+Shift+J")), "zoom-select");
    connect(m_zoomZone, &QAction::triggered, map, [map] { map->zoomToLayer(MapLayer::Zones); });
    QAction *zoomGrid = action(QStringLiteral("actionZoomGrid"), tr("Zoom to &Grid"), QKeySequence(tr("Ctrl+Shift+G")));
    connect(zoomGrid, &QAction::triggered, map, [map] { map->zoomToLayer(MapLayer::HeatMap); });
    view->addActions({m_zoomIn, m_zoomOut, m_zoomFull, m_zoomZone, zoomGrid});
    view->addSeparator();
    m_pan = action(QStringLiteral("actionPan"), tr("&Pan"), QKeySequence(tr("P")), "transform-move");
    map->panTool()->setAction(m_pan);
    m_pan->setChecked(true);
    connect(m_pan, &QAction::triggered, map, [map] { map->setTool(map->panTool()); });
    view->addAction(m_pan);
    view->addSeparator();
    m_panels = view->addMenu(tr("&Panels"));
    for (QDockWidget *dock : m_targets.panels)
        m_panels->addAction(dock->toggleViewAction());
}

void StudioActions::createZoneMenu()
{
    MapView *map = m_targets.map;
    StudioSession *session = m_targets.session;
    QMenu *zoneMenu = m_targets.window->menuBar()->addMenu(tr("&Zone"));
    m_draw = action(QStringLiteral("actionDrawZone"), tr("&Draw Zone"), QKeySequence(tr("Ctrl+D")), "draw-polygon");
    m_draw->setToolTip(tr("Click the vertices; double-click or Enter to finish, Esc to cancel, Backspace to remove the last vertex"));
    m_targets.drawTool->setAction(m_draw);
    connect(m_draw, &QAction::triggered, map, [this, map] { map->setTool(m_targets.drawTool); });
    m_editVertices = action(QStringLiteral("actionEditVertices"), tr("&Edit Vertices"), QKeySequence(tr("Ctrl+Shift+E")), "edit-node");
    m_editVertices->setToolTip(tr("Drag a vertex of the selected zone to move it; double-click an edge to insert one"));
    m_targets.editTool->setAction(m_editVertices);
    connect(m_editVertices, &QAction::triggered, map, [this, map] { map->setTool(m_targets.editTool); });
    m_select = action(QStringLiteral("actionSelectZone"), tr("&Select Zone"), QKeySequence(tr("S")), "edit-select");
    m_select->setToolTip(tr("Click a zone to select it (the zone the grid is built for); Delete removes it; drag to pan"));
    m_targets.selectTool->setAction(m_select);
    connect(m_select, &QAction::triggered, map, [this, map] { map->setTool(m_targets.selectTool); });
    auto *tools = new QActionGroup(m_targets.window);
    for (QAction *tool : {m_pan, m_select, m_draw, m_editVertices})
        tools->addAction(tool);
    QAction *rename = action(QStringLiteral("actionRenameZone"), tr("&Rename Zone…"), QKeySequence(tr("F2")));
    connect(rename, &QAction::triggered, this, [this, session] {
        const int row = session->project().selectedZone;
        if (row < 0 || row >= session->zoneModel()->rowCount())
            return;
        bool ok = false;
        const QString name = QInputDialog::getText(m_targets.window, tr("Rename Zone"), tr("Name:"), QLineEdit::Normal,
                                                   session->zoneModel()->entry(row).zone.name, &ok);
        if (ok)
            session->zoneEditor()->renameZone(row, name);
    });
    QAction *remove = action(QStringLiteral("actionDeleteZone"), tr("De&lete Zone"), QKeySequence(tr("Ctrl+Del")), "edit-delete");
    connect(remove, &QAction::triggered, session, [session] { session->zoneEditor()->deleteZone(session->project().selectedZone); });
    QAction *importZones = action(QStringLiteral("actionImportZone"), tr("&Import Zones…"), QKeySequence(tr("Ctrl+Shift+I")));
    importZones->setToolTip(tr("Add zones from a polygon layer (police beats, districts), named by an attribute"));
    connect(importZones, &QAction::triggered, m_targets.importer, &DataImporter::askZones);
    zoneMenu->addActions({m_select, m_draw, m_editVertices, importZones});
    zoneMenu->addSeparator();
    zoneMenu->addActions({rename, remove, m_zoomZone});
}

void StudioActions::createGridMenu()
{
    QMainWindow *window = m_targets.window;
    QMenu *grid = window->menuBar()->addMenu(tr("&Grid"));
    m_build = action(QStringLiteral("actionBuildGrid"), tr("&Build Grid"), QKeySequence(tr("Ctrl+B")), "system-run");
    connect(m_build, &QAction::triggered, this, &StudioActions::buildRequested);
    m_cancel = action(QStringLiteral("actionCancelBuild"), tr("&Cancel Build"), QKeySequence(tr("Ctrl+.")), "process-stop");
    m_cancel->setEnabled(false);
    connect(m_cancel, &QAction::triggered, m_targets.session, &StudioSession::cancelBuild);
    QAction *exportGrid = action(QStringLiteral("actionExportGrid"), tr("E&xport Grid…"), QKeySequence(tr("Ctrl+Shift+X")));
    connect(exportGrid, &QAction::triggered, this, [this, window] {
        const QString path = QFileDialog::getSaveFileName(window, tr("Export Grid"), QString(),
                                                          tr("GeoPackage (*.gpkg);;Cell table (*.jsonl);;Statistics CSV (*.csv);;Statistics JSON (*.json)"));
        if (!path.isEmpty())
            m_targets.session->exportGrid(path);
    });
    grid->addActions({m_build, m_cancel});
    grid->addSeparator();
    grid->addAction(exportGrid);
}

void StudioActions::createHelpMenu()
{
    QMainWindow *window = m_targets.window;
    QMenu *help = window->menuBar()->addMenu(tr("&Help"));
    QAction *about = action(QStringLiteral("actionAbout"), tr("&About PatrolStudio"), QKeySequence());
    connect(about, &QAction::triggered, this, [window] {
        QMessageBox::about(window, tr("About PatrolStudio"),
                           tr("<b>PatrolStudio %1</b><p>Plans police patrol routes with cooperative multi-agent "
                              "reinforcement learning (after Palma-Borda et al., “Cooperative Patrol Routing”).</p>")
                               .arg(QStringLiteral(PATROL_VERSION)));
    });
    QAction *guide = action(QStringLiteral("actionUserGuide"), tr("&User Guide"), QKeySequence::HelpContents);
    connect(guide, &QAction::triggered, this, [this, window] {
        // One window, made on first use and raised after; it reads the guide installed beside the program.
        if (!m_help)
            m_help = new HelpWindow(window);
        m_help->show();
        m_help->raise();
        m_help->activateWindow();
    });
    help->addAction(guide);
    QAction *teaching = m_targets.teaching->toggleViewAction();
    teaching->setObjectName(QStringLiteral("actionTeachingMode"));
    teaching->setText(tr("&Teaching Mode"));
    teaching->setShortcut(QKeySequence(Qt::Key_F1 | Qt::ShiftModifier));
    help->addAction(teaching);
    help->addSeparator();
    help->addAction(about);
}

void StudioActions::createToolBar()
{
    QToolBar *toolbar = m_targets.window->addToolBar(tr("Main"));
    toolbar->setObjectName(QStringLiteral("MainToolBar"));
    toolbar->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    toolbar->addActions({m_new, m_open, m_save});
    toolbar->addSeparator();
    toolbar->addActions({m_undo, m_redo});
    toolbar->addSeparator();
    toolbar->addActions({m_pan, m_select, m_draw, m_editVertices, m_zoomIn, m_zoomOut, m_zoomFull, m_zoomZone});
    toolbar->addSeparator();
    toolbar->addActions({m_build, m_cancel});
}

void StudioActions::updateRecentMenu()
{
    m_recentMenu->clear();
    const QStringList recent = m_targets.session->recentProjects();
    for (int i = 0; i < recent.size(); ++i) {
        QAction *a = m_recentMenu->addAction(tr("&%1 %2").arg(i + 1).arg(QDir::toNativeSeparators(recent[i])));
        const QString path = recent[i];
        connect(a, &QAction::triggered, m_targets.session, [session = m_targets.session, path] { session->openProject(path); });
    }
    m_recentMenu->setEnabled(!recent.isEmpty());
}

} // namespace patrol::studio
