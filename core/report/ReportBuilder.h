#pragma once

#include "grid/BackgroundSource.h"

#include "ReportContent.h"
#include "grid/CrimeFilter.h"
#include "grid/GridBuildResult.h"
#include "grid/GridRequest.h"

#include <QTime>

#include <memory>
#include <optional>

namespace patrol {

class Feedback;
class StreetNameIndex;

// What a report is made of: the project's sources and scenario, the built grid,
// the comparison table and, optionally, the chosen training run and the episode to show.
struct ReportRequest
{
    QString projectName;
    QString zoneName;
    StreetSource streets;
    CrimeSource crimes;
    ZoneSource zone;
    std::vector<BackgroundSource> backgrounds; // listed with their attributions; files are hashed
    GridParameters grid;
    CrimeFilter filter;
    std::shared_ptr<const GridBuildResult> result; // required
    ScenarioConfig scenario;   // N, L, ν, η, α, start (T is grid.steps)
    uint64_t seed = 1;         // of the evaluation behind the episode (and of the run, when there is one)
    ComparisonTable table;     // empty: the report shows the row of its own greedy episode
    std::vector<BoundRow> bounds; // the planner's rows; empty: no "How close to the best possible" section
    QString runDir;            // chosen training run (its config.json goes into the config hash)
    QString runMethod;
    // The episode of the replay map and the route sheets; empty: the greedy baseline is evaluated
    // here from scenario.start (one episode, seed `seed`), as the Evaluation dock does.
    std::optional<EvaluationResult> evaluation;
    QString evaluationMethod;  // "Greedy", "VDPPO", ...; empty: "Greedy"
    int episode = 0;           // which episode of `evaluation`
    QTime shiftStart{8, 0};    // clock time of step 0
    int minutesPerStep = 10;
    // Where to write the cells.jsonl that is hashed (beside the report); empty: hashed in memory.
    QString cellsPath;
    // The Audit dock's policies, audited on this grid; empty: no Audit section.
    std::vector<PolicyAudit> audits;
    // Its trade-off points (ReportContent::tradeOff); empty: no trade-off section.
    std::vector<TradeOffPoint> tradeOff;
};

class ReportBuilder
{
public:
    // Gathers the content; runs the greedy evaluation when the request has none, reads the street
    // names and hashes the data files. Throws PatrolError ("canceled" when feedback is canceled).
    static ReportContent build(const ReportRequest &request, Feedback *feedback = nullptr);

    // The route sheets of one episode: for each patrol, step 0 (its start) to T, with the clock
    // time and the street label of each cell (names may be null: no street column).
    static std::vector<RouteSheet> routeSheets(const EpisodeRun &run, RouteKind kind, const CellTable &cells, double cellSize,
                                               const StreetNameIndex *names, QTime shiftStart, int minutesPerStep = 10);
    // The cell centre in the working CRS: ((col + ½)·s, (row + ½)·s).
    static QPointF cellCentre(const GridCell &cell, double cellSize);
    // "22:00", "22:10", ... wrapping past midnight.
    static QString clockText(QTime shiftStart, int minutes);

    // Compact JSON with the keys sorted (QJsonObject keeps them sorted): the canonical config.
    static QByteArray canonicalJson(const QJsonObject &object);
    static QString sha256Hex(const QByteArray &bytes);
    // Throws PatrolError naming the role and the path when the file cannot be read.
    static QString sha256OfFile(const QString &path, const QString &role);
    // The files of a data set: the path itself, and for a shapefile its .shx, .dbf, .prj and .cpg.
    static QStringList dataSetFiles(const QString &path);
    // The attribution beside a data file: the first of copyright, COPYRIGHT, LICENSE, LICENCE,
    // COPYING, ATTRIBUTION (optionally .txt / .md) in its folder. A Debian copyright file is
    // summarised (Source, Upstream-Name, the "Files: *" copyright lines and licence); another file
    // gives its first 6 non-empty lines.
    static ReportSource source(const QString &role, const QString &path, const QString &layer);
};

} // namespace patrol
