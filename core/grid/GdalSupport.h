#pragma once

// GDAL helpers shared by the grid sources (internal to core/grid; never included by widgets).

#include <QString>
#include <QStringList>

#include <gdal_priv.h>
#include <ogr_spatialref.h>
#include <ogrsf_frmts.h>

#include <QTemporaryDir>

#include <memory>

namespace patrol::gdal {

// Registers the GDAL drivers once (thread-safe).
void ensureRegistered();

struct CoordinateTransformationDeleter
{
    void operator()(OGRCoordinateTransformation *ct) const { OGRCoordinateTransformation::DestroyCT(ct); }
};
using CoordinateTransformationPtr = std::unique_ptr<OGRCoordinateTransformation, CoordinateTransformationDeleter>;

struct SpatialReferenceDeleter
{
    void operator()(OGRSpatialReference *srs) const
    {
        if (srs)
            srs->Release();
    }
};
using SpatialReferencePtr = std::unique_ptr<OGRSpatialReference, SpatialReferenceDeleter>;

// A spatial reference from user text ("EPSG:4326", WKT, PROJ string), in the traditional GIS axis
// order; throws PatrolError naming `what` when the text is not a CRS.
SpatialReferencePtr spatialReferenceFromUserInput(const QString &text, const QString &what);
// A copy of srs in the traditional GIS axis order.
SpatialReferencePtr traditionalOrderCopy(const OGRSpatialReference &srs);
SpatialReferencePtr epsg(int code);
// WGS 84 / UTM zone of a lon/lat point (grid-rules.md rule a): 326zz north of the equator, 327zz south.
int utmEpsg(double lon, double lat);
CoordinateTransformationPtr transformation(const OGRSpatialReference &from, const OGRSpatialReference &to, const QString &what);

// The names of a data set's vector layers, joined with ", " ("(none)" when it has none).
QString layerNames(GDALDataset &dataset);

// Collects GDAL's errors (instead of printing them) for the lifetime of the object, on this thread.
class ErrorCapture
{
public:
    ErrorCapture();
    ~ErrorCapture();
    ErrorCapture(const ErrorCapture &) = delete;
    ErrorCapture &operator=(const ErrorCapture &) = delete;

    bool hasFailure() const { return !m_failures.isEmpty(); }
    QString firstFailure() const { return m_failures.isEmpty() ? QString() : m_failures.first(); }
    void clear() { m_failures.clear(); }

private:
    static void CPL_STDCALL handler(CPLErr level, CPLErrorNum number, const char *message);
    QStringList m_failures;
};

// Decompresses a .bz2 file into `target` with the system's libbz2 (loaded at run time, so no
// development package is needed); throws PatrolError naming `role` and the file on failure.
void decompressBzip2(const QString &source, const QString &target, const QString &role);

// An open vector data set; a compressed source (.osm.bz2) is decompressed into a scratch folder
// that lives as long as the data set.
struct OpenedVector
{
    std::unique_ptr<QTemporaryDir> scratch; // destroyed after the data set
    GDALDatasetUniquePtr dataset;

    GDALDataset *operator->() const { return dataset.get(); }
    GDALDataset &operator*() const { return *dataset; }
};

// Opens a vector dataset read-only; throws PatrolError "<role> file <path>: ..." when the file is
// missing, unreadable or not something GDAL can open.
OpenedVector openVector(const QString &path, const QString &role, const QStringList &openOptions = {});

} // namespace patrol::gdal
