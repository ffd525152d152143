#pragma once

#include "SyntheticCityConfig.h"
#include "grid/GridRequest.h"

#include <QJsonObject>
#include <QPointF>
#include <QRectF>
#include <QString>

#include <vector>

namespace patrol {

class Feedback;

// One street feature of the synthetic city: a maximal run of kept lattice segments along one
// lattice line (a street cut by a removed block becomes two features with the same name).
struct SyntheticStreet
{
    QString name;                 // "1st Street" (east-west, numbered from the south), "A Avenue" (north-south, from the west)
    std::vector<QPointF> points;  // junctions in order, at least 2
};

struct SyntheticCrime
{
    QPointF position;
    QString type;
    QString date;                 // ISO date, yyyy-MM-dd
    int hotspot = -1;             // index of the hotspot that produced it, -1 for background
};

// The generated city in memory (the GeoPackage holds the same features, in the same order).
struct SyntheticCityData
{
    int epsg = 0;
    QRectF extent;                // the lattice's rectangle (x, y, width, height), metres
    QRectF zoneRect;              // the zone: extent shrunk by zone_margin
    QString zoneName;
    std::vector<QPoint> removedBlocks;  // (i, j), in the order they were chosen
    std::vector<SyntheticStreet> streets;
    int streetSegments = 0;
    std::vector<QPointF> hotspots;      // centres, on kept streets inside the zone
    std::vector<double> hotspotWeights; // relative intensities (1, 1/2, 1/3, ...), sum 1
    std::vector<SyntheticCrime> crimes;
    int backgroundCrimes = 0;
    std::vector<std::vector<double>> typeWeights; // typeMixes(config): [0] background, [1 + k] hotspot k
};

// What generate() wrote.
struct SyntheticCityResult
{
    QString path;                 // the GeoPackage (layers streets, crimes, zone)
    int epsg = 0;
    QRectF extent;
    QRectF zoneRect;
    int streetFeatures = 0;
    int streetSegments = 0;
    int removedBlocks = 0;
    int crimes = 0;
    int backgroundCrimes = 0;
    int hotspots = 0;
    std::vector<QPointF> hotspotCentres;

    // A grid request for GridBuilder on the written file (cell size etc. at their defaults).
    GridRequest gridRequest() const;
    QJsonObject toJson() const;
};

// Generates a synthetic city from its config (teaching mode). Deterministic: the same
// config (seed included) gives the same features. std::mt19937_64 is used with our own uniform and
// Gaussian transforms, because the standard distributions differ between standard libraries.
// Lattice, hotspots and crimes use separate streams derived from the seed, so changing the crime
// count does not move the streets or the hotspots. Without hotspots every crime is background.
//
// For the studio: generate(config, path), then GridBuilder::build(result.gridRequest()).
//
// Rules:
// - Removed blocks: removed_blocks when given, else round(removed · blocks) blocks drawn without
//   replacement. A removed block drops the four lattice segments on its boundary (a segment shared
//   by two removed blocks is dropped once), so the result depends only on the set of blocks.
// - Hotspot k: a uniform point on a uniformly drawn kept segment, redrawn until it lies inside the
//   zone; intensity ∝ 1/(k+1).
// - Crimes: exactly round(background · crimes) background crimes, at uniform points of the kept
//   street network (uniform segment, uniform position), in random order among the hotspot crimes;
//   a hotspot crime picks a hotspot by intensity and lies at centre + spread · (Z1, Z2) with
//   Z standard normal, redrawn until it lies inside the city's rectangle. Type by weight (see
//   typeMixes: each hotspot favours one type), date uniform over [date_from, date_to].
//
// The presets' measured grids are in SyntheticCityConfig.h.
class SyntheticCity
{
public:
    // Throws PatrolError for a bad config (naming the field) or "canceled".
    static SyntheticCityData generateData(const SyntheticCityConfig &config, Feedback *feedback = nullptr);

    // Generates and writes one GeoPackage with layers streets (name), crimes (type, date) and zone
    // (name), atomically: a temporary file next to `path`, renamed over it once complete. On any
    // failure nothing is left behind. Throws PatrolError naming the path, the field or "canceled".
    static SyntheticCityResult generate(const SyntheticCityConfig &config, const QString &path, Feedback *feedback = nullptr);

    // Writes already generated data (same file layout and atomicity as generate()).
    static SyntheticCityResult write(const SyntheticCityData &data, const QString &path, Feedback *feedback = nullptr);

    // The type probabilities (sum 1, in crime_types order): [0] for background crimes (the base
    // weights), [1 + k] for hotspot k, whose own type k mod |types| has its weight multiplied by
    // hotspot_type_boost, so that filtering by type moves the heat map.
    static std::vector<std::vector<double>> typeMixes(const SyntheticCityConfig &config);

    // "1st", "2nd", "3rd", "4th", "11th", "21st", ...
    static QString ordinal(int n);
    // 0 -> "A", 25 -> "Z", 26 -> "AA", 27 -> "AB", ...
    static QString letters(int index);
};

} // namespace patrol
