#pragma once

#include "GridBuildResult.h"

#include <QString>

namespace patrol {

class Feedback;

// Options of the reference cell import.
struct ReferenceCellRequest
{
    QString path;                        // JSON lines, schema below
    QString zone;                        // Z: the zone id whose environment is built
    int steps = 50;                      // T
    bool skipEdgesTowardNodeZero = true; // model-spec §1.6 [QUIRK], used for the edge count
};

// Builds the kept-cell table from the reference implementation's own per-cell records
// (model-spec.md §1.1), following §1.3–1.9 exactly, quirks included.
//
// File format: JSON lines, one object per stored grid cell, with the field names of §1.1:
//
//   {"lat_idx": 12, "lon_idx": 7, "zone": "3", "walkable": true,
//    "street_neighbours": [[13, 7], [12, 8]],           // (lat_idx, lon_idx) pairs
//    "neighbours": [[13, 6], ...],                       // optional, unused
//    "streets": [["A12", "GTA", "Gran Via"], ["w99", null, null]],   // (id, type|null, name|null)
//    "street_info": {"A12": {"points_in_cell": 2, "points_total": 313, "cells_total": 40,
//                            "crimes": [{"robbery": 554}, {"theft": 294}]}}}
//
// `zone` is a string, a number or null; street ids are strings or numbers. Every field except
// `neighbours` is required; `street_info` needs an entry (points_in_cell, points_total, crimes)
// for every street whose type is not null. A line holding only {"grid": {...}} (the grid header:
// n_rows, n_cols, lat_min, lat_max, lon_min, lon_max) is allowed and ignored.
//
// §1.8: S(x) = Σ over typed streets, in list order, of (crimes(s) / points_total(s)) ·
// points_in_cell(s, x); the table's `crimes` is real_crimes = round_half_even(2 · S) (std::nearbyint).
// §1.9: est = (real_crimes / total · 100) · T over all kept cells. The result has no geometry.
class ReferenceCellImport
{
public:
    static GridBuildResult build(const ReferenceCellRequest &request, Feedback *feedback = nullptr);
};

} // namespace patrol
