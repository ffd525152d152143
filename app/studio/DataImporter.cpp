#include "DataImporter.h"

#include "CsvImportDialog.h"
#include "FileDialogFolder.h"
#include "OpenLayerDialog.h"
#include "PatrolError.h"
#include "RoadTypesDialog.h"
#include "StudioSession.h"
#include "ZoneEditor.h"
#include "ZoneImportDialog.h"
#include "grid/RoadTypes.h"
#include "grid/UnreadableFileError.h"
#include "grid/ZoneCatalog.h"

#include <QFileDialog>
#include <QFileInfo>

#include <algorithm>

namespace patrol::studio {

DataImporter::DataImporter(StudioSession *session, QWidget *dialogParent, bool showDialogs, QObject *parent)
    : QObject(parent), m_session(session), m_dialogParent(dialogParent), m_showDialogs(showDialogs)
{
}

bool DataImporter::isCsvFile(const QString &path)
{
    const QString suffix = QFileInfo(path).suffix().toLower();
    return suffix == QLatin1String("csv") || suffix == QLatin1String("tsv");
}


std::optional<std::vector<VectorLayerInfo>> DataImporter::listLayers(const QString &path, const QString &action)
{
    try {
        return VectorLayerInfo::list(path);
    } catch (const UnreadableFileError &e) {
        const QString reason = e.gdalReason().isEmpty() ? tr("no driver recognises it") : e.gdalReason();
        m_session->reportError(tr("%1: %2 is not a map file that PatrolStudio can read (GDAL: %3)").arg(action, path, reason));
    } catch (const PatrolError &e) {
        m_session->reportError(tr("%1: %2").arg(action, e.message()));
    }
    return std::nullopt;
}

std::optional<QString> DataImporter::chooseLayer(const QString &path, VectorLayerInfo::Kind kind, const QString &role)
{
    const QString action = tr("Open %1").arg(role);
    const std::optional<std::vector<VectorLayerInfo>> listed = listLayers(path, action);
    if (!listed)
        return std::nullopt;
    const std::vector<VectorLayerInfo> &layers = *listed;
    if (layers.empty()) {
        m_session->reportError(tr("Open %1: the file %2 has no layer").arg(role, path));
        return std::nullopt;
    }
    if (layers.size() == 1)
        return layers[0].name;
    if (m_showDialogs) {
        OpenLayerDialog dialog(path, layers, kind, m_dialogParent);
        if (dialog.exec() != QDialog::Accepted || dialog.selectedLayer().isEmpty())
            return std::nullopt;
        return dialog.selectedLayer();
    }
    const int index = VectorLayerInfo::firstOfKind(layers, kind);
    if (index < 0) {
        m_session->reportError(tr("Open %1: the file %2 has no layer of that geometry").arg(role, path));
        return std::nullopt;
    }
    return layers[index].name;
}

std::optional<VectorLayerInfo> DataImporter::checkLayerKind(const QString &path, const QString &layer, VectorLayerInfo::Kind wanted)
{
    // The project's source changes only once the file is known to hold the right geometry: a
    // refused file must leave the streets or crimes (and the map built from them) as they were.
    const bool streets = wanted == VectorLayerInfo::Kind::Line;
    const QString action = streets ? tr("Open streets") : tr("Open crimes");
    const std::optional<std::vector<VectorLayerInfo>> layers = listLayers(path, action);
    if (!layers)
        return std::nullopt;
    const auto it = std::find_if(layers->begin(), layers->end(), [&](const VectorLayerInfo &l) { return l.name == layer; });
    if (it == layers->end()) {
        m_session->reportError(tr("%1: the file %2 has no layer “%3”").arg(action, path, layer));
        return std::nullopt;
    }
    switch (it->kind) {
    case VectorLayerInfo::Kind::Point:
        if (streets) {
            m_session->reportError(tr("Open streets: the layer “%1” of %2 holds points, not street lines. "
                                      "If these are crimes, open them with File > Open Crimes.")
                                       .arg(layer, path));
            return std::nullopt;
        }
        return *it;
    case VectorLayerInfo::Kind::Line:
        if (!streets) {
            m_session->reportError(tr("Open crimes: the layer “%1” of %2 holds lines, not crime points. "
                                      "If these are streets, open them with File > Open Streets.")
                                       .arg(layer, path));
            return std::nullopt;
        }
        return *it;
    case VectorLayerInfo::Kind::Polygon:
        m_session->reportError((streets ? tr("Open streets: the layer “%1” of %2 holds polygons, not street lines. "
                                             "If it is a zone outline, import it with Zone > Import Zones.")
                                        : tr("Open crimes: the layer “%1” of %2 holds polygons, not crime points. "
                                             "If it is a zone outline, import it with Zone > Import Zones."))
                                   .arg(layer, path));
        return std::nullopt;
    case VectorLayerInfo::Kind::None:
        m_session->reportError(tr("%1: the layer “%2” of %3 has no geometry").arg(action, layer, path));
        return std::nullopt;
    case VectorLayerInfo::Kind::Other:
        break;
    }
    // A layer of mixed geometries: its features tell (the grid builder reads only the lines, or
    // only the points, of such a layer).
    try {
        if (VectorLayerInfo::holdsKind(path, layer, wanted))
            return *it;
    } catch (const PatrolError &e) {
        m_session->reportError(tr("%1: %2").arg(action, e.message()));
        return std::nullopt;
    }
    m_session->reportError(streets ? tr("Open streets: the layer “%1” of %2 holds no street lines (LineString or MultiLineString).").arg(layer, path)
                                   : tr("Open crimes: the layer “%1” of %2 holds no crime points (Point or MultiPoint).").arg(layer, path));
    return std::nullopt;
}

bool DataImporter::openStreets(const QString &path, const QString &layer)
{
    if (!QFileInfo::exists(path)) {
        m_session->reportError(tr("Open streets: the file %1 does not exist").arg(path));
        return false;
    }
    QString chosen = layer;
    if (chosen.isEmpty()) {
        const std::optional<QString> picked = chooseLayer(path, VectorLayerInfo::Kind::Line, tr("streets"));
        if (!picked)
            return false;
        chosen = *picked;
    }
    const std::optional<VectorLayerInfo> checked = checkLayerKind(path, chosen, VectorLayerInfo::Kind::Line);
    if (!checked)
        return false;
    StreetSource streets = m_session->project().streets;
    const bool sameFile = streets.path == QFileInfo(path).absoluteFilePath() && streets.layer == chosen;
    streets.path = QFileInfo(path).absoluteFilePath();
    streets.layer = chosen;
    streets.crs.clear(); // another file: its own CRS
    if (!sameFile)
        streets.excludedRoadTypes.clear();
    // Streets that say their road kind (OpenStreetMap's highway tag): ask which kinds count.
    if (m_showDialogs && checked->fields.contains(QStringLiteral("highway"))) {
        RoadTypesDialog dialog(m_dialogParent);
        dialog.setExcluded(streets.excludedRoadTypes);
        if (dialog.exec() == QDialog::Accepted)
            streets.excludedRoadTypes = dialog.excluded();
    }
    m_session->setStreets(streets);
    return true;
}

bool DataImporter::setExcludedRoadTypes(const QStringList &excluded)
{
    StreetSource streets = m_session->project().streets;
    if (streets.path.isEmpty()) {
        m_session->reportError(tr("Road types: open the streets first"));
        return false;
    }
    try {
        streets.excludedRoadTypes = RoadTypes::normalised(excluded, QStringLiteral("road types"));
    } catch (const PatrolError &e) {
        m_session->reportError(e.message());
        return false;
    }
    if (streets.excludedRoadTypes == m_session->project().streets.excludedRoadTypes)
        return true;
    m_session->setStreets(streets);
    return true;
}

void DataImporter::askRoadTypes()
{
    if (m_session->project().streets.path.isEmpty()) {
        m_session->reportError(tr("Road types: open the streets first"));
        return;
    }
    RoadTypesDialog dialog(m_dialogParent);
    dialog.setExcluded(m_session->project().streets.excludedRoadTypes);
    if (dialog.exec() == QDialog::Accepted)
        setExcludedRoadTypes(dialog.excluded());
}

bool DataImporter::openCrimes(const CrimeSource &source)
{
    if (!QFileInfo::exists(source.path)) {
        m_session->reportError(tr("Open crimes: the file %1 does not exist").arg(source.path));
        return false;
    }
    CrimeSource crimes = source;
    crimes.path = QFileInfo(source.path).absoluteFilePath();
    if (!isCsvFile(crimes.path)) {
        if (crimes.layer.isEmpty()) {
            const std::optional<QString> picked = chooseLayer(crimes.path, VectorLayerInfo::Kind::Point, tr("crimes"));
            if (!picked)
                return false;
            crimes.layer = *picked;
        }
        if (!checkLayerKind(crimes.path, crimes.layer, VectorLayerInfo::Kind::Point))
            return false;
    }
    m_session->setCrimes(crimes);
    return true;
}

bool DataImporter::importCsvCrimes(const QString &path)
{
    CsvImportDialog dialog(path, m_dialogParent);
    if (!dialog.isReadable()) {
        m_session->reportError(dialog.errorText());
        return false;
    }
    if (m_showDialogs && dialog.exec() != QDialog::Accepted)
        return false;
    return openCrimes(dialog.crimeSource());
}

int DataImporter::openDroppedFiles(const QStringList &paths)
{
    int taken = 0;
    for (const QString &path : paths) {
        if (isCsvFile(path)) {
            taken += importCsvCrimes(path) ? 1 : 0;
            continue;
        }
        const std::optional<std::vector<VectorLayerInfo>> listed = listLayers(path, tr("Dropped file"));
        if (!listed)
            continue;
        const std::vector<VectorLayerInfo> &layers = *listed;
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
            m_session->zoneEditor()->importZone(path, {}, {}, layers.size() == 1 ? QString() : layer);
            ++taken;
            break;
        default:
            m_session->reportError(tr("Dropped file %1: no line, point or polygon layer").arg(path));
        }
    }
    return taken;
}

void DataImporter::importZonesFrom(const QString &path)
{
    const std::optional<QString> layer = chooseLayer(path, VectorLayerInfo::Kind::Polygon, tr("zones"));
    if (!layer)
        return;
    ZoneCatalog catalog;
    try {
        catalog = ZoneCatalog::read(path, *layer);
    } catch (const PatrolError &e) {
        m_session->reportError(e.message());
        return;
    }
    if (catalog.features.size() == 1) {
        m_session->zoneEditor()->importZone(path, {}, {}, catalog.layer);
        return;
    }
    if (!m_showDialogs)
        return; // several features and no one to choose among them: nothing is guessed
    ZoneImportDialog dialog(std::move(catalog), m_dialogParent);
    if (dialog.exec() == QDialog::Accepted)
        m_session->zoneEditor()->importZones(path, dialog.nameField(), dialog.selectedValues(), *layer);
}

void DataImporter::askStreets()
{
    const QString path = QFileDialog::getOpenFileName(m_dialogParent, tr("Open Streets"), FileDialogFolder::start(QStringLiteral("streets")),
                                                      tr("Vector files (*.shp *.gpkg *.geojson *.json *.osm *.osm.bz2 *.pbf *.fgb *.kml *.gml);;All files (*)"));
    FileDialogFolder::remember(QStringLiteral("streets"), path);
    if (!path.isEmpty())
        openStreets(path);
}

void DataImporter::askCrimes()
{
    const QString path = QFileDialog::getOpenFileName(m_dialogParent, tr("Open Crimes"), FileDialogFolder::start(QStringLiteral("crimes")),
                                                      tr("Point layers and tables (*.shp *.gpkg *.geojson *.json *.csv *.tsv *.fgb *.kml *.gml);;All files (*)"));
    FileDialogFolder::remember(QStringLiteral("crimes"), path);
    if (path.isEmpty())
        return;
    if (isCsvFile(path))
        importCsvCrimes(path);
    else
        openCrimes(CrimeSource{path, {}, {}, {}, {}, {}, {}});
}

void DataImporter::askZones()
{
    const QString path = QFileDialog::getOpenFileName(m_dialogParent, tr("Import Zone"), FileDialogFolder::start(QStringLiteral("zones")),
                                                      tr("Polygon layers (*.geojson *.json *.gpkg *.shp *.fgb *.kml);;All files (*)"));
    FileDialogFolder::remember(QStringLiteral("zones"), path);
    if (!path.isEmpty())
        importZonesFrom(path);
}

} // namespace patrol::studio
