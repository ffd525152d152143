#pragma once

#include "MapStyle.h"
#include "grid/BackgroundSource.h"
#include "grid/GridRequest.h"

#include <QDir>
#include <QJsonObject>
#include <QString>
#include <QStringList>

#include <vector>

namespace patrol::studio {

// A patrol zone of the project: a polygon file (optionally one feature chosen by attribute) or a
// polygon drawn in the studio, kept as WKT in EPSG:4326.
struct ProjectZone
{
    QString name;
    ZoneSource source;
    friend bool operator==(const ProjectZone &a, const ProjectZone &b)
    {
        return a.name == b.name && a.source.path == b.source.path && a.source.layer == b.source.layer
               && a.source.attribute == b.source.attribute && a.source.value == b.source.value && a.source.wkt == b.source.wkt;
    }
};

// The .patrolproj file: JSON, versioned, with every data path relative to the project file.
//   {"format": "patrolstudio-project", "version": 1, "name": ...,
//    "streets": {"path", "layer"}, "crimes": {"path", "layer", "x_column", "y_column", "crs",
//    "type_field", "date_field"}, "zones": [{"name", "path", "layer", "attribute", "value", "wkt"}],
//    "selected_zone": 0, "scenario": {"cell_size", "steps", "snap_distance"},
//    "filter": {"types": [], "from", "to"}, "style": MapStyle::toJson(), "runs": [paths],
//    "sweeps": [sweep folders], "backgrounds": [BackgroundSource::toJson(), first at the bottom]}
// In memory the paths are absolute.
struct StudioProject
{
    static constexpr int currentVersion = 1;
    static constexpr const char *formatName = "patrolstudio-project";

    QString name;
    StreetSource streets;
    CrimeSource crimes;
    std::vector<ProjectZone> zones;
    int selectedZone = 0;
    GridParameters scenario;
    CrimeFilter filter;
    MapStyle style;
    QStringList runs;
    QStringList sweeps; // folders of `patrol sweep plan` (or the Training panel's Plan Sweep)
    std::vector<BackgroundSource> backgrounds; // under the heat map, the first at the bottom

    // The request that builds the grid of one zone (the selected one by default).
    GridRequest gridRequest(int zone = -1) const;

    // Paths relative to `base` (the project file's folder).
    QJsonObject toJson(const QDir &base) const;
    // Throws PatrolError naming `file` and the field when the object is not a project this version
    // reads (wrong format, newer version, wrong types).
    static StudioProject fromJson(const QJsonObject &object, const QDir &base, const QString &file);

    // Reads a project; throws PatrolError for a missing, corrupt or future-version file.
    static StudioProject load(const QString &path);
    // Writes through QSaveFile: a failure leaves the previous file as it was. Throws PatrolError.
    void save(const QString &path) const;

    friend bool operator==(const StudioProject &a, const StudioProject &b);
};

} // namespace patrol::studio
