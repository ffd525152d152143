#include "MapBackground.h"

namespace patrol {

QImage MapBackground::image(const BackgroundLayer &layer)
{
    if (layer.kind != BackgroundLayer::Kind::Raster || layer.argb.empty() || layer.width <= 0 || layer.height <= 0)
        return {};
    const QImage view(reinterpret_cast<const uchar *>(layer.argb.data()), layer.width, layer.height, layer.width * 4, QImage::Format_ARGB32);
    // A deep copy, premultiplied: the painter's fastest format, and independent of the layer's buffer.
    return view.convertToFormat(QImage::Format_ARGB32_Premultiplied);
}

} // namespace patrol
