#pragma once

#include "grid/BackgroundLayer.h"
#include "grid/BackgroundSource.h"

#include <QImage>
#include <QString>

#include <memory>

namespace patrol {

// One background layer of the map as the renderer draws it: the project's source (its look and
// order), what was read of it (null while it loads or when it could not be read) and why not.
struct MapBackground
{
    BackgroundSource source;
    std::shared_ptr<const BackgroundLayer> layer;
    QString error;

    // A raster's pixels as an image for the painter (null for a vector layer or none).
    static QImage image(const BackgroundLayer &layer);
};

} // namespace patrol
