#include "PpoUpdate.h"

#include "Feedback.h"
#include "Gae.h"
#include "JointObservation.h"
#include "MinibatchLayout.h"
#include "PpoLoss.h"
#include "RolloutCollector.h"

#include <torch/torch.h>

#include <algorithm>
#include <future>
#include <cmath>

namespace patrol {

namespace {

// Fisher–Yates with our own generator (identical on every platform).
std::vector<int64_t> permutation(int64_t n, std::mt19937_64 &rng)
{
    std::vector<int64_t> p(static_cast<size_t>(n));
    for (int64_t i = 0; i < n; ++i)
        p[static_cast<size_t>(i)] = i;
    for (int64_t i = n - 1; i > 0; --i) {
        const auto j = static_cast<int64_t>(rng() % static_cast<uint64_t>(i + 1));
        std::swap(p[static_cast<size_t>(i)], p[static_cast<size_t>(j)]);
    }
    return p;
}

} // namespace

TrainingBatch PpoUpdate::prepare(const RolloutBatch &batch) const
{
    torch::NoGradGuard noGrad;
    const auto &learn = settings.learn;
    const int n = shape.agents;
    const int d = observationSize;
    const int t = settings.scenario.steps;
    const int64_t rows = batch.observations.size(0);
    const int l = std::min(learn.effectiveSequenceLength(), t);
    const int c = (t + l - 1) / l;
    const int tp = c * l;

    const auto input = model->normalise(batch.observations); // network input, normalised once per iteration
    // t/T of every step (the critic's time input, when the config asks for it).
    const auto time = model->criticTimeInput() ? (torch::arange(t, torch::kFloat32) / t).unsqueeze(0).expand({rows, t}).contiguous() : torch::Tensor();
    const auto rowIds = torch::arange(rows, torch::kInt64);
    const int64_t chunkRows = 256;
    torch::Tensor individual, baseline;
    if (learn.algorithm == LearnAlgorithm::Mappo) {
        const auto order = centralOrder(n);
        std::vector<torch::Tensor> parts;
        for (int64_t r0 = 0; r0 < rows; r0 += chunkRows) {
            const auto ids = rowIds.slice(0, r0, std::min(rows, r0 + chunkRows));
            auto joint = gatherJoint(input, ids, order, n, 1);
            parts.push_back(model->valueNormalised(joint.view({ids.size(0), t, n * d}), time.defined() ? time.slice(0, r0, r0 + ids.size(0)) : time));
        }
        baseline = torch::cat(parts, 0);
    } else {
        individual = model->valueNormalised(input, time);
        baseline = individual;
        if (learn.algorithm == LearnAlgorithm::Vdppo) {
            // Whole episodes: every agent's Vtot of an env step from its N observations at once.
            const auto order = agentRelativeOrder(n).view({-1});
            const int64_t episodes = rows / n;
            const int64_t chunkEpisodes = std::max<int64_t>(1, chunkRows / n);
            std::vector<torch::Tensor> parts;
            for (int64_t e0 = 0; e0 < episodes; e0 += chunkEpisodes) {
                const int64_t eb = std::min(episodes, e0 + chunkEpisodes) - e0;
                auto obs = input.slice(0, e0 * n, (e0 + eb) * n).view({eb, n, t, d}).transpose(1, 2).reshape({eb * t, n, d});
                auto v = individual.slice(0, e0 * n, (e0 + eb) * n).view({eb, n, t}).transpose(1, 2).reshape({eb * t, n});
                auto values = v.index_select(1, order).view({eb * t, n, n});
                auto mixed = model->mixAllAgentsNormalised(values, obs); // [eb·t, n]
                parts.push_back(mixed.view({eb, t, n}).transpose(1, 2).reshape({eb * n, t}));
            }
            baseline = torch::cat(parts, 0);
        }
    }
    auto gae = computeGae(batch.rewards, baseline, learn.gamma, learn.lambda);
    auto adv = standardiseAdvantages(gae.advantages).to(torch::kFloat32);
    auto ret = gae.returns.to(torch::kFloat32);

    torch::Tensor centre = baseline;
    if (learn.algorithm == LearnAlgorithm::Vdppo && learn.valueClipCentre == ValueClipCentre::OldIndividual)
        centre = individual; // [QUIRK] model-spec §7.5

    auto pad = [&](const torch::Tensor &x) {
        if (tp == t)
            return x.contiguous();
        std::vector<int64_t> shape(x.sizes().begin(), x.sizes().end());
        shape[1] = tp - t;
        return torch::cat({x, torch::zeros(shape, x.options())}, 1).contiguous();
    };
    auto toSeq = [&](const torch::Tensor &x) {
        auto p = pad(x);
        std::vector<int64_t> shape{rows * c, l};
        for (int64_t k = 2; k < p.dim(); ++k)
            shape.push_back(p.size(k));
        return p.view(shape);
    };
    TrainingBatch b;
    b.obs = toSeq(input);
    b.masks = toSeq(batch.masks);
    b.actions = toSeq(batch.actions);
    b.logpOld = toSeq(batch.logProbs);
    b.logitsOld = toSeq(batch.logits);
    b.advantages = toSeq(adv);
    b.returns = toSeq(ret);
    b.clipCentre = toSeq(centre);
    b.valid = toSeq(torch::ones({rows, t}));
    if (time.defined())
        b.time = toSeq(time);
    if (individual.defined())
        b.individualOld = toSeq(individual);
    if (batch.chunkHidden.defined())
        b.hidden = batch.chunkHidden.reshape({rows * c, batch.chunkHidden.size(2)});
    b.sequences = rows * c;
    return b;
}

std::vector<at::Tensor> PpoUpdate::epochMinibatches(int64_t sequences)
{
    const auto &learn = settings.learn;
    const int64_t q = sequences;
    const int64_t perBlock = std::min<int64_t>(sequencesPerMinibatch(learn, shape.agents, settings.scenario.steps), q);
    const int64_t blocks = std::max<int64_t>(1, q / perBlock);
    std::vector<torch::Tensor> blockIds;
    if (learn.shuffleSequences) {
        auto perm = permutation(q, shuffleRng);
        auto permT = torch::from_blob(perm.data(), {q}, torch::kInt64).clone();
        for (int64_t k = 0; k < blocks; ++k)
            blockIds.push_back(permT.slice(0, k * perBlock, (k + 1) * perBlock));
    } else {
        for (int64_t k : permutation(blocks, shuffleRng))
            blockIds.push_back(torch::arange(k * perBlock, (k + 1) * perBlock, torch::kInt64));
    }
    return blockIds;
}

std::vector<at::Tensor> PpoUpdate::gradientChunks(const at::Tensor &ids, int l, int64_t chunkSteps) const
{
    const int c = (settings.scenario.steps + l - 1) / l;
    const int64_t bs = ids.size(0);
    // Whole episodes stay together (the mixer's blockwise form needs them); otherwise any sequences.
    const int64_t unit = minibatchesHoldWholeEpisodes(settings.learn, shape.agents, settings.scenario.steps)
                             ? static_cast<int64_t>(shape.agents) * c
                             : 1;
    const int64_t perChunk = chunkSteps > 0 ? std::max<int64_t>(1, chunkSteps / (l * unit)) * unit : bs;
    std::vector<at::Tensor> chunks;
    for (int64_t s0 = 0; s0 < bs; s0 += perChunk)
        chunks.push_back(ids.slice(0, s0, std::min(bs, s0 + perChunk)));
    return chunks;
}

MinibatchTerms PpoUpdate::accumulateGradients(const TrainingBatch &b, const at::Tensor &ids, double klCoeff,
                                              double entropyCoeff, double firstStepEntropyCoeff, int64_t chunkSteps)
{
    const auto &learn = settings.learn;
    const int n = shape.agents;
    const int d = observationSize;
    const int l = static_cast<int>(b.obs.size(1));
    const int c = (settings.scenario.steps + l - 1) / l;
    const auto relative = agentRelativeOrder(n);
    const auto relativeFlat = relative.view({-1});
    const bool wholeEpisodes = minibatchesHoldWholeEpisodes(learn, n, settings.scenario.steps);
    const auto central = centralOrder(n);
    const float clip = static_cast<float>(learn.clip);
    const double vclip = learn.valueClip;
    const bool splitActorCritic = settings.splitsActorCritic();
    // Each chunk's means are weighted by its share of the minibatch's valid steps, so the chunks'
    // gradients and terms add up to the whole minibatch's (its losses are means over its steps).
    struct Chunk
    {
        at::Tensor ids, obs, valid;
        double share = 0;
    };
    std::vector<Chunk> chunks;
    double count = 0;
    for (const auto &part : gradientChunks(ids, l, chunkSteps)) { // both sides read the same inputs
        Chunk chunk{part, b.obs.index_select(0, part), b.valid.index_select(0, part)};
        chunk.share = chunk.valid.sum().item<double>();
        count += chunk.share;
        chunks.push_back(std::move(chunk));
    }
    for (auto &chunk : chunks)
        chunk.share /= count;

    // The critic side (critic and mixer parameters) and the actor side share no parameters, so
    // their losses are back-propagated separately: on two threads with the actor-critic split, one
    // after the other otherwise. The gradients are the same either way.
    auto criticSide = [&]() -> double {
        double total = 0;
        for (const auto &chunk : chunks) {
            const auto &part = chunk.ids, &obs = chunk.obs, &valid = chunk.valid;
            const auto bs = part.size(0);
            const double share = chunk.share;
            const auto time = b.time.defined() ? b.time.index_select(0, part) : torch::Tensor();
            torch::Tensor predicted;
            if (learn.algorithm == LearnAlgorithm::Vdppo && wholeEpisodes) {
                // The chunk is whole episodes in collection order (e, i, chunk): regroup it by env
                // step and mix every agent at once. Agent i's values: its new v_i first, the others'
                // old values in agent-relative order.
                const int64_t eb = bs / (n * c);
                auto byStep = [&](const torch::Tensor &x) { // [bs, l] → [eb·c·l, n]
                    return x.view({eb, n, c, l}).permute({0, 2, 3, 1}).reshape({eb * c * l, n});
                };
                auto vNew = byStep(model->valueNormalised(obs, time));
                auto old = byStep(b.individualOld.index_select(0, part)).index_select(1, relativeFlat).view({eb * c * l, n, n});
                auto values = torch::cat({vNew.unsqueeze(-1), old.slice(2, 1, n)}, -1);
                auto stepObs = obs.view({eb, n, c, l, d}).permute({0, 2, 3, 1, 4}).reshape({eb * c * l, n, d});
                predicted = model->mixAllAgentsNormalised(values, stepObs).view({eb, c, l, n}).permute({0, 3, 1, 2}).reshape({bs, l});
            } else if (learn.algorithm == LearnAlgorithm::Vdppo) {
                auto vNew = model->valueNormalised(obs, time);
                auto others = gatherJoint(b.individualOld.unsqueeze(-1), part, relative, n, c).view({bs, l, n});
                auto values = torch::cat({vNew.unsqueeze(-1), others.slice(2, 1, n)}, -1);
                auto state = model->hasQmix() ? gatherJoint(b.obs, part, relative, n, c).view({bs * l, n * d}) : torch::Tensor();
                predicted = model->mixNormalised(values.view({bs * l, n}), state).view({bs, l});
            } else if (learn.algorithm == LearnAlgorithm::Ippo) {
                predicted = model->valueNormalised(obs, time);
            } else {
                auto state = gatherJoint(b.obs, part, central, n, c).view({bs, l, n * d});
                predicted = model->valueNormalised(state, time);
            }
            auto valueLoss = clippedValueLoss(predicted, b.returns.index_select(0, part), b.clipCentre.index_select(0, part), vclip, valid);
            (learn.valueLossCoeff * share * valueLoss).backward();
            total += share * valueLoss.item<double>();
        }
        return total;
    };

    std::future<double> criticFuture;
    if (splitActorCritic)
        criticFuture = std::async(std::launch::async, [&] {
            at::init_num_threads(); // this thread's intra-op count (OpenMP settings are per thread)
            return criticSide();
        });
    MinibatchTerms terms;
    if (!splitActorCritic)
        terms.value = criticSide();

    for (const auto &chunk : chunks) {
        const auto &part = chunk.ids, &obs = chunk.obs, &valid = chunk.valid;
        const double share = chunk.share;
        auto masks = b.masks.index_select(0, part);
        torch::Tensor h0;
        if (b.hidden.defined())
            h0 = b.hidden.index_select(0, part).unsqueeze(0);
        auto out = model->actorNormalised(obs, h0);
        const auto loss = policyLoss(maskLogits(out.logits, masks), b.actions.index_select(0, part), b.logpOld.index_select(0, part),
                                     b.logitsOld.index_select(0, part), b.advantages.index_select(0, part), valid, learn.clip,
                                     klCoeff, entropyCoeff);
        torch::Tensor entropyTerm = entropyCoeff * loss.entropy;
        torch::Tensor actorLoss = loss.loss;
        if (firstStepEntropyCoeff >= 0) {
            // Sequence q holds chunk q % c of its agent trajectory: chunk 0 starts at t = 0.
            auto first = (part.remainder(c) == 0).to(torch::kFloat32) * valid.select(1, 0);
            auto firstEntropy = (loss.entropyPerStep.select(1, 0) * first).sum() / valid.sum();
            const auto extra = (firstStepEntropyCoeff - entropyCoeff) * firstEntropy;
            entropyTerm = entropyTerm + extra;
            actorLoss = actorLoss - extra;
        }
        (share * actorLoss).backward();
        torch::NoGradGuard noGrad;
        terms.policy += share * loss.surrogateLoss.item<double>();
        terms.kl += share * loss.kl.item<double>();
        terms.entropy += share * loss.entropy.item<double>();
        terms.entropyTerm += share * entropyTerm.item<double>();
        terms.clipFraction += (((loss.ratio - 1.0f).abs() > clip).to(torch::kFloat32) * valid).sum().item<double>() / count;
    }
    if (splitActorCritic)
        terms.value = criticFuture.get();
    return terms;
}

UpdateStats PpoUpdate::update(const TrainingBatch &b, int iteration, int totalIterations, double klCoeff, const Feedback *feedback)
{
    const auto &learn = settings.learn;
    const double entropyCoeff = learn.entropyCoeffAt(iteration, totalIterations);
    const double firstStepEntropyCoeff = learn.firstStepEntropyCoeffAt(iteration, totalIterations);
    const double klStop = learn.klEarlyStop > 0 ? learn.klEarlyStop * learn.klTarget : 0.0;
    const auto actorParameters = model->actorParameters();
    const auto criticParameters = model->criticSideParameters();

    UpdateStats stats;
    bool stopped = false;
    for (int epoch = 0; epoch < learn.epochs && !stopped; ++epoch) {
        for (const auto &ids : epochMinibatches(b.sequences)) {
            if (canceled(feedback)) {
                stats.canceled = true;
                return stats;
            }
            optimizer->zero_grad();
            const auto terms = accumulateGradients(b, ids, klCoeff, entropyCoeff, firstStepEntropyCoeff, kGradientChunkSteps);
            const double total = terms.policy + klCoeff * terms.kl + learn.valueLossCoeff * terms.value - terms.entropyTerm;
            if (!std::isfinite(total)) {
                stats.nonFinite = true; // no optimiser step with a non-finite loss
                return stats;
            }
            stats.policyLoss += terms.policy;
            stats.valueLoss += terms.value;
            stats.kl += terms.kl;
            stats.entropy += terms.entropy;
            stats.clipFraction += terms.clipFraction;
            ++stats.minibatches;
            if (klStop > 0 && terms.kl > klStop) {
                stopped = true; // the policy has moved far enough this iteration: no step, no more epochs
                break;
            }
            if (learn.gradClipNorm > 0) {
                torch::nn::utils::clip_grad_norm_(actorParameters, learn.gradClipNorm);
                torch::nn::utils::clip_grad_norm_(criticParameters, learn.gradClipNorm);
            }
            optimizer->step();
            ++stats.steps;
        }
    }
    const double m = std::max(1, stats.minibatches);
    stats.policyLoss /= m;
    stats.valueLoss /= m;
    stats.kl /= m;
    stats.entropy /= m;
    stats.clipFraction /= m;
    return stats;
}

} // namespace patrol
