#include "JointObservation.h"

#include <torch/torch.h>

namespace patrol {

at::Tensor agentRelativeOrder(int agents)
{
    auto order = torch::empty({agents, agents}, torch::kInt64);
    auto a = order.accessor<int64_t, 2>();
    for (int i = 0; i < agents; ++i) {
        a[i][0] = i;
        int k = 1;
        for (int j = 0; j < agents; ++j) {
            if (j != i)
                a[i][k++] = j;
        }
    }
    return order;
}

at::Tensor centralOrder(int agents)
{
    return torch::arange(agents, torch::kInt64).unsqueeze(0).repeat({agents, 1});
}

at::Tensor gatherJoint(const at::Tensor &perSequence, const at::Tensor &sequences, const at::Tensor &order,
                       int agents, int chunks)
{
    const auto chunk = sequences.remainder(chunks);
    const auto trajectory = sequences.div(chunks, "floor");
    const auto episode = trajectory.div(agents, "floor");
    const auto agent = trajectory.remainder(agents);
    // [B, N]: sequence id of every partner.
    auto index = ((episode.unsqueeze(1) * agents + order.index_select(0, agent)) * chunks) + chunk.unsqueeze(1);
    auto g = perSequence.index_select(0, index.reshape({-1}));
    const auto b = sequences.size(0);
    std::vector<int64_t> shape{b, agents};
    for (int64_t k = 1; k < perSequence.dim(); ++k)
        shape.push_back(perSequence.size(k));
    g = g.view(shape); // [B, N, L, F...]
    return g.transpose(1, 2).contiguous(); // [B, L, N, F...]
}

} // namespace patrol
