#pragma once

#include <QElapsedTimer>

#include <cstdint>
#include <random>
#include <vector>

namespace patrol {

class Feedback;
class PlanInstance;

// Iterated local search for the Team Orienteering Problem on a PlanInstance (after Vansteenwegen
// et al. 2009): local search by insert, swap (a routed target for an unrouted one), relocate and
// 2-opt; a shake removes a run of consecutive targets from every route. Every candidate is
// expanded to walks and valued by PlanInstance::coverage, so targets a walk passes on its way
// count too. Deterministic for a seed when it stops by its iteration count.
class TeamOrienteeringSearch
{
public:
    struct Outcome
    {
        std::vector<std::vector<int>> routes; // [N] targets in visiting order
        std::vector<std::vector<int>> walks;  // [N][T] positions at t = 1..T
        double value = 0.0;                   // PlanInstance::coverage(walks)
        int iterations = 0;
        bool timeLimited = false;
    };

    TeamOrienteeringSearch(const PlanInstance &instance, uint64_t seed);

    // Stops after `iterations` shakes, when `deadline` has expired, or once the value reaches
    // `target` (a bound). Throws PatrolError "plan: cancelled" when feedback is cancelled.
    Outcome run(int iterations, const QElapsedTimer &clock, double secondsLimit, double target, Feedback *feedback);

    // Randomised tie-breaking: every insertion score is multiplied by 1 + noise·U[0, 1), so
    // near-equal choices are taken in a seed-dependent order (0, the default: none).
    void setInsertNoise(double noise) { m_insertNoise = noise; }

private:
    using Routes = std::vector<std::vector<int>>;

    int totalSteps(const Routes &routes) const;
    void localSearch(Routes &routes);
    bool twoOpt(Routes &routes);
    bool relocate(Routes &routes);
    bool insert(Routes &routes);
    bool swapUnrouted(Routes &routes);
    void shake(Routes &routes, int length);
    std::vector<std::vector<int>> walksOf(const Routes &routes) const;
    void markRouted(const Routes &routes);
    // Steps added by target k between positions pos-1 and pos of patrol i's route.
    int insertionDelta(int agent, const std::vector<int> &route, int pos, int target) const;

    const PlanInstance &m_instance;
    std::mt19937_64 m_rng;
    std::vector<uint8_t> m_routed; // [K]
    std::vector<int> m_steps;      // [N] steps of each route
    double m_insertNoise = 0.0;
};

} // namespace patrol
