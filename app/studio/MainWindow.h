#pragma once

#include "GridBuildTask.h"
#include "ReportRequestFactory.h"
#include "ReportTask.h"
#include "StudioProject.h"

#include <QMainWindow>

#include <memory>

class QTimer;

namespace patrol {
struct SyntheticCityConfig;
class MapView;
class VertexEditTool;
class ZoneDrawTool;
class ZoneSelectTool;
}

namespace patrol::studio {

class DataImporter;
class LayersDock;
class ScenarioDock;
class AuditDock;
class EvaluationDock;
class StatisticsDock;
class StudioActions;
class StudioSession;
class StudioStatusBar;
class StudyDock;
class ReplayDock;
class RunsDock;
class TeachingDock;
class TrainingDock;
class WindowPlacement;

struct StudioOptions
{
    QString projectPath;             // empty: no project opened at start
    GridBuildTask::Function builder; // empty: GridBuilder::build
    GridBuildTask::Function previewer; // data without a zone; empty: GridBuilder::loadData
    QString screenshotPath;          // save the window there once the grid is shown, then quit
    bool showDialogs = true;         // false in tests: errors only go to errorReported()
    bool restoreWindowState = true;  // QSettings geometry and dock state
    bool backgroundRendering = true; // map layers rendered on a worker thread (MapView)
    int autosaveIntervalMs = 0;      // 0: the Preferences' interval (3 minutes by default)
    bool teaching = false;           // show the teaching walkthrough (Help › Teaching Mode) at start
    // An autosave left by a crash: ask (dialogs), or recover / ignore without asking (tests).
    enum class Recovery { Ask, Always, Never } recovery = Recovery::Ask;
};

// The studio's shell: the map in the middle, the docks around it, the menus and toolbar
// (StudioActions), a status bar (statistics, cursor position, scale, progress with Cancel), and
// the questions only a window can ask (save first? recover? where is the missing file?). The
// document is the StudioSession; the window wires each dock to it, never docks to docks.
class MainWindow : public QMainWindow
{
    Q_OBJECT
public:
    explicit MainWindow(StudioOptions options = {}, QWidget *parent = nullptr);
    ~MainWindow() override;

    StudioSession *session() const { return m_session; }
    DataImporter *importer() const { return m_importer; }
    MapView *mapView() const { return m_map; }
    LayersDock *layersDock() const { return m_layers; }
    ScenarioDock *scenarioDock() const { return m_scenario; }
    StatisticsDock *statisticsDock() const { return m_statistics; }
    TrainingDock *trainingDock() const { return m_training; }
    EvaluationDock *evaluationDock() const { return m_evaluation; }
    AuditDock *auditDock() const { return m_audit; }
    StudyDock *studyDock() const { return m_study; }
    ReplayDock *replayDock() const { return m_replayDock; }
    RunsDock *runsDock() const { return m_runs; }
    TeachingDock *teachingDock() const { return m_teaching; }
    ZoneDrawTool *zoneDrawTool() const { return m_drawTool; }
    VertexEditTool *vertexEditTool() const { return m_editTool; }
    ZoneSelectTool *zoneSelectTool() const { return m_selectTool; }
    ReportTask *reportTask() const { return m_reportTask; }
    QString statisticsText() const;
    QString cursorText() const;
    int autosaveInterval() const; // ms

    // Replaces the project by an empty one, or by `project` (untitled and unsaved), after
    // offering to save unsaved changes (with dialogs); false: canceled.
    bool newProject();
    bool newProjectFrom(StudioProject project);
    // File › New Synthetic City…: after offering to save changes and to replace an existing city of
    // that name, the session generates and opens it (StudioSession::newSyntheticCity).
    bool newSyntheticCity(const SyntheticCityConfig &config, const QString &folder, const QString &name);
    // Renders the current map view (with legend and scale bar) to a .png or .svg file.
    bool exportMap(const QString &path);
    // Writes the report on a worker thread: "<path>.pdf", "<path>.html" and the
    // "<path>_files/" folder (SVG images, config.json, cells.jsonl). Reports through reportWritten
    // or errorReported; false when there is no grid or a report is being written.
    bool writeReport(const QString &path, const ReportOptions &options = {});

public Q_SLOTS:
    // Builds the selected zone's grid with the Scenario dock's parameters.
    void buildGrid();

Q_SIGNALS:
    void reportWritten(const QString &pdfPath, const QString &htmlPath);
    // The session's grid is on the map and in every dock.
    void gridShown();
    // Every error of the session and of the docks, once each.
    void errorReported(const QString &message);

protected:
    void closeEvent(QCloseEvent *event) override;
    void showEvent(QShowEvent *event) override;

private:
    void createDocks();
    void connectSession();
    void connectDocks();
    void showProject();
    void showGrid(const std::shared_ptr<const GridBuildResult> &result);
    void showGridInDocks();
    void showZones();
    void showSelectedZone(int row);
    void updateTitle();
    void reportError(const QString &message);
    void showWarning(const QString &message);
    // With unsaved changes and dialogs: asks to save (Save As for a new project); false: canceled.
    bool maybeSaveChanges();
    void askSyntheticCity();
    void showPreferences();
    void saveScreenshotWhenRendered();

    StudioOptions m_options;
    StudioSession *m_session = nullptr;
    DataImporter *m_importer = nullptr;
    StudioActions *m_actions = nullptr;
    MapView *m_map = nullptr;
    ZoneDrawTool *m_drawTool = nullptr;
    VertexEditTool *m_editTool = nullptr;
    ZoneSelectTool *m_selectTool = nullptr;
    LayersDock *m_layers = nullptr;
    ScenarioDock *m_scenario = nullptr;
    StatisticsDock *m_statistics = nullptr;
    TrainingDock *m_training = nullptr;
    EvaluationDock *m_evaluation = nullptr;
    AuditDock *m_audit = nullptr;
    StudyDock *m_study = nullptr;
    ReplayDock *m_replayDock = nullptr;
    RunsDock *m_runs = nullptr;
    TeachingDock *m_teaching = nullptr;
    QDockWidget *m_history = nullptr;
    StudioStatusBar *m_status = nullptr;
    ReportTask *m_reportTask = nullptr;
    QTimer *m_autosaveTimer = nullptr;
    bool m_zoomed = false; // the map zoomed to the project's first grid
    bool m_docksPending = false; // showGridInDocks queued
    WindowPlacement *m_placement = nullptr;
};

} // namespace patrol::studio
