#include "StudioSession.h"

#include "FileDialogFolder.h"

#include "BackgroundLoader.h"
#include "RunController.h"

#include "PatrolError.h"
#include "SafeWrite.h"
#include "ZoneEditor.h"
#include "ZoneListModel.h"
#include "env/PatrolGraph.h"
#include "grid/GridExport.h"
#include "grid/PointTransformer.h"

#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonObject>
#include <QSettings>
#include <QStandardPaths>
#include <QUndoStack>

#include <algorithm>
#include <cmath>

namespace patrol::studio {

namespace {

constexpr int kRecentProjects = 8;

// The statistics as "key,value" rows: a spreadsheet opens them without a JSON reader.
void writeStatisticsCsv(const GridBuildResult &result, const QString &path)
{
    const QJsonObject stats = result.statistics.toJson();
    QByteArray csv("key,value\n");
    for (auto it = stats.begin(); it != stats.end(); ++it) {
        const QJsonValue v = it.value();
        const double d = v.toDouble();
        QStringList parts; // arrays (the box rows and cols, the road types left out) space-separated
        for (const QJsonValue &x : v.toArray())
            parts << (x.isString() ? x.toString() : QString::number(x.toInteger()));
        const QByteArray value = v.isArray() ? parts.join(QLatin1Char(' ')).toUtf8()
                                 : !v.isDouble() ? v.toVariant().toString().toUtf8()
                                 : (d == std::floor(d) && std::abs(d) < 1e15) ? QByteArray::number(static_cast<qint64>(d))
                                                                              : shortestDouble(d);
        csv += it.key().toUtf8() + ',' + (value.contains(',') ? '"' + value + '"' : value) + '\n';
    }
    writeFileAtomically(path, csv, QStringLiteral("statistics file %1: cannot be written").arg(path));
}

void writeGrid(const GridBuildResult &result, const QString &path, const QString &suffix)
{
    if (suffix == QLatin1String("gpkg"))
        GridExport::writeGeoPackage(result, path);
    else if (suffix == QLatin1String("jsonl"))
        result.cells.writeJsonl(path);
    else if (suffix == QLatin1String("json"))
        GridExport::writeStatistics(result, path);
    else
        writeStatisticsCsv(result, path);
}

} // namespace

StudioSession::StudioSession(GridBuildTask::Function builder, GridBuildTask::Function previewer, QObject *parent)
    : QObject(parent)
{
    m_task = new GridBuildTask(std::move(builder), this);
    m_task->setPreviewFunction(std::move(previewer));
    m_zones = new ZoneListModel(this);
    m_zoneEditor = new ZoneEditor(m_zones, this);
    m_exportTask = new StudioTask<QString>(this);
    m_cityTask = new StudioTask<SyntheticCityResult>(this);
    m_training = new RunController(this);
    m_backgrounds = new BackgroundLoader(this);
    connect(m_backgrounds, &BackgroundLoader::loadFailed, this, [this](const QString &path, const QString &message) {
        if (m_addedBackgrounds.contains(path))
            reportError(message);
        else
            Q_EMIT warningReported(message);
    });

    connect(m_zones, &ZoneListModel::zonesChanged, this, &StudioSession::onZonesChanged);
    connect(m_zoneEditor, &ZoneEditor::zonesAdded, this, &StudioSession::selectAddedZone);
    connect(m_zoneEditor->undoStack(), &QUndoStack::cleanChanged, this, &StudioSession::updateModified);
    connect(m_zoneEditor, &ZoneEditor::errorReported, this, &StudioSession::reportError);
    connect(m_zoneEditor, &ZoneEditor::editRejected, this, &StudioSession::warningReported);
    connect(m_task, &GridBuildTask::finished, this, &StudioSession::onBuilt);
    connect(m_task, &GridBuildTask::failed, this, &StudioSession::reportError);
    connect(m_exportTask, &StudioTaskBase::failed, this, &StudioSession::reportError);
    connect(m_training, &RunController::errorReported, this, &StudioSession::reportError);
    connect(m_training, &RunController::runStarted, this, [this](const QString &runDir) { addRun(runDir); });
    connect(m_cityTask, &StudioTaskBase::failed, this, [this](const QString &message) {
        Q_EMIT statusMessage(QString(), 0);
        reportError(message);
    });
}

StudioSession::~StudioSession()
{
    // The tasks' result handlers use the session's members: no job may finish into a half-destroyed session.
    m_task->cancelAndWait();
    m_exportTask->cancelAndWait();
    m_cityTask->cancelAndWait();
}

QUndoStack *StudioSession::undoStack() const
{
    return m_zoneEditor->undoStack();
}

std::shared_ptr<const CellTable> StudioSession::cells() const
{
    // Aliasing: the table lives as long as the result that holds it.
    return m_result && m_result->cells.size() > 0 ? std::shared_ptr<const CellTable>(m_result, &m_result->cells) : nullptr;
}

void StudioSession::reportError(const QString &message)
{
    Q_EMIT errorReported(message);
}

bool StudioSession::openProject(const QString &path)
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
    if (m_recoveryPrompt && QFileInfo::exists(side) && QFileInfo(side).lastModified() >= QFileInfo(path).lastModified()) {
        if (m_recoveryPrompt(path, side)) {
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

void StudioSession::newProject()
{
    removeAutosave(); // the changes were saved or discarded on purpose
    installProject(StudioProject(), QString(), false);
    Q_EMIT statusMessage(tr("New project: open streets and crimes (File menu), draw a zone, then build the grid"), 10000);
}

void StudioSession::newProjectFrom(StudioProject project)
{
    removeAutosave();
    installProject(std::move(project), QString(), true);
}

void StudioSession::installProject(StudioProject project, const QString &path, bool modified)
{
    m_task->cancel();
    m_loading = true;
    m_project = std::move(project);
    m_result.reset();
    m_graph.reset();
    m_training->setCells(nullptr);
    m_toLonLat.reset();
    m_zoneEditor->setToLonLat(nullptr);
    m_zoneEditor->undoStack()->clear();
    m_addedBackgrounds.clear();
    m_backgrounds->setPlace(0, QRectF());
    m_backgrounds->setSources(m_project.backgrounds);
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
    setProjectPath(path);
    m_dirty = modified;
    locateMissingFiles();
    m_modified = isModified();
    // Still loading: the docks that take the project's settings echo them back, which is no edit.
    Q_EMIT projectChanged();
    Q_EMIT modifiedChanged(m_modified);
    Q_EMIT runsChanged(m_project.runs);
    Q_EMIT sweepsChanged(m_project.sweeps);
    m_loading = false;
    refreshGrid();
}

void StudioSession::setProjectPath(const QString &path)
{
    m_projectPath = path;
    m_training->setRunsFolder(runsFolder());
    FileDialogFolder::setProjectFolder(path.isEmpty() ? QString() : QFileInfo(path).absolutePath());
    Q_EMIT projectPathChanged(path);
}

bool StudioSession::isModified() const
{
    return m_dirty || !m_zoneEditor->undoStack()->isClean();
}

void StudioSession::updateModified()
{
    if (m_modified == isModified())
        return;
    m_modified = isModified();
    Q_EMIT modifiedChanged(m_modified);
}

void StudioSession::setDirty(bool dirty)
{
    m_dirty = dirty;
    updateModified();
}

void StudioSession::markModified()
{
    if (!m_loading)
        setDirty(true);
}

QString StudioSession::runsFolder() const
{
    // Next to the project file ("city.patrolproj" -> "city-runs/"); an unsaved project trains into
    // the application's data folder.
    if (m_projectPath.isEmpty())
        return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + QStringLiteral("/runs");
    const QFileInfo info(m_projectPath);
    return info.absolutePath() + QLatin1Char('/') + info.completeBaseName() + QStringLiteral("-runs");
}

bool StudioSession::saveProject(const QString &path)
{
    try {
        m_project.save(path);
    } catch (const PatrolError &e) {
        reportError(e.message());
        return false;
    }
    const QString previousSide = autosavePath();
    setProjectPath(QFileInfo(path).absoluteFilePath());
    QFile::remove(previousSide);
    QFile::remove(autosavePath());
    m_zoneEditor->undoStack()->setClean();
    setDirty(false);
    addRecentProject(m_projectPath);
    Q_EMIT statusMessage(tr("Saved %1").arg(QDir::toNativeSeparators(path)), 5000);
    return true;
}

bool StudioSession::newSyntheticCity(const SyntheticCityConfig &config, const QString &folder, const QString &name)
{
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
    Q_EMIT statusMessage(tr("Generating the synthetic city…"), 0);
    // SyntheticCity writes a temporary file and renames it over the target: a failed generation
    // leaves no half-written city behind.
    m_cityTask->startJob(
        [config, gpkg](Feedback *feedback) { return SyntheticCity::generate(config, gpkg, feedback); },
        [this, zoneName = config.zoneName, projectPath, name](const SyntheticCityResult &city) {
            // The city's layers, as SyntheticCityResult::gridRequest names them.
            const GridRequest layers = city.gridRequest();
            StudioProject project;
            project.name = name;
            project.streets = layers.streets;
            project.crimes = layers.crimes;
            project.zones.push_back(ProjectZone{zoneName, layers.zone});
            try {
                project.save(projectPath);
            } catch (const PatrolError &e) {
                reportError(e.message());
                return;
            }
            if (openProject(projectPath)) // builds the grid
                Q_EMIT syntheticCityCreated(projectPath);
        });
    return true;
}

bool StudioSession::exportGrid(const QString &path)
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
    m_exportTask->startJob(
        [result, path, suffix](Feedback *) {
            writeGrid(*result, path, suffix);
            return path;
        },
        [this](const QString &written) {
            Q_EMIT statusMessage(tr("Exported %1").arg(QDir::toNativeSeparators(written)), 5000);
            Q_EMIT gridExported(written);
        });
    return true;
}

QString StudioSession::autosavePath() const
{
    if (!m_projectPath.isEmpty())
        return m_projectPath + QStringLiteral(".autosave");
    const QString dir = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
    QDir().mkpath(dir);
    return dir + QStringLiteral("/untitled.patrolproj.autosave");
}

bool StudioSession::autosave()
{
    if (!isModified())
        return false;
    const QString path = autosavePath();
    try {
        m_project.save(path);
    } catch (const PatrolError &e) {
        Q_EMIT statusMessage(tr("Autosave failed: %1").arg(e.message()), 10000);
        return false;
    }
    Q_EMIT autosaved(path);
    return true;
}

void StudioSession::removeAutosave()
{
    QFile::remove(autosavePath());
}

QStringList StudioSession::recentProjects() const
{
    return QSettings().value(QStringLiteral("recentProjects")).toStringList();
}

void StudioSession::addRecentProject(const QString &path)
{
    QStringList recent = recentProjects();
    recent.removeAll(path);
    recent.prepend(path);
    while (recent.size() > kRecentProjects)
        recent.removeLast();
    QSettings().setValue(QStringLiteral("recentProjects"), recent);
    Q_EMIT recentProjectsChanged();
}

void StudioSession::locateMissingFiles()
{
    // Each missing file may be located; the rest of the project opens either way.
    const auto check = [this](const QString &role, QString &path) {
        if (path.isEmpty() || QFileInfo::exists(path))
            return;
        Q_EMIT missingFile(role, path);
        Q_EMIT statusMessage(tr("The %1 file %2 is missing").arg(role, QDir::toNativeSeparators(path)), 10000);
        if (!m_fileLocator)
            return;
        const QString found = m_fileLocator(role, path);
        if (!found.isEmpty()) {
            path = found;
            m_dirty = true;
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
}

void StudioSession::setStreets(const StreetSource &streets)
{
    m_project.streets = streets;
    sourcesChanged();
}

void StudioSession::setCrimes(const CrimeSource &crimes)
{
    m_project.crimes = crimes;
    sourcesChanged();
}

void StudioSession::setScenario(const GridParameters &scenario)
{
    m_project.scenario = scenario;
    markModified();
}

void StudioSession::setFilter(const CrimeFilter &filter)
{
    m_project.filter = filter;
    markModified();
    // σ comes from the filtered crimes: rebuild the grid on show (a build takes well under a
    // second, and a newer start cancels the running one).
    if (m_result && !m_project.zones.empty() && !m_loading)
        buildGrid();
}

void StudioSession::setStyle(const MapStyle &style)
{
    m_project.style = style;
    markModified();
}

void StudioSession::setBackgrounds(const std::vector<BackgroundSource> &backgrounds)
{
    if (backgrounds == m_project.backgrounds)
        return;
    m_addedBackgrounds.clear();
    for (const BackgroundSource &b : backgrounds)
        if (std::none_of(m_project.backgrounds.begin(), m_project.backgrounds.end(), [&](const BackgroundSource &old) { return old.path == b.path; }))
            m_addedBackgrounds << b.path;
    m_project.backgrounds = backgrounds;
    markModified();
    m_backgrounds->setSources(backgrounds);
}

void StudioSession::selectZone(int row)
{
    if (row < 0 || row >= m_zones->rowCount())
        return;
    if (row != m_project.selectedZone)
        markModified();
    m_project.selectedZone = row;
    Q_EMIT selectedZoneChanged(row);
}

void StudioSession::selectAddedZone(int row)
{
    // The selection that follows an added zone belongs to that edit: undoing it leaves the
    // project as saved.
    if (row < 0 || row >= m_zones->rowCount())
        return;
    m_project.selectedZone = row;
    Q_EMIT selectedZoneChanged(row);
}

void StudioSession::addRun(const QString &runDir)
{
    if (m_project.runs.contains(runDir))
        return; // a resumed run
    m_project.runs << runDir;
    markModified();
    Q_EMIT runsChanged(m_project.runs);
}

void StudioSession::removeRun(const QString &runDir)
{
    const QString removed = QFileInfo(runDir).absoluteFilePath();
    if (m_project.runs.removeIf([&](const QString &run) { return QFileInfo(run).absoluteFilePath() == removed; }) == 0)
        return;
    markModified();
    Q_EMIT runsChanged(m_project.runs);
}

void StudioSession::addSweep(const QString &sweepDir)
{
    const QString added = QFileInfo(sweepDir).absoluteFilePath();
    if (std::any_of(m_project.sweeps.begin(), m_project.sweeps.end(), [&](const QString &s) { return QFileInfo(s).absoluteFilePath() == added; }))
        return;
    m_project.sweeps << added;
    markModified();
    Q_EMIT sweepsChanged(m_project.sweeps);
}

void StudioSession::removeSweep(const QString &sweepDir)
{
    const QString removed = QFileInfo(sweepDir).absoluteFilePath();
    if (m_project.sweeps.removeIf([&](const QString &s) { return QFileInfo(s).absoluteFilePath() == removed; }) == 0)
        return;
    markModified();
    Q_EMIT sweepsChanged(m_project.sweeps);
}

void StudioSession::onZonesChanged()
{
    // Edits reach the model only through the zone history, which tracks whether they are saved.
    m_project.zones = m_zones->projectZones();
    const int count = m_zones->rowCount();
    if (m_project.selectedZone >= count)
        m_project.selectedZone = count - 1;
    if (m_project.selectedZone < 0 && count > 0)
        m_project.selectedZone = 0;
    Q_EMIT zonesChanged();
}

void StudioSession::buildGrid()
{
    if (m_project.zones.empty()) {
        reportError(tr("Build grid: the project has no zone; draw or import one first"));
        return;
    }
    Q_EMIT statusMessage(tr("Building the grid…"), 0);
    m_buildZone = m_project.selectedZone;
    m_task->start(m_project.gridRequest(m_buildZone));
}

void StudioSession::cancelBuild()
{
    m_task->cancel();
}

void StudioSession::refreshGrid()
{
    if (!m_project.zones.empty()) {
        buildGrid();
    } else if (!m_project.streets.path.isEmpty()) {
        Q_EMIT statusMessage(tr("Reading the streets and crimes…"), 0);
        m_buildZone = -1;
        m_task->startPreview(m_project.gridRequest());
    }
}

void StudioSession::sourcesChanged()
{
    setDirty(true);
    refreshGrid();
}

void StudioSession::onBuilt(std::shared_ptr<const GridBuildResult> result, std::shared_ptr<const PatrolGraph> graph)
{
    m_result = std::move(result);
    try {
        m_toLonLat = m_result->epsg > 0 ? std::make_unique<PointTransformer>(m_result->epsg, 4326) : nullptr;
    } catch (const PatrolError &) {
        m_toLonLat.reset();
    }
    m_zoneEditor->setToLonLat(m_toLonLat.get());
    // One graph per grid (built by the task's worker) for every dock that runs episodes on it.
    m_graph = std::move(graph);
    m_training->setCells(cells(), m_result->zone.name);
    m_backgrounds->setPlace(m_result->epsg, BackgroundLoader::areaAround(*m_result));
    // A zone read from a file gets its outline (in the working CRS) from the build; that is no edit.
    if (m_buildZone >= 0 && m_buildZone < m_zones->rowCount() && m_zones->entry(m_buildZone).ring.empty() && !m_result->zone.rings.empty()) {
        ZoneEntry entry = m_zones->entry(m_buildZone);
        entry.ring = m_result->zone.rings[0];
        const bool wasLoading = std::exchange(m_loading, true);
        m_zones->replaceEntry(m_buildZone, entry);
        m_loading = wasLoading;
    }
    Q_EMIT gridChanged(m_result);
}

} // namespace patrol::studio
