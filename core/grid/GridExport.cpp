#include "GridExport.h"

#include "GdalSupport.h"
#include "PatrolError.h"
#include "SafeWrite.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <cerrno>


#include "OutputSet.h"

namespace patrol {

namespace {

// SQLite reports a full disk as whatever statement failed next ("no such table:
// gpkg_geometry_columns"): name the full disk first when that is what happened.
QString gdalReason(const QString &target, const QString &gdalMessage)
{
    // (GDAL's own message then quotes the SQL statement that failed: it says nothing more.)
    const QString reason = writeFailureReason(target);
    return reason == systemError(ENOSPC) ? reason : gdalMessage;
}

void writeLayers(GDALDataset &dataset, const GridBuildResult &result, const QString &path)
{
    auto srs = gdal::epsg(result.epsg);
    const auto fail = [&](const QString &what) {
        throw PatrolError(QStringLiteral("%1: cannot write the GeoPackage: %2 (%3)").arg(path, what, gdalReason(path, QString::fromUtf8(CPLGetLastErrorMsg()))));
    };
    OGRLayer *cells = dataset.CreateLayer("cells", srs.get(), wkbPolygon, nullptr);
    if (!cells)
        fail(QStringLiteral("layer cells"));
    for (const auto &[name, type] : {std::pair{"node", OFTInteger}, std::pair{"row", OFTInteger}, std::pair{"col", OFTInteger},
                                     std::pair{"zone", OFTInteger}, std::pair{"crimes", OFTInteger}, std::pair{"est", OFTReal}}) {
        OGRFieldDefn field(name, type);
        if (QLatin1String(name) == QLatin1String("zone"))
            field.SetSubType(OFSTBoolean);
        if (cells->CreateField(&field) != OGRERR_NONE)
            fail(QStringLiteral("field %1").arg(QLatin1String(name)));
    }
    const double s = result.cellSize;
    dataset.StartTransaction();
    for (const GridCell &c : result.cells.cells()) {
        OGRFeature feature(cells->GetLayerDefn());
        feature.SetField("node", c.node);
        feature.SetField("row", c.row);
        feature.SetField("col", c.col);
        feature.SetField("zone", c.zone ? 1 : 0);
        feature.SetField("crimes", c.crimes);
        feature.SetField("est", c.est);
        OGRLinearRing ring;
        ring.addPoint(c.col * s, c.row * s);
        ring.addPoint((c.col + 1) * s, c.row * s);
        ring.addPoint((c.col + 1) * s, (c.row + 1) * s);
        ring.addPoint(c.col * s, (c.row + 1) * s);
        ring.closeRings();
        OGRPolygon square;
        square.addRing(&ring);
        feature.SetGeometry(&square);
        if (cells->CreateFeature(&feature) != OGRERR_NONE)
            fail(QStringLiteral("cell %1").arg(c.node));
    }
    OGRLayer *edges = dataset.CreateLayer("edges", srs.get(), wkbLineString, nullptr);
    if (!edges)
        fail(QStringLiteral("layer edges"));
    OGRFieldDefn from("from_node", OFTInteger), to("to_node", OFTInteger);
    if (edges->CreateField(&from) != OGRERR_NONE || edges->CreateField(&to) != OGRERR_NONE)
        fail(QStringLiteral("edge fields"));
    for (const auto &[a, b] : result.cells.edges(false)) {
        OGRFeature feature(edges->GetLayerDefn());
        feature.SetField("from_node", a);
        feature.SetField("to_node", b);
        const GridCell &ca = result.cells.cell(a);
        const GridCell &cb = result.cells.cell(b);
        OGRLineString line;
        line.addPoint((ca.col + 0.5) * s, (ca.row + 0.5) * s);
        line.addPoint((cb.col + 0.5) * s, (cb.row + 0.5) * s);
        feature.SetGeometry(&line);
        if (edges->CreateFeature(&feature) != OGRERR_NONE)
            fail(QStringLiteral("edge %1-%2").arg(a).arg(b));
    }
    if (dataset.CommitTransaction() != OGRERR_NONE)
        fail(QStringLiteral("commit"));
}

} // namespace

void GridExport::writeGeoPackage(const GridBuildResult &result, const QString &path)
{
    OutputSet outputs;
    writeGeoPackage(result, path, outputs);
    outputs.commit();
}

void GridExport::writeGeoPackage(const GridBuildResult &result, const QString &path, OutputSet &outputs)
{
    gdal::ensureRegistered();
    const QFileInfo target(path);
    if (!target.absoluteDir().exists())
        throw PatrolError(QStringLiteral("%1: cannot write the GeoPackage: the folder %2 does not exist").arg(path, target.absolutePath()));
    GDALDriver *driver = GetGDALDriverManager()->GetDriverByName("GPKG");
    if (!driver)
        throw PatrolError(QStringLiteral("%1: cannot write the GeoPackage: GDAL has no GPKG driver").arg(path));
    const QString temporary = outputs.addWrittenByName(path, QStringLiteral("gpkg"), QStringLiteral("%1: cannot write the GeoPackage").arg(path));
    gdal::ErrorCapture errors;
    GDALDatasetUniquePtr dataset(driver->Create(temporary.toUtf8().constData(), 0, 0, 0, GDT_Unknown, nullptr));
    if (!dataset)
        throw PatrolError(QStringLiteral("%1: cannot write the GeoPackage: %2").arg(path, gdalReason(path, errors.firstFailure())));
    writeLayers(*dataset, result, path);
    dataset.reset(); // closes and flushes the file
    if (errors.hasFailure())
        throw PatrolError(QStringLiteral("%1: cannot write the GeoPackage: %2").arg(path, gdalReason(path, errors.firstFailure())));
}

QByteArray GridExport::statisticsJson(const GridBuildResult &result)
{
    QJsonObject object = result.statistics.toJson();
    object.insert(QStringLiteral("cell_size_m"), result.cellSize);
    object.insert(QStringLiteral("warnings"), QJsonArray::fromStringList(result.warnings));
    return QJsonDocument(object).toJson(QJsonDocument::Indented);
}

void GridExport::writeStatistics(const GridBuildResult &result, const QString &path)
{
    writeFileAtomically(path, statisticsJson(result), QStringLiteral("%1: cannot write the statistics").arg(path));
}

} // namespace patrol
