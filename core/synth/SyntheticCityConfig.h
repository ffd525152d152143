#pragma once

#include <QJsonObject>
#include <QPoint>
#include <QString>

#include <cstdint>
#include <vector>

namespace patrol {

// One crime type and its relative frequency.
struct CrimeTypeWeight
{
    QString type;
    double weight = 1.0;

    friend bool operator==(const CrimeTypeWeight &, const CrimeTypeWeight &) = default;
};

// Parameters of a synthetic city for classes (teaching mode): a lattice of blocks with
// some blocks removed (parks, rail yards), crimes around hotspots on the street network plus a
// uniform background, and a rectangular zone inside the city. Defaults are the classroom preset.
//
// Geometry: junction (i, j), 0 <= i <= blocksX, 0 <= j <= blocksY, lies at
// (originX + i·blockSpacing, originY + j·blockSpacing). The default origin is 25 m past a multiple
// of 50 m, so with 50 m cells the streets run along cell centres, never on a cell edge.
struct SyntheticCityConfig
{
    int blocksX = 10;                   // blocks_x, 1..1000
    int blocksY = 8;                    // blocks_y, 1..1000
    double blockSpacing = 150.0;        // spacing, metres between parallel streets, 20..2000
    double removedFraction = 0.05;      // removed, share of blocks removed, 0..0.5 (ignored when removedBlocks is set)
    std::vector<QPoint> removedBlocks;  // removed_blocks: explicit blocks (i, j) to remove
    int hotspots = 3;                   // hotspots, 0..1000 (0: every crime is background)
    double hotspotSpread = 100.0;       // spread, Gaussian σ per axis in metres, 1..10000
    int crimes = 600;                   // crimes, 0..5,000,000
    double backgroundShare = 0.3;       // background, share of crimes spread uniformly over the streets, 0..1
    std::vector<CrimeTypeWeight> crimeTypes{{QStringLiteral("theft"), 0.45},
                                            {QStringLiteral("burglary"), 0.2},
                                            {QStringLiteral("assault"), 0.15},
                                            {QStringLiteral("vandalism"), 0.2}};
    double hotspotTypeBoost = 3.0;      // hotspot_type_boost: hotspot k's own type (k mod types) weighs this much more, 1..100
    QString dateFrom = QStringLiteral("2024-01-01"); // date_from, ISO date
    QString dateTo = QStringLiteral("2024-12-31");   // date_to, ISO date, >= date_from
    uint64_t seed = 1;
    double originX = 400025.0;          // origin_x: south-west junction, in the CRS's units (metres)
    double originY = 3700025.0;         // origin_y
    int epsg = 32612;                   // a projected CRS in metres (default WGS 84 / UTM 12 N, near Phoenix)
    double zoneMargin = 75.0;           // zone_margin: the zone is the city's rectangle shrunk by this, metres
    QString zoneName = QStringLiteral("Synthetic city");

    double width() const { return blocksX * blockSpacing; }
    double height() const { return blocksY * blockSpacing; }
    // Number of blocks removed: removedBlocks.size(), or round(removedFraction · blocksX · blocksY).
    int removedCount() const;

    // Throws PatrolError "synthetic city: <field> (<flag>): expected ..., got ..." for a value out of range.
    void validate() const;

    QJsonObject toJson() const;
    // Missing keys keep their defaults; a key of the wrong type throws naming the key.
    static SyntheticCityConfig fromJson(const QJsonObject &object);

    // A small city for a class: 10 x 8 blocks of 150 m (1.5 x 1.2 km), 4 blocks removed, 600 crimes
    // around 3 hotspots. Measured with GridBuilder (cell 50 m, snap 100 m): box 21 x 27 = 567 cells,
    // M = 289 nodes (all in the zone), 324 edges, 528 crimes kept; generated in 0.11 s, built in
    // 0.02-0.03 s (2-core shared machine, load ~1.5, 14 Dec 2026).
    static SyntheticCityConfig classroom();
    // A large city for latency tests: 82 x 82 blocks of 150 m (12.3 km square, 151 km²), 5 % of the
    // blocks (336) removed, 20,000 crimes around 12 hotspots (spread 250 m). Measured with
    // GridBuilder (cell 50 m, snap 100 m): box (grid-rules.md rule f) 243 x 243 = 59,049 cells,
    // 31,467 walkable cells, M = 30,219 nodes (all in the zone), 35,389 edges, 1,307 street
    // features of 12,306 segments, 19,699 crimes kept, zone 147.6 km²; generated in 0.55 s, built
    // in 0.07-0.27 s (same machine; `patrol bench grid` times it, docs/benchmarks.md).
    static SyntheticCityConfig large();

    friend bool operator==(const SyntheticCityConfig &, const SyntheticCityConfig &) = default;
};

} // namespace patrol
