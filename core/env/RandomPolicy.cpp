#include "RandomPolicy.h"

#include "PatrolError.h"

namespace patrol {

void RandomPolicy::act(const PolicyInput &input, int32_t *actionsOut)
{
    if (!input.episodeRngs)
        throw PatrolError(QStringLiteral("random policy: PolicyInput::episodeRngs is not set"));
    for (int b = 0; b < input.rows; ++b) {
        const float *mask = input.masks + static_cast<size_t>(b) * 9;
        int valid[9];
        int count = 0;
        for (int d = 0; d < 9; ++d) {
            if (mask[d] != 0.0f)
                valid[count++] = d;
        }
        if (count == 0) { // cannot happen (stay is always valid); stay
            actionsOut[b] = 4;
            continue;
        }
        std::uniform_int_distribution<int> pick(0, count - 1);
        actionsOut[b] = valid[pick(input.episodeRngs[b / input.agentsPerEpisode])];
    }
}

} // namespace patrol
