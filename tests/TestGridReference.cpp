#include "PatrolError.h"
#include "grid/ReferenceCellImport.h"

#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

using namespace patrol;

// model-spec.md §1.3–1.9 on a hand-written record set in the JSON-lines schema of
// ReferenceCellImport.h: three cells in one row, two typed streets and one OSM way.
//   street A: type "GTA", crimes 554 + 294 = 848, 313 vertices
//   street B: type "PSO", crimes 3 + 2 = 5, 4 vertices
//   street w1: type null (OSM way): contributes nothing, even with crimes
// cell (11, 20), zone "3": A with 2 vertices, B with 1: S = 848/313·2 + 5/4·1
//     = 5.4185303514377 + 1.25 = 6.6685303514377; 2S = 13.337 -> 13
// cell (11, 21), zone "9": A with 3 vertices, w1: S = 848/313·3 = 8.1277955271565; 2S = 16.2556 -> 16
// cell (11, 22), zone "3": B with 1 vertex: S = 1.25, 2S = 2.5 -> 2 (half to even; std::round
//     would give 3)
// Zone "3": its walkable cells (11, 20) and (11, 22) give the box lat 11, lon 20..22; B holds all
// three cells; (11, 21) is the auxiliary cell. All have a street neighbour in B: all kept.
// Nodes (one row, lon ascending): 0, 1, 2. total = 13 + 16 + 2 = 31;
// est = (13/31·100)·50, (16/31·100)·50, (2/31·100)·50. Edges 0-1 and 1-2.
class TestGridReference : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;

    static QByteArray records()
    {
        return R"({"grid": {"n_rows": 324, "n_cols": 516, "lat_min": 36.644322, "lat_max": 36.789936, "lon_min": -4.576464, "lon_max": -4.289452}}
{"lat_idx": 11, "lon_idx": 20, "zone": "3", "walkable": true, "street_neighbours": [[11, 21]], "neighbours": [[11, 21], [10, 20]], "streets": [["A", "GTA", "Gran Via"], ["B", "PSO", "Paseo"]], "street_info": {"A": {"points_in_cell": 2, "points_total": 313, "cells_total": 40, "crimes": [{"robbery": 554}, {"theft": 294}]}, "B": {"points_in_cell": 1, "points_total": 4, "cells_total": 3, "crimes": [{"robbery": 3}, {"theft": 2}]}}}
{"lat_idx": 11, "lon_idx": 21, "zone": "9", "walkable": true, "street_neighbours": [[11, 22], [11, 20]], "streets": [["A", "GTA", "Gran Via"], ["w1", null, null]], "street_info": {"A": {"points_in_cell": 3, "points_total": 313, "cells_total": 40, "crimes": [{"robbery": 554}, {"theft": 294}]}, "w1": {"points_in_cell": 5, "points_total": 6, "cells_total": 2, "crimes": [{"theft": 100}]}}}
{"lat_idx": 11, "lon_idx": 22, "zone": 3, "walkable": true, "street_neighbours": [[11, 21]], "streets": [["B", "PSO", "Paseo"]], "street_info": {"B": {"points_in_cell": 1, "points_total": 4, "cells_total": 3, "crimes": [{"robbery": 3}, {"theft": 2}]}}}
)";
    }

    QString write(const QString &name, const QByteArray &content)
    {
        const QString path = m_dir.filePath(name);
        QFile f(path);
        if (!f.open(QIODevice::WriteOnly) || f.write(content) != content.size())
            qFatal("cannot write %s", qPrintable(path));
        return path;
    }

private Q_SLOTS:
    void threeCellsTwoStreets()
    {
        ReferenceCellRequest request;
        request.path = write(QStringLiteral("cells.jsonl"), records());
        request.zone = QStringLiteral("3");
        const GridBuildResult r = ReferenceCellImport::build(request);
        const CellTable &t = r.cells;
        QCOMPARE(t.size(), 3);
        QCOMPARE(t.cell(0).index(), (CellIndex{11, 20}));
        QCOMPARE(t.cell(1).index(), (CellIndex{11, 21}));
        QCOMPARE(t.cell(2).index(), (CellIndex{11, 22}));
        QCOMPARE(t.cell(0).crimes, 13);
        QCOMPARE(t.cell(1).crimes, 16);
        QCOMPARE(t.cell(2).crimes, 2);
        QVERIFY(t.cell(0).est == 13.0 / 31.0 * 100.0 * 50.0);
        QVERIFY(t.cell(1).est == 16.0 / 31.0 * 100.0 * 50.0);
        QVERIFY(t.cell(2).est == 2.0 / 31.0 * 100.0 * 50.0);
        QCOMPARE(t.cell(0).zone, true);
        QCOMPARE(t.cell(1).zone, false);
        QCOMPARE(t.cell(2).zone, true); // the zone given as the number 3
        // street_neighbours sorted in node order.
        const std::vector<CellIndex> middle{{11, 20}, {11, 22}};
        QCOMPARE(t.cell(1).streetNeighbours, middle);
        QCOMPARE(r.statistics.zoneNodes, 2);
        QCOMPARE(r.statistics.auxiliaryNodes, 1);
        QCOMPARE(r.statistics.edges, 2);
        QCOMPARE(r.statistics.boxRowMin, 11);
        QCOMPARE(r.statistics.boxColMin, 20);
        QCOMPARE(r.statistics.boxColMax, 22);

        // T = 10 scales est: (13/31·100)·10.
        request.steps = 10;
        QVERIFY(ReferenceCellImport::build(request).cells.cell(0).est == 13.0 / 31.0 * 100.0 * 10.0);
    }

    // §1.3: the box comes from zone "9"'s walkable cells only: (11, 21) alone; B = {(11, 21)};
    // its street neighbours (11, 20), (11, 22) are outside B: nothing is kept... except that
    // §1.4 requires a neighbour in B, so the table is empty.
    void otherZone()
    {
        ReferenceCellRequest request;
        request.path = write(QStringLiteral("cells9.jsonl"), records());
        request.zone = QStringLiteral("9");
        QCOMPARE(ReferenceCellImport::build(request).cells.size(), 0);
    }

    void missingFields_data()
    {
        QTest::addColumn<QByteArray>("line");
        QTest::addColumn<QString>("message");
        QTest::newRow("no street_info") << QByteArray(R"({"lat_idx": 1, "lon_idx": 2, "zone": "3", "walkable": true, "street_neighbours": [], "streets": []})")
                                        << QStringLiteral("line 1: field \"street_info\" is missing");
        QTest::newRow("no lat_idx") << QByteArray(R"({"lon_idx": 2, "zone": "3", "walkable": true, "street_neighbours": [], "streets": [], "street_info": {}})")
                                    << QStringLiteral("line 1: field \"lat_idx\" is missing");
        QTest::newRow("no entry for a typed street")
            << QByteArray(R"({"lat_idx": 1, "lon_idx": 2, "zone": "3", "walkable": true, "street_neighbours": [], "streets": [["B", "PSO", null]], "street_info": {}})")
            << QStringLiteral("line 1: field \"street_info.B\" is missing");
        QTest::newRow("no points_total")
            << QByteArray(R"({"lat_idx": 1, "lon_idx": 2, "zone": "3", "walkable": true, "street_neighbours": [], "streets": [["B", "PSO", null]], "street_info": {"B": {"points_in_cell": 1, "crimes": []}}})")
            << QStringLiteral("line 1: field \"street_info.B.points_total\" is missing");
    }
    void missingFields()
    {
        QFETCH(QByteArray, line);
        QFETCH(QString, message);
        ReferenceCellRequest request;
        request.path = write(QStringLiteral("bad.jsonl"), line + '\n');
        request.zone = QStringLiteral("3");
        try {
            ReferenceCellImport::build(request);
            QFAIL("no error");
        } catch (const PatrolError &e) {
            QVERIFY2(e.message().contains(message), qPrintable(e.message()));
            QVERIFY(e.message().contains(request.path));
        }
    }
};

QTEST_GUILESS_MAIN(TestGridReference)
#include "TestGridReference.moc"
