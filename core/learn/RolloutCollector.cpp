#include "RolloutCollector.h"

#include "ActionSampling.h"
#include "ActorNetwork.h"
#include "Feedback.h"

#include <torch/torch.h>

namespace patrol {

RolloutCollector::RolloutCollector(const PatrolGraph &graph, const ScenarioConfig &scenario, int episodes, uint64_t baseSeed)
    : m_env(graph, scenario, episodes, baseSeed)
{
    const int t = scenario.steps;
    const int e = m_env.batchSize();
    const int n = m_env.agents();
    const int d = m_env.observationSize();
    m_obs = torch::zeros({t + 1, e, n, d});
    m_masks = torch::zeros({t + 1, e, n, 9});
    m_rewards = torch::zeros({t, e, n}, torch::kFloat64);
    m_actions = torch::zeros({t, e, n}, torch::kInt32);
    m_logits = torch::zeros({t, e * n, 9});
    m_logp = torch::zeros({t, e * n});
}

RolloutBatch RolloutCollector::collect(PolicyModel &model, int64_t firstEpisode, int sequenceLength, const Feedback *feedback)
{
    torch::NoGradGuard noGrad;
    const int t = steps();
    const int e = episodes();
    const int n = agents();
    const int d = observationSize();
    const int rows = e * n;
    const int chunks = (t + sequenceLength - 1) / sequenceLength;
    const int h = model->gruSize();

    RolloutBatch batch;
    torch::Tensor chunkHidden;
    if (h > 0)
        chunkHidden = torch::zeros({chunks, rows, h});

    auto buffers = [&](int k) {
        EnvBuffers out;
        out.observations = m_obs[k].data_ptr<float>();
        out.masks = m_masks[k].data_ptr<float>();
        out.rewards = k > 0 ? m_rewards[k - 1].data_ptr<double>() : nullptr;
        return out;
    };
    m_env.reset(firstEpisode, buffers(0));
    torch::Tensor hidden = h > 0 ? torch::zeros({1, rows, h}) : torch::Tensor();
    std::mt19937_64 *rngs = m_env.rngs();
    for (int k = 0; k < t; ++k) {
        if (canceled(feedback))
            return batch;
        if (h > 0 && k % sequenceLength == 0)
            chunkHidden[k / sequenceLength].copy_(hidden[0]);
        auto obs = m_obs[k].view({rows, 1, d});
        auto mask = m_masks[k].view({rows, 9});
        auto out = model->actor(obs, hidden);
        hidden = out.hidden;
        auto logits = maskLogits(out.logits.view({rows, 9}), mask);
        auto logp = torch::log_softmax(logits, -1);
        auto probs = logp.exp().contiguous();
        const float *p = probs.data_ptr<float>();
        const float *m = mask.data_ptr<float>();
        int32_t *a = m_actions[k].data_ptr<int32_t>();
        for (int r = 0; r < rows; ++r)
            a[r] = sampleAction(p + r * 9, m + r * 9, rngs[r / n]);
        m_logits[k].copy_(logits);
        m_logp[k].copy_(logp.gather(1, m_actions[k].view({rows, 1}).to(torch::kInt64)).view({rows}));
        m_env.step(a, buffers(k + 1));
    }

    batch.observations = m_obs.slice(0, 0, t).view({t, rows, d}).transpose(0, 1).contiguous();
    batch.masks = m_masks.slice(0, 0, t).view({t, rows, 9}).transpose(0, 1).contiguous();
    batch.actions = m_actions.view({t, rows}).transpose(0, 1).to(torch::kInt64).contiguous();
    batch.logProbs = m_logp.transpose(0, 1).contiguous();
    batch.logits = m_logits.transpose(0, 1).contiguous();
    batch.rewards = m_rewards.view({t, rows}).transpose(0, 1).contiguous();
    if (h > 0)
        batch.chunkHidden = chunkHidden.transpose(0, 1).contiguous();
    batch.episodeRewards = m_rewards.sum(2).sum(0);
    batch.complete = true;
    return batch;
}

} // namespace patrol
