#pragma once

#include "CliCommand.h"

#include "env/ScenarioConfig.h"

#include <QJsonObject>

#include <vector>

namespace patrol {
class PatrolGraph;
}

namespace patrol::cli {

// `patrol trace`: one episode with a fixed action sequence, written in the layout of
// tests/data/mesa-reference/traces.json ({"cases": [case]}) plus individual rewards and done flags.
class TraceCommand : public CliCommand
{
public:
    QString name() const override { return QStringLiteral("trace"); }
    QString summary() const override { return QStringLiteral("Replay fixed actions and write every step's state (reference trace layout)"); }
    int run(const QStringList &arguments) override;

    static QString usage();

    // Reads --actions: a JSON list of at most T lists of N direction codes 0..8 (actions[t][agent]).
    // Throws PatrolError naming the file, the step and what was expected.
    static std::vector<std::vector<int>> readActions(const QString &path, int agents, int steps);

    // Runs the episode (best start unless starts is non-empty) and returns one case object:
    // name, agents, los, init, params, actions, start {positions, obs, mask},
    // steps [{positions, obs, mask, reward, individual_reward, done}].
    static QJsonObject traceCase(const PatrolGraph &graph, const ScenarioConfig &scenario, const std::vector<int> &starts,
                                 const std::vector<std::vector<int>> &actions);
};

} // namespace patrol::cli
