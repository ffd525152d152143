#include "UpdateCost.h"

#include "MinibatchLayout.h"

#include <vector>

namespace patrol {

namespace {

// Forward and backward multiply-adds of a stack of Linear layers (tanh between them) ending in a
// layer of `outputs`; the first layer's input is data.
struct StackCost
{
    double forward = 0;
    double backward = 0;
};

StackCost linearStack(int inputs, const std::vector<int> &layers, int outputs, bool inputIsData = true)
{
    StackCost c;
    int in = inputs;
    bool first = inputIsData;
    auto layer = [&](int out) {
        const double mac = double(in) * out;
        c.forward += mac;
        c.backward += first ? mac : 2 * mac;
        first = false;
        in = out;
    };
    for (int width : layers)
        layer(width);
    layer(outputs);
    return c;
}

} // namespace

UpdateCost UpdateCost::count(const LearnConfig &config, int agents, int observationSize, int steps)
{
    const int n = agents, d = observationSize;
    UpdateCost cost;

    // Actor: encoder (data in), GRU (input gates 3H·in, hidden gates 3H·H), 9 logits.
    double actorBackward = 0;
    {
        const std::vector<int> &encoder = config.encoderLayers;
        const int encoded = encoder.empty() ? d : encoder.back();
        if (config.gruSize > 0) {
            const StackCost enc = encoder.empty() ? StackCost{} : linearStack(d, {encoder.begin(), encoder.end() - 1}, encoder.back());
            const double h = config.gruSize;
            const double gru = 3 * h * encoded + 3 * h * h;
            const bool gruOnData = encoder.empty();
            const StackCost head = linearStack(config.gruSize, {}, 9, false);
            cost.actorForward = enc.forward + gru + head.forward;
            actorBackward = enc.backward + (gruOnData ? 2 * gru - 3 * h * encoded : 2 * gru) + head.backward;
        } else {
            const StackCost all = linearStack(d, encoder, 9);
            cost.actorForward = all.forward;
            actorBackward = all.backward;
        }
    }

    // Critic: individual (D) or central (N·D, MAPPO) input, plus t/T with criticTimeInput.
    const int criticInput = (config.algorithm == LearnAlgorithm::Mappo ? n * d : d) + (config.criticTimeInput ? 1 : 0);
    const StackCost critic = linearStack(criticInput, config.criticLayers, 1);
    cost.criticForward = critic.forward;

    // QMIX (VDPPO): four hypernetworks on the state (data), V's second layer, two bmm.
    double mixerBackward = 0, prepareMixer = 0;
    if (config.algorithm == LearnAlgorithm::Vdppo && config.mixer == ValueMixer::Qmix) {
        const double e = config.mixerEmbedding, outputs = e * (n + 3); // w1 (E·N), b1, wf, v1
        const double direct = double(n) * d * outputs;
        const double blockwise = double(3 * n - 2) * d * outputs / n;
        const double small = e + n * e + e; // v2, values·w1, hidden·wf
        cost.blockwiseMixerUpdate = minibatchesHoldWholeEpisodes(config, n, steps);
        const double hyper = cost.blockwiseMixerUpdate ? blockwise : direct;
        cost.mixerForward = hyper + small;
        mixerBackward = hyper + 2 * small;
        prepareMixer = blockwise + small;
    }

    const double perAgentStep = 2.0 * n; // FLOPs per multiply-add × agent-steps per env step
    cost.rolloutFlopsPerEnvStep = perAgentStep * cost.actorForward;
    cost.prepareFlopsPerEnvStep = perAgentStep * (cost.criticForward + prepareMixer);
    cost.updateFlopsPerEnvStep = perAgentStep * config.epochs
                                 * (cost.actorForward + actorBackward + critic.forward + critic.backward + cost.mixerForward + mixerBackward);
    return cost;
}

QJsonObject UpdateCost::toJson() const
{
    QJsonObject o;
    o[QStringLiteral("actor_forward_mac_per_agent_step")] = actorForward;
    o[QStringLiteral("critic_forward_mac_per_agent_step")] = criticForward;
    o[QStringLiteral("mixer_forward_mac_per_agent_step")] = mixerForward;
    o[QStringLiteral("blockwise_mixer_update")] = blockwiseMixerUpdate;
    o[QStringLiteral("rollout_flop_per_env_step")] = rolloutFlopsPerEnvStep;
    o[QStringLiteral("prepare_flop_per_env_step")] = prepareFlopsPerEnvStep;
    o[QStringLiteral("update_flop_per_env_step")] = updateFlopsPerEnvStep;
    o[QStringLiteral("flop_per_env_step")] = flopsPerEnvStep();
    return o;
}

} // namespace patrol
