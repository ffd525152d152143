#include "ActionSampling.h"

namespace patrol {

int32_t sampleAction(const float *probs, const float *mask, std::mt19937_64 &rng)
{
    double total = 0.0;
    for (int a = 0; a < 9; ++a)
        total += mask[a] > 0.0f ? static_cast<double>(probs[a]) : 0.0;
    const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53 * total;
    double cumulative = 0.0;
    int32_t last = -1;
    for (int a = 0; a < 9; ++a) {
        if (mask[a] <= 0.0f)
            continue;
        last = a;
        cumulative += probs[a];
        if (u < cumulative)
            return a;
    }
    return last >= 0 ? last : 4; // rounding at the top end; 4 (stay) if nothing is available
}

int32_t greedyAction(const float *probs, const float *mask)
{
    int32_t best = -1;
    for (int a = 0; a < 9; ++a) {
        if (mask[a] > 0.0f && (best < 0 || probs[a] > probs[best]))
            best = a;
    }
    return best >= 0 ? best : 4;
}

} // namespace patrol
