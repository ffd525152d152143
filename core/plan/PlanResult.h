#pragma once

#include "PlanConfig.h"

#include <QJsonObject>

#include <cstdint>
#include <optional>
#include <vector>

namespace patrol {

// Which bound a plan reports: B0 (reachable Top_ψ nodes, capped by the steps the patrols have)
// or B1 (the Lagrangian ng-route bound, NgRouteBound), the least of those computed.
enum class PlanBoundKind { B0, B1 };
QString planBoundKindName(PlanBoundKind kind); // "B0", "B1"

// One plan: the walks of N patrols from given starts, what they cover, and the upper bound no
// walks (so no policy, in any episode from these starts) can beat.
struct PlanResult
{
    PlanConfig config;
    int topSize = 0;                          // |Top_ψ|
    std::vector<int> starts;                  // [N]
    std::vector<std::vector<int>> walks;      // [N][T] positions at t = 1..T, replayed by the environment
    std::vector<std::vector<int32_t>> actions; // [N][T] direction codes 0..8
    int covered = 0;                          // Top_ψ nodes covered (the convention's visited set)
    double value = 0.0;                       // the objective: covered (top) or their Σ est (sigma)
    double bound = 0.0;                       // upper bound on value
    PlanBoundKind boundKind = PlanBoundKind::B0;
    double b0 = 0.0;
    std::optional<double> b1;                 // when computed (B0 not met)
    double gap = 0.0;                         // (bound − value) / bound; 0 when bound is 0
    bool optimal = false;                     // value == bound
    double seconds = 0.0;                     // wall-clock time of the plan
    bool timeLimited = false;                 // the time cap cut the search or the bound short
    int searchIterations = 0;
    int boundIterations = 0;
    int ngSize = 0;                           // ng-route memory B1 used

    // covered / |Top_ψ| (the W_ψ of this one episode, unrounded); bound over the same denominator
    // (the count for top, Σ est of Top_ψ for sigma).
    double w() const;
    double boundW(double topEst) const;
    QJsonObject toJson(double topEst) const;  // the per-plan keys of `patrol plan --json`
};

} // namespace patrol
