#include "MesaSample.h"
#include "CellTable.h"
#include "GridCli.h"
#include "grid/GridBuilder.h"
#include "TestPaths.h"

#include <QDir>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

#include <gdal_priv.h>
#include <sys/stat.h>
#include <ogrsf_frmts.h>

using namespace patrol;
using namespace patrol::test;

// `patrol grid` end to end on Mesa: the three outputs and the printed statistics.
class TestGridCli : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void mesaOutputs()
    {
        QTemporaryDir dir;
        const QString cells = dir.filePath(QStringLiteral("cells.jsonl"));
        const QString gpkg = dir.filePath(QStringLiteral("grid.gpkg"));
        const QString stats = dir.filePath(QStringLiteral("stats.json"));
        const CliRun run = runPatrol({QStringLiteral("grid"), QStringLiteral("--streets"), TestPaths::sampleData(u"/mesa/streets.shp"),
                                      QStringLiteral("--crimes"), TestPaths::sampleData(u"/mesa/crimes.shp"), QStringLiteral("--zone"),
                                      TestPaths::resources(u"/samples/mesa/zone.geojson"), QStringLiteral("--out"), cells,
                                      QStringLiteral("--gpkg"), gpkg, QStringLiteral("--stats"), stats});
        QVERIFY2(run.exitCode == 0, qPrintable(run.err));
        // The table, as printed.
        QVERIFY(run.out.contains(QRegularExpression(QStringLiteral("M \\(kept nodes\\)\\s+311\\n"))));
        QVERIFY(run.out.contains(QRegularExpression(QStringLiteral("zone nodes \\|C\\|\\s+308\\n"))));
        QVERIFY(run.out.contains(QRegularExpression(QStringLiteral("edges \\(undirected\\)\\s+360\\n"))));
        QVERIFY(run.out.contains(QRegularExpression(QStringLiteral("zone area \\(km²\\)\\s+1.6938149297404803\\n"))));
        QVERIFY(run.out.contains(QRegularExpression(QStringLiteral("crimes kept\\s+170 \\(169 in zone nodes\\)"))));
        QVERIFY(run.out.contains(QRegularExpression(QStringLiteral("outside the kept cells\\s+117\\n"))));
        QVERIFY(run.out.contains(QRegularExpression(QStringLiteral("snap distance median \\(m\\)\\s+29.888523222546432\\n"))));

        // cells.jsonl reads back as the builder's table.
        GridRequest request = patrol::test::mesaSampleRequest();
        const GridBuildResult built = GridBuilder::build(request);
        QVERIFY(CellTable::readJsonl(cells) == built.cells);

        // Statistics JSON.
        QFile file(stats);
        QVERIFY(file.open(QIODevice::ReadOnly));
        const QJsonObject s = QJsonDocument::fromJson(file.readAll()).object();
        QCOMPARE(s.value(QStringLiteral("kept_nodes")).toInt(), 311);
        QCOMPARE(s.value(QStringLiteral("working_crs")).toString(), QStringLiteral("EPSG:32612"));
        QCOMPARE(GridStatistics::fromJson(s).medianSnapDistance, built.statistics.medianSnapDistance);
        QVERIFY(GridStatistics::fromJson(s).zoneAreaKm2 == built.statistics.zoneAreaKm2);

        // GeoPackage: 311 squares of 50 m (2500 m²) and 360 edges, in EPSG:32612.
        GDALAllRegister();
        GDALDatasetUniquePtr ds(GDALDataset::Open(gpkg.toUtf8().constData(), GDAL_OF_VECTOR));
        QVERIFY(ds);
        OGRLayer *cellLayer = ds->GetLayerByName("cells");
        OGRLayer *edgeLayer = ds->GetLayerByName("edges");
        QVERIFY(cellLayer && edgeLayer);
        QCOMPARE(cellLayer->GetFeatureCount(), GIntBig(311));
        QCOMPARE(edgeLayer->GetFeatureCount(), GIntBig(360));
        QCOMPARE(QString::fromUtf8(cellLayer->GetSpatialRef()->GetAuthorityCode(nullptr)), QStringLiteral("32612"));
        OGRFeatureUniquePtr first(cellLayer->GetNextFeature());
        QCOMPARE(first->GetFieldAsInteger("node"), 0);
        QCOMPARE(first->GetFieldAsInteger("row"), built.cells.cell(0).row);
        QCOMPARE(first->GetFieldAsInteger("col"), built.cells.cell(0).col);
        QCOMPARE(first->GetFieldAsDouble("est"), built.cells.cell(0).est);
        QCOMPARE(first->GetGeometryRef()->toPolygon()->get_Area(), 2500.0);
        // No temporary file is left next to the outputs.
        QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden | QDir::NoDotAndDotDot).size(), 3);
    }

    void outputsAreCommittedTogether()
    {
        // A grid whose --stats cannot be written (a FIFO) writes none of its outputs: the previous
        // cells.jsonl and grid.gpkg stay as they were, the FIFO stays a FIFO, no temporary is left.
        QTemporaryDir dir;
        const QString cells = dir.filePath(QStringLiteral("cells.jsonl"));
        const QString gpkg = dir.filePath(QStringLiteral("grid.gpkg"));
        const QString stats = dir.filePath(QStringLiteral("stats.json"));
        for (const QString &path : {cells, gpkg}) {
            QFile f(path);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write("previous run\n");
        }
        QCOMPARE(::mkfifo(stats.toLocal8Bit().constData(), 0644), 0);
        const CliRun run = runPatrol({QStringLiteral("grid"), QStringLiteral("--streets"), TestPaths::sampleData(u"/mesa/streets.shp"),
                                      QStringLiteral("--crimes"), TestPaths::sampleData(u"/mesa/crimes.shp"), QStringLiteral("--zone"),
                                      TestPaths::resources(u"/samples/mesa/zone.geojson"), QStringLiteral("--out"), cells,
                                      QStringLiteral("--gpkg"), gpkg, QStringLiteral("--stats"), stats, QStringLiteral("--quiet")});
        QCOMPARE(run.exitCode, 1);
        QVERIFY2(run.err.contains(stats + QStringLiteral(": cannot write the statistics: it is a FIFO, not a regular file")), qPrintable(run.err));
        for (const QString &path : {cells, gpkg}) {
            QFile f(path);
            QVERIFY(f.open(QIODevice::ReadOnly));
            QCOMPARE(f.readAll(), QByteArray("previous run\n"));
        }
        QVERIFY(QFileInfo(stats).isFile() == false && QFileInfo::exists(stats));
        // The standard output here is a pipe: /dev/stdout names no file to replace, "-" does it.
        const CliRun device = runPatrol({QStringLiteral("grid"), QStringLiteral("--streets"), TestPaths::sampleData(u"/mesa/streets.shp"),
                                         QStringLiteral("--crimes"), TestPaths::sampleData(u"/mesa/crimes.shp"), QStringLiteral("--zone"),
                                         TestPaths::resources(u"/samples/mesa/zone.geojson"), QStringLiteral("--out"), cells,
                                         QStringLiteral("--stats"), QStringLiteral("/dev/stdout"), QStringLiteral("--quiet")});
        QCOMPARE(device.exitCode, 1);
        QVERIFY2(device.err.contains(QStringLiteral("/dev/stdout: cannot write the statistics: it is a FIFO, not a regular file; refusing to replace it "
                                                    "(write to - for the standard output)")),
                 qPrintable(device.err));
        QCOMPARE(QDir(dir.path()).entryList(QDir::AllEntries | QDir::Hidden | QDir::System | QDir::NoDotAndDotDot).size(), 3);
    }

    void referenceForm()
    {
        QTemporaryDir dir;
        const QString in = dir.filePath(QStringLiteral("ref.jsonl"));
        QFile f(in);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(R"({"lat_idx": 5, "lon_idx": 5, "zone": "1", "walkable": true, "street_neighbours": [[5, 6]], "streets": [["s", "T", null]], "street_info": {"s": {"points_in_cell": 1, "points_total": 2, "cells_total": 2, "crimes": [{"a": 4}]}}}
{"lat_idx": 5, "lon_idx": 6, "zone": "1", "walkable": true, "street_neighbours": [[5, 5]], "streets": [["s", "T", null]], "street_info": {"s": {"points_in_cell": 1, "points_total": 2, "cells_total": 2, "crimes": [{"a": 4}]}}}
)");
        f.close();
        const QString out = dir.filePath(QStringLiteral("cells.jsonl"));
        const CliRun run = runPatrol({QStringLiteral("grid"), QStringLiteral("--reference-cells"), in, QStringLiteral("--zone-id"), QStringLiteral("1"),
                                      QStringLiteral("--out"), out});
        QVERIFY2(run.exitCode == 0, qPrintable(run.err));
        // Each cell: S = 4/2·1 = 2, real_crimes = 4; est = (4/8·100)·50 = 2500.
        const CellTable t = CellTable::readJsonl(out);
        QCOMPARE(t.size(), 2);
        QCOMPARE(t.cell(0).crimes, 4);
        QCOMPARE(t.cell(1).est, 2500.0);
    }

    void help()
    {
        const CliRun run = runPatrol({QStringLiteral("grid"), QStringLiteral("--help")});
        QCOMPARE(run.exitCode, 0);
        for (const char *flag : {"--streets", "--streets-layer", "--crimes", "--crimes-layer", "--crimes-x", "--crimes-y", "--crimes-crs",
                                 "--zone", "--zone-wkt", "--cell", "--steps", "--snap", "--out", "--gpkg", "--stats", "--reference-cells", "--zone-id"})
            QVERIFY2(run.out.contains(QLatin1String(flag)), flag);
        const CliRun top = runPatrol({QStringLiteral("--help")});
        QVERIFY(top.out.contains(QStringLiteral("grid")));
        const CliRun bad = runPatrol({QStringLiteral("grid"), QStringLiteral("--bogus")});
        QCOMPARE(bad.exitCode, 2);
        QVERIFY(bad.err.contains(QStringLiteral("unknown option \"--bogus\"")));
    }
};

QTEST_GUILESS_MAIN(TestGridCli)
#include "TestGridCli.moc"
