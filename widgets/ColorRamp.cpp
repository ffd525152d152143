#include "ColorRamp.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace patrol {

QColor ColorRamp::viridis(double t)
{
    // matplotlib's viridis sampled at 9 evenly spaced stops, linearly interpolated.
    static constexpr std::array<std::array<int, 3>, 9> stops{{{68, 1, 84}, {71, 44, 122}, {59, 81, 139}, {44, 113, 142}, {33, 144, 141},
                                                              {39, 173, 129}, {92, 200, 99}, {170, 220, 50}, {253, 231, 37}}};
    if (!std::isfinite(t))
        t = 0.0;
    t = std::clamp(t, 0.0, 1.0) * (stops.size() - 1);
    const auto i = std::min<size_t>(static_cast<size_t>(t), stops.size() - 2);
    const double f = t - static_cast<double>(i);
    const auto mix = [&](int k) { return static_cast<int>(std::lround(stops[i][k] + f * (stops[i + 1][k] - stops[i][k]))); };
    return QColor(mix(0), mix(1), mix(2));
}

} // namespace patrol
