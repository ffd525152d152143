#include "TrainedPolicy.h"

#include "ActionSampling.h"
#include "PatrolError.h"
#include "PolicyModel.h"

#include <torch/torch.h>

namespace patrol {

struct TrainedPolicy::Network
{
    PolicyModel model;
    torch::Tensor hidden;
};

TrainedPolicy::TrainedPolicy(const PolicyModel &model, bool argmax)
    : m_network(std::make_unique<Network>(Network{model, {}})), m_argmax(argmax)
{
}

TrainedPolicy::~TrainedPolicy() = default;

std::unique_ptr<TrainedPolicy> TrainedPolicy::load(const QString &runDir, const QString &checkpoint,
                                                   const ScenarioConfig &scenario, int observationSize, bool argmax)
{
    const QString path = checkpoint.isEmpty() ? runDir + QStringLiteral("/checkpoint.pt") : checkpoint;
    auto state = Checkpoint::readState(path);
    Checkpoint::validate(state, scenario, observationSize, QString(), path);
    PolicyModel model(state.learn, state.shape);
    Checkpoint::load(path, model, nullptr);
    model->eval();
    auto policy = std::make_unique<TrainedPolicy>(model, argmax);
    policy->m_state = state;
    return policy;
}

QString TrainedPolicy::name() const
{
    return m_argmax ? QStringLiteral("trained (argmax)") : QStringLiteral("trained");
}

void TrainedPolicy::beginEpisodes(int rows)
{
    const int gru = m_network->model->gruSize();
    m_network->hidden = gru > 0 ? torch::zeros({1, rows, gru}) : torch::Tensor();
}

void TrainedPolicy::act(const PolicyInput &input, int32_t *actionsOut)
{
    torch::NoGradGuard noGrad;
    const int b = input.rows;
    torch::Tensor &hidden = m_network->hidden;
    if (m_network->model->gruSize() > 0 && (!hidden.defined() || hidden.size(1) != b))
        beginEpisodes(b);
    auto obs = torch::from_blob(const_cast<float *>(input.observations), {b, 1, input.observationSize});
    auto mask = torch::from_blob(const_cast<float *>(input.masks), {b, 9});
    auto out = m_network->model->actor(obs, hidden);
    hidden = out.hidden;
    auto probs = torch::softmax(maskLogits(out.logits.squeeze(1), mask), -1).contiguous();
    const float *p = probs.data_ptr<float>();
    const int n = std::max(input.agentsPerEpisode, 1);
    for (int r = 0; r < b; ++r) {
        if (m_argmax || !input.episodeRngs)
            actionsOut[r] = greedyAction(p + r * 9, input.masks + r * 9);
        else
            actionsOut[r] = sampleAction(p + r * 9, input.masks + r * 9, input.episodeRngs[r / n]);
    }
}

} // namespace patrol
