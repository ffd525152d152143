#pragma once

#include "GridBuildTask.h"
#include "ReportTask.h"
#include "StudioProject.h"
#include "grid/VectorLayerInfo.h"

#include <QMainWindow>

#include <memory>
#include <optional>

class QLabel;
class QMenu;
class QTimer;
class QProgressBar;
class QToolButton;
class QUndoStack;

namespace patrol {
struct SyntheticCityConfig;
class MapView;
class PointTransformer;
class VertexEditTool;
class ZoneDrawTool;
class ZoneSelectTool;
}

namespace patrol::studio {

class LayersDock;
class ScenarioDock;
class EvaluationDock;
class StatisticsDock;
class StudyDock;
class ReplayDock;
class RunsDock;
class TeachingDock;
class TrainingDock;
class ZoneListModel;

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

// The studio's main window: the map in the middle, the Layers, Scenario and Statistics docks, menus,
// a toolbar and a status bar (statistics, cursor position, scale, progress with Cancel). Grid builds
// run on a worker thread through GridBuildTask, so the GUI never waits for them.
class MainWindow : public QMainWindow
{
    Q_OBJECT
public:
    explicit MainWindow(StudioOptions options = {}, QWidget *parent = nullptr);
    ~MainWindow() override;

    MapView *mapView() const { return m_map; }
    LayersDock *layersDock() const { return m_layers; }
    ScenarioDock *scenarioDock() const { return m_scenario; }
    StatisticsDock *statisticsDock() const { return m_statistics; }
    TrainingDock *trainingDock() const { return m_training; }
    EvaluationDock *evaluationDock() const { return m_evaluation; }
    StudyDock *studyDock() const { return m_study; }
    ReplayDock *replayDock() const { return m_replayDock; }
    RunsDock *runsDock() const { return m_runs; }
    TeachingDock *teachingDock() const { return m_teaching; }
    // Where the training panel puts new runs: "<project>-runs/" next to the project file.
    QString runsFolder() const;
    GridBuildTask *buildTask() const { return m_task; }
    ZoneListModel *zoneModel() const { return m_zones; }
    QUndoStack *undoStack() const { return m_undo; }
    ZoneDrawTool *zoneDrawTool() const { return m_drawTool; }
    VertexEditTool *vertexEditTool() const { return m_editTool; }
    ZoneSelectTool *zoneSelectTool() const { return m_selectTool; }
    const StudioProject &project() const { return m_project; }
    const QString &projectPath() const { return m_projectPath; }
    std::shared_ptr<const GridBuildResult> result() const { return m_result; }
    QString statisticsText() const;
    bool isModified() const { return m_modified; }
    // The side file autosaves go to: "<project>.autosave", or one in the app data folder when the
    // project has no file yet.
    QString autosavePath() const;
    int autosaveInterval() const; // ms
    QStringList recentProjects() const;
    QString cursorText() const;

    // Opens a project and starts building its grid; on error the current project stays as it was
    // and false is returned (the message goes to errorReported and, with dialogs, a message box).
    bool openProject(const QString &path);
    // Replaces the project by an empty one (after offering to save unsaved changes, with dialogs).
    bool newProject();
    // Replaces the project by `project`, untitled and unsaved (after offering to save changes), and
    // builds its grid or shows its data. The teaching walkthrough starts from the sample's data so.
    bool newProjectFrom(StudioProject project);
    bool saveProject(const QString &path);
    // File › New Synthetic City…: generates <folder>/<name>.gpkg from `config` on a worker thread
    // (atomically), writes <name>.patrolproj beside it (its streets, crimes with type and date, and
    // zone layers) and opens it, which builds the grid; syntheticCityCreated follows. False (and
    // errorReported) for a bad config, name or folder; a failed generation reports later.
    bool newSyntheticCity(const SyntheticCityConfig &config, const QString &folder, const QString &name);
    // Renders the current map view (with legend and scale bar) to a .png or .svg file.
    bool exportMap(const QString &path);
    // Writes the built grid on a worker thread, by suffix: .gpkg (cells and edges layers), .jsonl
    // (the kept-cell table), .csv (statistics, one "key,value" row each) or .json (statistics).
    // Reports through gridExported or errorReported; false when there is no grid or no such format.
    bool exportGrid(const QString &path);
    // Writes the report on a worker thread: "<path>.pdf", "<path>.html" and the
    // "<path>_files/" folder (SVG images, config.json, cells.jsonl). Reports through reportWritten
    // or errorReported; false when there is no grid or a report is being written.
    bool writeReport(const QString &path, const ReportOptions &options = {});
    ReportTask *reportTask() const { return m_reportTask; }

    // Undoable zone edits.
    void renameZone(int row, const QString &name);
    void deleteZone(int row);
    void selectZone(int row);
    // Adds a zone read from a polygon file (the first polygon, or the feature whose `attribute`
    // equals `value`) as an undoable edit; its outline appears once its grid is built.
    void importZone(const QString &path, const QString &attribute = {}, const QString &value = {}, const QString &layer = {});
    // Adds one zone per value (the feature whose `attribute` equals it, named after it) as a single
    // undoable edit, and selects the first.
    void importZones(const QString &path, const QString &attribute, const QStringList &values, const QString &layer = {});

    // Data import: sets the project's streets or crimes and rebuilds the grid (when there is a zone).
    // An empty layer means: ask with the layer chooser when the file holds several layers (with
    // dialogs), else take the first layer of the right kind. False (and errorReported) when the
    // file cannot be read or has no such layer.
    bool openStreets(const QString &path, const QString &layer = {});
    bool openCrimes(const CrimeSource &source);
    // Files dropped on the map: a line layer becomes the streets, a point layer or a CSV the crimes,
    // a polygon layer is imported as a zone. Returns how many files were taken.
    int openDroppedFiles(const QStringList &paths);

public Q_SLOTS:
    void buildGrid();
    void cancelBuild();

    // Writes the autosave side file now (when there are unsaved changes).
    bool autosave();

Q_SIGNALS:
    void gridExported(const QString &path);
    void reportWritten(const QString &pdfPath, const QString &htmlPath);
    // A data file of the opened project does not exist (role: "streets", "crimes" or "zone N").
    void missingFile(const QString &role, const QString &path);
    void autosaved(const QString &path);
    // An autosave newer than the project was found when opening it; recovered tells whether it
    // was loaded instead.
    void recoveryOffered(const QString &autosavePath, bool recovered);
    void projectOpened();
    void syntheticCityCreated(const QString &projectPath);
    void gridShown();
    void errorReported(const QString &message);

protected:
    void closeEvent(QCloseEvent *event) override;

private:
    void createActions();
    void createStatusBar();
    void showResult(std::shared_ptr<const GridBuildResult> result);
    void showCursor(QPointF world);
    void updateScale();
    void reportError(const QString &message);
    void setBusy(bool busy);
    void syncProjectToDocks();
    // Makes `project` the current one (path empty: not saved yet) and builds its grid.
    void installProject(StudioProject project, const QString &path, bool modified);
    // With unsaved changes and dialogs: asks to save (Save As for a new project); false: cancelled.
    bool maybeSaveChanges();
    void applyCrimeFilter();
    void saveScreenshotWhenRendered();
    void showPreferences();
    // Shows the streets and crimes without a zone (so that one can be drawn on them).
    void previewData();
    // A zone to build for: build the grid; none: preview the data when there is some.
    void refreshGrid();
    void updateTitle();
    void onZonesChanged();
    void addDrawnZone(const std::vector<QPointF> &ring);
    void editZoneRing(int row, const std::vector<QPointF> &ring, const QString &text);
    void showWarning(const QString &message);
    void markModified();
    void locateMissingFiles();
    void addRecentProject(const QString &path);
    void updateRecentMenu();
    // The layer of `path` to read for `kind` (empty optional: cancelled or none fits).
    std::optional<QString> chooseLayer(const QString &path, VectorLayerInfo::Kind kind, const QString &role);
    bool importCsvCrimes(const QString &path);
    void sourcesChanged();

    StudioOptions m_options;
    StudioProject m_project;
    QString m_projectPath;
    std::shared_ptr<const GridBuildResult> m_result;
    std::unique_ptr<PointTransformer> m_toLonLat;

    MapView *m_map = nullptr;
    GridBuildTask *m_task = nullptr;
    int m_buildZone = -1;
    ZoneListModel *m_zones = nullptr;
    QUndoStack *m_undo = nullptr;
    ZoneDrawTool *m_drawTool = nullptr;
    VertexEditTool *m_editTool = nullptr;
    ZoneSelectTool *m_selectTool = nullptr;
    LayersDock *m_layers = nullptr;
    ScenarioDock *m_scenario = nullptr;
    StatisticsDock *m_statistics = nullptr;
    TrainingDock *m_training = nullptr;
    EvaluationDock *m_evaluation = nullptr;
    StudyDock *m_study = nullptr;
    ReplayDock *m_replayDock = nullptr;
    RunsDock *m_runs = nullptr;
    TeachingDock *m_teaching = nullptr;
    QDockWidget *m_history = nullptr;
    QLabel *m_statsLabel = nullptr;
    QLabel *m_cursorLabel = nullptr;
    QLabel *m_scaleLabel = nullptr;
    QProgressBar *m_progress = nullptr;
    QToolButton *m_cancel = nullptr;
    QAction *m_buildAction = nullptr;
    QAction *m_cancelAction = nullptr;
    QMenu *m_recentMenu = nullptr;
    ReportTask *m_reportTask = nullptr;
    QTimer *m_autosaveTimer = nullptr;
    bool m_modified = false;
    bool m_loading = false;
};

} // namespace patrol::studio
