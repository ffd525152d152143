#include "SynthCommand.h"

#include "Feedback.h"
#include "EvaluateCommand.h"
#include "PatrolError.h"
#include "grid/GridBuilder.h"
#include "synth/SyntheticCity.h"
#include "synth/SyntheticCityConfig.h"

#include <QFile>
#include <QJsonDocument>
#include <QTextStream>

#include <algorithm>
#include <cmath>
#include <optional>

namespace patrol::cli {

namespace {

long long toInteger(const QString &flag, const QString &text)
{
    bool ok = false;
    const long long v = text.toLongLong(&ok);
    if (!ok)
        throw PatrolError(QStringLiteral("%1: expected an integer, got \"%2\"").arg(flag, text));
    return v;
}

int clampedInt(const QString &flag, const QString &text)
{
    const long long v = toInteger(flag, text);
    // Out-of-range values are reported by SyntheticCityConfig::validate() with the allowed range.
    return static_cast<int>(std::clamp<long long>(v, -2000000000LL, 2000000000LL));
}

} // namespace

QString SynthCommand::usage()
{
    return QStringLiteral(
        "Usage: patrol synth --out city.gpkg [options]\n"
        "Writes a synthetic city to one GeoPackage (layers streets, crimes, zone), ready for patrol grid:\n"
        "  patrol grid --streets city.gpkg --streets-layer streets --crimes city.gpkg --crimes-layer crimes \\\n"
        "              --zone city.gpkg --out cells.jsonl\n"
        "  --preset classroom|large   starting values (classroom: 10 x 8 blocks, 600 crimes; large: 82 x 82 blocks,\n"
        "                        20,000 crimes, about 59,000 cells in the grid box at 50 m)\n"
        "  --config FILE.json    a SyntheticCityConfig as JSON (keys as in --json's \"config\")\n"
        "  --blocks-x N --blocks-y N   blocks east-west and north-south (1..1000)\n"
        "  --spacing M           metres between parallel streets (150; 20..2000)\n"
        "  --removed F           share of blocks removed, parks and yards (0.05; 0..0.5)\n"
        "  --removed-block I,J   remove this block (repeatable; replaces --removed)\n"
        "  --hotspots K          crime hotspots on the streets (3; 0..1000)\n"
        "  --spread M            Gaussian spread of a hotspot, metres (100)\n"
        "  --crimes C            crime points (600)\n"
        "  --background F        share of crimes spread uniformly over the streets (0.3)\n"
        "  --types T:W,...       crime types and weights (theft:0.45,burglary:0.2,assault:0.15,vandalism:0.2)\n"
        "  --type-boost B        hotspot k favours type k: its weight times B (3; 1 = one mix everywhere)\n"
        "  --date-from D --date-to D   ISO dates of the crimes (2024-01-01 .. 2024-12-31)\n"
        "  --seed S              random seed (1); the same seed gives the same city\n"
        "  --origin X,Y          south-west corner in the CRS (400025,3700025)\n"
        "  --epsg N              projected CRS in metres (32612)\n"
        "  --margin M            the zone is the city shrunk by M metres (75)\n"
        "  --zone-name NAME      the zone's name\n"
        "  --cells cells.jsonl   also build the grid (cell 50 m, snap 100 m, T = 50) and write the cell table\n"
        "  --json                print the config and what was written as JSON\n");
}

SyntheticCityConfig SynthCommand::parse(const QStringList &args, QString &outPath, bool &json)
{
    SyntheticCityConfig c;
    // The preset and --config come first, whatever their position, so single flags override them.
    for (int k = 0; k < args.size(); ++k) {
        if (args[k] == QLatin1String("--preset")) {
            const QString p = EvaluateCommand::takeValue(args, k);
            if (p == QLatin1String("classroom"))
                c = SyntheticCityConfig::classroom();
            else if (p == QLatin1String("large"))
                c = SyntheticCityConfig::large();
            else
                throw PatrolError(QStringLiteral("--preset: expected classroom or large, got \"%1\"").arg(p));
        }
    }
    for (int k = 0; k < args.size(); ++k) {
        if (args[k] == QLatin1String("--config")) {
            const QString path = EvaluateCommand::takeValue(args, k);
            QFile file(path);
            if (!file.open(QIODevice::ReadOnly))
                throw PatrolError(QStringLiteral("--config %1: cannot read the file: %2").arg(path, file.errorString()));
            QJsonParseError error;
            const QJsonDocument doc = QJsonDocument::fromJson(file.readAll(), &error);
            if (error.error != QJsonParseError::NoError || !doc.isObject())
                throw PatrolError(QStringLiteral("--config %1: expected a JSON object (%2)").arg(path, error.errorString()));
            try {
                c = SyntheticCityConfig::fromJson(doc.object());
            } catch (const PatrolError &e) {
                throw PatrolError(QStringLiteral("--config %1: %2").arg(path, e.message()));
            }
        }
    }
    std::vector<QPoint> removed;
    for (int k = 0; k < args.size(); ++k) {
        const QString a = args[k];
        if (a == QLatin1String("--preset") || a == QLatin1String("--config"))
            ++k;
        else if (a == QLatin1String("--out"))
            outPath = EvaluateCommand::takeValue(args, k);
        else if (a == QLatin1String("--json"))
            json = true;
        else if (a == QLatin1String("--cells"))
            ++k; // read by run()
        else if (a == QLatin1String("--blocks-x"))
            c.blocksX = clampedInt(a, EvaluateCommand::takeValue(args, k));
        else if (a == QLatin1String("--blocks-y"))
            c.blocksY = clampedInt(a, EvaluateCommand::takeValue(args, k));
        else if (a == QLatin1String("--spacing"))
            c.blockSpacing = EvaluateCommand::toNumber(a, EvaluateCommand::takeValue(args, k));
        else if (a == QLatin1String("--removed"))
            c.removedFraction = EvaluateCommand::toNumber(a, EvaluateCommand::takeValue(args, k));
        else if (a == QLatin1String("--removed-block")) {
            const QString v = EvaluateCommand::takeValue(args, k);
            const QStringList parts = v.split(QLatin1Char(','));
            if (parts.size() != 2)
                throw PatrolError(QStringLiteral("--removed-block: expected I,J (block column and row), got \"%1\"").arg(v));
            removed.emplace_back(clampedInt(a, parts[0].trimmed()), clampedInt(a, parts[1].trimmed()));
        } else if (a == QLatin1String("--hotspots"))
            c.hotspots = clampedInt(a, EvaluateCommand::takeValue(args, k));
        else if (a == QLatin1String("--spread"))
            c.hotspotSpread = EvaluateCommand::toNumber(a, EvaluateCommand::takeValue(args, k));
        else if (a == QLatin1String("--crimes"))
            c.crimes = clampedInt(a, EvaluateCommand::takeValue(args, k));
        else if (a == QLatin1String("--background"))
            c.backgroundShare = EvaluateCommand::toNumber(a, EvaluateCommand::takeValue(args, k));
        else if (a == QLatin1String("--types")) {
            const QString v = EvaluateCommand::takeValue(args, k);
            c.crimeTypes.clear();
            for (const QString &item : v.split(QLatin1Char(','))) {
                const QStringList parts = item.split(QLatin1Char(':'));
                if (parts.size() > 2)
                    throw PatrolError(QStringLiteral("--types: expected TYPE[:WEIGHT],..., such as theft:3,burglary:1, got \"%1\"").arg(v));
                c.crimeTypes.push_back({parts[0].trimmed(), parts.size() == 2 ? EvaluateCommand::toNumber(a, parts[1].trimmed()) : 1.0});
            }
        } else if (a == QLatin1String("--type-boost"))
            c.hotspotTypeBoost = EvaluateCommand::toNumber(a, EvaluateCommand::takeValue(args, k));
        else if (a == QLatin1String("--date-from"))
            c.dateFrom = EvaluateCommand::takeValue(args, k);
        else if (a == QLatin1String("--date-to"))
            c.dateTo = EvaluateCommand::takeValue(args, k);
        else if (a == QLatin1String("--seed")) {
            const QString v = EvaluateCommand::takeValue(args, k);
            bool ok = false;
            c.seed = v.toULongLong(&ok);
            if (!ok)
                throw PatrolError(QStringLiteral("--seed: expected a non-negative integer, got \"%1\"").arg(v));
        } else if (a == QLatin1String("--origin")) {
            const QString v = EvaluateCommand::takeValue(args, k);
            const QStringList parts = v.split(QLatin1Char(','));
            if (parts.size() != 2)
                throw PatrolError(QStringLiteral("--origin: expected X,Y, got \"%1\"").arg(v));
            c.originX = EvaluateCommand::toNumber(a, parts[0].trimmed());
            c.originY = EvaluateCommand::toNumber(a, parts[1].trimmed());
        } else if (a == QLatin1String("--epsg"))
            c.epsg = clampedInt(a, EvaluateCommand::takeValue(args, k));
        else if (a == QLatin1String("--margin"))
            c.zoneMargin = EvaluateCommand::toNumber(a, EvaluateCommand::takeValue(args, k));
        else if (a == QLatin1String("--zone-name"))
            c.zoneName = EvaluateCommand::takeValue(args, k);
        else
            throw PatrolError(QStringLiteral("%1: unknown option (see patrol synth --help)").arg(a));
    }
    if (!removed.empty())
        c.removedBlocks = removed;
    if (outPath.isEmpty())
        throw PatrolError(QStringLiteral("--out: the output GeoPackage is required"));
    c.validate();
    return c;
}

int SynthCommand::run(const QStringList &arguments)
{
    QTextStream out(stdout);
    QTextStream err(stderr);
    if (arguments.contains(QLatin1String("--help")) || arguments.contains(QLatin1String("-h"))) {
        out << usage();
        return 0;
    }
    try {
        QString outPath;
        bool json = false;
        const SyntheticCityConfig config = parse(arguments, outPath, json);
        QString cellsPath;
        for (int k = 0; k + 1 < arguments.size(); ++k)
            if (arguments[k] == QLatin1String("--cells"))
                cellsPath = arguments[k + 1];
        if (arguments.endsWith(QStringLiteral("--cells")))
            throw PatrolError(QStringLiteral("--cells: a value is required"));
        const SyntheticCityResult r = SyntheticCity::generate(config, outPath);
        std::optional<GridStatistics> grid;
        if (!cellsPath.isEmpty()) {
            const GridBuildResult built = GridBuilder::build(r.gridRequest());
            built.cells.writeJsonl(cellsPath);
            grid = built.statistics;
        }
        if (json) {
            QJsonObject o = r.toJson();
            o.insert(QStringLiteral("config"), config.toJson());
            if (grid)
                o.insert(QStringLiteral("grid"), grid->toJson());
            out << QJsonDocument(o).toJson(QJsonDocument::Indented);
        } else {
            out << QStringLiteral("Synthetic city written to %1 (EPSG:%2)\n").arg(outPath).arg(r.epsg);
            out << QStringLiteral("  blocks                %1 x %2 of %3 m (%4 x %5 km), %6 removed\n")
                       .arg(config.blocksX).arg(config.blocksY).arg(config.blockSpacing)
                       .arg(config.width() / 1000.0, 0, 'f', 2).arg(config.height() / 1000.0, 0, 'f', 2).arg(r.removedBlocks);
            out << QStringLiteral("  streets               %1 features, %2 segments\n").arg(r.streetFeatures).arg(r.streetSegments);
            out << QStringLiteral("  crimes                %1 (%2 background, %3 around %4 hotspots, spread %5 m)\n")
                       .arg(r.crimes).arg(r.backgroundCrimes).arg(r.crimes - r.backgroundCrimes).arg(r.hotspots).arg(config.hotspotSpread);
            out << QStringLiteral("  zone                  \"%1\", %2 x %3 km\n")
                       .arg(config.zoneName).arg(r.zoneRect.width() / 1000.0, 0, 'f', 2).arg(r.zoneRect.height() / 1000.0, 0, 'f', 2);
            out << QStringLiteral("  seed                  %1\n").arg(config.seed);
            if (grid)
                out << QStringLiteral("Grid written to %1: box %2 x %3, M = %4 nodes (%5 in the zone), %6 edges, %7 crimes kept\n")
                           .arg(cellsPath)
                           .arg(grid->boxRowMax - grid->boxRowMin + 1)
                           .arg(grid->boxColMax - grid->boxColMin + 1)
                           .arg(grid->keptNodes)
                           .arg(grid->zoneNodes)
                           .arg(grid->edges)
                           .arg(grid->crimesKept);
        }
        return 0;
    } catch (const PatrolError &e) {
        err << "patrol synth: " << e.message() << "\n";
        return 1;
    }
}

} // namespace patrol::cli
