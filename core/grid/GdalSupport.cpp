#include "GdalSupport.h"

#include "PatrolError.h"
#include "UnreadableFileError.h"

#include <QFile>
#include <QFileInfo>
#include <QLibrary>

#include <algorithm>
#include <cmath>

#include <cpl_conv.h>
#include <cpl_string.h>

#include <mutex>

namespace patrol::gdal {

void ensureRegistered()
{
    static std::once_flag once;
    std::call_once(once, [] { GDALAllRegister(); });
}

SpatialReferencePtr traditionalOrderCopy(const OGRSpatialReference &srs)
{
    SpatialReferencePtr copy(srs.Clone());
    copy->SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    return copy;
}

SpatialReferencePtr spatialReferenceFromUserInput(const QString &text, const QString &what)
{
    SpatialReferencePtr srs(new OGRSpatialReference());
    srs->SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    ErrorCapture quiet;
    if (srs->SetFromUserInput(text.toUtf8().constData()) != OGRERR_NONE)
        throw PatrolError(QStringLiteral("%1: \"%2\" is not a coordinate reference system (expected e.g. EPSG:4326)").arg(what, text));
    return srs;
}

SpatialReferencePtr epsg(int code)
{
    SpatialReferencePtr srs(new OGRSpatialReference());
    srs->SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    if (srs->importFromEPSG(code) != OGRERR_NONE)
        throw PatrolError(QStringLiteral("EPSG:%1 is not known to PROJ").arg(code));
    return srs;
}

int utmEpsg(double lon, double lat)
{
    const int zone = std::clamp(static_cast<int>(std::floor((lon + 180.0) / 6.0)) + 1, 1, 60);
    return (lat < 0.0 ? 32700 : 32600) + zone;
}

CoordinateTransformationPtr transformation(const OGRSpatialReference &from, const OGRSpatialReference &to, const QString &what)
{
    ErrorCapture quiet;
    CoordinateTransformationPtr ct(OGRCreateCoordinateTransformation(&from, &to));
    if (!ct)
        throw PatrolError(QStringLiteral("%1: cannot transform its CRS to the working CRS: %2").arg(what, quiet.firstFailure()));
    return ct;
}

QString layerNames(GDALDataset &dataset)
{
    QStringList names;
    for (OGRLayer *layer : dataset.GetLayers())
        names << QString::fromUtf8(layer->GetName());
    return names.isEmpty() ? QStringLiteral("(none)") : names.join(QStringLiteral(", "));
}

ErrorCapture::ErrorCapture()
{
    CPLPushErrorHandlerEx(&ErrorCapture::handler, this);
}

ErrorCapture::~ErrorCapture()
{
    CPLPopErrorHandler();
}

void CPL_STDCALL ErrorCapture::handler(CPLErr level, CPLErrorNum, const char *message)
{
    auto *self = static_cast<ErrorCapture *>(CPLGetErrorHandlerUserData());
    if (self && (level == CE_Failure || level == CE_Fatal))
        self->m_failures.append(QString::fromUtf8(message));
}

void decompressBzip2(const QString &source, const QString &target, const QString &role)
{
    using Open = void *(*)(const char *, const char *);
    using Read = int (*)(void *, void *, int);
    using Close = void (*)(void *);
    static QLibrary library(QStringLiteral("bz2"), 1);
    if (!library.isLoaded() && !library.load())
        throw PatrolError(QStringLiteral("%1 file %2: cannot decompress it: libbz2 is not available (%3)").arg(role, source, library.errorString()));
    const auto bzOpen = reinterpret_cast<Open>(library.resolve("BZ2_bzopen"));
    const auto bzRead = reinterpret_cast<Read>(library.resolve("BZ2_bzread"));
    const auto bzClose = reinterpret_cast<Close>(library.resolve("BZ2_bzclose"));
    if (!bzOpen || !bzRead || !bzClose)
        throw PatrolError(QStringLiteral("%1 file %2: cannot decompress it: libbz2 lacks BZ2_bzopen").arg(role, source));
    const std::unique_ptr<void, Close> in(bzOpen(QFile::encodeName(source).constData(), "rb"), bzClose);
    if (!in)
        throw PatrolError(QStringLiteral("%1 file %2: cannot open it for decompression").arg(role, source));
    QFile out(target);
    if (!out.open(QIODevice::WriteOnly))
        throw PatrolError(QStringLiteral("%1 file %2: cannot decompress it into %3: %4").arg(role, source, target, out.errorString()));
    std::vector<char> buffer(1 << 20);
    while (true) {
        const int n = bzRead(in.get(), buffer.data(), static_cast<int>(buffer.size()));
        if (n < 0)
            throw PatrolError(QStringLiteral("%1 file %2: the bzip2 data are damaged or truncated").arg(role, source));
        if (n == 0)
            break;
        if (out.write(buffer.data(), n) != n)
            throw PatrolError(QStringLiteral("%1 file %2: cannot decompress it into %3: %4").arg(role, source, target, out.errorString()));
    }
}

OpenedVector openVector(const QString &path, const QString &role, const QStringList &openOptions)
{
    ensureRegistered();
    const QFileInfo info(path);
    if (path.isEmpty())
        throw PatrolError(QStringLiteral("%1: no file was given").arg(role));
    if (!info.exists())
        throw PatrolError(QStringLiteral("%1 file %2: the file does not exist").arg(role, path));
    if (!info.isReadable() || (info.isFile() && !QFile(path).open(QIODevice::ReadOnly)))
        throw PatrolError(QStringLiteral("%1 file %2: the file cannot be read (permission denied)").arg(role, path));
    OpenedVector opened;
    QString openPath = path;
    if (info.suffix().compare(QLatin1String("bz2"), Qt::CaseInsensitive) == 0) {
        opened.scratch = std::make_unique<QTemporaryDir>();
        if (!opened.scratch->isValid())
            throw PatrolError(QStringLiteral("%1 file %2: cannot create a scratch folder to decompress it").arg(role, path));
        openPath = opened.scratch->filePath(info.completeBaseName()); // West-Oakland.osm.bz2 -> West-Oakland.osm
        decompressBzip2(path, openPath, role);
    }
    CPLStringList options;
    for (const QString &o : openOptions)
        options.AddString(o.toUtf8().constData());
    ErrorCapture errors;
    opened.dataset.reset(GDALDataset::Open(openPath.toUtf8().constData(), GDAL_OF_VECTOR | GDAL_OF_READONLY,
                                           nullptr, options.List(), nullptr));
    if (!opened.dataset) {
        // Without GDAL_OF_VERBOSE_ERROR a file no driver recognises leaves no message behind.
        const QString reason = errors.firstFailure();
        throw UnreadableFileError(QStringLiteral("%1 file %2 is not a map file that PatrolStudio can read (GDAL: %3)")
                                      .arg(role, path, reason.isEmpty() ? QStringLiteral("no driver recognises it") : reason),
                                  path, reason);
    }
    return opened;
}

} // namespace patrol::gdal
