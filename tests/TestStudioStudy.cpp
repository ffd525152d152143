// The patrol-count dock: the greedy for N = 1..10 on the snapped Mesa grid, off the GUI thread,
// plotted with the knee of each curve marked. The N = 2, 5, 10 points must equal
// tests/data/mesa-reference/expected.md (greedy from the best start); the knee is recomputed here
// from the plotted points with the Kneedle rule (max of y' − x' after scaling both axes to [0, 1]).

#include "MesaSample.h"
#include "grid/GridBuilder.h"
#include "studio/QCustomPlotSupport.h"
#include "studio/StudyDock.h"
#include "TestPaths.h"

#include <QFile>
#include <QLabel>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTest>

using namespace patrol;
using namespace patrol::studio;

class TestStudioStudy : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void greedyCurvesAndKnees();
};

void TestStudioStudy::greedyCurvesAndKnees()
{
    if (!QFile::exists(TestPaths::sampleData(u"/mesa/streets.shp")))
        QSKIP("Mesa sample data not fetched (scripts/setup.sh)");
    GridRequest request = patrol::test::mesaSampleRequest();
    auto cells = std::make_shared<const CellTable>(GridBuilder::build(request).cells);
    QCOMPARE(cells->size(), 311);

    StudyDock dock;
    QVERIFY(!dock.runStudy()); // no grid yet
    dock.setCells(cells);
    QSignalSpy finished(&dock, &StudyDock::studyFinished);
    QVERIFY(dock.runStudy());
    QVERIFY(dock.isRunning());
    QVERIFY(finished.wait(60000));
    QVERIFY(!dock.isRunning());

    // expected.md, greedy from the best start: W3 / W5 / W10 / W20 at N = 2, 5, 10.
    const QMap<int, std::array<double, 4>> expected{{2, {0.222, 0.133, 0.067, 0.049}},
                                                   {5, {0.667, 0.400, 0.200, 0.115}},
                                                   {10, {1.000, 0.667, 0.367, 0.213}}};
    for (int psi = 0; psi < 4; ++psi) {
        QCPGraph *curve = dock.plot()->graph(psi);
        QCOMPARE(curve->dataCount(), 10);
        std::vector<double> x, y;
        for (int k = 0; k < curve->dataCount(); ++k) {
            x.push_back(curve->data()->at(k)->key);
            y.push_back(curve->data()->at(k)->value);
            QCOMPARE(x.back(), double(k + 1));
            if (expected.contains(k + 1))
                QCOMPARE(y.back(), expected[k + 1][psi]);
        }
        // Kneedle on the plotted (rounded) points; the study uses the unrounded ones, so only
        // check that the marked knee is the best point here or ties with it within the rounding.
        int best = -1;
        double bestDistance = 0.0;
        for (size_t k = 0; k < x.size(); ++k) {
            const double xs = (x[k] - x.front()) / (x.back() - x.front());
            const double ys = y.back() > y.front() ? (y[k] - y.front()) / (y.back() - y.front()) : 0.0;
            if (ys - xs > bestDistance + 1e-12) {
                bestDistance = ys - xs;
                best = static_cast<int>(x[k]);
            }
        }
        QCPGraph *knee = dock.plot()->graph(4 + psi);
        const std::optional<int> studyKnee = dock.result().curves.front().knee[psi];
        QCOMPARE(studyKnee.has_value(), best >= 0);
        if (best >= 0) {
            QCOMPARE(knee->dataCount(), 1);
            const int marked = static_cast<int>(knee->data()->at(0)->key);
            QCOMPARE(marked, *studyKnee);
            const double markedDistance = (y[marked - 1] - y.front()) / (y.back() - y.front()) - (marked - x.front()) / (x.back() - x.front());
            QVERIFY2(std::abs(markedDistance - bestDistance) < 0.01, qPrintable(QStringLiteral("W%1: marked N = %2, Kneedle N = %3").arg(psi).arg(marked).arg(best)));
            QVERIFY(dock.kneeLabel()->text().contains(QStringLiteral("at N = %1").arg(marked)));
        } else {
            QCOMPARE(knee->dataCount(), 0);
        }
    }

    // The legend sits under the axes, clear of the curves (W3 reaches 1 at N = 10, top right).
    dock.resize(520, 420);
    dock.plot()->replot();
    const QRect axes = dock.plot()->axisRect()->outerRect();
    const QRect legend = dock.plot()->legend->outerRect();
    QVERIFY(!legend.isEmpty());
    QVERIFY2(!axes.intersects(legend) && legend.top() >= axes.bottom(),
             qPrintable(QStringLiteral("axes %1,%2 %3x%4; legend %5,%6 %7x%8")
                            .arg(axes.x()).arg(axes.y()).arg(axes.width()).arg(axes.height())
                            .arg(legend.x()).arg(legend.y()).arg(legend.width()).arg(legend.height())));

    // Cancel: a long random-start study stops and reports no new result.
    dock.startBox()->setCurrentIndex(1);
    dock.episodesBox()->setValue(100000);
    QSignalSpy canceled(&dock, &StudyDock::studyCanceled);
    QSignalSpy failed(&dock, &StudyDock::studyFailed);
    const int before = static_cast<int>(dock.result().curves.front().points.size());
    QVERIFY(dock.runStudy());
    dock.cancel();
    QVERIFY(canceled.wait(30000));
    QCOMPARE(failed.size(), 0);
    QCOMPARE(static_cast<int>(dock.result().curves.front().points.size()), before); // the last result stays
    QVERIFY(dock.kneeLabel()->text().contains(QStringLiteral("canceled")));
}

QTEST_MAIN(TestStudioStudy)
#include "TestStudioStudy.moc"
