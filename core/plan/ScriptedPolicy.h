#pragma once

#include "env/PatrolPolicy.h"

#include <vector>

namespace patrol {

// Plays fixed direction codes: actions[episode][agent][t]. Made for one batch holding every
// episode (EvaluationRequest::batch = episodes), so row b is agent b % N of episode b / N; a
// second batch would replay the first one's actions. Lets the environment itself step, mask and
// record planned walks.
class ScriptedPolicy : public PatrolPolicy
{
public:
    ScriptedPolicy(QString name, std::vector<std::vector<std::vector<int32_t>>> actions);

    QString name() const override { return m_name; }
    bool isDeterministic() const override { return true; }
    void beginEpisodes(int rows) override;
    void act(const PolicyInput &input, int32_t *actionsOut) override;

private:
    QString m_name;
    std::vector<std::vector<std::vector<int32_t>>> m_actions;
    int m_step = 0;
};

} // namespace patrol
