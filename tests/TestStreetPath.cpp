// The way along the streets between two neighbouring cells, on hand-drawn streets in 50 m cells
// (cell (row, col) is the square [50·col, 50·col + 50] × [50·row, 50·row + 50], centre +25, +25).
#include "eval/StreetPath.h"

#include <QTest>

using namespace patrol;

Q_DECLARE_METATYPE(patrol::CellIndex)
Q_DECLARE_METATYPE(std::vector<patrol::StreetFeature>)
Q_DECLARE_METATYPE(std::vector<QPointF>)

namespace {

StreetFeature street(std::vector<QPointF> points)
{
    return {{std::move(points)}, QString()};
}

bool samePath(const std::vector<QPointF> &actual, const std::vector<QPointF> &expected)
{
    if (actual.size() != expected.size())
        return false;
    for (size_t i = 0; i < actual.size(); ++i)
        if (std::abs(actual[i].x() - expected[i].x()) > 1e-9 || std::abs(actual[i].y() - expected[i].y()) > 1e-9)
            return false;
    return true;
}

QString text(const std::vector<QPointF> &path)
{
    QStringList points;
    for (const QPointF &p : path)
        points << QStringLiteral("(%1, %2)").arg(p.x()).arg(p.y());
    return points.join(QStringLiteral(" "));
}

} // namespace

class TestStreetPath : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void ways_data();
    void ways();
};

void TestStreetPath::ways_data()
{
    QTest::addColumn<std::vector<StreetFeature>>("streets");
    QTest::addColumn<CellIndex>("from");
    QTest::addColumn<CellIndex>("to");
    QTest::addColumn<std::vector<QPointF>>("expected");
    // A street along y = 25 through row 0: from centre to centre, its turns only (none).
    const std::vector<StreetFeature> straight{street({QPointF(0, 25), QPointF(150, 25)})};
    QTest::newRow("straight, east") << straight << CellIndex{0, 0} << CellIndex{0, 1} << std::vector<QPointF>{{25, 25}, {75, 25}};
    QTest::newRow("straight, west") << straight << CellIndex{0, 2} << CellIndex{0, 1} << std::vector<QPointF>{{125, 25}, {75, 25}};
    // An L: north along x = 25 to y = 75, then east. Cells (0, 0) and (1, 1) are diagonal street
    // neighbours; the way turns through (1, 0) at the corner (25, 75).
    const std::vector<StreetFeature> bend{street({QPointF(25, 0), QPointF(25, 75), QPointF(100, 75)})};
    QTest::newRow("diagonal through the corner") << bend << CellIndex{0, 0} << CellIndex{1, 1}
                                                 << std::vector<QPointF>{{25, 25}, {25, 75}, {75, 75}};
    QTest::newRow("the same, back") << bend << CellIndex{1, 1} << CellIndex{0, 0} << std::vector<QPointF>{{75, 75}, {25, 75}, {25, 25}};
    // A street off-centre at y = 40 in row 0: the way runs on it, at its points nearest the centres.
    const std::vector<StreetFeature> offCentre{street({QPointF(0, 40), QPointF(100, 40)})};
    QTest::newRow("off the centres") << offCentre << CellIndex{0, 0} << CellIndex{0, 1} << std::vector<QPointF>{{25, 40}, {75, 40}};
    // Two features meet both cells: a detour north (200 m) and a straight one (50 m); the shorter wins.
    const std::vector<StreetFeature> twoWays{street({QPointF(25, 25), QPointF(25, 120), QPointF(75, 120), QPointF(75, 25)}),
                                             street({QPointF(10, 30), QPointF(90, 30)})};
    QTest::newRow("the shorter way") << twoWays << CellIndex{0, 0} << CellIndex{0, 1} << std::vector<QPointF>{{25, 30}, {75, 30}};
    // No street in the second cell: no way (the move is drawn straight).
    QTest::newRow("no street there") << straight << CellIndex{0, 0} << CellIndex{1, 1} << std::vector<QPointF>{};
    // A street feature of two parts that are not joined: no way along it between them.
    const std::vector<StreetFeature> twoParts{{{{QPointF(0, 25), QPointF(40, 25)}, {QPointF(60, 25), QPointF(100, 25)}}, QString()}};
    QTest::newRow("parts are not joined") << twoParts << CellIndex{0, 0} << CellIndex{0, 1} << std::vector<QPointF>{};
}

void TestStreetPath::ways()
{
    QFETCH(std::vector<StreetFeature>, streets);
    QFETCH(CellIndex, from);
    QFETCH(CellIndex, to);
    QFETCH(std::vector<QPointF>, expected);
    const StreetPath paths(streets, 50.0);
    const std::vector<QPointF> &way = paths.between(from, to);
    QVERIFY2(samePath(way, expected), qPrintable(text(way) + QStringLiteral(" vs ") + text(expected)));
    // Asked again: the same (kept) answer.
    QVERIFY(&paths.between(from, to) == &way);
}

QTEST_GUILESS_MAIN(TestStreetPath)
#include "TestStreetPath.moc"
