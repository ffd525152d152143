#pragma once

#include "env/EvaluationRunner.h"
#include "env/ScenarioConfig.h"

#include <QString>

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

namespace patrol {

class PatrolGraph;

// The reward of one patrol for the step that led to a frame (model-spec §4.1–4.2), as the
// environment computed it. All zero at t = 0 (no step led there).
struct ReplayReward
{
    double ratio = 0.0;              // (est / vis) / η; 0 off the zone
    double explorationBonus = 0.0;   // 0, α or α⁺
    double lowInterestPenalty = 0.0; // 0 or ν/2; ν itself off the zone
    double individual = 0.0;         // R'_i = ratio + bonus + penalty
    double cooperativeSum = 0.0;     // Σ_j R'_j of the step (the same for every patrol)
    double total = 0.0;              // R_i = R'_i + Σ_j R'_j
};

// One patrol at one step t of a replay.
struct ReplayPatrol
{
    int node = 0;                // where the patrol is at t
    int action = -1;             // direction code 0..8 of the step that led here; -1 at t = 0
    std::array<float, 9> mask{}; // action mask of `node` (§3.5), 0/1
    std::vector<float> crimes;   // observation window, CRIMES values as the env writes them (§3.3)
    std::vector<float> visits;   // observation window, VISITS values
    ReplayReward reward;
};

// The whole state at one step t = 0..T.
struct ReplayFrame
{
    int t = 0;
    std::vector<ReplayPatrol> patrols; // [N]
    std::vector<int32_t> visits;       // [M] vis(v) at t (start placements included)
    std::vector<double> remaining;     // [M] σ(v) / max(vis(v), 1), the value still to collect
    std::array<int, 4> topVisited{};   // per ψ of CoverageMetrics::kPsi: Top_ψ nodes visited by t
};

// The replay of one recorded episode: the environment is run again with
// E = 1 from the recorded start nodes, each step forcing the action that leads from a patrol's
// node to its next recorded node (looked up in the graph's action table; staying is action 4), and
// every frame t = 0..T keeps the patrols' nodes, the visit counts, the remaining value σ/vis, each
// patrol's observation window, action mask and reward terms, and how much of each Top_ψ has been
// visited. Step t is 10 min × t into the shift.
//
// "Visited" follows the route kind as CoverageMetrics does (§6.1): for StartAndPostStep (greedy) a
// node is visited once vis > 0 (start nodes at t = 0); for PostStep (MARL) once it occurs in the
// post-step route, so a start node counts only when a patrol comes back to it.
//
// A recorded "stay" is replayed as action 4, which counts a visit. The environment also leaves an
// agent in place, without a visit, for a masked action (§2.3 [QUIRK]): a masked policy never takes
// one, but the greedy does when every option scores −1 (on an auxiliary node with no better move,
// §5). For a run recorded from the greedy (policy "greedy", as the runs file names it) a stay is
// therefore replayed as the greedy's own choice when that choice is masked, which is exact.
class EpisodeReplay
{
public:
    static constexpr int kMinutesPerStep = 10;

    // The runs file written by `patrol evaluate --runs` (EvaluationResult::runsJson()).
    struct RunsFile
    {
        QString path;
        QString policy;
        ScenarioConfig scenario;
        RouteKind routes = RouteKind::PostStep;
        uint64_t seed = 1;
        bool deterministicSingleRun = false; // "deterministic_single_run" (false when absent)
        std::vector<EpisodeRun> episodes;
    };

    // Reads a runs file; throws PatrolError naming the file and the field that is missing or wrong.
    static RunsFile readRunsJson(const QString &file);
    // The replay of one episode (index into the file's episodes) of a runs file, on `graph`
    // (the graph the runs were recorded on). Throws PatrolError naming the file and field.
    static EpisodeReplay fromRunsJson(const QString &file, std::shared_ptr<const PatrolGraph> graph, int episode = 0);

    // The checks of the constructor without the replay: throws PatrolError (prefixed with
    // `context`) for a scenario that does not fit the graph, a run with another number of starts or
    // routes than N, a route of the wrong length for its kind, a node id outside 0..M−1, or a move
    // between two nodes that no action joins.
    static void checkRun(const PatrolGraph &graph, const ScenarioConfig &scenario, const EpisodeRun &run, RouteKind kind, const QString &context);

    // Throws PatrolError (prefixed with `context`, e.g. "runs.json: episodes[3]") for a run that
    // does not fit the graph and scenario: wrong counts, nodes out of range, or a move between two
    // nodes that no action joins. `policy` is the recording policy's name ("greedy" enables the
    // masked-stay rule above).
    EpisodeReplay(std::shared_ptr<const PatrolGraph> graph, const ScenarioConfig &scenario, const EpisodeRun &run, RouteKind kind,
                  const QString &context = QStringLiteral("episode"), const QString &policy = QString());

    const PatrolGraph &graph() const { return *m_graph; }
    std::shared_ptr<const PatrolGraph> sharedGraph() const { return m_graph; }
    const ScenarioConfig &scenario() const { return m_scenario; }
    const EpisodeRun &run() const { return m_run; }
    RouteKind routeKind() const { return m_kind; }
    int agents() const { return m_scenario.agents; }  // N
    int steps() const { return m_scenario.steps; }    // T
    int frameCount() const { return static_cast<int>(m_frames.size()); } // T + 1

    const ReplayFrame &frame(int t) const { return m_frames.at(static_cast<size_t>(t)); }
    int node(int t, int patrol) const { return frame(t).patrols.at(static_cast<size_t>(patrol)).node; }
    // Patrol i's nodes at t = 0..T (start first, whatever the route kind).
    std::vector<int> route(int patrol) const;

    static int minutesIntoShift(int t) { return kMinutesPerStep * t; }

    // Observation window geometry: side x side for L >= 0, box row k at lat_idx r + L − k (north
    // first), column m at lon_idx c − L + m; for L < 0 the whole rectangle, south first (§3.4).
    int windowRows() const { return m_windowRows; }
    int windowCols() const { return m_windowCols; }
    // Grid (row = lat_idx, col = lon_idx) of window entry (k, m) of a patrol standing on `node`.
    std::pair<int, int> windowCell(int node, int k, int m) const;

    // Top_ψ (first floor(|C|·ψ/100) zone nodes by est descending, as CoverageMetrics) for ψ of
    // CoverageMetrics::kPsi; psiIndex 0..3.
    const std::vector<int> &topCells(int psiIndex) const { return m_top.at(static_cast<size_t>(psiIndex)); }
    static int psiIndex(int psi); // -1 for a ψ that is not 3, 5, 10, 20
    // First step at which a node counts as visited (see above), -1 never.
    int firstVisit(int node) const { return m_firstVisit.at(static_cast<size_t>(node)); }
    bool visitedBy(int t, int node) const
    {
        const int f = firstVisit(node);
        return f >= 0 && f <= t;
    }

private:
    std::shared_ptr<const PatrolGraph> m_graph;
    ScenarioConfig m_scenario;
    EpisodeRun m_run;
    RouteKind m_kind = RouteKind::PostStep;
    int m_windowRows = 0, m_windowCols = 0;
    std::vector<ReplayFrame> m_frames;
    std::array<std::vector<int>, 4> m_top;
    std::vector<int> m_firstVisit;
};

} // namespace patrol
