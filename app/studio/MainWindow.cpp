#include "MainWindow.h"

#include "CsvImportDialog.h"
#include "LayersDock.h"
#include "OpenLayerDialog.h"
#include "MapView.h"
#include "PanZoomTool.h"
#include "PatrolError.h"
#include "ScenarioDock.h"
#include "CrimeFilterPanel.h"
#include "StatisticsDock.h"
#include "AddZoneCommand.h"
#include "RemoveZoneCommand.h"
#include "ReplaceZoneCommand.h"
#include "VertexEditTool.h"
#include "ZoneSelectTool.h"
#include "EvaluationDock.h"
#include "PreferencesDialog.h"
#include "ReplayDock.h"
#include "RunsDock.h"
#include "SyntheticCityDialog.h"
#include "synth/SyntheticCity.h"
#include "StudyDock.h"
#include "TeachingDock.h"
#include "TrainingDock.h"
#include "TrainingTask.h"
#include "ZoneImportDialog.h"
#include "grid/ZoneCatalog.h"
#include "ZoneDrawTool.h"
#include "ZoneListModel.h"
#include "grid/GridExport.h"
#include "grid/PointTransformer.h"

#include <QFutureWatcher>
#include <QJsonArray>
#include <QJsonObject>

#include <cmath>
#include <QSaveFile>
#include <QtConcurrent/QtConcurrentRun>

#include <QActionGroup>
#include <QComboBox>
#include <QInputDialog>
#include <QUndoStack>
#include <QUndoView>

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QImage>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QPainter>
#include <QProgressBar>
#include <QSettings>
#include <QStandardPaths>
#include <QStatusBar>
#include <QSvgGenerator>
#include <QTimer>
#include <QToolBar>
#include <QToolButton>

namespace patrol::studio {

namespace {

bool isCsvFile(const QString &path)
{
    const QString suffix = QFileInfo(path).suffix().toLower();
    return suffix == QLatin1String("csv") || suffix == QLatin1String("tsv");
}

} // namespace

MainWindow::MainWindow(StudioOptions options, QWidget *parent)
    : QMainWindow(parent), m_options(std::move(options))
{
    setObjectName(QStringLiteral("MainWindow"));
    m_map = new MapView(this);
    m_map->setObjectName(QStringLiteral("MapView"));
    m_map->setBackgroundRendering(m_options.backgroundRendering);
    setCentralWidget(m_map);
    m_task = new GridBuildTask(m_options.builder, this);
    m_task->setPreviewFunction(m_options.previewer);
    m_zones = new ZoneListModel(this);
    m_undo = new QUndoStack(this);
    m_drawTool = new ZoneDrawTool(m_map);
    m_editTool = new VertexEditTool(m_map);
    m_selectTool = new ZoneSelectTool(m_map);

    m_layers = new LayersDock(this);
    m_scenario = new ScenarioDock(this);
    m_statistics = new StatisticsDock(this);
    addDockWidget(Qt::LeftDockWidgetArea, m_layers);
    addDockWidget(Qt::LeftDockWidgetArea, m_scenario);
    addDockWidget(Qt::RightDockWidgetArea, m_statistics);
    // Training and evaluation share the right side with Statistics, as tabs.
    m_training = new TrainingDock(this);
    m_training->setShowDialogs(m_options.showDialogs);
    m_evaluation = new EvaluationDock(this);
    m_evaluation->setShowDialogs(m_options.showDialogs);
    addDockWidget(Qt::RightDockWidgetArea, m_training);
    addDockWidget(Qt::RightDockWidgetArea, m_evaluation);
    m_study = new StudyDock(this);
    addDockWidget(Qt::RightDockWidgetArea, m_study);
    tabifyDockWidget(m_statistics, m_training);
    tabifyDockWidget(m_training, m_evaluation);
    tabifyDockWidget(m_evaluation, m_study);
    // The route replay: its patrols move over the map; a tab beside the others.
    m_replayDock = new ReplayDock(this);
    m_replayDock->setShowDialogs(m_options.showDialogs);
    m_replayDock->setMapView(m_map);
    addDockWidget(Qt::RightDockWidgetArea, m_replayDock);
    tabifyDockWidget(m_study, m_replayDock);
    connect(m_replayDock, &ReplayDock::episodeFailed, this, &MainWindow::reportError);
    // The project's runs (reopen, resume, duplicate, delete), with the other training docks.
    m_runs = new RunsDock(m_training, this);
    m_runs->setShowDialogs(m_options.showDialogs);
    addDockWidget(Qt::RightDockWidgetArea, m_runs);
    tabifyDockWidget(m_study, m_runs);
    connect(m_runs, &RunsDock::errorReported, this, &MainWindow::reportError);
    connect(m_runs, &RunsDock::runDeleted, this, [this](const QString &runDir) {
        const QString deleted = QFileInfo(runDir).absoluteFilePath();
        m_project.runs.removeIf([&](const QString &run) { return QFileInfo(run).absoluteFilePath() == deleted; });
        m_study->setTrainedRuns(m_project.runs);
        markModified();
    });
    connect(m_study, &StudyDock::studyFailed, this, &MainWindow::reportError);
    m_statistics->raise();
    connect(m_training, &TrainingDock::errorReported, this, &MainWindow::reportError);
    connect(m_evaluation, &EvaluationDock::evaluationFailed, this, &MainWindow::reportError);
    connect(m_training, &TrainingDock::runStarted, this, [this](const QString &runDir) {
        // The project refers to its runs; the Evaluation dock can evaluate the newest one.
        if (m_project.runs.contains(runDir))
            return; // a resumed run
        m_project.runs << runDir;
        m_study->setTrainedRuns(m_project.runs);
        markModified();
    });
    // After the project took the new run: the Replay dock offers it.
    connect(m_training, &TrainingDock::runStarted, this, [this] { m_replayDock->setRuns(m_project.runs); });
    m_layers->setMapStyle(m_map->mapStyle());
    m_scenario->zoneBox()->setModel(m_zones);
    auto *history = new QDockWidget(tr("History"), this);
    history->setObjectName(QStringLiteral("HistoryDock"));
    auto *undoView = new QUndoView(m_undo, history);
    undoView->setEmptyLabel(tr("<opened project>"));
    history->setWidget(undoView);
    addDockWidget(Qt::RightDockWidgetArea, history);
    history->hide();
    m_history = history;

    // Teaching mode: the guided class walkthrough, beside the Layers dock (Help › Teaching Mode).
    m_teaching = new TeachingDock(this);
    addDockWidget(Qt::LeftDockWidgetArea, m_teaching);
    tabifyDockWidget(m_layers, m_teaching);
    m_teaching->setVisible(m_options.teaching);

    // The report: written on a worker thread by ReportTask.
    m_reportTask = new ReportTask(this);
    connect(m_reportTask, &ReportTask::finished, this, [this](const QString &pdf, const QString &html) {
        statusBar()->showMessage(tr("Report written: %1 and %2").arg(QDir::toNativeSeparators(pdf), QDir::toNativeSeparators(html)), 8000);
        Q_EMIT reportWritten(pdf, html);
    });
    connect(m_reportTask, &ReportTask::failed, this, &MainWindow::reportError);

    createActions();
    createStatusBar();

    connect(m_layers, &LayersDock::mapStyleChanged, this, [this](const MapStyle &style) {
        m_map->setMapStyle(style);
        m_project.style = style;
        markModified();
    });
    connect(m_scenario, &ScenarioDock::parametersChanged, this, [this] {
        m_project.scenario = m_scenario->parameters();
        markModified();
    });
    connect(m_scenario->filterPanel(), &CrimeFilterPanel::filterChanged, this, &MainWindow::applyCrimeFilter);
    connect(m_scenario, &ScenarioDock::selectedZoneChanged, this, &MainWindow::selectZone);
    connect(m_zones, &ZoneListModel::zonesChanged, this, &MainWindow::onZonesChanged);
    connect(m_drawTool, &ZoneDrawTool::polygonFinished, this, &MainWindow::addDrawnZone);
    connect(m_drawTool, &ZoneDrawTool::vertexRejected, this, &MainWindow::showWarning);
    connect(m_editTool, &VertexEditTool::editRejected, this, &MainWindow::showWarning);
    connect(m_selectTool, &ZoneSelectTool::zoneClicked, this, &MainWindow::selectZone);
    connect(m_selectTool, &ZoneSelectTool::deleteRequested, this, &MainWindow::deleteZone);
    connect(m_editTool, &VertexEditTool::vertexMoved, this, [this](int zone, int vertex, const std::vector<QPointF> &ring) {
        editZoneRing(zone, ring, tr("Move vertex %1").arg(vertex + 1));
    });
    connect(m_editTool, &VertexEditTool::vertexInserted, this, [this](int zone, int vertex, const std::vector<QPointF> &ring) {
        editZoneRing(zone, ring, tr("Insert vertex %1").arg(vertex + 1));
    });
    connect(m_scenario, &ScenarioDock::buildRequested, this, &MainWindow::buildGrid);
    connect(m_map, &MapView::cursorMoved, this, &MainWindow::showCursor);
    connect(m_map, &MapView::cursorLeft, this, [this] { m_cursorLabel->clear(); });
    connect(m_map, &MapView::viewportChanged, this, &MainWindow::updateScale);
    connect(m_map, &MapView::filesDropped, this, &MainWindow::openDroppedFiles);

    connect(m_task, &GridBuildTask::started, this, [this] { setBusy(true); });
    connect(m_task, &GridBuildTask::progressChanged, this, [this](double p) { m_progress->setValue(qRound(p)); });
    connect(m_task, &GridBuildTask::finished, this, [this](std::shared_ptr<const GridBuildResult> result) {
        setBusy(false);
        showResult(std::move(result));
    });
    connect(m_task, &GridBuildTask::failed, this, [this](const QString &message) {
        setBusy(false);
        reportError(message);
    });
    connect(m_task, &GridBuildTask::canceled, this, [this] {
        setBusy(false);
        statusBar()->showMessage(tr("Grid build cancelled"), 5000);
    });

    if (m_options.restoreWindowState) {
        QSettings settings;
        restoreGeometry(settings.value(QStringLiteral("mainWindow/geometry")).toByteArray());
        restoreState(settings.value(QStringLiteral("mainWindow/state")).toByteArray());
    }
    if (m_options.teaching) { // asked for on the command line: shown whatever the saved state says
        m_teaching->show();
        m_teaching->raise();
    }
    if (!m_options.screenshotPath.isEmpty()) {
        connect(this, &MainWindow::gridShown, this, [this] {
            // Let the layout settle and the map paint once, then save the window and quit.
            QTimer::singleShot(300, this, &MainWindow::saveScreenshotWhenRendered);
        });
        connect(this, &MainWindow::errorReported, this, [] { QTimer::singleShot(0, [] { QCoreApplication::exit(1); }); });
    }
    m_autosaveTimer = new QTimer(this);
    // Tests set their own interval; otherwise the one of the preferences.
    m_autosaveTimer->setInterval(m_options.autosaveIntervalMs > 0 ? m_options.autosaveIntervalMs
                                                                   : PreferencesDialog::savedAutosaveMinutes() * 60 * 1000);
    connect(m_autosaveTimer, &QTimer::timeout, this, &MainWindow::autosave);
    m_autosaveTimer->start();
    updateRecentMenu();
    updateTitle();
    if (!m_options.projectPath.isEmpty())
        openProject(m_options.projectPath);
}

MainWindow::~MainWindow() = default;

void MainWindow::createActions()
{
    const auto action = [this](const QString &name, const QString &text, const QKeySequence &shortcut, const char *icon = nullptr) {
        auto *a = new QAction(text, this);
        a->setObjectName(name);
        if (!shortcut.isEmpty())
            a->setShortcut(shortcut);
        if (icon)
            a->setIcon(QIcon::fromTheme(QLatin1String(icon)));
        return a;
    };

    QMenu *file = menuBar()->addMenu(tr("&File"));
    QAction *newAction = action(QStringLiteral("actionNewProject"), tr("&New Project"), QKeySequence::New, "document-new");
    newAction->setToolTip(tr("Start an empty project: then open streets and crimes, draw a zone and build the grid"));
    connect(newAction, &QAction::triggered, this, &MainWindow::newProject);
    QAction *newSynthetic = action(QStringLiteral("actionNewSyntheticCity"), tr("New S&ynthetic City…"), QKeySequence());
    newSynthetic->setToolTip(tr("Generate a seeded street grid with hotspot crimes (for a class, no data files needed) and build its grid"));
    connect(newSynthetic, &QAction::triggered, this, [this] {
        SyntheticCityDialog dialog(this);
        if (!m_projectPath.isEmpty())
            dialog.setFolder(QFileInfo(m_projectPath).absolutePath());
        if (dialog.exec() == QDialog::Accepted)
            newSyntheticCity(dialog.config(), dialog.folder(), dialog.cityName());
    });
    QAction *open = action(QStringLiteral("actionOpenProject"), tr("&Open Project…"), QKeySequence::Open, "document-open");
    connect(open, &QAction::triggered, this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("Open Project"), QFileInfo(m_projectPath).absolutePath(),
                                                          tr("PatrolStudio projects (*.patrolproj)"));
        if (!path.isEmpty())
            openProject(path);
    });
    QAction *save = action(QStringLiteral("actionSaveProject"), tr("&Save Project"), QKeySequence::Save, "document-save");
    connect(save, &QAction::triggered, this, [this] {
        if (m_projectPath.isEmpty()) {
            const QString path = QFileDialog::getSaveFileName(this, tr("Save Project"), QString(), tr("PatrolStudio projects (*.patrolproj)"));
            if (!path.isEmpty())
                saveProject(path);
        } else {
            saveProject(m_projectPath);
        }
    });
    QAction *saveAs = action(QStringLiteral("actionSaveProjectAs"), tr("Save Project &As…"), QKeySequence::SaveAs, "document-save-as");
    connect(saveAs, &QAction::triggered, this, [this] {
        const QString path = QFileDialog::getSaveFileName(this, tr("Save Project As"), m_projectPath, tr("PatrolStudio projects (*.patrolproj)"));
        if (!path.isEmpty())
            saveProject(path);
    });
    QAction *exportMapAction = action(QStringLiteral("actionExportMap"), tr("&Export Map…"), QKeySequence(tr("Ctrl+E")), "document-export");
    connect(exportMapAction, &QAction::triggered, this, [this] {
        const QString path = QFileDialog::getSaveFileName(this, tr("Export Map"), QString(), tr("PNG image (*.png);;SVG drawing (*.svg)"));
        if (!path.isEmpty())
            exportMap(path);
    });
    QAction *reportAction = action(QStringLiteral("actionReport"), tr("&Report…"), QKeySequence(tr("Ctrl+Shift+P")), "document-print");
    reportAction->setToolTip(tr("Write the report for a commander or a class: a PDF and an HTML version beside it"));
    connect(reportAction, &QAction::triggered, this, [this] {
        const QString path = QFileDialog::getSaveFileName(this, tr("Report"), QFileInfo(m_projectPath).absoluteDir().filePath(tr("report.pdf")),
                                                          tr("PDF and HTML report (*.pdf)"));
        if (!path.isEmpty())
            writeReport(path);
    });
    QAction *quit = action(QStringLiteral("actionQuit"), tr("&Quit"), QKeySequence::Quit, "application-exit");
    connect(quit, &QAction::triggered, this, &QWidget::close);
    QAction *openStreetsAction = action(QStringLiteral("actionOpenStreets"), tr("Open S&treets…"), QKeySequence(tr("Ctrl+Alt+S")));
    connect(openStreetsAction, &QAction::triggered, this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("Open Streets"), QFileInfo(m_projectPath).absolutePath(),
                                                          tr("Vector files (*.shp *.gpkg *.geojson *.json *.osm *.osm.bz2 *.pbf *.fgb *.kml *.gml);;All files (*)"));
        if (!path.isEmpty())
            openStreets(path);
    });
    QAction *openCrimesAction = action(QStringLiteral("actionOpenCrimes"), tr("Open &Crimes…"), QKeySequence(tr("Ctrl+Alt+C")));
    connect(openCrimesAction, &QAction::triggered, this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("Open Crimes"), QFileInfo(m_projectPath).absolutePath(),
                                                          tr("Point layers and tables (*.shp *.gpkg *.geojson *.json *.csv *.tsv *.fgb *.kml *.gml);;All files (*)"));
        if (path.isEmpty())
            return;
        if (isCsvFile(path))
            importCsvCrimes(path);
        else
            openCrimes(CrimeSource{path, {}, {}, {}, {}, {}, {}});
    });
    m_recentMenu = new QMenu(tr("Open &Recent"), this);
    m_recentMenu->setObjectName(QStringLiteral("recentMenu"));
    file->addActions({newAction, newSynthetic, open});
    file->addMenu(m_recentMenu);
    file->addActions({save, saveAs});
    file->addSeparator();
    file->addActions({openStreetsAction, openCrimesAction});
    file->addSeparator();
    file->addAction(exportMapAction);
    file->addAction(reportAction);
    file->addSeparator();
    file->addAction(quit);

    QMenu *edit = menuBar()->addMenu(tr("&Edit"));
    QAction *undo = m_undo->createUndoAction(this, tr("&Undo"));
    undo->setObjectName(QStringLiteral("actionUndo"));
    undo->setShortcut(QKeySequence::Undo);
    undo->setIcon(QIcon::fromTheme(QStringLiteral("edit-undo")));
    QAction *redo = m_undo->createRedoAction(this, tr("&Redo"));
    redo->setObjectName(QStringLiteral("actionRedo"));
    redo->setShortcuts({QKeySequence(tr("Ctrl+Shift+Z")), QKeySequence::Redo});
    redo->setIcon(QIcon::fromTheme(QStringLiteral("edit-redo")));
    edit->addActions({undo, redo});

    QMenu *view = menuBar()->addMenu(tr("&View"));
    QAction *zoomIn = action(QStringLiteral("actionZoomIn"), tr("Zoom &In"), QKeySequence::ZoomIn, "zoom-in");
    connect(zoomIn, &QAction::triggered, m_map, &MapView::zoomIn);
    QAction *zoomOut = action(QStringLiteral("actionZoomOut"), tr("Zoom &Out"), QKeySequence::ZoomOut, "zoom-out");
    connect(zoomOut, &QAction::triggered, m_map, &MapView::zoomOut);
    QAction *zoomFull = action(QStringLiteral("actionZoomFull"), tr("Zoom to &Extent"), QKeySequence(tr("Ctrl+Shift+F")), "zoom-fit-best");
    connect(zoomFull, &QAction::triggered, m_map, &MapView::zoomToExtent);
    QAction *zoomZone = action(QStringLiteral("actionZoomZone"), tr("Zoom to &Zone"), QKeySequence(tr("Ctrl+Shift+Z")), "zoom-select");
    zoomZone->setShortcut(QKeySequence(tr("Ctrl+Shift+J")));
    connect(zoomZone, &QAction::triggered, this, [this] { m_map->zoomToLayer(MapLayer::Zones); });
    QAction *zoomGrid = action(QStringLiteral("actionZoomGrid"), tr("Zoom to &Grid"), QKeySequence(tr("Ctrl+Shift+G")));
    connect(zoomGrid, &QAction::triggered, this, [this] { m_map->zoomToLayer(MapLayer::HeatMap); });
    view->addActions({zoomIn, zoomOut, zoomFull, zoomZone, zoomGrid});
    view->addSeparator();
    QAction *pan = action(QStringLiteral("actionPan"), tr("&Pan"), QKeySequence(tr("P")), "transform-move");
    m_map->panTool()->setAction(pan);
    pan->setChecked(true);
    connect(pan, &QAction::triggered, this, [this] { m_map->setTool(m_map->panTool()); });
    view->addAction(pan);
    view->addSeparator();
    QMenu *panels = view->addMenu(tr("&Panels"));
    panels->addActions({m_layers->toggleViewAction(), m_scenario->toggleViewAction(), m_statistics->toggleViewAction(),
                        m_training->toggleViewAction(), m_evaluation->toggleViewAction(), m_study->toggleViewAction()});
    panels->addAction(m_replayDock->toggleViewAction());
    panels->addAction(m_runs->toggleViewAction());

    QMenu *zoneMenu = menuBar()->addMenu(tr("&Zone"));
    QAction *draw = action(QStringLiteral("actionDrawZone"), tr("&Draw Zone"), QKeySequence(tr("Ctrl+D")), "draw-polygon");
    draw->setToolTip(tr("Click the vertices; double-click or Enter to finish, Esc to cancel, Backspace to remove the last vertex"));
    m_drawTool->setAction(draw);
    connect(draw, &QAction::triggered, this, [this] { m_map->setTool(m_drawTool); });
    QAction *editVertices = action(QStringLiteral("actionEditVertices"), tr("&Edit Vertices"), QKeySequence(tr("Ctrl+Shift+E")), "edit-node");
    editVertices->setToolTip(tr("Drag a vertex of the selected zone to move it; double-click an edge to insert one"));
    m_editTool->setAction(editVertices);
    connect(editVertices, &QAction::triggered, this, [this] { m_map->setTool(m_editTool); });
    QAction *select = action(QStringLiteral("actionSelectZone"), tr("&Select Zone"), QKeySequence(tr("S")), "edit-select");
    select->setToolTip(tr("Click a zone to select it (the zone the grid is built for); Delete removes it; drag to pan"));
    m_selectTool->setAction(select);
    connect(select, &QAction::triggered, this, [this] { m_map->setTool(m_selectTool); });
    auto *tools = new QActionGroup(this);
    tools->addAction(pan);
    tools->addAction(select);
    tools->addAction(draw);
    tools->addAction(editVertices);
    QAction *rename = action(QStringLiteral("actionRenameZone"), tr("&Rename Zone…"), QKeySequence(tr("F2")));
    connect(rename, &QAction::triggered, this, [this] {
        const int row = m_project.selectedZone;
        if (row < 0 || row >= m_zones->rowCount())
            return;
        bool ok = false;
        const QString name = QInputDialog::getText(this, tr("Rename Zone"), tr("Name:"), QLineEdit::Normal, m_zones->entry(row).zone.name, &ok);
        if (ok)
            renameZone(row, name);
    });
    QAction *remove = action(QStringLiteral("actionDeleteZone"), tr("De&lete Zone"), QKeySequence(tr("Ctrl+Del")), "edit-delete");
    connect(remove, &QAction::triggered, this, [this] { deleteZone(m_project.selectedZone); });
    QAction *importZoneAction = action(QStringLiteral("actionImportZone"), tr("&Import Zones…"), QKeySequence(tr("Ctrl+Shift+I")));
    importZoneAction->setToolTip(tr("Add zones from a polygon layer (police beats, districts), named by an attribute"));
    connect(importZoneAction, &QAction::triggered, this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("Import Zone"), QFileInfo(m_projectPath).absolutePath(),
                                                          tr("Polygon layers (*.geojson *.json *.gpkg *.shp *.fgb *.kml);;All files (*)"));
        if (path.isEmpty())
            return;
        const std::optional<QString> layer = chooseLayer(path, VectorLayerInfo::Kind::Polygon, tr("zones"));
        if (!layer)
            return;
        ZoneCatalog catalog;
        try {
            catalog = ZoneCatalog::read(path, *layer);
        } catch (const PatrolError &e) {
            reportError(e.message());
            return;
        }
        if (catalog.features.size() == 1) {
            importZone(path, {}, {}, catalog.layer);
            return;
        }
        ZoneImportDialog dialog(std::move(catalog), this);
        if (dialog.exec() == QDialog::Accepted)
            importZones(path, dialog.nameField(), dialog.selectedValues(), *layer);
    });
    zoneMenu->addActions({select, draw, editVertices, importZoneAction});
    zoneMenu->addSeparator();
    zoneMenu->addActions({rename, remove, zoomZone});
    panels->addAction(m_history->toggleViewAction());

    QMenu *grid = menuBar()->addMenu(tr("&Grid"));
    m_buildAction = action(QStringLiteral("actionBuildGrid"), tr("&Build Grid"), QKeySequence(tr("Ctrl+B")), "system-run");
    connect(m_buildAction, &QAction::triggered, this, &MainWindow::buildGrid);
    m_cancelAction = action(QStringLiteral("actionCancelBuild"), tr("&Cancel Build"), QKeySequence(tr("Ctrl+.")), "process-stop");
    m_cancelAction->setEnabled(false);
    connect(m_cancelAction, &QAction::triggered, this, &MainWindow::cancelBuild);
    QAction *exportGridAction = action(QStringLiteral("actionExportGrid"), tr("E&xport Grid…"), QKeySequence(tr("Ctrl+Shift+X")));
    connect(exportGridAction, &QAction::triggered, this, [this] {
        const QString path = QFileDialog::getSaveFileName(this, tr("Export Grid"), QString(),
                                                          tr("GeoPackage (*.gpkg);;Cell table (*.jsonl);;Statistics CSV (*.csv);;Statistics JSON (*.json)"));
        if (!path.isEmpty())
            exportGrid(path);
    });
    grid->addActions({m_buildAction, m_cancelAction});
    grid->addSeparator();
    grid->addAction(exportGridAction);

    QAction *preferences = action(QStringLiteral("actionPreferences"), tr("&Preferences…"), QKeySequence::Preferences, "preferences-system");
    connect(preferences, &QAction::triggered, this, &MainWindow::showPreferences);
    edit->addSeparator();
    edit->addAction(preferences);

    QMenu *help = menuBar()->addMenu(tr("&Help"));
    QAction *about = action(QStringLiteral("actionAbout"), tr("&About PatrolStudio"), QKeySequence());
    connect(about, &QAction::triggered, this, [this] {
        QMessageBox::about(this, tr("About PatrolStudio"),
                           tr("<b>PatrolStudio %1</b><p>Plans police patrol routes with cooperative multi-agent "
                              "reinforcement learning (after Palma-Borda et al., “Cooperative Patrol Routing”).</p>")
                               .arg(QStringLiteral(PATROL_VERSION)));
    });
    QAction *teaching = m_teaching->toggleViewAction();
    teaching->setObjectName(QStringLiteral("actionTeachingMode"));
    teaching->setText(tr("&Teaching Mode"));
    teaching->setShortcut(QKeySequence(Qt::Key_F1 | Qt::ShiftModifier));
    help->addAction(teaching);
    help->addSeparator();
    help->addAction(about);

    QToolBar *toolbar = addToolBar(tr("Main"));
    toolbar->setObjectName(QStringLiteral("MainToolBar"));
    toolbar->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    toolbar->addActions({newAction, open, save});
    toolbar->addSeparator();
    toolbar->addActions({undo, redo});
    toolbar->addSeparator();
    toolbar->addActions({pan, select, draw, editVertices, zoomIn, zoomOut, zoomFull, zoomZone});
    toolbar->addSeparator();
    toolbar->addActions({m_buildAction, m_cancelAction});
}

void MainWindow::createStatusBar()
{
    m_statsLabel = new QLabel(this);
    m_statsLabel->setObjectName(QStringLiteral("statisticsLabel"));
    statusBar()->addWidget(m_statsLabel, 1);
    m_cursorLabel = new QLabel(this);
    m_cursorLabel->setObjectName(QStringLiteral("cursorLabel"));
    m_cursorLabel->setMinimumWidth(m_cursorLabel->fontMetrics().horizontalAdvance(QStringLiteral("E 000000.0  N 0000000.0 m  ·  000.000000°W 00.000000°N")));
    statusBar()->addPermanentWidget(m_cursorLabel);
    m_scaleLabel = new QLabel(this);
    m_scaleLabel->setObjectName(QStringLiteral("scaleLabel"));
    statusBar()->addPermanentWidget(m_scaleLabel);
    m_progress = new QProgressBar(this);
    m_progress->setRange(0, 100);
    m_progress->setMaximumWidth(160);
    m_progress->hide();
    statusBar()->addPermanentWidget(m_progress);
    m_cancel = new QToolButton(this);
    m_cancel->setDefaultAction(m_cancelAction);
    m_cancel->setToolButtonStyle(Qt::ToolButtonTextOnly);
    m_cancel->hide();
    statusBar()->addPermanentWidget(m_cancel);
}

bool MainWindow::openProject(const QString &path)
{
    StudioProject project;
    try {
        project = StudioProject::load(path);
    } catch (const PatrolError &e) {
        reportError(e.message());
        return false;
    }
    // An autosave newer than the file means the studio did not close normally: offer it.
    const QString side = path + QStringLiteral(".autosave");
    bool recovered = false;
    if (QFileInfo::exists(side) && QFileInfo(side).lastModified() >= QFileInfo(path).lastModified()) {
        bool recover = m_options.recovery == StudioOptions::Recovery::Always;
        if (m_options.recovery == StudioOptions::Recovery::Ask)
            recover = QMessageBox::question(this, tr("Recover Project"),
                                            tr("PatrolStudio did not close normally while “%1” had unsaved changes.\n"
                                               "Recover them from the autosave of %2?")
                                                .arg(QFileInfo(path).fileName(), QLocale().toString(QFileInfo(side).lastModified(), QLocale::ShortFormat)))
                      == QMessageBox::Yes;
        if (recover) {
            try {
                project = StudioProject::load(side);
                recovered = true;
            } catch (const PatrolError &e) {
                reportError(e.message());
            }
        }
        if (!recovered)
            QFile::remove(side);
        Q_EMIT recoveryOffered(side, recovered);
    }
    installProject(std::move(project), QFileInfo(path).absoluteFilePath(), recovered);
    addRecentProject(m_projectPath);
    return true;
}

void MainWindow::installProject(StudioProject project, const QString &path, bool modified)
{
    m_task->cancel();
    m_loading = true;
    m_project = std::move(project);
    m_projectPath = path;
    m_result.reset();
    m_toLonLat.reset();
    m_map->setResult(nullptr);
    m_scenario->filterPanel()->setCrimes({});
    m_undo->clear();
    {
        std::vector<ZoneEntry> entries;
        for (ProjectZone z : m_project.zones) {
            if (z.name.isEmpty())
                z.name = tr("Zone %1").arg(entries.size() + 1);
            entries.push_back({z, {}});
        }
        const int selected = m_project.selectedZone;
        m_zones->setEntries(std::move(entries));
        m_project.selectedZone = selected;
    }
    m_statistics->clear();
    m_statsLabel->clear();
    syncProjectToDocks();
    m_loading = false;
    m_modified = modified;
    locateMissingFiles();
    updateTitle();
    m_training->setRunsFolder(runsFolder());
    m_training->setCells(nullptr);
    m_evaluation->setCells(nullptr);
    m_study->setCells(nullptr);
    m_replayDock->setResult(nullptr);
    m_replayDock->setRuns(m_project.runs);
    m_runs->setRuns(m_project.runs);
    m_study->setTrainedRuns(m_project.runs);
    Q_EMIT projectOpened();
    refreshGrid();
}

QString MainWindow::runsFolder() const
{
    // Next to the project file ("city.patrolproj" -> "city-runs/"); an unsaved project trains into
    // the application's data folder.
    if (m_projectPath.isEmpty())
        return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + QStringLiteral("/runs");
    const QFileInfo info(m_projectPath);
    return info.absolutePath() + QLatin1Char('/') + info.completeBaseName() + QStringLiteral("-runs");
}

bool MainWindow::newProject()
{
    if (!maybeSaveChanges())
        return false;
    QFile::remove(autosavePath()); // the changes were saved or discarded on purpose
    installProject(StudioProject(), QString(), false);
    statusBar()->showMessage(tr("New project: open streets and crimes (File menu), draw a zone, then build the grid"), 10000);
    return true;
}

bool MainWindow::newProjectFrom(StudioProject project)
{
    if (!maybeSaveChanges())
        return false;
    QFile::remove(autosavePath());
    installProject(std::move(project), QString(), true);
    return true;
}

bool MainWindow::newSyntheticCity(const SyntheticCityConfig &config, const QString &folder, const QString &name)
{
    if (!maybeSaveChanges())
        return false;
    try {
        config.validate();
    } catch (const PatrolError &e) {
        reportError(e.message());
        return false;
    }
    if (name.isEmpty() || name.contains(QLatin1Char('/')) || name.contains(QLatin1Char('\\'))) {
        reportError(tr("New synthetic city: the name “%1” cannot be a file name").arg(name));
        return false;
    }
    if (!QDir().mkpath(folder)) {
        reportError(tr("New synthetic city: the folder %1 cannot be created").arg(QDir::toNativeSeparators(folder)));
        return false;
    }
    const QString gpkg = QDir(folder).absoluteFilePath(name + QStringLiteral(".gpkg"));
    const QString projectPath = QDir(folder).absoluteFilePath(name + QStringLiteral(".patrolproj"));
    if (m_options.showDialogs && (QFileInfo::exists(gpkg) || QFileInfo::exists(projectPath))
        && QMessageBox::question(this, tr("New Synthetic City"), tr("%1 already holds “%2”. Replace it?").arg(QDir::toNativeSeparators(folder), name),
                                 QMessageBox::Yes | QMessageBox::No, QMessageBox::No)
               != QMessageBox::Yes)
        return false;
    statusBar()->showMessage(tr("Generating the synthetic city…"));
    // Generated on a worker thread into a temporary file renamed over the target (SyntheticCity).
    auto *watcher = new QFutureWatcher<QString>(this);
    connect(watcher, &QFutureWatcher<QString>::finished, this, [this, watcher, config, gpkg, projectPath, name] {
        watcher->deleteLater();
        if (const QString error = watcher->result(); !error.isEmpty()) {
            statusBar()->clearMessage();
            reportError(error);
            return;
        }
        StudioProject project;
        project.name = name;
        project.streets.path = gpkg;
        project.streets.layer = QStringLiteral("streets");
        project.crimes.path = gpkg;
        project.crimes.layer = QStringLiteral("crimes");
        project.crimes.typeField = QStringLiteral("type");
        project.crimes.dateField = QStringLiteral("date");
        ProjectZone zone;
        zone.name = config.zoneName;
        zone.source.path = gpkg;
        zone.source.layer = QStringLiteral("zone");
        project.zones.push_back(zone);
        try {
            project.save(projectPath);
        } catch (const PatrolError &e) {
            reportError(e.message());
            return;
        }
        if (openProject(projectPath)) // builds the grid
            Q_EMIT syntheticCityCreated(projectPath);
    });
    watcher->setFuture(QtConcurrent::run([config, gpkg]() -> QString {
        try {
            SyntheticCity::generate(config, gpkg);
            return {};
        } catch (const PatrolError &e) {
            return e.message();
        }
    }));
    return true;
}

bool MainWindow::maybeSaveChanges()
{
    if (!m_modified || !m_options.showDialogs)
        return true;
    const auto answer = QMessageBox::question(this, tr("PatrolStudio"), tr("Save the changes to the project first?"),
                                              QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
    if (answer == QMessageBox::Cancel)
        return false;
    if (answer == QMessageBox::Discard)
        return true;
    QString path = m_projectPath;
    if (path.isEmpty())
        path = QFileDialog::getSaveFileName(this, tr("Save Project"), QString(), tr("PatrolStudio projects (*.patrolproj)"));
    return !path.isEmpty() && saveProject(path);
}

bool MainWindow::saveProject(const QString &path)
{
    try {
        m_project.save(path);
    } catch (const PatrolError &e) {
        reportError(e.message());
        return false;
    }
    const QString previousSide = autosavePath();
    m_projectPath = QFileInfo(path).absoluteFilePath();
    m_training->setRunsFolder(runsFolder());
    m_modified = false;
    QFile::remove(previousSide);
    QFile::remove(autosavePath());
    addRecentProject(m_projectPath);
    updateTitle();
    statusBar()->showMessage(tr("Saved %1").arg(QDir::toNativeSeparators(path)), 5000);
    return true;
}

bool MainWindow::exportMap(const QString &path)
{
    const MapViewport viewport = m_map->viewport();
    if (path.endsWith(QLatin1String(".svg"), Qt::CaseInsensitive)) {
        QSvgGenerator svg;
        svg.setFileName(path);
        svg.setSize(viewport.size());
        svg.setViewBox(QRect(QPoint(0, 0), viewport.size()));
        svg.setTitle(m_project.name);
        svg.setDescription(tr("PatrolStudio map"));
        QPainter painter;
        if (!painter.begin(&svg)) {
            reportError(tr("map export %1: the file cannot be written").arg(path));
            return false;
        }
        m_map->renderer().render(painter, viewport);
        painter.end();
    } else {
        const double scale = 2.0; // print-friendly resolution
        QImage image(viewport.size() * scale, QImage::Format_ARGB32_Premultiplied);
        image.setDevicePixelRatio(scale);
        {
            QPainter painter(&image);
            m_map->renderer().render(painter, viewport);
        }
        if (!image.save(path)) {
            reportError(tr("map export %1: the file cannot be written (use .png or .svg)").arg(path));
            return false;
        }
    }
    statusBar()->showMessage(tr("Exported %1").arg(QDir::toNativeSeparators(path)), 5000);
    return true;
}

void MainWindow::buildGrid()
{
    if (m_project.zones.empty()) {
        reportError(tr("Build grid: the project has no zone; draw or import one first"));
        return;
    }
    m_project.scenario = m_scenario->parameters();
    statusBar()->showMessage(tr("Building the grid…"));
    m_buildZone = m_project.selectedZone;
    m_task->start(m_project.gridRequest(m_buildZone));
}

void MainWindow::cancelBuild()
{
    m_task->cancel();
}

void MainWindow::showResult(std::shared_ptr<const GridBuildResult> result)
{
    const bool first = !m_result;
    m_result = std::move(result);
    try {
        m_toLonLat = m_result->epsg > 0 ? std::make_unique<PointTransformer>(m_result->epsg, 4326) : nullptr;
    } catch (const PatrolError &) {
        m_toLonLat.reset();
    }
    m_map->setResult(m_result);
    // A zone read from a file gets its outline (in the working CRS) from the build.
    if (m_buildZone >= 0 && m_buildZone < m_zones->rowCount() && m_zones->entry(m_buildZone).ring.empty() && !m_result->zone.rings.empty()) {
        ZoneEntry entry = m_zones->entry(m_buildZone);
        entry.ring = m_result->zone.rings[0];
        const bool wasLoading = std::exchange(m_loading, true); // not an edit: the project is unchanged
        m_zones->replaceEntry(m_buildZone, entry);
        m_loading = wasLoading;
    } else {
        const bool wasLoading = std::exchange(m_loading, true);
        onZonesChanged();
        m_loading = wasLoading;
    }
    if (first) {
        if (m_project.zones.empty())
            m_map->zoomToExtent();
        else
            m_map->zoomToLayer(MapLayer::Zones);
    }
    m_scenario->filterPanel()->setCrimes(m_result->crimes);
    statusBar()->clearMessage();
    // The docks share the result's cell table (aliasing: it lives as long as the result).
    const std::shared_ptr<const CellTable> cells = m_result->cells.size() > 0 ? std::shared_ptr<const CellTable>(m_result, &m_result->cells) : nullptr;
    m_training->setCells(cells);
    m_evaluation->setCells(cells);
    m_study->setCells(cells);
    m_replayDock->setResult(m_result);
    if (m_result->cells.size() == 0) {
        // A preview of the data: no grid statistics yet.
        m_statistics->clear();
        m_statsLabel->setText(tr("%n street(s), %1 crimes — draw a zone (Ctrl+D), then build the grid (Ctrl+B)", nullptr,
                                 static_cast<int>(m_result->streets.size()))
                                  .arg(m_result->crimes.size()));
    } else {
        m_statistics->setStatistics(m_result->statistics, m_result->warnings);
        m_statsLabel->setText(statisticsText());
    }
    for (const QString &w : m_result->warnings)
        statusBar()->showMessage(w, 10000);
    Q_EMIT gridShown();
}

QString MainWindow::statisticsText() const
{
    if (!m_result)
        return {};
    const GridStatistics &s = m_result->statistics;
    return tr("M %1 · zone nodes %2 · aux %3 · edges %4 · %5 km² · crimes kept %6, dropped %7")
        .arg(s.keptNodes)
        .arg(s.zoneNodes)
        .arg(s.auxiliaryNodes)
        .arg(s.edges)
        .arg(QLocale().toString(s.zoneAreaKm2, 'f', 2))
        .arg(s.crimesKept)
        .arg(s.crimesDroppedTooFar + s.crimesDroppedOutsideKept);
}

QString MainWindow::cursorText() const
{
    return m_cursorLabel->text();
}

void MainWindow::showCursor(QPointF world)
{
    QString text = tr("E %1  N %2 m").arg(world.x(), 0, 'f', 1).arg(world.y(), 0, 'f', 1);
    if (m_toLonLat) {
        if (const auto ll = m_toLonLat->transform(world)) {
            const auto hemi = [](double v, QChar pos, QChar neg) {
                return QStringLiteral("%1°%2").arg(std::abs(v), 0, 'f', 6).arg(v < 0 ? neg : pos);
            };
            text += QStringLiteral("  ·  ") + hemi(ll->x(), QLatin1Char('E'), QLatin1Char('W')) + QLatin1Char(' ')
                    + hemi(ll->y(), QLatin1Char('N'), QLatin1Char('S'));
        }
    }
    m_cursorLabel->setText(text);
}

void MainWindow::updateScale()
{
    const double n = m_map->viewport().scaleDenominator(m_map->logicalDpiX());
    m_scaleLabel->setText(tr("1 : %1").arg(QLocale().toString(qRound64(n))));
}

void MainWindow::reportError(const QString &message)
{
    statusBar()->showMessage(message, 15000);
    Q_EMIT errorReported(message);
    if (m_options.showDialogs)
        QMessageBox::warning(this, tr("PatrolStudio"), message);
}

void MainWindow::setBusy(bool busy)
{
    m_progress->setValue(0);
    m_progress->setVisible(busy);
    m_cancel->setVisible(busy);
    m_cancelAction->setEnabled(busy);
}

int MainWindow::autosaveInterval() const
{
    return m_autosaveTimer->interval();
}

void MainWindow::showPreferences()
{
    PreferencesDialog dialog(this);
    const QString language = PreferencesDialog::savedLanguage();
    if (dialog.exec() != QDialog::Accepted)
        return;
    if (m_options.autosaveIntervalMs <= 0)
        m_autosaveTimer->setInterval(PreferencesDialog::savedAutosaveMinutes() * 60 * 1000);
    if (PreferencesDialog::savedLanguage() != language)
        statusBar()->showMessage(tr("The language changes the next time PatrolStudio starts"), 10000);
}

void MainWindow::saveScreenshotWhenRendered()
{
    // A paint that starts no background render means the map shows the current data.
    m_map->repaint();
    if (m_map->isRendering()) {
        connect(m_map, &MapView::renderFinished, this, &MainWindow::saveScreenshotWhenRendered, Qt::SingleShotConnection);
        return;
    }
    const bool saved = grab().save(m_options.screenshotPath);
    QCoreApplication::exit(saved ? 0 : 1);
}

void MainWindow::applyCrimeFilter()
{
    m_project.filter = m_scenario->filterPanel()->filter();
    markModified();
    // σ comes from the filtered crimes: rebuild the grid on show (a build takes well under a
    // second, and a newer start cancels the running one).
    if (m_result && !m_project.zones.empty())
        buildGrid();
}

void MainWindow::syncProjectToDocks()
{
    m_scenario->setParameters(m_project.scenario);
    m_scenario->filterPanel()->setFilter(m_project.filter);
    const QSignalBlocker blocker(m_scenario->zoneBox());
    m_scenario->zoneBox()->setCurrentIndex(m_project.selectedZone);
    m_layers->setMapStyle(m_project.style);
    m_map->setMapStyle(m_project.style);
}

void MainWindow::updateTitle()
{
    const QString name = m_project.name.isEmpty() ? (m_projectPath.isEmpty() ? tr("Untitled") : QFileInfo(m_projectPath).completeBaseName())
                                                  : m_project.name;
    setWindowTitle(tr("%1%2 — PatrolStudio").arg(m_modified ? QStringLiteral("*") : QString(), name));
}

void MainWindow::locateMissingFiles()
{
    // Each missing file may be located; the rest of the project opens either way.
    const auto check = [this](const QString &role, QString &path) {
        if (path.isEmpty() || QFileInfo::exists(path))
            return;
        Q_EMIT missingFile(role, path);
        statusBar()->showMessage(tr("The %1 file %2 is missing").arg(role, QDir::toNativeSeparators(path)), 10000);
        if (!m_options.showDialogs)
            return;
        const QString found = QFileDialog::getOpenFileName(this, tr("Locate the %1 file %2").arg(role, QFileInfo(path).fileName()),
                                                           QFileInfo(m_projectPath).absolutePath());
        if (!found.isEmpty()) {
            path = found;
            m_modified = true;
        }
    };
    check(tr("streets"), m_project.streets.path);
    check(tr("crimes"), m_project.crimes.path);
    for (size_t i = 0; i < m_project.zones.size(); ++i)
        if (m_project.zones[i].source.wkt.isEmpty())
            check(tr("zone %1").arg(i + 1), m_project.zones[i].source.path);
    // Located zone files go back into the model.
    std::vector<ZoneEntry> entries = m_zones->entries();
    bool changed = false;
    for (size_t i = 0; i < entries.size() && i < m_project.zones.size(); ++i)
        if (entries[i].zone.source.path != m_project.zones[i].source.path) {
            entries[i].zone.source.path = m_project.zones[i].source.path;
            changed = true;
        }
    if (changed) {
        const bool wasLoading = std::exchange(m_loading, true);
        m_zones->setEntries(std::move(entries));
        m_loading = wasLoading;
    }
    updateTitle();
}

bool MainWindow::writeReport(const QString &path, const ReportOptions &options)
{
    if (!m_reportTask->start(path, options))
        return false;
    statusBar()->showMessage(tr("Writing the report %1…").arg(QDir::toNativeSeparators(ReportJob::pdfPath(path))));
    return true;
}

bool MainWindow::exportGrid(const QString &path)
{
    if (!m_result) {
        reportError(tr("Export grid: there is no grid yet; build one first"));
        return false;
    }
    const QString suffix = QFileInfo(path).suffix().toLower();
    if (!QStringList{QStringLiteral("gpkg"), QStringLiteral("jsonl"), QStringLiteral("csv"), QStringLiteral("json")}.contains(suffix)) {
        reportError(tr("Export grid %1: the file name must end in .gpkg, .jsonl, .csv or .json").arg(path));
        return false;
    }
    const std::shared_ptr<const GridBuildResult> result = m_result;
    auto *watcher = new QFutureWatcher<QString>(this);
    connect(watcher, &QFutureWatcher<QString>::finished, this, [this, watcher, path] {
        const QString error = watcher->result();
        watcher->deleteLater();
        if (!error.isEmpty()) {
            reportError(error);
            return;
        }
        statusBar()->showMessage(tr("Exported %1").arg(QDir::toNativeSeparators(path)), 5000);
        Q_EMIT gridExported(path);
    });
    watcher->setFuture(QtConcurrent::run([result, path, suffix]() -> QString {
        try {
            if (suffix == QLatin1String("gpkg")) {
                GridExport::writeGeoPackage(*result, path);
            } else if (suffix == QLatin1String("jsonl")) {
                result->cells.writeJsonl(path);
            } else if (suffix == QLatin1String("json")) {
                GridExport::writeStatistics(*result, path);
            } else {
                QSaveFile file(path);
                if (!file.open(QIODevice::WriteOnly))
                    return QStringLiteral("statistics file %1: cannot be written (%2)").arg(path, file.errorString());
                const QJsonObject stats = result->statistics.toJson();
                QByteArray csv("key,value\n");
                for (auto it = stats.begin(); it != stats.end(); ++it) {
                    const QJsonValue v = it.value();
                    const double d = v.toDouble();
                    QStringList parts; // arrays (the box rows and cols) as "min max"
                    for (const QJsonValue &x : v.toArray())
                        parts << QString::number(x.toInteger());
                    const QByteArray value = v.isArray() ? parts.join(QLatin1Char(' ')).toUtf8()
                                             : !v.isDouble() ? v.toVariant().toString().toUtf8()
                                             : (d == std::floor(d) && std::abs(d) < 1e15) ? QByteArray::number(static_cast<qint64>(d))
                                                                                          : shortestDouble(d);
                    csv += it.key().toUtf8() + ',' + (value.contains(',') ? '"' + value + '"' : value) + '\n';
                }
                file.write(csv);
                if (!file.commit())
                    return QStringLiteral("statistics file %1: cannot be written (%2)").arg(path, file.errorString());
            }
        } catch (const PatrolError &e) {
            return e.message();
        }
        return QString();
    }));
    return true;
}

void MainWindow::markModified()
{
    if (m_loading || m_modified)
        return;
    m_modified = true;
    updateTitle();
}

QString MainWindow::autosavePath() const
{
    if (!m_projectPath.isEmpty())
        return m_projectPath + QStringLiteral(".autosave");
    const QString dir = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
    QDir().mkpath(dir);
    return dir + QStringLiteral("/untitled.patrolproj.autosave");
}

bool MainWindow::autosave()
{
    if (!m_modified)
        return false;
    const QString path = autosavePath();
    try {
        m_project.save(path);
    } catch (const PatrolError &e) {
        statusBar()->showMessage(tr("Autosave failed: %1").arg(e.message()), 10000);
        return false;
    }
    Q_EMIT autosaved(path);
    return true;
}

QStringList MainWindow::recentProjects() const
{
    return QSettings().value(QStringLiteral("recentProjects")).toStringList();
}

void MainWindow::addRecentProject(const QString &path)
{
    QStringList recent = recentProjects();
    recent.removeAll(path);
    recent.prepend(path);
    while (recent.size() > 8)
        recent.removeLast();
    QSettings().setValue(QStringLiteral("recentProjects"), recent);
    updateRecentMenu();
}

void MainWindow::updateRecentMenu()
{
    if (!m_recentMenu)
        return;
    m_recentMenu->clear();
    const QStringList recent = recentProjects();
    for (int i = 0; i < recent.size(); ++i) {
        QAction *a = m_recentMenu->addAction(tr("&%1 %2").arg(i + 1).arg(QDir::toNativeSeparators(recent[i])));
        const QString path = recent[i];
        connect(a, &QAction::triggered, this, [this, path] { openProject(path); });
    }
    m_recentMenu->setEnabled(!recent.isEmpty());
}

void MainWindow::onZonesChanged()
{
    markModified();
    m_project.zones = m_zones->projectZones();
    std::vector<ZonePolygon> polygons;
    for (const ZoneEntry &e : m_zones->entries()) {
        ZonePolygon p;
        p.name = e.zone.name;
        if (!e.ring.empty())
            p.rings.push_back(e.ring);
        polygons.push_back(p);
    }
    m_map->setZones(std::move(polygons));
    const int count = m_zones->rowCount();
    if (m_project.selectedZone >= count)
        m_project.selectedZone = count - 1;
    if (m_project.selectedZone < 0 && count > 0)
        m_project.selectedZone = 0;
    m_map->setSelectedZone(m_project.selectedZone);
    const QSignalBlocker blocker(m_scenario->zoneBox());
    m_scenario->zoneBox()->setCurrentIndex(m_project.selectedZone);
}

void MainWindow::selectZone(int row)
{
    if (row < 0 || row >= m_zones->rowCount())
        return;
    if (row != m_project.selectedZone)
        markModified();
    m_project.selectedZone = row;
    m_map->setSelectedZone(row);
    const QSignalBlocker blocker(m_scenario->zoneBox());
    m_scenario->zoneBox()->setCurrentIndex(row);
}

void MainWindow::addDrawnZone(const std::vector<QPointF> &ring)
{
    if (!m_toLonLat) {
        showWarning(tr("Draw zone: open the streets first (File > Open Streets), so that the studio knows where and in which CRS to draw"));
        return;
    }
    // A name not yet taken: "Zone N".
    QString name;
    for (int n = m_zones->rowCount() + 1;; ++n) {
        name = tr("Zone %1").arg(n);
        const auto &entries = m_zones->entries();
        if (std::none_of(entries.begin(), entries.end(), [&](const ZoneEntry &e) { return e.zone.name == name; }))
            break;
    }
    try {
        const int row = m_zones->rowCount();
        m_undo->push(new AddZoneCommand(m_zones, row, ZoneListModel::drawnZone(name, ring, *m_toLonLat)));
        selectZone(row);
    } catch (const PatrolError &e) {
        showWarning(e.message());
    }
}

void MainWindow::editZoneRing(int row, const std::vector<QPointF> &ring, const QString &text)
{
    if (row < 0 || row >= m_zones->rowCount() || !m_toLonLat)
        return;
    try {
        // An edited zone is kept as a drawn one (WKT), whatever its origin.
        ZoneEntry after = ZoneListModel::drawnZone(m_zones->entry(row).zone.name, ring, *m_toLonLat);
        m_undo->push(new ReplaceZoneCommand(m_zones, row, std::move(after), text));
    } catch (const PatrolError &e) {
        showWarning(e.message());
    }
}

void MainWindow::importZone(const QString &path, const QString &attribute, const QString &value, const QString &layer)
{
    if (!QFileInfo::exists(path)) {
        reportError(tr("Import zone: the file %1 does not exist").arg(path));
        return;
    }
    ZoneEntry entry;
    entry.zone.name = value.isEmpty() ? QFileInfo(path).completeBaseName() : value;
    entry.zone.source.path = QFileInfo(path).absoluteFilePath();
    entry.zone.source.attribute = attribute;
    entry.zone.source.value = value;
    entry.zone.source.layer = layer;
    const int row = m_zones->rowCount();
    m_undo->push(new AddZoneCommand(m_zones, row, std::move(entry)));
    selectZone(row);
}

void MainWindow::importZones(const QString &path, const QString &attribute, const QStringList &values, const QString &layer)
{
    if (values.isEmpty())
        return;
    if (!QFileInfo::exists(path)) {
        reportError(tr("Import zone: the file %1 does not exist").arg(path));
        return;
    }
    // One undo step for the whole import.
    m_undo->beginMacro(tr("Import %n zone(s)", nullptr, static_cast<int>(values.size())));
    const int first = m_zones->rowCount();
    for (const QString &value : values) {
        ZoneEntry entry;
        entry.zone.name = value;
        entry.zone.source.path = QFileInfo(path).absoluteFilePath();
        entry.zone.source.layer = layer;
        entry.zone.source.attribute = attribute;
        entry.zone.source.value = value;
        m_undo->push(new AddZoneCommand(m_zones, m_zones->rowCount(), std::move(entry)));
    }
    m_undo->endMacro();
    selectZone(first);
}

void MainWindow::renameZone(int row, const QString &name)
{
    if (row < 0 || row >= m_zones->rowCount() || name.trimmed().isEmpty() || m_zones->entry(row).zone.name == name.trimmed())
        return;
    ZoneEntry after = m_zones->entry(row);
    after.zone.name = name.trimmed();
    m_undo->push(new ReplaceZoneCommand(m_zones, row, std::move(after), tr("Rename zone to “%1”").arg(name.trimmed())));
}

void MainWindow::deleteZone(int row)
{
    if (row < 0 || row >= m_zones->rowCount())
        return;
    m_undo->push(new RemoveZoneCommand(m_zones, row));
}

std::optional<QString> MainWindow::chooseLayer(const QString &path, VectorLayerInfo::Kind kind, const QString &role)
{
    std::vector<VectorLayerInfo> layers;
    try {
        layers = VectorLayerInfo::list(path);
    } catch (const PatrolError &e) {
        reportError(tr("Open %1: %2").arg(role, e.message()));
        return std::nullopt;
    }
    if (layers.empty()) {
        reportError(tr("Open %1: the file %2 has no layer").arg(role, path));
        return std::nullopt;
    }
    if (layers.size() == 1)
        return layers[0].name;
    if (m_options.showDialogs) {
        OpenLayerDialog dialog(path, layers, kind, this);
        if (dialog.exec() != QDialog::Accepted || dialog.selectedLayer().isEmpty())
            return std::nullopt;
        return dialog.selectedLayer();
    }
    const int index = VectorLayerInfo::firstOfKind(layers, kind);
    if (index < 0) {
        reportError(tr("Open %1: the file %2 has no layer of that geometry").arg(role, path));
        return std::nullopt;
    }
    return layers[index].name;
}

bool MainWindow::openStreets(const QString &path, const QString &layer)
{
    if (!QFileInfo::exists(path)) {
        reportError(tr("Open streets: the file %1 does not exist").arg(path));
        return false;
    }
    QString chosen = layer;
    if (chosen.isEmpty()) {
        const std::optional<QString> picked = chooseLayer(path, VectorLayerInfo::Kind::Line, tr("streets"));
        if (!picked)
            return false;
        chosen = *picked;
    }
    m_project.streets.path = QFileInfo(path).absoluteFilePath();
    m_project.streets.layer = chosen;
    m_project.streets.crs.clear();
    sourcesChanged();
    return true;
}

bool MainWindow::openCrimes(const CrimeSource &source)
{
    if (!QFileInfo::exists(source.path)) {
        reportError(tr("Open crimes: the file %1 does not exist").arg(source.path));
        return false;
    }
    CrimeSource crimes = source;
    crimes.path = QFileInfo(source.path).absoluteFilePath();
    if (crimes.layer.isEmpty() && !isCsvFile(crimes.path)) {
        const std::optional<QString> picked = chooseLayer(crimes.path, VectorLayerInfo::Kind::Point, tr("crimes"));
        if (!picked)
            return false;
        crimes.layer = *picked;
    }
    m_project.crimes = crimes;
    sourcesChanged();
    return true;
}

bool MainWindow::importCsvCrimes(const QString &path)
{
    CsvImportDialog dialog(path, this);
    if (!dialog.isReadable()) {
        reportError(dialog.errorText());
        return false;
    }
    if (m_options.showDialogs && dialog.exec() != QDialog::Accepted)
        return false;
    return openCrimes(dialog.crimeSource());
}

int MainWindow::openDroppedFiles(const QStringList &paths)
{
    int taken = 0;
    for (const QString &path : paths) {
        if (isCsvFile(path)) {
            taken += importCsvCrimes(path) ? 1 : 0;
            continue;
        }
        std::vector<VectorLayerInfo> layers;
        try {
            layers = VectorLayerInfo::list(path);
        } catch (const PatrolError &e) {
            reportError(tr("Dropped file: %1").arg(e.message()));
            continue;
        }
        // A single-layer file goes by its geometry; a multi-layer one by its first line, point
        // or polygon layer, with the chooser when dialogs are shown.
        VectorLayerInfo::Kind kind = VectorLayerInfo::Kind::None;
        for (const auto k : {VectorLayerInfo::Kind::Line, VectorLayerInfo::Kind::Point, VectorLayerInfo::Kind::Polygon})
            if (VectorLayerInfo::firstOfKind(layers, k) >= 0) {
                kind = k;
                break;
            }
        QString layer;
        if (layers.size() == 1) {
            layer = layers[0].name;
        } else if (kind != VectorLayerInfo::Kind::None) {
            const std::optional<QString> picked = chooseLayer(path, kind, tr("dropped file"));
            if (!picked)
                continue;
            layer = *picked;
            for (const VectorLayerInfo &l : layers)
                if (l.name == layer)
                    kind = l.kind;
        }
        switch (kind) {
        case VectorLayerInfo::Kind::Line:
            taken += openStreets(path, layer) ? 1 : 0;
            break;
        case VectorLayerInfo::Kind::Point:
            taken += openCrimes(CrimeSource{path, layer, {}, {}, {}, {}, {}}) ? 1 : 0;
            break;
        case VectorLayerInfo::Kind::Polygon:
            importZone(path, {}, {}, layers.size() == 1 ? QString() : layer);
            ++taken;
            break;
        default:
            reportError(tr("Dropped file %1: no line, point or polygon layer").arg(path));
        }
    }
    return taken;
}

void MainWindow::sourcesChanged()
{
    m_modified = true;
    updateTitle();
    refreshGrid();
}

void MainWindow::refreshGrid()
{
    if (!m_project.zones.empty())
        buildGrid();
    else if (!m_project.streets.path.isEmpty())
        previewData();
}

void MainWindow::previewData()
{
    statusBar()->showMessage(tr("Reading the streets and crimes…"));
    m_buildZone = -1;
    m_task->startPreview(m_project.gridRequest());
}

void MainWindow::showWarning(const QString &message)
{
    statusBar()->showMessage(message, 10000);
    Q_EMIT errorReported(message);
}

void MainWindow::closeEvent(QCloseEvent *event)
{
    // Closing stops a training run at its last checkpoint; the Runs dock can resume it later.
    if (m_training->task()->isRunning() && m_options.showDialogs
        && QMessageBox::question(this, tr("PatrolStudio"),
                                 tr("A run is training. Close anyway?\nIt stops at its last checkpoint, and Resume in the Runs panel continues it."),
                                 QMessageBox::Yes | QMessageBox::No, QMessageBox::No)
               != QMessageBox::Yes) {
        event->ignore();
        return;
    }
    if (!maybeSaveChanges()) {
        event->ignore();
        return;
    }
    // A normal close leaves no autosave behind (one that remains means a crash).
    QFile::remove(autosavePath());
    if (m_options.restoreWindowState) {
        QSettings settings;
        settings.setValue(QStringLiteral("mainWindow/geometry"), saveGeometry());
        settings.setValue(QStringLiteral("mainWindow/state"), saveState());
    }
    m_task->cancel();
    QMainWindow::closeEvent(event);
}

} // namespace patrol::studio
