#pragma once

#include <QJsonObject>

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

namespace patrol {

class PatrolGraph;
struct EpisodeRun;

// Mean, standard deviation (population, divides by the count), minimum and maximum.
struct Spread
{
    double mean = 0.0;
    double sd = 0.0;
    double min = 0.0;
    double max = 0.0;

    static Spread of(const std::vector<double> &values);
    QJsonObject toJson() const;
};

// The metrics of one ψ (model-spec §6.2, §6.4). Empty optionals mean |Top_ψ| = 0 ("n/a").
struct PsiCoverage
{
    int psi = 0;
    int topSize = 0;                    // |Top_ψ| = floor(|C|·ψ/100)
    std::optional<double> w;            // W_ψ rounded to 3 decimals (Python round)
    std::optional<double> wRaw;         // unrounded
    std::optional<double> pai;          // PAI* = (Σ_Top est / Σ_C est) / (|Top| / |C|)
    std::optional<Spread> perEpisode;   // spread of the per-episode fraction of Top_ψ covered
};

// All coverage metrics of one evaluation.
struct CoverageResult
{
    int episodes = 0;
    std::vector<PsiCoverage> psi;       // ψ = 3, 5, 10, 20
    double entropyFormula = 0.0;        // §6.3 exactly: p = count / (100·T·N), zone nodes only
    double entropyPaper = 0.0;          // rounded to 2; 0.00 for a deterministic single run
    double entropyNormalised = 0.0;     // counts renormalised over zone nodes, divided by ln |C|
    double crimesSurveilled = 0.0;      // §6.4, mean over episodes

    const PsiCoverage *find(int psi) const;
    QJsonObject toJson() const;         // "W", "W_raw" keyed "3".."20" (null for n/a), ...
};

// Coverage index, entropy, crimes surveilled and PAI* (model-spec §6.2–6.4).
class CoverageMetrics
{
public:
    static constexpr std::array<int, 4> kPsi{3, 5, 10, 20};

    // floor(|C|·ψ/100)
    static int topSize(int zoneNodes, int psi);
    // Python's round(x, decimals): the decimal rounding of the exact binary value, ties to even.
    static double roundTo(double value, int decimals);
    // W_ψ raw from the hits of the ranked Top_ψ nodes (in rank order): Σ (hits/S), divided by |Top|.
    static std::optional<double> coverageIndex(const std::vector<int> &hitsOfTop, int episodes);
    // −Σ p ln p over the given counts with p = count / denominator (zero counts skipped), in order.
    static double entropy(const std::vector<int64_t> &counts, double denominator);
    // Entropy of counts / Σ counts divided by ln(n) (n = counts.size()); 0 when n < 2 or Σ = 0.
    static double normalisedEntropy(const std::vector<int64_t> &counts);
    // The Top_ψ nodes (the first topSize of C by est descending) in one episode's visited set, and
    // their Σ est: the one count behind W_ψ, the per-episode spread and the planner's value.
    struct TopCover
    {
        int nodes = 0;
        double est = 0.0;
    };
    static TopCover topCovered(const PatrolGraph &graph, const std::vector<int> &visited, int topSize);
    // Σ_v Σ_{k=1..n(v)} est(v)/k over nodes in id order (n = per-node counts, [M]).
    static double crimesSurveilled(const std::vector<double> &est, const std::vector<int32_t> &counts);

    // hits(v) of §6.2: the number of episodes whose visited set (§6.1) contains v, [M].
    static std::vector<int> episodeHits(const std::vector<EpisodeRun> &runs, int nodeCount);
    // count(v) of §6.3: occurrences of v in every recorded route of every episode, [M]. What a
    // route holds depends on the policy (§6.1): the greedy's start entry counts, a MARL start does not.
    static std::vector<int64_t> routeOccurrences(const std::vector<EpisodeRun> &runs, int nodeCount);
    // The entries of a per-node vector [M] for the zone nodes C, in node order.
    static std::vector<int64_t> zoneCounts(const PatrolGraph &graph, const std::vector<int64_t> &perNode);
    // The visited set of §6.1 of one recorded episode, ascending: the distinct nodes of its routes.
    // For post-step routes that is the definition; for start-and-post-step routes it equals the
    // nodes with vis > 0, since every entry is a start placement, a counted move, or a masked stay
    // on a node already visited. For runs read back without their "visited" field.
    static std::vector<int> visitedNodes(const std::vector<std::vector<int>> &routes, int nodeCount);

    // Everything from the recorded runs. entropyEpisodes is the reference's hard-coded 100;
    // deterministicSingleRun prints 0.00 as the paper entropy.
    static CoverageResult compute(const PatrolGraph &graph, const std::vector<EpisodeRun> &runs, int agents, int steps,
                                  bool deterministicSingleRun, int entropyEpisodes = 100);
};

} // namespace patrol
