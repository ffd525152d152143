#include "GreedyPolicy.h"

#include "PatrolError.h"

namespace patrol {

GreedyPolicy::GreedyPolicy(int lineOfSight)
    : m_lineOfSight(lineOfSight)
{
    if (lineOfSight < 1)
        throw PatrolError(QStringLiteral("greedy: needs a local box with L >= 1, got L = %1").arg(lineOfSight));
}

int32_t GreedyPolicy::choose(const float *observation, const float *mask, int agents) const
{
    const int L = m_lineOfSight;
    const int side = 2 * L + 1;
    const float *crimes = observation + agents; // CRIMES box follows the N position entries
    int32_t best = 0;
    float bestScore = 0.0f;
    for (int d = 0; d < 9; ++d) {
        const int dr = d / 3 - 1; // −1 = north row L−1
        const int dc = d % 3 - 1; // −1 = west column L−1
        const float score = mask[d] != 0.0f ? crimes[(L + dr) * side + (L + dc)] : -1.0f;
        if (d == 0 || score > bestScore) { // strictly greater: ties keep the lowest code
            best = d;
            bestScore = score;
        }
    }
    return best;
}

void GreedyPolicy::act(const PolicyInput &input, int32_t *actionsOut)
{
    const int side = 2 * m_lineOfSight + 1;
    if (input.observationSize != input.agentsPerEpisode + 2 * side * side)
        throw PatrolError(QStringLiteral("greedy: observation size %1 does not match N = %2, L = %3")
                              .arg(input.observationSize)
                              .arg(input.agentsPerEpisode)
                              .arg(m_lineOfSight));
    for (int b = 0; b < input.rows; ++b)
        actionsOut[b] = choose(input.observations + static_cast<size_t>(b) * input.observationSize, input.masks + static_cast<size_t>(b) * 9, input.agentsPerEpisode);
}

} // namespace patrol
