#pragma once

#include <QColor>

namespace patrol {

// Perceptual colour ramp (viridis) for the sigma heat map: t in [0, 1].
class ColorRamp
{
public:
    static QColor viridis(double t);
    // Diverging (ColorBrewer RdBu, reversed): blue at 0, white at 0.5, red at 1; for ratios
    // centred on 1 (under- and over-patrolled cells).
    static QColor diverging(double t);
    // Sequential (ColorBrewer OrRd): pale at 0, dark red at 1; for the observer exposure.
    static QColor exposure(double t);
};

} // namespace patrol
