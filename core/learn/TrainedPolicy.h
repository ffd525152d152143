#pragma once

#include "Checkpoint.h"
#include "env/PatrolPolicy.h"

#include <memory>

namespace patrol {

class PolicyModel;

// A trained actor behind the torch-free PatrolPolicy interface, for EvaluationRunner: the GRU
// hidden state is cleared on beginEpisodes and carried between act() calls. Samples stochastically
// from each row's episode generator (rows in order), as the reference's evaluation does
// (model-spec §6.1), or takes the most probable action with `argmax`.
// The network lives behind a pointer so that this header, which the CLI and the studio include,
// does not pull in libtorch.
class TrainedPolicy : public PatrolPolicy
{
public:
    TrainedPolicy(const PolicyModel &model, bool argmax);
    ~TrainedPolicy() override;

    // Loads a trained policy for `patrol evaluate --policy RUN_DIR [--checkpoint FILE] [--argmax]`:
    // `checkpoint` empty = RUN_DIR/checkpoint.pt. Only tensors and JSON are read; the checkpoint is
    // checked against the scenario (N, L, D, T) and throws PatrolError on a mismatch.
    static std::unique_ptr<TrainedPolicy> load(const QString &runDir, const QString &checkpoint,
                                               const ScenarioConfig &scenario, int observationSize, bool argmax);

    const CheckpointState &checkpointState() const { return m_state; }

    QString name() const override;
    bool isDeterministic() const override { return m_argmax; }
    void beginEpisodes(int rows) override;
    void act(const PolicyInput &input, int32_t *actionsOut) override;

private:
    struct Network;
    std::unique_ptr<Network> m_network;
    bool m_argmax;
    CheckpointState m_state;
};

} // namespace patrol
