#include "MainWindow.h"

#include "BackgroundLoader.h"

#include "BoundTableModel.h"

#include "CrimeFilterPanel.h"
#include "DataImporter.h"
#include "FileDialogFolder.h"
#include "AuditDock.h"
#include "EvaluationDock.h"
#include "ComparisonTableModel.h"
#include "LayersDock.h"
#include "MapView.h"
#include "PatrolError.h"
#include "PreferencesDialog.h"
#include "ReplayDock.h"
#include "ReportJob.h"
#include "RunsDock.h"
#include "ScenarioDock.h"
#include "StatisticsDock.h"
#include "StudioActions.h"
#include "StudioSession.h"
#include "StudioStatusBar.h"
#include "StudyDock.h"
#include "SyntheticCityDialog.h"
#include "TeachingDock.h"
#include "RunController.h"
#include "TrainingDock.h"
#include "TrainingTask.h"
#include "VertexEditTool.h"
#include "ZoneDrawTool.h"
#include "WindowPlacement.h"
#include "ZoneEditor.h"
#include "ZoneListModel.h"
#include "ZoneSelectTool.h"
#include "synth/SyntheticCity.h"

#include <QCloseEvent>
#include <QComboBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QImage>
#include <QMessageBox>
#include <QPainter>
#include <QStatusBar>
#include <QSvgGenerator>
#include <QTimer>
#include <QUndoView>

#include <algorithm>
#include <cstdio>
#include <utility>

namespace patrol::studio {

MainWindow::MainWindow(StudioOptions options, QWidget *parent)
    : QMainWindow(parent), m_options(std::move(options))
{
    setObjectName(QStringLiteral("MainWindow"));
    m_session = new StudioSession(m_options.builder, m_options.previewer, this);
    m_importer = new DataImporter(m_session, this, m_options.showDialogs, this);
    m_map = new MapView(this);
    m_map->setObjectName(QStringLiteral("MapView"));
    m_map->setBackgroundRendering(m_options.backgroundRendering);
    setCentralWidget(m_map);
    m_drawTool = new ZoneDrawTool(m_map);
    m_editTool = new VertexEditTool(m_map);
    m_selectTool = new ZoneSelectTool(m_map);
    createDocks();
    connectSession();
    // Teaching mode: the guided class walkthrough, beside the Layers dock (Help › Teaching Mode).
    // Its lesson watches the session's grid after the window does (connectSession came first), so
    // a step it marks done finds every dock up to date.
    m_teaching = new TeachingDock({m_session, m_training, m_replayDock, m_evaluation, [this] { return maybeSaveChanges(); }}, this);
    addDockWidget(Qt::LeftDockWidgetArea, m_teaching);
    tabifyDockWidget(m_layers, m_teaching);
    m_teaching->setVisible(m_options.teaching);
    m_reportTask = new ReportTask(this);
    m_actions = new StudioActions({this, m_session, m_importer, m_map, m_drawTool, m_editTool, m_selectTool,
                                   {m_layers, m_scenario, m_statistics, m_training, m_evaluation, m_audit, m_study, m_replayDock, m_runs, m_history},
                                   m_teaching});
    connect(m_actions, &StudioActions::newProjectRequested, this, &MainWindow::newProject);
    connect(m_actions, &StudioActions::syntheticCityRequested, this, &MainWindow::askSyntheticCity);
    connect(m_actions, &StudioActions::exportMapRequested, this, &MainWindow::exportMap);
    connect(m_actions, &StudioActions::reportRequested, this, [this](const QString &path) { writeReport(path); });
    connect(m_actions, &StudioActions::buildRequested, this, &MainWindow::buildGrid);
    connect(m_actions, &StudioActions::preferencesRequested, this, &MainWindow::showPreferences);
    m_status = new StudioStatusBar(m_session, m_map, m_actions->cancelAction(), this);
    setStatusBar(m_status);
    connectDocks();

    // The Replay dock scrolls its own panel already.
    m_placement = new WindowPlacement(this);
    m_placement->scrollContents({m_layers, m_scenario, m_statistics, m_training, m_evaluation, m_audit, m_study, m_runs, m_teaching});
    m_placement->restoreOrFit(m_options.restoreWindowState);
    if (m_options.teaching) { // asked for on the command line: shown whatever the saved state says
        m_teaching->show();
        m_teaching->raise();
    }
    if (!m_options.screenshotPath.isEmpty()) {
        connect(this, &MainWindow::gridShown, this, [this] {
            // Let the layout settle and the map paint once, then save the window and quit.
            QTimer::singleShot(300, this, &MainWindow::saveScreenshotWhenRendered);
        });
        // Nobody sees the window: the error goes to stderr, and the exit status says it failed.
        connect(this, &MainWindow::errorReported, this, [](const QString &message) {
            std::fprintf(stderr, "patrol-studio: %s\n", message.toLocal8Bit().constData());
            std::fflush(stderr);
            QTimer::singleShot(0, [] { QCoreApplication::exit(1); });
        });
    }
    m_autosaveTimer = new QTimer(this);
    // Tests set their own interval; otherwise the one of the preferences.
    m_autosaveTimer->setInterval(m_options.autosaveIntervalMs > 0 ? m_options.autosaveIntervalMs
                                                                   : PreferencesDialog::savedAutosaveMinutes() * 60 * 1000);
    connect(m_autosaveTimer, &QTimer::timeout, m_session, &StudioSession::autosave);
    m_autosaveTimer->start();
    updateTitle();
    if (!m_options.projectPath.isEmpty())
        m_session->openProject(m_options.projectPath);
}

MainWindow::~MainWindow() = default;

void MainWindow::showEvent(QShowEvent *event)
{
    QMainWindow::showEvent(event);
    m_placement->shown(m_layers, m_statistics);
}

void MainWindow::createDocks()
{
    m_layers = new LayersDock(this);
    m_scenario = new ScenarioDock(this);
    m_statistics = new StatisticsDock(this);
    addDockWidget(Qt::LeftDockWidgetArea, m_layers);
    addDockWidget(Qt::LeftDockWidgetArea, m_scenario);
    addDockWidget(Qt::RightDockWidgetArea, m_statistics);
    // Training, evaluation, study, replay and runs share the right side with Statistics, as tabs.
    m_training = new TrainingDock(m_session->training(), this);
    m_training->setShowDialogs(m_options.showDialogs);
    m_evaluation = new EvaluationDock(this);
    m_evaluation->setShowDialogs(m_options.showDialogs);
    m_audit = new AuditDock(this);
    m_audit->setShowDialogs(m_options.showDialogs);
    m_study = new StudyDock(this);
    m_replayDock = new ReplayDock(this);
    m_replayDock->setShowDialogs(m_options.showDialogs);
    m_replayDock->setMapView(m_map);
    connect(m_evaluation, &EvaluationDock::plansReady, m_replayDock, &ReplayDock::setPlans);
    connect(m_evaluation, &EvaluationDock::randomisedReady, m_replayDock, &ReplayDock::setRandomised);
    m_runs = new RunsDock(m_session->training(), this);
    m_runs->setShowDialogs(m_options.showDialogs);
    for (QDockWidget *dock : std::initializer_list<QDockWidget *>{m_training, m_evaluation, m_audit, m_study, m_replayDock, m_runs})
        addDockWidget(Qt::RightDockWidgetArea, dock);
    tabifyDockWidget(m_statistics, m_training);
    tabifyDockWidget(m_training, m_evaluation);
    tabifyDockWidget(m_evaluation, m_audit);
    tabifyDockWidget(m_audit, m_study);
    tabifyDockWidget(m_study, m_replayDock);
    tabifyDockWidget(m_study, m_runs);
    m_statistics->raise();
    m_layers->setMapStyle(m_map->mapStyle());
    m_scenario->zoneBox()->setModel(m_session->zoneModel());

    m_history = new QDockWidget(tr("History"), this);
    m_history->setObjectName(QStringLiteral("HistoryDock"));
    auto *undoView = new QUndoView(m_session->undoStack(), m_history);
    undoView->setEmptyLabel(tr("<opened project>"));
    m_history->setWidget(undoView);
    addDockWidget(Qt::RightDockWidgetArea, m_history);
    m_history->hide();

}

void MainWindow::connectSession()
{
    StudioSession *s = m_session;
    connect(s, &StudioSession::errorReported, this, &MainWindow::reportError);
    connect(s, &StudioSession::warningReported, this, &MainWindow::showWarning);
    connect(s, &StudioSession::projectChanged, this, &MainWindow::showProject);
    connect(s, &StudioSession::projectPathChanged, this, &MainWindow::updateTitle);
    connect(s, &StudioSession::modifiedChanged, this, &MainWindow::updateTitle);
    connect(s, &StudioSession::zonesChanged, this, &MainWindow::showZones);
    connect(s, &StudioSession::selectedZoneChanged, this, &MainWindow::showSelectedZone);
    connect(s, &StudioSession::gridChanged, this, &MainWindow::showGrid);
    connect(s, &StudioSession::runsChanged, this, [this](const QStringList &runs) {
        m_study->setTrainedRuns(runs);
        m_audit->setTrainedRuns(runs);
        m_replayDock->setRuns(runs);
        m_evaluation->setRuns(runs);
    });
    // A missing data file: the window asks where it went, when it may ask.
    if (m_options.showDialogs)
        s->setFileLocator([this](const QString &role, const QString &path) {
            return QFileDialog::getOpenFileName(this, tr("Locate the %1 file %2").arg(role, QFileInfo(path).fileName()),
                                                QFileInfo(m_session->projectPath()).absolutePath());
        });
    // Nobody to ask (--screenshot): no prompt, so the saved project opens and the autosave stays
    // for the next start that can ask.
    if (m_options.showDialogs || m_options.recovery != StudioOptions::Recovery::Ask)
        s->setRecoveryPrompt([this](const QString &path, const QString &side) {
            if (m_options.recovery != StudioOptions::Recovery::Ask)
                return m_options.recovery == StudioOptions::Recovery::Always;
            return QMessageBox::question(this, tr("Recover Project"),
                                         tr("PatrolStudio did not close normally while “%1” had unsaved changes.\n"
                                            "Recover them from the autosave of %2?")
                                             .arg(QFileInfo(path).fileName(), QLocale().toString(QFileInfo(side).lastModified(), QLocale::ShortFormat)))
                   == QMessageBox::Yes;
        });
}

void MainWindow::connectDocks()
{
    // Every dock reports into the one error channel, and edits go to the session.
    connect(m_replayDock, &ReplayDock::episodeFailed, this, &MainWindow::reportError);
    connect(m_runs, &RunsDock::errorReported, this, &MainWindow::reportError);
    connect(m_study, &StudyDock::studyFailed, this, &MainWindow::reportError);
    connect(m_training, &TrainingDock::errorReported, this, &MainWindow::reportError);
    connect(m_evaluation, &EvaluationDock::evaluationFailed, this, &MainWindow::reportError);
    connect(m_audit, &AuditDock::auditFailed, this, &MainWindow::reportError);
    connect(m_audit, &AuditDock::mapAuditChanged, m_map, &MapView::setAudit);
    connect(m_reportTask, &ReportTask::failed, this, &MainWindow::reportError);
    connect(m_reportTask, &ReportTask::finished, this, [this](const QString &pdf, const QString &html) {
        statusBar()->showMessage(tr("Report written: %1 and %2").arg(QDir::toNativeSeparators(pdf), QDir::toNativeSeparators(html)), 8000);
        Q_EMIT reportWritten(pdf, html);
    });
    connect(m_runs, &RunsDock::runDeleted, m_session, &StudioSession::removeRun);
    connect(m_runs, &RunsDock::sweepAdded, m_session, &StudioSession::addSweep);
    connect(m_runs, &RunsDock::sweepRemoved, m_session, &StudioSession::removeSweep);
    connect(m_layers, &LayersDock::mapStyleChanged, this, [this](const MapStyle &style) {
        m_map->setMapStyle(style);
        m_session->setStyle(style);
    });
    connect(m_layers, &LayersDock::backgroundsEdited, m_session, &StudioSession::setBackgrounds);
    connect(m_session->backgrounds(), &BackgroundLoader::backgroundsChanged, this, [this] {
        const std::vector<MapBackground> &backgrounds = m_session->backgrounds()->backgrounds();
        m_map->setBackgrounds(backgrounds);
        m_layers->setBackgrounds(backgrounds);
    });
    connect(m_scenario, &ScenarioDock::parametersChanged, this, [this] { m_session->setScenario(m_scenario->parameters()); });
    connect(m_scenario->filterPanel(), &CrimeFilterPanel::filterChanged, this,
            [this] { m_session->setFilter(m_scenario->filterPanel()->filter()); });
    connect(m_scenario, &ScenarioDock::selectedZoneChanged, m_session, &StudioSession::selectZone);
    connect(m_scenario, &ScenarioDock::buildRequested, this, &MainWindow::buildGrid);

    ZoneEditor *zones = m_session->zoneEditor();
    connect(m_drawTool, &ZoneDrawTool::polygonFinished, zones, &ZoneEditor::addDrawnZone);
    connect(m_drawTool, &ZoneDrawTool::vertexRejected, this, &MainWindow::showWarning);
    connect(m_drawTool, &ZoneDrawTool::hintChanged, this, [this](const QString &hint) {
        if (hint.isEmpty())
            statusBar()->clearMessage();
        else
            statusBar()->showMessage(hint);
    });
    connect(m_editTool, &VertexEditTool::editRejected, this, &MainWindow::showWarning);
    connect(m_selectTool, &ZoneSelectTool::zoneClicked, m_session, &StudioSession::selectZone);
    connect(m_selectTool, &ZoneSelectTool::deleteRequested, zones, &ZoneEditor::deleteZone);
    connect(m_editTool, &VertexEditTool::vertexMoved, zones, [zones](int zone, int vertex, const std::vector<QPointF> &ring) {
        zones->editRing(zone, ring, tr("Move vertex %1").arg(vertex + 1));
    });
    connect(m_editTool, &VertexEditTool::vertexInserted, zones, [zones](int zone, int vertex, const std::vector<QPointF> &ring) {
        zones->editRing(zone, ring, tr("Insert vertex %1").arg(vertex + 1));
    });
    connect(m_map, &MapView::filesDropped, m_importer, &DataImporter::openDroppedFiles);
}

void MainWindow::showProject()
{
    const StudioProject &project = m_session->project();
    m_zoomed = false;
    m_map->setResult(nullptr);
    m_scenario->filterPanel()->setCrimes({});
    m_statistics->clear();
    m_scenario->setParameters(project.scenario);
    m_scenario->filterPanel()->setFilter(project.filter);
    showSelectedZone(project.selectedZone);
    m_layers->setMapStyle(project.style);
    m_map->setMapStyle(project.style);
    m_evaluation->setCells(nullptr);
    m_audit->setCells(nullptr);
    m_audit->setTrainedRuns(project.runs);
    m_study->setCells(nullptr);
    m_replayDock->setResult(nullptr);
    m_runs->setRuns(project.runs);
    m_runs->setSweeps(project.sweeps);
    updateTitle();
}

void MainWindow::showGrid(const std::shared_ptr<const GridBuildResult> &result)
{
    m_map->setResult(result);
    showZones();
    if (!std::exchange(m_zoomed, true)) {
        if (m_session->project().zones.empty())
            m_map->zoomToExtent();
        else
            m_map->zoomToLayer(MapLayer::Zones);
    }
    // The docks follow in an event of their own: a city-sized grid's map and docks together would
    // hold the GUI thread for too long at once. The session's newest grid is the one they get.
    if (!std::exchange(m_docksPending, true))
        QTimer::singleShot(0, this, &MainWindow::showGridInDocks);
}

void MainWindow::showGridInDocks()
{
    m_docksPending = false;
    const std::shared_ptr<const GridBuildResult> result = m_session->result();
    if (!result)
        return;
    m_scenario->filterPanel()->setCrimes(result->crimes);
    // The docks share the session's cells and its one graph of them.
    const std::shared_ptr<const CellTable> cells = m_session->cells();
    m_evaluation->setCells(cells, m_session->graph());
    m_audit->setCells(cells, m_session->graph(), result->epsg, result->cellSize);
    m_study->setCells(cells, m_session->graph());
    m_replayDock->setResult(result, m_session->graph());
    if (result->cells.size() == 0)
        m_statistics->clear(); // a preview of the data: no grid statistics yet
    else
        m_statistics->setStatistics(result->statistics, result->warnings);
    Q_EMIT gridShown();
}

void MainWindow::showZones()
{
    std::vector<ZonePolygon> polygons;
    for (const ZoneEntry &e : m_session->zoneModel()->entries()) {
        ZonePolygon p;
        p.name = e.zone.name;
        if (!e.ring.empty())
            p.rings.push_back(e.ring);
        polygons.push_back(p);
    }
    m_map->setZones(std::move(polygons));
    showSelectedZone(m_session->project().selectedZone);
}

void MainWindow::showSelectedZone(int row)
{
    m_map->setSelectedZone(row);
    const QSignalBlocker blocker(m_scenario->zoneBox());
    m_scenario->zoneBox()->setCurrentIndex(row);
}

void MainWindow::buildGrid()
{
    m_session->setScenario(m_scenario->parameters());
    m_session->buildGrid();
}

bool MainWindow::newProject()
{
    if (!maybeSaveChanges())
        return false;
    m_session->newProject();
    return true;
}

bool MainWindow::newProjectFrom(StudioProject project)
{
    if (!maybeSaveChanges())
        return false;
    m_session->newProjectFrom(std::move(project));
    return true;
}

void MainWindow::askSyntheticCity()
{
    SyntheticCityDialog dialog(this);
    if (!m_session->projectPath().isEmpty())
        dialog.setFolder(QFileInfo(m_session->projectPath()).absolutePath());
    if (dialog.exec() == QDialog::Accepted)
        newSyntheticCity(dialog.config(), dialog.folder(), dialog.cityName());
}

bool MainWindow::newSyntheticCity(const SyntheticCityConfig &config, const QString &folder, const QString &name)
{
    if (!maybeSaveChanges())
        return false;
    const QDir dir(folder);
    const bool exists = QFileInfo::exists(dir.absoluteFilePath(name + QStringLiteral(".gpkg")))
                        || QFileInfo::exists(dir.absoluteFilePath(name + QStringLiteral(".patrolproj")));
    if (m_options.showDialogs && !name.isEmpty() && exists
        && QMessageBox::question(this, tr("New Synthetic City"), tr("%1 already holds “%2”. Replace it?").arg(QDir::toNativeSeparators(folder), name),
                                 QMessageBox::Yes | QMessageBox::No, QMessageBox::No)
               != QMessageBox::Yes)
        return false;
    return m_session->newSyntheticCity(config, folder, name);
}

bool MainWindow::maybeSaveChanges()
{
    if (!m_session->isModified() || !m_options.showDialogs)
        return true;
    const auto answer = QMessageBox::question(this, tr("PatrolStudio"), tr("Save the changes to the project first?"),
                                              QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
    if (answer == QMessageBox::Cancel)
        return false;
    if (answer == QMessageBox::Discard)
        return true;
    QString path = m_session->projectPath();
    if (path.isEmpty())
        path = QFileDialog::getSaveFileName(this, tr("Save Project"), FileDialogFolder::startFile(QStringLiteral("project"), tr("project.patrolproj")),
                                            tr("PatrolStudio projects (*.patrolproj)"));
    FileDialogFolder::remember(QStringLiteral("project"), path);
    return !path.isEmpty() && m_session->saveProject(path);
}

bool MainWindow::exportMap(const QString &path)
{
    const MapViewport viewport = m_map->viewport();
    if (path.endsWith(QLatin1String(".svg"), Qt::CaseInsensitive)) {
        QSvgGenerator svg;
        svg.setFileName(path);
        svg.setSize(viewport.size());
        svg.setViewBox(QRect(QPoint(0, 0), viewport.size()));
        svg.setTitle(m_session->project().name);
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

bool MainWindow::writeReport(const QString &path, const ReportOptions &options)
{
    ReportRequest request;
    // A project without a name is called after its file in the report.
    ReportOptions withPath = options;
    withPath.projectPath = m_session->projectPath();
    try {
        request = ReportRequestFactory::fromProject(m_session->project(), m_session->result(), m_training->settings(),
                                                    m_evaluation->model()->table(), m_session->training()->currentRunDir(), withPath);
        request.bounds = m_evaluation->boundModel()->rows();
        request.audits = m_audit->audits();
        request.tradeOff = m_audit->reportTradeOff();
    } catch (const PatrolError &e) {
        reportError(e.message());
        return false;
    }
    const ReportCurves curves = ReportJob::runCurves(request.runDir);
    if (!m_reportTask->start(path, std::move(request), m_map->renderer(), curves))
        return false;
    statusBar()->showMessage(tr("Writing the report %1…").arg(QDir::toNativeSeparators(ReportJob::pdfPath(path))));
    return true;
}

QString MainWindow::statisticsText() const
{
    return m_status->statisticsText();
}

QString MainWindow::cursorText() const
{
    return m_status->cursorText();
}

void MainWindow::updateTitle()
{
    const StudioProject &project = m_session->project();
    const QString &path = m_session->projectPath();
    const QString name = project.name.isEmpty() ? (path.isEmpty() ? tr("Untitled") : QFileInfo(path).completeBaseName()) : project.name;
    setWindowTitle(tr("%1%2 — PatrolStudio").arg(m_session->isModified() ? QStringLiteral("*") : QString(), name));
}

void MainWindow::reportError(const QString &message)
{
    statusBar()->showMessage(message, 15000);
    Q_EMIT errorReported(message);
    if (m_options.showDialogs)
        QMessageBox::warning(this, tr("PatrolStudio"), message);
}

void MainWindow::showWarning(const QString &message)
{
    statusBar()->showMessage(message, 10000);
    Q_EMIT errorReported(message);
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
    if (!saved)
        std::fprintf(stderr, "patrol-studio: --screenshot %s: the image cannot be written\n", m_options.screenshotPath.toLocal8Bit().constData());
    QCoreApplication::exit(saved ? 0 : 1);
}

void MainWindow::closeEvent(QCloseEvent *event)
{
    // Closing stops a training run at its last checkpoint; the Runs dock can resume it later.
    if (m_session->training()->isTraining() && m_options.showDialogs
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
    m_session->removeAutosave();
    if (m_options.restoreWindowState)
        m_placement->save();
    m_session->cancelBuild();
    QMainWindow::closeEvent(event);
}

} // namespace patrol::studio
