#include "PatrolPalette.h"

#include <iterator>

namespace patrol {

namespace {

const QColor kPalette[] = {
    QColor(0xe6, 0x9f, 0x00), QColor(0x56, 0xb4, 0xe9), QColor(0xd5, 0x5e, 0x00), QColor(0xcc, 0x79, 0xa7),
    QColor(0x00, 0x9e, 0x73), QColor(0x00, 0x72, 0xb2), QColor(0xe1, 0x57, 0x59), QColor(0x9c, 0x75, 0x5f),
    QColor(0xb0, 0x7a, 0xa1), QColor(0xff, 0x9d, 0xa7), QColor(0x76, 0xb7, 0xb2), QColor(0xed, 0xc9, 0x48),
};

} // namespace

int PatrolPalette::distinctColours()
{
    return static_cast<int>(std::size(kPalette));
}

QColor PatrolPalette::colour(int patrol)
{
    const int count = distinctColours();
    const int k = ((patrol % count) + count) % count;
    QColor c = kPalette[k];
    if (patrol >= count)
        c = c.darker(100 + 40 * (patrol / count));
    return c;
}

} // namespace patrol
