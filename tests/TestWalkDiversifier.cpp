// The randomised planner's walk diversifier on a 3 × 4 block of streets: a walk that reaches its
// prizes early and parks comes back as a legal walk of the same length that reaches every one of
// those prizes, differs with the generator, and is the same for the same generator seed.

#include "PatrolError.h"
#include "TestEnvFixtures.h"
#include "env/PatrolGraph.h"
#include "plan/WalkDiversifier.h"

#include <QTest>

#include <set>

using namespace patrol;
using namespace patrol::testing;

class TestWalkDiversifier : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void keepsEveryPrizeAndMovesLegally_data();
    void keepsEveryPrizeAndMovesLegally();
    void noSlackLeavesTheWalkAsItIs();
};

namespace {

// Rows 0..2, columns 0..3, rook edges: node ids in row-major order (0 = (0,0) ... 11 = (2,3)).
CellTable blockTable()
{
    std::vector<FixtureCell> cells;
    std::vector<FixtureEdge> edges;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 4; ++c) {
            cells.push_back({r, c, true, static_cast<double>(r * 4 + c)});
            if (c > 0)
                edges.push_back({{r, c - 1}, {r, c}});
            if (r > 0)
                edges.push_back({{r - 1, c}, {r, c}});
        }
    return makeTable(cells, edges);
}

bool legalMove(const PatrolGraph &graph, int from, int to)
{
    for (int d = 0; d < 9; ++d)
        if (graph.actionMask(from)[d] == 1.0f && graph.actionTarget(from, d) == to)
            return true;
    return false;
}

// The shortest walk along the given nodes (each next one a neighbour or the same), then parked.
std::vector<int> parked(const std::vector<int> &path, int steps)
{
    std::vector<int> walk = path;
    while (static_cast<int>(walk.size()) < steps)
        walk.push_back(path.back());
    return walk;
}

} // namespace

void TestWalkDiversifier::keepsEveryPrizeAndMovesLegally_data()
{
    QTest::addColumn<int>("start");
    QTest::addColumn<QList<int>>("path"); // positions t = 1.. before parking
    QTest::addColumn<QList<int>>("prizes");
    QTest::addColumn<int>("steps");
    // From node 0 along the top row to node 3, then parked for 7 steps; prizes 2 and 3.
    QTest::newRow("top row, 7 spare steps") << 0 << QList<int>{1, 2, 3} << QList<int>{2, 3, 11} << 10;
    // Down the left column and across the bottom: prizes 8 and 11 reached, 9 passed on the way.
    QTest::newRow("corner to corner") << 0 << QList<int>{4, 8, 9, 10, 11} << QList<int>{8, 9, 11} << 12;
    // A prize at the start, reached again after a step away and back (post-step counts it then).
    QTest::newRow("start revisited") << 5 << QList<int>{6, 5} << QList<int>{5, 6} << 8;
}

void TestWalkDiversifier::keepsEveryPrizeAndMovesLegally()
{
    QFETCH(int, start);
    QFETCH(QList<int>, path);
    QFETCH(QList<int>, prizes);
    QFETCH(int, steps);
    const PatrolGraph graph(blockTable(), false);
    const std::vector<int> prizeNodes(prizes.begin(), prizes.end());
    const WalkDiversifier diversifier(graph, prizeNodes, steps);
    const std::vector<int> walk = parked(std::vector<int>(path.begin(), path.end()), steps);
    std::set<int> reachedBefore;
    for (int v : walk)
        if (prizes.contains(v))
            reachedBefore.insert(v);

    std::set<std::vector<int>> distinct;
    for (uint64_t seed = 1; seed <= 40; ++seed) {
        std::mt19937_64 rng(seed);
        const std::vector<int> out = diversifier.diversify(start, walk, rng);
        QCOMPARE(static_cast<int>(out.size()), steps);
        int at = start;
        std::set<int> reached;
        for (int v : out) {
            QVERIFY2(legalMove(graph, at, v), qPrintable(QStringLiteral("seed %1: %2 -> %3").arg(seed).arg(at).arg(v)));
            if (prizes.contains(v))
                reached.insert(v);
            at = v;
        }
        for (int v : reachedBefore)
            QVERIFY2(reached.count(v), qPrintable(QStringLiteral("seed %1: prize %2 lost").arg(seed).arg(v)));
        distinct.insert(out);
        // The same seed, the same walk.
        std::mt19937_64 again(seed);
        QCOMPARE(diversifier.diversify(start, walk, again), out);
    }
    // With spare steps the walks differ (40 seeds give more than a handful of distinct walks).
    QVERIFY2(distinct.size() >= 10, qPrintable(QString::number(distinct.size())));
}

void TestWalkDiversifier::noSlackLeavesTheWalkAsItIs()
{
    // Node 0 to node 11 in exactly 5 moves (the Manhattan distance): only shortest paths remain,
    // and every one ends on node 11 at T; the prize in the far corner is always reached at T.
    const PatrolGraph graph(blockTable(), false);
    const WalkDiversifier diversifier(graph, {11}, 5);
    const std::vector<int> walk{1, 2, 3, 7, 11};
    for (uint64_t seed = 1; seed <= 20; ++seed) {
        std::mt19937_64 rng(seed);
        const std::vector<int> out = diversifier.diversify(0, walk, rng);
        QCOMPARE(out.back(), 11);
        int at = 0;
        for (int v : out) {
            // Each move gets one step closer: row + column grows by one.
            QCOMPARE(v / 4 + v % 4, at / 4 + at % 4 + 1);
            at = v;
        }
    }
    // A walk of the wrong length is refused, naming T.
    std::mt19937_64 rng(1);
    QVERIFY_THROWS_EXCEPTION(PatrolError, diversifier.diversify(0, {1, 2}, rng));
}

QTEST_GUILESS_MAIN(TestWalkDiversifier)
#include "TestWalkDiversifier.moc"
