#include "PolicyModel.h"

#include <torch/torch.h>

#include <cmath>

namespace patrol {

PolicyModelImpl::PolicyModelImpl(const LearnConfig &config, const ModelShape &shape)
    : m_algorithm(config.algorithm), m_mixerKind(config.mixer), m_shape(shape),
      m_normalise(config.normaliseObservations), m_criticTime(config.criticTimeInput)
{
    const int n = shape.agents;
    const int d = shape.observationSize;
    auto isPosition = torch::zeros({d}, torch::kBool);
    isPosition.slice(0, 0, n).fill_(true);
    auto logScale = torch::zeros({d});
    const int box = (d - n) / 2;
    logScale.slice(0, n, n + box).fill_(1.0 / std::log1p(std::max(shape.maxEst, 1.0)));
    logScale.slice(0, n + box, d).fill_(1.0 / std::log1p(std::max(n * shape.steps, 1)));
    m_isPosition = register_buffer("obs_is_position", isPosition);
    m_logScale = register_buffer("obs_log_scale", logScale);

    m_actor = register_module("actor", ActorNetwork(d, config.encoderLayers, config.gruSize));
    const int criticInput = (config.algorithm == LearnAlgorithm::Mappo ? n * d : d) + (m_criticTime ? 1 : 0);
    m_critic = register_module("critic", CriticNetwork(criticInput, config.criticLayers));
    if (config.algorithm == LearnAlgorithm::Vdppo && config.mixer == ValueMixer::Qmix)
        m_mixer = register_module("mixer", QMixer(n, n * d, config.mixerEmbedding));
}

std::vector<torch::Tensor> PolicyModelImpl::criticSideParameters() const
{
    auto parameters = m_critic->parameters();
    if (m_mixer) {
        const auto mixer = m_mixer->parameters();
        parameters.insert(parameters.end(), mixer.begin(), mixer.end());
    }
    return parameters;
}

torch::Tensor PolicyModelImpl::normalise(const torch::Tensor &obs) const
{
    if (!m_normalise)
        return obs;
    // Positions → id / (M−1); box values ≥ 0 → log1p(x)·scale; sentinels −1/−2 → −0.5/−1.
    const int d = m_shape.observationSize;
    const auto reps = obs.size(-1) / d; // 1, or N for joint inputs
    auto isPos = m_isPosition.repeat({reps});
    auto logScale = m_logScale.repeat({reps});
    const double posScale = 1.0 / std::max(m_shape.nodeCount - 1, 1);
    auto box = torch::where(obs >= 0, torch::log1p(torch::clamp_min(obs, 0)) * logScale, obs * 0.5);
    return torch::where(isPos, obs * posScale, box);
}

ActorOutput PolicyModelImpl::actor(const torch::Tensor &obs, const torch::Tensor &hidden)
{
    return m_actor->forward(normalise(obs), hidden);
}

torch::Tensor PolicyModelImpl::value(const torch::Tensor &obs, const torch::Tensor &timeFraction)
{
    return valueNormalised(normalise(obs), timeFraction);
}

torch::Tensor PolicyModelImpl::mix(const torch::Tensor &values, const torch::Tensor &state)
{
    if (!m_mixer)
        return values.sum(-1);
    return m_mixer->forward(values, normalise(state));
}

ActorOutput PolicyModelImpl::actorNormalised(const torch::Tensor &input, const torch::Tensor &hidden)
{
    return m_actor->forward(input, hidden);
}

torch::Tensor PolicyModelImpl::valueNormalised(const torch::Tensor &input, const torch::Tensor &timeFraction)
{
    if (!m_criticTime)
        return m_critic->forward(input);
    TORCH_CHECK(timeFraction.defined(), "PolicyModel::value: the critic takes t/T (critic_time_input)");
    return m_critic->forward(torch::cat({input, timeFraction.unsqueeze(-1).expand_as(input.narrow(-1, 0, 1))}, -1));
}

torch::Tensor PolicyModelImpl::mixNormalised(const torch::Tensor &values, const torch::Tensor &stateInput)
{
    if (!m_mixer)
        return values.sum(-1);
    return m_mixer->forward(values, stateInput);
}

torch::Tensor PolicyModelImpl::mixAllAgentsNormalised(const torch::Tensor &values, const torch::Tensor &observations)
{
    if (!m_mixer)
        return values.sum(-1);
    return m_mixer->forwardAllAgents(values, observations);
}

} // namespace patrol
