#include "GridCommand.h"

#include "ProgressBar.h"

#include "CellTable.h"
#include "Feedback.h"
#include "OutputSet.h"
#include "PatrolError.h"
#include "grid/GridBuilder.h"
#include "grid/GridExport.h"
#include "grid/ReferenceCellImport.h"
#include "grid/RoadTypes.h"

#include <QDate>
#include <QFile>
#include <QFileInfo>
#include <QHash>
#include <QTextStream>

#include <cstdio>
#include <unistd.h>

namespace patrol::cli {

namespace {

// Flags that take a value, and flags that do not.
const QStringList kValueFlags{
    QStringLiteral("--streets"),     QStringLiteral("--streets-layer"),  QStringLiteral("--streets-crs"),
    QStringLiteral("--crimes"),      QStringLiteral("--crimes-layer"),   QStringLiteral("--crimes-x"),
    QStringLiteral("--crimes-y"),    QStringLiteral("--crimes-crs"),     QStringLiteral("--crimes-type"),
    QStringLiteral("--crimes-date"), QStringLiteral("--zone"),           QStringLiteral("--zone-layer"),
    QStringLiteral("--zone-where"),  QStringLiteral("--zone-crs"),       QStringLiteral("--zone-wkt"),
    QStringLiteral("--cell"),        QStringLiteral("--steps"),          QStringLiteral("--snap"),
    QStringLiteral("--out"),         QStringLiteral("--gpkg"),           QStringLiteral("--stats"),
    QStringLiteral("--reference-cells"), QStringLiteral("--zone-id"), QStringLiteral("--filter-types"),
    QStringLiteral("--filter-from"), QStringLiteral("--filter-to"), QStringLiteral("--exclude-roads")};
const QStringList kSwitches{QStringLiteral("--help"), QStringLiteral("-h"), QStringLiteral("--keep-node-zero-edges"),
                            QStringLiteral("--quiet")};

double number(const QHash<QString, QString> &values, const QString &flag, double fallback)
{
    if (!values.contains(flag))
        return fallback;
    bool ok = false;
    const double v = values.value(flag).toDouble(&ok);
    if (!ok)
        throw PatrolError(QStringLiteral("%1 \"%2\": expected a number").arg(flag, values.value(flag)));
    return v;
}

int integer(const QHash<QString, QString> &values, const QString &flag, int fallback)
{
    if (!values.contains(flag))
        return fallback;
    bool ok = false;
    const int v = values.value(flag).toInt(&ok);
    if (!ok)
        throw PatrolError(QStringLiteral("%1 \"%2\": expected a whole number").arg(flag, values.value(flag)));
    return v;
}

QString text(double v)
{
    return QString::fromLatin1(shortestDouble(v));
}

void printStatistics(QTextStream &out, const GridBuildResult &result)
{
    const GridStatistics &s = result.statistics;
    const auto row = [&](const QString &label, const QString &value) { out << "  " << label.leftJustified(40) << value << "\n"; };
    out << "Grid statistics\n";
    row(QStringLiteral("working CRS"), s.workingCrs);
    row(QStringLiteral("cell size (m)"), text(result.cellSize));
    row(QStringLiteral("box (rows x cols)"), QStringLiteral("%1 x %2 (rows %3..%4, cols %5..%6)")
                                                 .arg(s.boxRowMax - s.boxRowMin + 1).arg(s.boxColMax - s.boxColMin + 1)
                                                 .arg(s.boxRowMin).arg(s.boxRowMax).arg(s.boxColMin).arg(s.boxColMax));
    row(QStringLiteral("M (kept nodes)"), QString::number(s.keptNodes));
    row(QStringLiteral("zone nodes |C|"), QString::number(s.zoneNodes));
    row(QStringLiteral("auxiliary nodes"), QString::number(s.auxiliaryNodes));
    row(QStringLiteral("edges (undirected)"), QString::number(s.edges));
    row(QStringLiteral("walkable cells (whole map)"), QString::number(s.walkableCells));
    if (s.streetFeatures > 0)
        row(QStringLiteral("street features / segments"), QStringLiteral("%1 / %2").arg(s.streetFeatures).arg(s.streetSegments));
    if (!s.excludedRoadTypes.isEmpty())
        row(QStringLiteral("road types left out"), QStringLiteral("%1 (%2 line features)").arg(s.excludedRoadTypes.join(QStringLiteral(", "))).arg(s.streetFeaturesExcludedByRoadType));
    if (s.zoneAreaKm2 > 0.0) {
        row(QStringLiteral("zone area (km²)"), text(s.zoneAreaKm2));
        row(QStringLiteral("crime density (per km² of zone)"), text(s.crimeDensityPerKm2));
    }
    row(QStringLiteral("crime points"), QString::number(s.crimePoints));
    row(QStringLiteral("crimes kept"), QStringLiteral("%1 (%2 in zone nodes)").arg(s.crimesKept).arg(s.crimesInZoneNodes));
    row(QStringLiteral("dropped: farther than D from a street"), QString::number(s.crimesDroppedTooFar));
    row(QStringLiteral("dropped: outside the kept cells"), QString::number(s.crimesDroppedOutsideKept));
    if (s.crimesFilteredOut > 0)
        row(QStringLiteral("left out by the crime filter"), QStringLiteral("%1 (type %2, date %3, undated %4)")
                                                                 .arg(s.crimesFilteredOut).arg(s.crimesFilteredByType)
                                                                 .arg(s.crimesFilteredByDate).arg(s.crimesUndated));
    row(QStringLiteral("snap distance median (m)"), text(s.medianSnapDistance));
    row(QStringLiteral("snap distance max (m)"), text(s.maxSnapDistance));
}

} // namespace

QString GridCommand::helpText()
{
    return QStringLiteral(
        "Usage:\n"
        "  patrol grid --streets FILE [--streets-layer L] --crimes FILE [--crimes-layer L]\n"
        "              [--crimes-x COL --crimes-y COL --crimes-crs EPSG:N] --zone FILE|--zone-wkt WKT\n"
        "              [--cell 50] [--steps 50] [--snap 100] --out cells.jsonl [--gpkg grid.gpkg] [--stats stats.json]\n"
        "  patrol grid --reference-cells FILE.jsonl --zone-id ID [--steps 50] --out cells.jsonl\n"
        "\n"
        "Builds the walkable cell graph of grid-rules.md (rules a-j) and writes the kept-cell table.\n"
        "\n"
        "Inputs:\n"
        "  --streets FILE          street lines: any OGR vector source (GeoPackage, Shapefile, GeoJSON,\n"
        "                          FlatGeobuf, OpenStreetMap .osm/.osm.bz2/.pbf; OSM reads the `lines`\n"
        "                          layer restricted to highway features). Only LineString and\n"
        "                          MultiLineString features count.\n"
        "  --streets-layer L       the layer to read (default: the first line layer; OSM: lines)\n"
        "  --streets-crs CRS       the CRS of the streets when the layer has none (e.g. EPSG:2223)\n"
        "  --exclude-roads LIST    road kinds to leave out where the streets have a `highway` field (OSM):\n"
        "                          footway (also path, pedestrian), platform, steps, cycleway, service,\n"
        "                          comma-separated (default: none)\n"
        "  --crimes FILE           crime points: any OGR point layer, or a CSV of coordinates\n"
        "  --crimes-layer L        the layer to read (default: the first point layer)\n"
        "  --crimes-x COL          CSV column of x / longitude (default: recognised from x, lon,\n"
        "                          longitude, lng, long, easting)\n"
        "  --crimes-y COL          CSV column of y / latitude (default: recognised from y, lat,\n"
        "                          latitude, northing)\n"
        "  --crimes-crs CRS        the CRS of the crimes (required for a CSV or a layer with no CRS;\n"
        "                          overrides the layer's own), e.g. EPSG:4326\n"
        "  --crimes-type FIELD     the crime type field kept with each crime (default: recognised from\n"
        "                          type, crime_type, primary_type, category, offense, ...)\n"
        "  --crimes-date FIELD     the date/time field kept with each crime (default: recognised from\n"
        "                          datetime, date_time, date, timestamp, occurred, time, ...)\n"
        "  --filter-types A,B,...  count only crimes of these types (exact values of the type field,\n"
        "                          comma-separated); sigma then comes from the filtered crimes\n"
        "  --filter-from DATE      count only crimes on or after DATE (yyyy-MM-dd); crimes without a\n"
        "                          readable date are left out while a date bound is set\n"
        "  --filter-to DATE        count only crimes on or before DATE (yyyy-MM-dd)\n"
        "  --zone FILE             the zone: a polygon layer (its first polygon, or see --zone-where)\n"
        "  --zone-layer L          the layer of the zone file to read\n"
        "  --zone-where ATTR=VALUE the zone polygon whose attribute ATTR equals VALUE\n"
        "  --zone-crs CRS          the CRS of the zone when the layer has none\n"
        "  --zone-wkt WKT          the zone as a WKT polygon in EPSG:4326 (lon lat), instead of --zone\n"
        "  --reference-cells FILE  the reference implementation's per-cell records as JSON lines\n"
        "                          (model-spec.md 1.1; schema in core/grid/ReferenceCellImport.h)\n"
        "  --zone-id ID            with --reference-cells: the zone whose environment is built\n"
        "\n"
        "Parameters:\n"
        "  --cell S                the cell size in metres, 5 to 1000 (default 50)\n"
        "  --steps T               the shift length in steps, for est = (count/total*100)*T (default 50)\n"
        "  --snap D                snap crimes to the nearest street within D metres; 0 counts the raw\n"
        "                          points (default 100)\n"
        "  --keep-node-zero-edges  with --reference-cells: count edges towards node 0 too (switches\n"
        "                          off the reference's [QUIRK] of model-spec.md 1.6)\n"
        "\n"
        "Outputs (written to temporary files and renamed together: all or none):\n"
        "  --out FILE              the kept-cell table, cells.jsonl (required)\n"
        "  --gpkg FILE             a GeoPackage with the layers cells (squares) and edges, in the\n"
        "                          working CRS\n"
        "  --stats FILE            the statistics as JSON\n"
        "  --quiet                 do not print the statistics table\n"
        "  -h, --help              show this help\n"
        "\n"
        "Exit status: 0 on success, 1 on bad input (the message names the file or flag), 2 on bad usage.\n");
}

int GridCommand::run(const QStringList &arguments)
{
    QTextStream out(stdout);
    QTextStream err(stderr);
    QHash<QString, QString> values;
    QSet<QString> switches;
    for (int i = 0; i < arguments.size(); ++i) {
        QString flag = arguments.at(i);
        QString value;
        const int eq = flag.indexOf(QLatin1Char('='));
        const bool inlineValue = flag.startsWith(QLatin1String("--")) && eq > 0;
        if (inlineValue) {
            value = flag.mid(eq + 1);
            flag = flag.left(eq);
        }
        if (kSwitches.contains(flag)) {
            switches.insert(flag);
        } else if (kValueFlags.contains(flag)) {
            if (!inlineValue) {
                if (i + 1 >= arguments.size()) {
                    err << "patrol grid: " << flag << " needs a value\n";
                    return 2;
                }
                value = arguments.at(++i);
            }
            values.insert(flag, value);
        } else {
            err << "patrol grid: unknown option \"" << flag << "\"; see `patrol grid --help`\n";
            return 2;
        }
    }
    if (switches.contains(QStringLiteral("--help")) || switches.contains(QStringLiteral("-h"))) {
        out << helpText();
        return 0;
    }
    if (arguments.isEmpty()) {
        err << helpText();
        return 2;
    }

    try {
        const QString outPath = values.value(QStringLiteral("--out"));
        if (outPath.isEmpty())
            throw PatrolError(QStringLiteral("--out: the output cells.jsonl is required"));
        Feedback feedback;
        ProgressBar bar(isatty(fileno(stderr)) != 0, "building grid");
        feedback.setProgressCallback([&bar](double p) { bar.draw(p); });

        GridBuildResult result;
        if (values.contains(QStringLiteral("--reference-cells"))) {
            for (const QString &flag : {QStringLiteral("--streets"), QStringLiteral("--crimes"), QStringLiteral("--zone"), QStringLiteral("--zone-wkt"),
                                        QStringLiteral("--gpkg"), QStringLiteral("--snap"), QStringLiteral("--cell"),
                                        QStringLiteral("--filter-types"), QStringLiteral("--filter-from"), QStringLiteral("--filter-to")}) {
                if (values.contains(flag))
                    throw PatrolError(QStringLiteral("%1 cannot be combined with --reference-cells").arg(flag));
            }
            ReferenceCellRequest request;
            request.path = values.value(QStringLiteral("--reference-cells"));
            request.zone = values.value(QStringLiteral("--zone-id"));
            request.steps = integer(values, QStringLiteral("--steps"), request.steps);
            request.skipEdgesTowardNodeZero = !switches.contains(QStringLiteral("--keep-node-zero-edges"));
            result = ReferenceCellImport::build(request, &feedback);
        } else {
            GridRequest request;
            request.streets.path = values.value(QStringLiteral("--streets"));
            request.streets.layer = values.value(QStringLiteral("--streets-layer"));
            request.streets.crs = values.value(QStringLiteral("--streets-crs"));
            if (values.contains(QStringLiteral("--exclude-roads")))
                request.streets.excludedRoadTypes =
                    RoadTypes::normalised(values.value(QStringLiteral("--exclude-roads")).split(QLatin1Char(','), Qt::SkipEmptyParts), QStringLiteral("--exclude-roads"));
            request.crimes.path = values.value(QStringLiteral("--crimes"));
            request.crimes.layer = values.value(QStringLiteral("--crimes-layer"));
            request.crimes.xColumn = values.value(QStringLiteral("--crimes-x"));
            request.crimes.yColumn = values.value(QStringLiteral("--crimes-y"));
            request.crimes.crs = values.value(QStringLiteral("--crimes-crs"));
            request.crimes.typeField = values.value(QStringLiteral("--crimes-type"));
            request.crimes.dateField = values.value(QStringLiteral("--crimes-date"));
            if (values.contains(QStringLiteral("--filter-types"))) {
                for (const QString &t : values.value(QStringLiteral("--filter-types")).split(QLatin1Char(','), Qt::SkipEmptyParts))
                    request.filter.types << t.trimmed();
                if (request.filter.types.isEmpty())
                    throw PatrolError(QStringLiteral("--filter-types \"%1\": expected one or more crime types separated by commas")
                                          .arg(values.value(QStringLiteral("--filter-types"))));
            }
            for (const auto &[flag, bound] : {std::pair{QStringLiteral("--filter-from"), &request.filter.from},
                                              std::pair{QStringLiteral("--filter-to"), &request.filter.to}}) {
                *bound = values.value(flag);
                if (values.contains(flag) && !QDate::fromString(*bound, Qt::ISODate).isValid())
                    throw PatrolError(QStringLiteral("%1 \"%2\": expected a date as yyyy-MM-dd (for example 2021-01-31)").arg(flag, *bound));
            }
            if (!request.filter.from.isEmpty() && !request.filter.to.isEmpty() && request.filter.from > request.filter.to)
                throw PatrolError(QStringLiteral("--filter-from %1 is after --filter-to %2; expected from <= to").arg(request.filter.from, request.filter.to));
            request.zone.path = values.value(QStringLiteral("--zone"));
            request.zone.layer = values.value(QStringLiteral("--zone-layer"));
            request.zone.crs = values.value(QStringLiteral("--zone-crs"));
            request.zone.wkt = values.value(QStringLiteral("--zone-wkt"));
            if (values.contains(QStringLiteral("--zone-where"))) {
                const QString where = values.value(QStringLiteral("--zone-where"));
                const int eq = where.indexOf(QLatin1Char('='));
                if (eq <= 0)
                    throw PatrolError(QStringLiteral("--zone-where \"%1\": expected ATTRIBUTE=VALUE").arg(where));
                request.zone.attribute = where.left(eq);
                request.zone.value = where.mid(eq + 1);
            }
            if (request.streets.path.isEmpty())
                throw PatrolError(QStringLiteral("--streets: the street file is required"));
            if (request.crimes.path.isEmpty())
                throw PatrolError(QStringLiteral("--crimes: the crime file is required"));
            if (request.zone.path.isEmpty() == request.zone.wkt.isEmpty())
                throw PatrolError(QStringLiteral("--zone / --zone-wkt: give exactly one of them"));
            request.parameters.cellSize = number(values, QStringLiteral("--cell"), request.parameters.cellSize);
            request.parameters.steps = integer(values, QStringLiteral("--steps"), request.parameters.steps);
            request.parameters.snapDistance = number(values, QStringLiteral("--snap"), request.parameters.snapDistance);
            result = GridBuilder::build(request, &feedback);
        }
        bar.finish();

        // The outputs are committed together: a failure or a kill leaves all of them as they were.
        OutputSet outputs;
        const QString gpkg = values.value(QStringLiteral("--gpkg"));
        if (!gpkg.isEmpty())
            GridExport::writeGeoPackage(result, gpkg, outputs);
        const QString stats = values.value(QStringLiteral("--stats"));
        if (!stats.isEmpty())
            outputs.add(stats, GridExport::statisticsJson(result), QStringLiteral("%1: cannot write the statistics").arg(stats));
        outputs.add(outPath, result.cells.toJsonl(), QStringLiteral("%1: cannot write the cell table").arg(outPath));
        out.flush();
        outputs.commit();

        // --stats - puts the statistics on the standard output; the summary then goes to stderr.
        QTextStream &report = OutputSet::isStandardOutput(stats) ? err : out;
        for (const QString &w : result.warnings)
            err << "patrol grid: warning: " << w << "\n";
        if (!switches.contains(QStringLiteral("--quiet")))
            printStatistics(report, result);
        report << "wrote " << outPath << " (" << result.cells.size() << " cells)";
        if (!gpkg.isEmpty())
            report << ", " << gpkg;
        if (!stats.isEmpty())
            report << ", " << stats;
        report << "\n";
        return 0;
    } catch (const PatrolError &e) {
        err << "patrol grid: " << e.message() << "\n";
        return 1;
    } catch (const std::exception &e) {
        err << "patrol grid: " << errorLine(e) << "\n";
        return 1;
    }
}

} // namespace patrol::cli
