#include "BackgroundLayer.h"

#include "GdalSupport.h"
#include "PatrolError.h"
#include "UnreadableFileError.h"

#include <QFile>
#include <QFileInfo>

#include <cpl_string.h>
#include <gdal_alg.h>
#include <gdal_utils.h>
#include <ogr_geometry.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace patrol {

namespace {

QString where(const BackgroundSource &source)
{
    return QStringLiteral("background layer %1").arg(source.path);
}

GDALDatasetUniquePtr openDataset(const BackgroundSource &source, const QString &path, unsigned flags)
{
    gdal::ErrorCapture errors;
    GDALDatasetUniquePtr dataset(GDALDataset::Open(path.toUtf8().constData(), flags | GDAL_OF_READONLY, nullptr, nullptr, nullptr));
    if (!dataset) {
        const QString reason = errors.firstFailure();
        throw UnreadableFileError(QStringLiteral("%1 is not a map file that PatrolStudio can read (GDAL: %2)")
                                      .arg(where(source), reason.isEmpty() ? QStringLiteral("no driver recognises it") : reason),
                                  source.path, reason);
    }
    return dataset;
}

// The raster subdataset named `name` (a GeoPackage's tile table, a NetCDF variable), or the first.
QString subdatasetPath(GDALDataset &dataset, const QString &name)
{
    const CPLStringList subdatasets(CSLDuplicate(dataset.GetMetadata("SUBDATASETS")));
    QString first;
    for (int i = 1;; ++i) {
        const char *value = subdatasets.FetchNameValue(QStringLiteral("SUBDATASET_%1_NAME").arg(i).toLatin1().constData());
        if (!value)
            break;
        const QString path = QString::fromUtf8(value);
        if (first.isEmpty())
            first = path;
        if (!name.isEmpty() && (path == name || path.endsWith(QLatin1Char(':') + name)))
            return path;
    }
    return name.isEmpty() ? first : QString();
}

// The bounds, after `ct`, of points along the four edges of a quadrilateral (its corners in
// order): an outline's bounds in another CRS, where its edges may curve. `complete` is false when
// some points did not transform; the bounds are then those of the ones that did.
struct TransformedBounds
{
    QRectF rect;
    bool complete = true;
};

TransformedBounds transformedOutline(OGRCoordinateTransformation &ct, const std::array<QPointF, 4> &corners, int samples)
{
    std::vector<double> xs, ys;
    for (int edge = 0; edge < 4; ++edge) {
        const QPointF a = corners[size_t(edge)], b = corners[size_t(edge + 1) % 4];
        for (int i = 0; i < samples; ++i) {
            const QPointF p = a + (b - a) * (double(i) / samples);
            xs.push_back(p.x());
            ys.push_back(p.y());
        }
    }
    std::vector<int> ok(xs.size());
    ct.Transform(static_cast<int>(xs.size()), xs.data(), ys.data(), nullptr, ok.data());
    TransformedBounds out;
    double minX = std::numeric_limits<double>::infinity(), minY = minX, maxX = -minX, maxY = -minX;
    for (size_t i = 0; i < xs.size(); ++i) {
        if (!ok[i] || !std::isfinite(xs[i]) || !std::isfinite(ys[i])) {
            out.complete = false;
            continue;
        }
        minX = std::min(minX, xs[i]);
        maxX = std::max(maxX, xs[i]);
        minY = std::min(minY, ys[i]);
        maxY = std::max(maxY, ys[i]);
    }
    if (minX <= maxX)
        out.rect = QRectF(QPointF(minX, minY), QPointF(maxX, maxY));
    return out;
}

// 0..255 from a band value: bytes as they are, wider types stretched over [low, high].
int channel(double v, double low, double high)
{
    if (!(high > low))
        return std::clamp(static_cast<int>(std::lround(v)), 0, 255);
    return std::clamp(static_cast<int>(std::lround(255.0 * (v - low) / (high - low))), 0, 255);
}

BackgroundLayer readRaster(GDALDataset &source, const BackgroundSource &description, int epsg, const QRectF &area, int maxSide)
{
    if (!source.GetSpatialRef())
        throw PatrolError(QStringLiteral("%1: the raster has no coordinate reference system (GDAL needs one to place it: a GeoTIFF's own, "
                                         "or a .prj or .aux.xml beside the file)")
                              .arg(where(description)));
    double geoTransform[6];
    const bool hasGeoTransform = source.GetGeoTransform(geoTransform) == CE_None;
    if (!hasGeoTransform && source.GetGCPCount() == 0)
        throw PatrolError(QStringLiteral("%1: the raster is not georeferenced (no geotransform and no ground control points)").arg(where(description)));

    const gdal::SpatialReferencePtr target = gdal::epsg(epsg);
    char *targetWkt = nullptr;
    target->exportToWkt(&targetWkt);
    const QByteArray wkt(targetWkt);
    CPLFree(targetWkt);

    // The raster's own footprint and resolution in the working CRS.
    gdal::ErrorCapture errors;
    CPLStringList transformerOptions;
    transformerOptions.SetNameValue("DST_SRS", wkt.constData());
    void *transformer = GDALCreateGenImgProjTransformer2(GDALDataset::ToHandle(&source), nullptr, transformerOptions.List());
    if (!transformer)
        throw PatrolError(QStringLiteral("%1: cannot transform the raster into EPSG:%2 (GDAL: %3)").arg(where(description)).arg(epsg).arg(errors.firstFailure()));
    double suggested[6];
    int pixels = 0;
    int lines = 0;
    double extent[4];
    const CPLErr suggestedError = GDALSuggestedWarpOutput2(GDALDataset::ToHandle(&source), GDALGenImgProjTransform, transformer, suggested, &pixels, &lines, extent, 0);
    GDALDestroyGenImgProjTransformer(transformer);
    if (suggestedError != CE_None)
        throw PatrolError(QStringLiteral("%1: cannot transform the raster into EPSG:%2 (GDAL: %3)").arg(where(description)).arg(epsg).arg(errors.firstFailure()));

    BackgroundLayer layer;
    layer.kind = BackgroundLayer::Kind::Raster;
    // The footprint is the raster's outline, sampled along its edges and transformed; GDAL's
    // suggested extent is rounded out to whole pixels of its suggested size.
    QRectF footprint(QPointF(extent[0], extent[1]), QPointF(extent[2], extent[3]));
    if (hasGeoTransform) {
        const gdal::SpatialReferencePtr from = gdal::traditionalOrderCopy(*source.GetSpatialRef());
        const auto forward = gdal::transformation(*from, *target, where(description));
        const auto pixel = [&](double col, double row) {
            return QPointF(geoTransform[0] + col * geoTransform[1] + row * geoTransform[2], geoTransform[3] + col * geoTransform[4] + row * geoTransform[5]);
        };
        const double w = source.GetRasterXSize(), h = source.GetRasterYSize();
        const TransformedBounds outline = transformedOutline(*forward, {pixel(0, 0), pixel(w, 0), pixel(w, h), pixel(0, h)}, 32);
        // A world-wide raster does not transform everywhere: GDAL's extent is kept then.
        if (outline.complete && !outline.rect.isNull())
            footprint = outline.rect;
    }
    const QRectF covered = area.isNull() ? footprint : footprint.intersected(area);
    if (covered.isEmpty()) {
        layer.description = QStringLiteral("raster: it does not overlap the project's area");
        return layer;
    }
    const double pixelWidth = std::abs(suggested[1]);
    const double pixelHeight = std::abs(suggested[5]);
    double width = std::max(1.0, std::ceil(covered.width() / pixelWidth));
    double height = std::max(1.0, std::ceil(covered.height() / pixelHeight));
    const double shrink = std::min(1.0, maxSide / std::max(width, height));
    layer.width = std::max(1, static_cast<int>(std::lround(width * shrink)));
    layer.height = std::max(1, static_cast<int>(std::lround(height * shrink)));
    layer.world = covered;

    GDALRasterBand *first = source.GetRasterBand(1);
    const bool paletted = source.GetRasterCount() == 1 && first->GetColorTable() != nullptr;
    CPLStringList arguments;
    for (const QString &a : {QStringLiteral("-of"), QStringLiteral("MEM"), QStringLiteral("-t_srs"), QString::fromLatin1(wkt), QStringLiteral("-te"),
                             QString::number(covered.left(), 'g', 17), QString::number(covered.top(), 'g', 17), QString::number(covered.right(), 'g', 17),
                             QString::number(covered.bottom(), 'g', 17), QStringLiteral("-ts"), QString::number(layer.width), QString::number(layer.height),
                             QStringLiteral("-r"), paletted ? QStringLiteral("near") : QStringLiteral("bilinear"), QStringLiteral("-dstalpha")})
        arguments.AddString(a.toUtf8().constData());
    GDALWarpAppOptions *options = GDALWarpAppOptionsNew(arguments.List(), nullptr);
    GDALDatasetH sourceHandle = GDALDataset::ToHandle(&source);
    int usageError = 0;
    errors.clear();
    GDALDatasetUniquePtr warped(GDALDataset::FromHandle(GDALWarp("", nullptr, 1, &sourceHandle, options, &usageError)));
    GDALWarpAppOptionsFree(options);
    if (!warped)
        throw PatrolError(QStringLiteral("%1: cannot warp the raster into EPSG:%2 (GDAL: %3)").arg(where(description)).arg(epsg).arg(errors.firstFailure()));

    const int bands = warped->GetRasterCount();
    const qsizetype count = qsizetype(layer.width) * layer.height;
    auto readBand = [&](int index) {
        // Float32 holds every 8- and 16-bit value exactly, at half the memory of doubles.
        std::vector<float> values(static_cast<size_t>(count));
        if (warped->GetRasterBand(index)->RasterIO(GF_Read, 0, 0, layer.width, layer.height, values.data(), layer.width, layer.height, GDT_Float32, 0, 0, nullptr) !=
            CE_None)
            throw PatrolError(QStringLiteral("%1: cannot read band %2 of the raster (GDAL: %3)").arg(where(description)).arg(index).arg(errors.firstFailure()));
        return values;
    };
    const std::vector<float> alpha = readBand(bands);
    const int colourBands = bands - 1;
    std::vector<std::vector<float>> colour;
    if (colourBands >= 3) {
        int red = 1, green = 2, blue = 3;
        for (int b = 1; b <= colourBands; ++b) {
            const GDALColorInterp interp = warped->GetRasterBand(b)->GetColorInterpretation();
            if (interp == GCI_RedBand)
                red = b;
            else if (interp == GCI_GreenBand)
                green = b;
            else if (interp == GCI_BlueBand)
                blue = b;
        }
        colour = {readBand(red), readBand(green), readBand(blue)};
    } else {
        colour = {readBand(1)};
    }
    // Bytes are shown as they are; a wider type (elevations, 16-bit imagery) is stretched over the
    // values of the pixels that are there.
    double low = 0.0, high = 0.0;
    if (warped->GetRasterBand(1)->GetRasterDataType() != GDT_Byte && !paletted) {
        low = std::numeric_limits<double>::infinity();
        high = -low;
        for (const auto &band : colour)
            for (qsizetype i = 0; i < count; ++i)
                if (alpha[size_t(i)] > 0) {
                    low = std::min(low, double(band[size_t(i)]));
                    high = std::max(high, double(band[size_t(i)]));
                }
    }
    const GDALColorTable *palette = paletted ? warped->GetRasterBand(1)->GetColorTable() : nullptr;
    layer.argb.resize(static_cast<size_t>(count));
    for (qsizetype i = 0; i < count; ++i) {
        const auto k = size_t(i);
        const int a = std::clamp(static_cast<int>(std::lround(alpha[k])), 0, 255);
        int r = 0, g = 0, b = 0, entryAlpha = 255;
        if (palette) {
            const GDALColorEntry *e = palette->GetColorEntry(static_cast<int>(colour[0][k]));
            if (e) {
                r = e->c1;
                g = e->c2;
                b = e->c3;
                entryAlpha = e->c4;
            }
        } else if (colour.size() == 3) {
            r = channel(colour[0][k], low, high);
            g = channel(colour[1][k], low, high);
            b = channel(colour[2][k], low, high);
        } else {
            r = g = b = channel(colour[0][k], low, high);
        }
        const int shown = a * entryAlpha / 255;
        layer.argb[k] = (quint32(shown) << 24) | (quint32(r) << 16) | (quint32(g) << 8) | quint32(b);
    }
    const OGRSpatialReference *sourceCrs = source.GetSpatialRef();
    const char *crsName = sourceCrs->GetName();
    layer.description = QStringLiteral("raster %1 × %2 px (%3, %4 band(s), %5), shown at %6 × %7 px")
                            .arg(source.GetRasterXSize())
                            .arg(source.GetRasterYSize())
                            .arg(QString::fromUtf8(source.GetDriver() ? source.GetDriver()->GetDescription() : ""))
                            .arg(source.GetRasterCount())
                            .arg(QString::fromUtf8(crsName ? crsName : "unnamed CRS"))
                            .arg(layer.width)
                            .arg(layer.height);
    return layer;
}

class VectorCollector
{
public:
    VectorCollector(BackgroundLayer &layer, const BackgroundSource &source) : m_layer(layer), m_source(source) {}

    void add(const OGRGeometry &geometry)
    {
        const OGRwkbGeometryType flat = wkbFlatten(geometry.getGeometryType());
        if (geometry.IsEmpty())
            return;
        if (flat == wkbPoint) {
            const auto &p = *geometry.toPoint();
            count(1);
            m_layer.points.emplace_back(p.getX(), p.getY());
        } else if (flat == wkbLineString || flat == wkbLinearRing) {
            m_layer.lines.push_back(points(*geometry.toLineString()));
        } else if (flat == wkbPolygon) {
            std::vector<std::vector<QPointF>> rings;
            for (const OGRLinearRing *ring : *geometry.toPolygon())
                rings.push_back(points(*ring));
            m_layer.polygons.push_back(std::move(rings));
        } else if (OGR_GT_IsSubClassOf(flat, wkbGeometryCollection)) {
            for (const OGRGeometry *part : *geometry.toGeometryCollection())
                add(*part);
        } else if (OGR_GT_IsCurve(flat) || OGR_GT_IsSurface(flat)) {
            const std::unique_ptr<OGRGeometry> linear(geometry.getLinearGeometry());
            if (linear)
                add(*linear);
        }
    }
    long long vertices() const { return m_vertices; }

private:
    void count(long long n)
    {
        m_vertices += n;
        if (m_vertices > BackgroundLayer::maxVertices)
            throw PatrolError(QStringLiteral("%1: more than %2 vertices inside the project's area; clip or simplify it first "
                                             "(for example with ogr2ogr -clipsrc)")
                                  .arg(where(m_source))
                                  .arg(BackgroundLayer::maxVertices));
    }
    std::vector<QPointF> points(const OGRSimpleCurve &curve)
    {
        count(curve.getNumPoints());
        std::vector<QPointF> out;
        out.reserve(static_cast<size_t>(curve.getNumPoints()));
        for (int i = 0; i < curve.getNumPoints(); ++i)
            out.emplace_back(curve.getX(i), curve.getY(i));
        return out;
    }

    BackgroundLayer &m_layer;
    const BackgroundSource &m_source;
    long long m_vertices = 0;
};

BackgroundLayer readVector(GDALDataset &dataset, OGRLayer &ogrLayer, const BackgroundSource &source, int epsg, const QRectF &area)
{
    const OGRSpatialReference *crs = ogrLayer.GetSpatialRef();
    if (!crs)
        throw PatrolError(QStringLiteral("%1: layer \"%2\" has no coordinate reference system (a .prj beside a shapefile gives one)")
                              .arg(where(source), QString::fromUtf8(ogrLayer.GetName())));
    const gdal::SpatialReferencePtr from = gdal::traditionalOrderCopy(*crs);
    const gdal::SpatialReferencePtr to = gdal::epsg(epsg);
    const auto forward = gdal::transformation(*from, *to, where(source));
    if (!area.isNull()) {
        // The area's outline, sampled along its edges, in the layer's CRS: its bounds are the filter.
        const auto backward = gdal::transformation(*to, *from, where(source));
        const TransformedBounds filter =
            transformedOutline(*backward, {area.topLeft(), area.topRight(), area.bottomRight(), area.bottomLeft()}, 16);
        if (!filter.rect.isNull())
            ogrLayer.SetSpatialFilterRect(filter.rect.left(), filter.rect.top(), filter.rect.right(), filter.rect.bottom());
    }
    BackgroundLayer layer;
    layer.kind = BackgroundLayer::Kind::Vector;
    VectorCollector collector(layer, source);
    long long features = 0, skipped = 0;
    ogrLayer.ResetReading();
    for (const auto &feature : ogrLayer) {
        const OGRGeometry *geometry = feature->GetGeometryRef();
        if (!geometry)
            continue;
        std::unique_ptr<OGRGeometry> copy(geometry->clone());
        if (copy->transform(forward.get()) != OGRERR_NONE) {
            ++skipped;
            continue;
        }
        collector.add(*copy);
        ++features;
    }
    ogrLayer.SetSpatialFilter(nullptr);
    layer.description = QStringLiteral("vector layer \"%1\" (%2): %3 feature(s), %4 vertices")
                            .arg(QString::fromUtf8(ogrLayer.GetName()), QString::fromUtf8(dataset.GetDriver() ? dataset.GetDriver()->GetDescription() : ""))
                            .arg(features)
                            .arg(collector.vertices());
    if (skipped > 0)
        layer.description += QStringLiteral("; %1 outside the working CRS's area of use left out").arg(skipped);
    return layer;
}

} // namespace

BackgroundLayer BackgroundLayer::read(const BackgroundSource &source, int epsg, const QRectF &area, int maxSide)
{
    gdal::ensureRegistered();
    if (source.path.isEmpty())
        throw PatrolError(QStringLiteral("background layer: no file was given"));
    if (maxSide < 1)
        throw PatrolError(QStringLiteral("%1: the largest image side must be at least 1 pixel, got %2").arg(where(source)).arg(maxSide));
    if (!source.isConnectionString()) {
        const QFileInfo info(source.path);
        if (!info.exists())
            throw PatrolError(QStringLiteral("%1: the file does not exist").arg(where(source)));
        if (!info.isReadable() || (info.isFile() && !QFile(source.path).open(QIODevice::ReadOnly)))
            throw PatrolError(QStringLiteral("%1: the file cannot be read (permission denied)").arg(where(source)));
        if (info.suffix().compare(QLatin1String("bz2"), Qt::CaseInsensitive) == 0) {
            // A compressed OpenStreetMap extract: vector only (openVector decompresses it).
            gdal::OpenedVector opened = gdal::openVector(source.path, QStringLiteral("background layer"));
            OGRLayer *layer = source.layer.isEmpty() ? opened->GetLayer(0) : opened->GetLayerByName(source.layer.toUtf8().constData());
            if (!layer)
                throw PatrolError(QStringLiteral("%1: no layer \"%2\"; the layers are: %3").arg(where(source), source.layer, gdal::layerNames(*opened.dataset)));
            return readVector(*opened, *layer, source, epsg, area);
        }
    }
    GDALDatasetUniquePtr dataset = openDataset(source, source.path, GDAL_OF_RASTER | GDAL_OF_VECTOR);
    if (!source.layer.isEmpty()) {
        if (OGRLayer *layer = dataset->GetLayerByName(source.layer.toUtf8().constData()))
            return readVector(*dataset, *layer, source, epsg, area);
        const QString sub = subdatasetPath(*dataset, source.layer);
        // A file with a single raster (a GeoPackage with one tile table) lists no subdatasets.
        if (sub.isEmpty() && dataset->GetRasterCount() > 0 && !dataset->GetMetadata("SUBDATASETS"))
            return readRaster(*dataset, source, epsg, area, maxSide);
        if (sub.isEmpty())
            throw PatrolError(QStringLiteral("%1: no layer \"%2\"; the layers are: %3")
                                  .arg(where(source), source.layer, gdal::layerNames(*dataset)));
        GDALDatasetUniquePtr raster = openDataset(source, sub, GDAL_OF_RASTER);
        return readRaster(*raster, source, epsg, area, maxSide);
    }
    if (dataset->GetRasterCount() > 0)
        return readRaster(*dataset, source, epsg, area, maxSide);
    if (dataset->GetLayerCount() > 0)
        return readVector(*dataset, *dataset->GetLayer(0), source, epsg, area);
    const QString sub = subdatasetPath(*dataset, QString());
    if (!sub.isEmpty()) {
        GDALDatasetUniquePtr raster = openDataset(source, sub, GDAL_OF_RASTER);
        return readRaster(*raster, source, epsg, area, maxSide);
    }
    throw PatrolError(QStringLiteral("%1: the file holds neither a raster nor a vector layer").arg(where(source)));
}

} // namespace patrol
