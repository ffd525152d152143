#include "ColorRamp.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace patrol {

namespace {

// Linear interpolation between evenly spaced stops.
template <size_t N>
QColor interpolateRampStops(const std::array<std::array<int, 3>, N> &stops, double t)
{
    if (!std::isfinite(t))
        t = 0.0;
    t = std::clamp(t, 0.0, 1.0) * (stops.size() - 1);
    const auto i = std::min<size_t>(static_cast<size_t>(t), stops.size() - 2);
    const double f = t - static_cast<double>(i);
    const auto mix = [&](int k) { return static_cast<int>(std::lround(stops[i][k] + f * (stops[i + 1][k] - stops[i][k]))); };
    return QColor(mix(0), mix(1), mix(2));
}

} // namespace

QColor ColorRamp::viridis(double t)
{
    // matplotlib's viridis sampled at 9 evenly spaced stops, linearly interpolated.
    static constexpr std::array<std::array<int, 3>, 9> stops{{{68, 1, 84}, {71, 44, 122}, {59, 81, 139}, {44, 113, 142}, {33, 144, 141},
                                                              {39, 173, 129}, {92, 200, 99}, {170, 220, 50}, {253, 231, 37}}};
    return interpolateRampStops(stops, t);
}

QColor ColorRamp::diverging(double t)
{
    static constexpr std::array<std::array<int, 3>, 9> stops{{{33, 102, 172}, {67, 147, 195}, {146, 197, 222}, {209, 229, 240}, {247, 247, 247},
                                                              {253, 219, 199}, {244, 165, 130}, {214, 96, 77}, {178, 24, 43}}};
    return interpolateRampStops(stops, t);
}

QColor ColorRamp::exposure(double t)
{
    static constexpr std::array<std::array<int, 3>, 9> stops{{{255, 247, 236}, {254, 232, 200}, {253, 212, 158}, {253, 187, 132}, {252, 141, 89},
                                                              {239, 101, 72}, {215, 48, 31}, {179, 0, 0}, {127, 0, 0}}};
    return interpolateRampStops(stops, t);
}

} // namespace patrol
