#pragma once

#include "Checkpoint.h"
#include "PolicyModel.h"
#include "env/PatrolPolicy.h"

#include <memory>

namespace patrol {

// A trained actor behind the torch-free PatrolPolicy interface, for EvaluationRunner: the GRU
// hidden state is cleared on beginEpisodes and carried between act() calls. Samples stochastically
// from each row's episode generator (rows in order), as the reference's evaluation does
// (model-spec §6.1), or takes the most probable action with `argmax`.
class TrainedPolicy : public PatrolPolicy
{
public:
    TrainedPolicy(PolicyModel model, bool argmax);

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
    PolicyModel m_model;
    bool m_argmax;
    torch::Tensor m_hidden;
    CheckpointState m_state;
};

} // namespace patrol
