#pragma once

#include "grid/GridRequest.h"
#include "grid/VectorLayerInfo.h"

#include <QObject>
#include <QString>
#include <QStringList>

#include <optional>
#include <vector>

class QWidget;

namespace patrol::studio {

class StudioSession;

// Brings data files into the session's project: streets, crimes (with the CSV column dialog),
// zones from a polygon layer (with the zone chooser), and files dropped on the map. It picks the
// layer of a multi-layer file (asking with dialogs, else the first of the right kind) and checks
// that the file exists; the session then takes the source and rebuilds. Errors go through the
// session's errorReported, so that every front end sees them in one place.
class DataImporter : public QObject
{
    Q_OBJECT
public:
    // `dialogParent` parents the file, layer and CSV dialogs; without dialogs none is shown.
    DataImporter(StudioSession *session, QWidget *dialogParent, bool showDialogs, QObject *parent = nullptr);

    // Sets the project's streets or crimes and rebuilds the grid (when there is a zone). An empty
    // layer: the layer chooser (dialogs) or the first layer of the right kind. False (and
    // errorReported) when the file cannot be read, has no such layer, or the layer holds another
    // geometry (points as streets, lines as crimes); the project is then left as it was.
    bool openStreets(const QString &path, const QString &layer = {});
    bool openCrimes(const CrimeSource &source);
    // A CSV or TSV table of crimes: the column dialog (with dialogs), then openCrimes.
    bool importCsvCrimes(const QString &path);
    // A line layer becomes the streets, a point layer or a CSV the crimes, a polygon layer is
    // imported as a zone. Returns how many files were taken.
    int openDroppedFiles(const QStringList &paths);
    // The zones of a polygon file: one feature is added directly, several through the chooser.
    void importZonesFrom(const QString &path);

    // The road kinds left out of the streets (RoadTypes names): the project's streets keep the
    // choice and the grid is built again. False (and errorReported) without streets.
    bool setExcludedRoadTypes(const QStringList &excluded);
    // File > Road Types…: the road-type dialog for the current streets.
    void askRoadTypes();

    // The File and Zone menus: a file dialog, then the import above.
    void askStreets();
    void askCrimes();
    void askZones();

    static bool isCsvFile(const QString &path);

private:
    // The layers of `path`; empty optional (and errorReported, prefixed with `action`) when
    // GDAL cannot read it.
    std::optional<std::vector<VectorLayerInfo>> listLayers(const QString &path, const QString &action);
    // The layer of `path` to read for `kind` (empty optional: canceled or none fits).
    std::optional<QString> chooseLayer(const QString &path, VectorLayerInfo::Kind kind, const QString &role);
    // The layer, when `layer` of `path` can be the streets (wanted Line) or the crimes (wanted
    // Point); none (and errorReported, with the menu command the file seems meant for) when it cannot.
    std::optional<VectorLayerInfo> checkLayerKind(const QString &path, const QString &layer, VectorLayerInfo::Kind wanted);

    StudioSession *m_session;
    QWidget *m_dialogParent;
    bool m_showDialogs;
};

} // namespace patrol::studio
