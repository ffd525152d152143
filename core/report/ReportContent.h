#pragma once

#include "audit/PolicyAudit.h"
#include "audit/TradeOffPoint.h"
#include "env/EvaluationRunner.h"
#include "env/ScenarioConfig.h"
#include "eval/ComparisonTable.h"
#include "grid/GridStatistics.h"
#include "learn/RunSummary.h"
#include "plan/BoundRow.h"

#include <QDateTime>
#include <QJsonObject>
#include <QString>
#include <QStringList>
#include <QTime>

#include <optional>
#include <vector>

namespace patrol {

// A data source of the report with its attribution (from a copyright / licence file beside it).
struct ReportSource
{
    QString role;            // "streets", "crimes", "zone"
    QString path;            // absolute
    QString layer;           // empty: the default layer
    QString attributionFile; // the file the attribution was read from; empty: none found
    QStringList attribution; // short lines: source, copyright holders, licence
};

// sha256 of one input file.
struct DataHash
{
    QString role; // "streets", "crimes", "zone", "cells.jsonl"
    QString path;
    QString sha256; // lower-case hex
};

// One row of a route sheet: where patrol i is at step t of the shift.
struct RouteSheetRow
{
    int step = 0;        // t = 0 (the start) ... T
    int minutes = 0;     // minutes into the shift: 10 · t
    QString clock;       // "22:00", clock time of the step (shift start + minutes)
    int node = 0;        // cell id (node of cells.jsonl)
    int row = 0;         // grid row / col of the cell
    int col = 0;
    bool zone = true;    // false for an auxiliary (out-of-zone) cell
    QString street;      // StreetNameIndex's label of the street nearest to the cell centre
};

struct RouteSheet
{
    int patrol = 1; // 1-based, as printed ("Patrol 1")
    std::vector<RouteSheetRow> rows;
    int distinctCells = 0;
};

// The reproducibility block: what it takes to get the same report again.
struct Reproducibility
{
    QString productVersion; // PATROL_VERSION
    QString qtVersion;
    uint64_t seed = 1;
    QByteArray configJson;  // canonical (compact, sorted keys) JSON of every setting that shaped the report
    QString configSha256;   // sha256 of configJson
    std::vector<DataHash> dataHashes;
};

// Everything the report says, gathered without Gui (ReportBuilder), laid out by the studio's
// ReportWriter as PDF and HTML.
struct ReportContent
{
    QString title;            // "Patrol report: <zone>"
    QString projectName;
    QString zoneName;
    QDateTime generated;      // UTC
    // The scenario.
    double cellSize = 50.0;   // s, metres
    double snapDistance = 100.0;
    ScenarioConfig scenario;  // N, L, T, start, ν, η, α
    QString crimeFilter;      // "all crimes" or the filter in words
    int minutesPerStep = 10;
    QTime shiftStart;
    // Data.
    std::vector<ReportSource> sources;
    int epsg = 0;
    GridStatistics statistics;
    // Training: the chosen run (empty: none).
    QString runDir;
    QString runMethod;        // "VDPPO", ...
    // Where the run stands (RunSummary): a canceled, interrupted or failed run is only partly
    // trained, and the report says so with its env steps out of its budget.
    std::optional<RunStatus> runStatus;
    long long runEnvSteps = 0;
    long long runBudget = 0;  // learn.total_env_steps
    // Coverage.
    ComparisonTable table;
    // How close to the best possible: the planner's and the bound's rows and each policy's share
    // (the Evaluation dock's planner table); empty: no such section.
    std::vector<BoundRow> bounds;
    // The episode of the replay map and the route sheets.
    QString episodePolicy;    // "Greedy" or the run's method
    int episodeNumber = 0;    // which episode of the evaluation
    RouteKind routeKind = RouteKind::StartAndPostStep;
    EpisodeRun episode;
    std::vector<RouteSheet> routeSheets;
    QString streetRule;       // StreetNameIndex::ruleText()
    // The audit of the policies side by side (empty: the report has no Audit section).
    std::vector<PolicyAudit> audits;
    // Coverage against positional predictability (the Audit dock's Trade-off tab): each audited
    // policy and the deterministic plan (no target), then the randomised planner at each target;
    // empty (no randomised planner in the audit): no such section.
    std::vector<TradeOffPoint> tradeOff;
    Reproducibility reproducibility;

    int routeRowCount() const;
};

} // namespace patrol
