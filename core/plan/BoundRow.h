#pragma once

#include <QString>

#include <array>
#include <optional>

namespace patrol {

// One row of the "best possible" table (the Evaluation dock, the report): the plan's W, the
// upper bound's W, or a policy's share of the bound W_policy / W_bound, under one convention.
struct BoundRow
{
    enum class Kind { Planner, Bound, Share };
    Kind kind = Kind::Planner;
    QString method;                         // Share: the policy's method ("Greedy", "VDPPO", ...)
    QString losLabel;                       // Share: the policy's LoS label
    QString convention;                     // "post-step" (trained) or "with-starts" (greedy)
    QString init;                           // "best", "random"
    int agents = 0;                         // N
    int episodes = 0;                       // S
    std::array<std::optional<double>, 4> w; // ψ = 3, 5, 10, 20: W of the plan, of the bound, or W_policy / W_bound
};


} // namespace patrol
