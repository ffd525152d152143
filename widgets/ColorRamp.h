#pragma once

#include <QColor>

namespace patrol {

// Perceptual colour ramp (viridis) for the sigma heat map: t in [0, 1].
class ColorRamp
{
public:
    static QColor viridis(double t);
};

} // namespace patrol
