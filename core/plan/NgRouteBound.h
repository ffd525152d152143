#pragma once

#include <QElapsedTimer>

#include <cstdint>
#include <vector>

namespace patrol {

class Feedback;
class PlanInstance;

// The Lagrangian bound B1 on the prize a team can collect (beyond what the starts already hold).
//
// Relaxing "a node's prize counts once for the team" with multipliers 0 <= λ_v <= p_v gives
//     L(λ) = Σ_v (p_v − λ_v) + Σ_i max over walks W of patrol i of Σ_{v first seen on W} λ_v,
// an upper bound for every λ. Each patrol's walk problem is itself relaxed to ng-routes
// (Baldacci, Mingozzi and Roberti 2011): a walk remembers only the visited prize nodes among the
// ngSize nearest to where it stands, and may collect a forgotten one again. That over-counts
// and so keeps L a bound, and it is solved exactly by dynamic programming over
// (step, node, memory). Subgradient steps (Polyak, target = the best known plan) lower L;
// every iterate is a valid bound and the least one is kept.
class NgRouteBound
{
public:
    struct Outcome
    {
        double bound = 0.0;     // least L(λ) met (rounded down when prizes are integers)
        int iterations = 0;     // pricing rounds done
        int ngSize = 0;         // the memory size used
        bool timeLimited = false;
    };

    // A real-valued (σ) bound this close to the plan, relative, proves it optimal.
    static constexpr double kRelativeTolerance = 1e-6;

    NgRouteBound(const PlanInstance &instance, int ngSize);

    // Bytes the dynamic programme holds for an instance of M nodes, T steps and memory size ng.
    static double bytesNeeded(int nodes, int steps, int ngSize);

    // Stops after `iterations` rounds, at the time limit, or once the bound reaches `lowerBound`
    // (the value of a known plan, then proven optimal). integral: prizes are whole numbers.
    Outcome run(double lowerBound, int iterations, bool integral, const QElapsedTimer &clock, double secondsLimit,
                Feedback *feedback);

private:
    // Σ_i best ng-walk value under λ; counts[v] += the times patrol walks collect v.
    double price(const std::vector<double> &lambda, std::vector<int> &counts);

    const PlanInstance &m_instance;
    int m_nodes = 0;
    int m_steps = 0;
    int m_ng = 0;
    int m_masks = 1;
    std::vector<int> m_prizeNodes;      // nodes with a prize
    std::vector<int> m_edgeBegin;       // [M + 1]
    std::vector<int> m_edgeTarget;      // [E]
    std::vector<int8_t> m_collectBit;   // [E] −2: no prize, −1: always collected, >= 0: memory bit at the tail
    std::vector<uint16_t> m_nextMask;   // [E][masks]
    std::vector<double> m_value;        // [(T + 1)][M][masks]: best value to go
};

} // namespace patrol
