#pragma once

#include "PatrolPolicy.h"

namespace patrol {

// The greedy baseline of model-spec §5: score each direction by the CRIMES value of the matching
// cell of the 3×3 centre of the box (−1 where masked), take the highest, ties to the lowest code.
// The reference runs it on an L = 6 observation (kGreedyLineOfSight); the scores only read the
// centre, so any L >= 1 works. A masked winner (all scores −1) is returned as is: the environment
// then does not move the agent.
class GreedyPolicy : public PatrolPolicy
{
public:
    static constexpr int kGreedyLineOfSight = 6;

    explicit GreedyPolicy(int lineOfSight = kGreedyLineOfSight);

    QString name() const override { return QStringLiteral("greedy"); }
    bool isDeterministic() const override { return true; }
    void act(const PolicyInput &input, int32_t *actionsOut) override;

    // One row: the chosen code for an observation (obs part) and mask.
    int32_t choose(const float *observation, const float *mask, int agents) const;

private:
    int m_lineOfSight;
};

} // namespace patrol
