#pragma once

#include <ATen/core/Tensor.h>

namespace patrol {

// Agent orders of the joint inputs (model-spec §7.2, §7.8), as an int64 [N, N] table whose row i
// lists the agents whose observations make up agent i's input.
//  - agent-relative (VDPPO mixer state and value vector): row i = (i, j ≠ i ascending);
//  - central (MAPPO critic): every row = (0, 1, …, N−1).
at::Tensor agentRelativeOrder(int agents);
at::Tensor centralOrder(int agents);

// Gathers joint inputs for a set of training sequences. `perSequence` is [Q, L, F] with sequences
// laid out (episode, agent, chunk) — q = (e·N + i)·chunks + c; `sequences` [B] are sequence ids;
// `order` is one of the tables above. Returns [B, L, N, F]: entry k is the same chunk of agent
// order[i][k] of the same episode.
at::Tensor gatherJoint(const at::Tensor &perSequence, const at::Tensor &sequences, const at::Tensor &order,
                       int agents, int chunks);

} // namespace patrol
