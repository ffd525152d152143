#pragma once

#include "GridBuildTask.h"
#include "StudioProject.h"
#include "StudioTask.h"
#include "grid/GridBuildResult.h"
#include "synth/SyntheticCity.h"

#include <QObject>
#include <QPointF>
#include <QString>
#include <QStringList>

#include <functional>
#include <memory>

class QUndoStack;

namespace patrol {
struct SyntheticCityConfig;
class PatrolGraph;
class PointTransformer;
}

namespace patrol::studio {

class BackgroundLoader;
class RunController;
class ZoneEditor;
class ZoneListModel;

// The studio's document, without any widget: the project and its file, the modified flag, the
// zones and their undo history (ZoneEditor), the grid of the selected zone with the one PatrolGraph
// every dock shares, the runs, autosave, recovery and the recent-projects list. Docks observe its
// signals; the main window wires them and asks the user where a question is needed (recovery,
// missing files), through the prompt and locator hooks, so that tests and a future headless
// front end can drive the same lifecycle.
class StudioSession : public QObject
{
    Q_OBJECT
public:
    // An autosave newer than its project was found: true loads it instead. Unset: not recovered.
    using RecoveryPrompt = std::function<bool(const QString &projectPath, const QString &autosavePath)>;
    // A data file of the opened project is missing: its new path, or empty to leave it missing.
    using FileLocator = std::function<QString(const QString &role, const QString &path)>;

    // builder: GridBuilder::build when empty; previewer (data without a zone): GridBuilder::loadData.
    explicit StudioSession(GridBuildTask::Function builder = {}, GridBuildTask::Function previewer = {}, QObject *parent = nullptr);
    ~StudioSession() override;

    void setRecoveryPrompt(RecoveryPrompt prompt) { m_recoveryPrompt = std::move(prompt); }
    void setFileLocator(FileLocator locator) { m_fileLocator = std::move(locator); }

    const StudioProject &project() const { return m_project; }
    const QString &projectPath() const { return m_projectPath; }
    // Unsaved changes: an edit besides the zones, or zone edits since the last save (undoing
    // them back to the saved state leaves the project unmodified).
    bool isModified() const;
    // Where new runs go: "<project>-runs/" next to the project file.
    QString runsFolder() const;
    // The side file autosaves go to: "<project>.autosave", or one in the app data folder when the
    // project has no file yet.
    QString autosavePath() const;
    QStringList recentProjects() const;

    ZoneListModel *zoneModel() const { return m_zones; }
    ZoneEditor *zoneEditor() const { return m_zoneEditor; }
    QUndoStack *undoStack() const;
    GridBuildTask *buildTask() const { return m_task; }
    // The project's training: it trains on the current grid's cells and puts new runs in
    // runsFolder(); the runs it starts are added to the project.
    RunController *training() const { return m_training; }
    // The project's background layers as read for the current grid's map.
    BackgroundLoader *backgrounds() const { return m_backgrounds; }
    // The last grid shown (a preview of the data has no cells), its cell table (aliasing the
    // result), and the graph on its cells, built once per grid; null before the first grid.
    std::shared_ptr<const GridBuildResult> result() const { return m_result; }
    std::shared_ptr<const CellTable> cells() const;
    std::shared_ptr<const PatrolGraph> graph() const { return m_graph; }
    // Working CRS to EPSG:4326 for the current grid; null without one or for a local CRS.
    const PointTransformer *toLonLat() const { return m_toLonLat.get(); }

    // Opens a project and starts building its grid; on error the current project stays as it was
    // and false is returned (errorReported names the file).
    bool openProject(const QString &path);
    // An empty project; the unsaved changes are dropped (the caller asked first).
    void newProject();
    // `project`, untitled and unsaved, with its grid or data; the teaching walkthrough starts so.
    void newProjectFrom(StudioProject project);
    bool saveProject(const QString &path);
    // Generates <folder>/<name>.gpkg on a worker thread, writes <name>.patrolproj beside it and
    // opens it (syntheticCityCreated). False (and errorReported) for a bad config, name or folder.
    bool newSyntheticCity(const SyntheticCityConfig &config, const QString &folder, const QString &name);
    // Writes the grid on a worker thread by suffix: .gpkg (cells and edges layers), .jsonl (the
    // kept-cell table), .csv or .json (statistics). gridExported or errorReported follow; false
    // when there is no grid or no such format.
    bool exportGrid(const QString &path);
    // A normal close leaves no autosave behind (one that remains means a crash).
    void removeAutosave();

    // Edits of the project besides its zones; data changes rebuild the grid (or the preview).
    void setStreets(const StreetSource &streets);
    void setCrimes(const CrimeSource &crimes);
    void setScenario(const GridParameters &scenario);
    void setFilter(const CrimeFilter &filter);
    void setStyle(const MapStyle &style);
    // The background layers, in drawing order; a layer not shown before is read (errorReported
    // when it cannot be; one that fails on opening a project is only a warning).
    void setBackgrounds(const std::vector<BackgroundSource> &backgrounds);
    void selectZone(int row);
    // The project refers to its runs; a run already there (a resumed one) is not added twice.
    void addRun(const QString &runDir);
    void removeRun(const QString &runDir);
    // The same for the sweeps the project shows (folders of a planned sweep; never deleted here).
    void addSweep(const QString &sweepDir);
    void removeSweep(const QString &sweepDir);

    // The session's one error channel: the importer and the zone editor report through it too.
    void reportError(const QString &message);

public Q_SLOTS:
    // Builds the selected zone's grid (errorReported when there is no zone).
    void buildGrid();
    void cancelBuild();
    // Writes the autosave side file now (when there are unsaved changes).
    bool autosave();

Q_SIGNALS:
    // Another project (opened, new, recovered): everything shown of the previous one is stale.
    void projectChanged();
    void projectPathChanged(const QString &path);
    void modifiedChanged(bool modified);
    void zonesChanged();
    void selectedZoneChanged(int row);
    void gridChanged(std::shared_ptr<const patrol::GridBuildResult> result);
    void runsChanged(const QStringList &runs);
    void sweepsChanged(const QStringList &sweeps);
    void recentProjectsChanged();
    void errorReported(const QString &message);
    // Refused edits (a drawn vertex outside the projection): worth a status line, not a dialog.
    void warningReported(const QString &message);
    // For the status bar; timeoutMs 0 keeps it until the next message.
    void statusMessage(const QString &text, int timeoutMs);
    // A data file of the opened project does not exist (role: "streets", "crimes" or "zone N").
    void missingFile(const QString &role, const QString &path);
    void autosaved(const QString &path);
    // An autosave newer than the project was found; recovered tells whether it was loaded.
    void recoveryOffered(const QString &autosavePath, bool recovered);
    void gridExported(const QString &path);
    void syntheticCityCreated(const QString &projectPath);

private:
    // Makes `project` the current one (path empty: not saved yet) and builds its grid.
    void installProject(StudioProject project, const QString &path, bool modified);
    void setProjectPath(const QString &path);
    // Sets the edits besides the zones (saving also marks the zone history clean).
    void setDirty(bool dirty);
    void markModified();
    void updateModified();
    void selectAddedZone(int row);
    void locateMissingFiles();
    void addRecentProject(const QString &path);
    void onZonesChanged();
    void onBuilt(std::shared_ptr<const GridBuildResult> result, std::shared_ptr<const PatrolGraph> graph);
    // A zone to build for: build the grid; none: preview the data when there is some.
    void refreshGrid();
    void sourcesChanged();

    StudioProject m_project;
    QString m_projectPath;
    bool m_dirty = false;     // an edit outside the zone history
    bool m_modified = false;  // the last isModified() announced
    bool m_loading = false; // installing a project or taking a build's outline: not an edit
    RecoveryPrompt m_recoveryPrompt;
    FileLocator m_fileLocator;
    ZoneListModel *m_zones = nullptr;
    ZoneEditor *m_zoneEditor = nullptr;
    GridBuildTask *m_task = nullptr;
    int m_buildZone = -1;
    std::shared_ptr<const GridBuildResult> m_result;
    std::shared_ptr<const PatrolGraph> m_graph;
    std::unique_ptr<PointTransformer> m_toLonLat;
    StudioTask<QString> *m_exportTask = nullptr;   // result: the written path
    StudioTask<SyntheticCityResult> *m_cityTask = nullptr; // result: the generated GeoPackage
    RunController *m_training = nullptr;
    BackgroundLoader *m_backgrounds = nullptr;
    QStringList m_addedBackgrounds; // paths just added by the user: a failure is an error, not a warning
};

} // namespace patrol::studio
