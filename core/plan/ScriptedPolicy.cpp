#include "ScriptedPolicy.h"

#include "PatrolError.h"

namespace patrol {

ScriptedPolicy::ScriptedPolicy(QString name, std::vector<std::vector<std::vector<int32_t>>> actions)
    : m_name(std::move(name)), m_actions(std::move(actions))
{
}

void ScriptedPolicy::beginEpisodes(int rows)
{
    (void)rows;
    m_step = 0;
}

void ScriptedPolicy::act(const PolicyInput &input, int32_t *actionsOut)
{
    const int n = input.agentsPerEpisode;
    for (int b = 0; b < input.rows; ++b) {
        const size_t episode = static_cast<size_t>(b / n), agent = static_cast<size_t>(b % n);
        if (episode >= m_actions.size() || agent >= m_actions[episode].size() || m_step >= static_cast<int>(m_actions[episode][agent].size()))
            throw PatrolError(QStringLiteral("%1: no scripted action for episode %2, agent %3, step %4").arg(m_name).arg(episode).arg(agent).arg(m_step + 1));
        actionsOut[b] = m_actions[episode][agent][static_cast<size_t>(m_step)];
    }
    ++m_step;
}

} // namespace patrol
