#pragma once

#include <QColor>

namespace patrol {

// The colour of each patrol, the same on the map, in the replay, in the report and in every
// export: Okabe–Ito (colour-blind safe) without its black and yellow, then Tableau's extras; past
// those, darker shades of the same hues.
class PatrolPalette
{
public:
    static QColor colour(int patrol);
    static int distinctColours(); // colours before the shades repeat
};

} // namespace patrol
