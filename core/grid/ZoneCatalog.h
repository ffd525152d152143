#pragma once

#include <QString>
#include <QStringList>

#include <vector>

namespace patrol {

// The polygon features of a zone layer with their attributes, for the studio's "Import Zones"
// dialog: the analyst picks the attribute that names the zones (police beats, districts) and the
// features to import; each becomes a zone whose source is (path, layer, attribute = value).
struct ZoneCatalog
{
    struct Feature
    {
        QStringList values;  // one per field, as text
        double areaKm2 = 0.0; // geodesic area on the WGS 84 ellipsoid, for the chooser
        int parts = 1;        // MultiPolygon parts (zones must have one)
    };
    QString path;
    QString layer;
    QStringList fields;
    std::vector<Feature> features; // Polygon and MultiPolygon features only, in file order
    int otherFeatures = 0;         // features without a polygon geometry (skipped)

    // The field that names zones best: the first of name, zone, beat, district, id... when the
    // layer has one, else the first field whose values are all distinct and non-empty; -1 if none.
    int suggestedNameField() const;
    // Whether every feature has a distinct, non-empty value of `field` (so each can be addressed).
    bool isUnique(int field) const;

    // Reads the layer (empty: the first polygon layer). Throws PatrolError naming the file when it
    // cannot be opened or has no polygon layer.
    static ZoneCatalog read(const QString &path, const QString &layer = {});
};

} // namespace patrol
