#include "MesaSample.h"
#include "grid/GridBuilder.h"
#include "env/EvaluationRunner.h"
#include "env/GreedyPolicy.h"
#include "env/PatrolGraph.h"
#include "TestPaths.h"

#include <QFile>
#include <QTest>

#include <gdal_priv.h>

using namespace patrol;

// The greedy baseline from the best start on the snapped Mesa table (built here from the sample
// data with GridBuilder), against the rows and unrounded values of
// tests/data/mesa-reference/expected.md, compared with ==.
class TestGreedyMesa : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void initTestCase();
    void matchesExpected_data();
    void matchesExpected();

private:
    CellTable m_cells;
};

void TestGreedyMesa::initTestCase()
{
    GDALAllRegister();
    if (!QFile::exists(TestPaths::sampleData(u"/mesa/streets.shp")))
        QFAIL("sample data missing: run scripts/setup.sh");
    GridRequest request = patrol::test::mesaSampleRequest();
    m_cells = GridBuilder::build(request).cells;
    QCOMPARE(m_cells.size(), 311);
    QCOMPARE(m_cells.zoneNodeCount(), 308);
}

void TestGreedyMesa::matchesExpected_data()
{
    QTest::addColumn<int>("agents");
    QTest::addColumn<QString>("row");           // the printed table row
    QTest::addColumn<QList<double>>("wRaw");    // W_raw 3 / 5 / 10 / 20
    QTest::addColumn<double>("entropy");        // entropy formula
    QTest::addColumn<double>("crimes");         // crimes surveilled
    QTest::newRow("N = 2") << 2 << "Greedy | best | 2 | 0.222 | 0.133 | 0.067 | 0.049 | 0.00"
                           << QList<double>{0.2222222222222222, 0.13333333333333333, 0.06666666666666667, 0.04918032786885246}
                           << 0.054684612170408944 << 6912.141036476148;
    QTest::newRow("N = 5") << 5 << "Greedy | best | 5 | 0.667 | 0.400 | 0.200 | 0.115 | 0.00"
                           << QList<double>{0.6666666666666666, 0.4, 0.2, 0.11475409836065574}
                           << 0.06543855102738659 << 9564.263057669776;
    QTest::newRow("N = 10") << 10 << "Greedy | best | 10 | 1.000 | 0.667 | 0.367 | 0.213 | 0.00"
                            << QList<double>{1.0, 0.6666666666666666, 0.36666666666666664, 0.21311475409836064}
                            << 0.07217328882727159 << 11459.165739242315;
}

void TestGreedyMesa::matchesExpected()
{
    QFETCH(int, agents);
    QFETCH(QString, row);
    QFETCH(QList<double>, wRaw);
    QFETCH(double, entropy);
    QFETCH(double, crimes);
    const PatrolGraph graph(m_cells);
    EvaluationRequest request;
    request.scenario.agents = agents;
    request.scenario.lineOfSight = GreedyPolicy::kGreedyLineOfSight; // the greedy's own box
    request.scenario.start = StartMode::Best;
    request.scenario.nu = -25;
    request.scenario.alpha = 5;
    request.scenario.eta = 10;
    request.episodes = 1;
    request.routes = RouteKind::StartAndPostStep;
    GreedyPolicy greedy;
    const EvaluationResult r = EvaluationRunner::run(graph, request, greedy);
    const int sizes[4] = {9, 15, 30, 61};
    QStringList cells{QStringLiteral("Greedy"), QStringLiteral("best"), QString::number(agents)};
    for (int k = 0; k < 4; ++k) {
        const PsiCoverage &p = r.coverage.psi[static_cast<size_t>(k)];
        QCOMPARE(p.topSize, sizes[k]);
        QVERIFY2(*p.wRaw == wRaw[k], qPrintable(QString::number(*p.wRaw, 'g', 17)));
        cells << QString::number(*p.w, 'f', 3);
    }
    cells << QString::number(r.coverage.entropyPaper, 'f', 2);
    QCOMPARE(cells.join(QStringLiteral(" | ")), row);
    QVERIFY2(r.coverage.entropyFormula == entropy, qPrintable(QString::number(r.coverage.entropyFormula, 'g', 17)));
    QVERIFY2(r.coverage.crimesSurveilled == crimes, qPrintable(QString::number(r.coverage.crimesSurveilled, 'g', 17)));
    QCOMPARE(r.runs.size(), size_t{1});
    QCOMPARE(r.runs[0].routes[0].size(), size_t{51});
}

QTEST_GUILESS_MAIN(TestGreedyMesa)
#include "TestGreedyMesa.moc"
