// The crime filter in the studio: the Scenario dock's type list and date range rebuild the grid,
// σ follows the filtered crimes (values worked by hand on the fixture of GridFixture.h:
// writeCrimeFilterFixture), and the filter is saved in the project and restored on open.

#include "GridFixture.h"
#include "grid/GridBuilder.h"
#include "TestStudioFixtures.h"
#include "studio/CrimeFilterPanel.h"
#include "studio/ScenarioDock.h"
#include "StudioProject.h"
#include "TestPaths.h"

#include <QAbstractItemModelTester>
#include <QCheckBox>
#include <QDateEdit>
#include <QSignalSpy>
#include <QStandardItemModel>
#include <QTest>

using namespace patrol;
using namespace patrol::studio;

class TestStudioCrimeFilter : public QObject
{
    Q_OBJECT

private:
    // Waits for the grid build(s) started by the last change to finish and the grid to be shown.
    static bool waitForGrid(MainWindow *window, QSignalSpy &shown)
    {
        while (window->session()->buildTask()->isRunning() || shown.isEmpty()) {
            if (!shown.wait(20000))
                return false;
        }
        return true;
    }
    static QList<double> est(const MainWindow *window)
    {
        QList<double> out;
        for (int node = 0; node < 4; ++node)
            out << window->session()->result()->cells.cell(node).est;
        return out;
    }
    static void compareEst(const QList<double> &actual, const QList<double> &expected)
    {
        QCOMPARE(actual.size(), expected.size());
        for (int i = 0; i < actual.size(); ++i)
            QVERIFY2(qFuzzyCompare(1.0 + actual[i], 1.0 + expected[i]), qPrintable(QStringLiteral("node %1: %2, expected %3").arg(i).arg(actual[i]).arg(expected[i])));
    }

private Q_SLOTS:
    void filterPanelRebuildsSigmaAndIsSaved();
    void summaryBeforeAndAfterCrimes_data();
    void summaryBeforeAndAfterCrimes();
};

void TestStudioCrimeFilter::summaryBeforeAndAfterCrimes_data()
{
    // The Mesa sample's crimes carry no type field; an empty project has no crimes at all.
    QTest::addColumn<bool>("loadCrimes");
    QTest::addColumn<QString>("summary");
    QTest::newRow("empty project") << false << QStringLiteral("No crimes loaded yet: open a crimes file to filter them by type or date.");
    QTest::newRow("Mesa crimes") << true << QStringLiteral("The crimes have no type field; a date range still applies when they have dates.");
}

void TestStudioCrimeFilter::summaryBeforeAndAfterCrimes()
{
    QFETCH(bool, loadCrimes);
    QFETCH(QString, summary);
    CrimeFilterPanel panel;
    if (loadCrimes) {
        GridRequest request;
        request.streets.path = TestPaths::sampleData(u"/mesa/streets.shp");
        request.crimes.path = TestPaths::sampleData(u"/mesa/crimes.shp");
        const GridBuildResult data = GridBuilder::loadData(request);
        QVERIFY(!data.crimes.empty());
        panel.setCrimes(data.crimes);
    }
    QCOMPARE(panel.summaryText(), summary);
}

void TestStudioCrimeFilter::filterPanelRebuildsSigmaAndIsSaved()
{
    QTemporaryDir dir;
    const GridRequest request = test::writeCrimeFilterFixture(dir.path());
    QVERIFY(!request.streets.path.isEmpty());
    StudioProject project;
    project.name = QStringLiteral("Filter fixture");
    project.streets = request.streets;
    project.crimes = request.crimes;
    project.zones = {ProjectZone{QStringLiteral("Fixture"), request.zone}};
    const QString path = dir.filePath(QStringLiteral("filter.patrolproj"));
    project.save(path);

    std::unique_ptr<MainWindow> window(testing::newTestWindow({})); // the real GridBuilder
    QVERIFY(QTest::qWaitForWindowExposed(window.get()));
    CrimeFilterPanel *panel = window->scenarioDock()->filterPanel();
    QAbstractItemModelTester tester(panel->typeModel(), QAbstractItemModelTester::FailureReportingMode::QtTest);
    QSignalSpy shown(window.get(), &MainWindow::gridShown);
    QVERIFY(window->session()->openProject(path));
    QVERIFY(waitForGrid(window.get(), shown));
    // No filter: counts 1, 1, 2, 1 of 5.
    compareEst(est(window.get()), {1000, 1000, 2000, 1000});

    // The type list comes from the data, by count then name: theft 3, assault 1, burglary 1.
    QStandardItemModel *types = panel->typeModel();
    QCOMPARE(types->rowCount(), 3);
    QCOMPARE(types->item(0)->text(), QStringLiteral("theft (3)"));
    QCOMPARE(types->item(1)->text(), QStringLiteral("assault (1)"));
    QCOMPARE(types->item(2)->text(), QStringLiteral("burglary (1)"));
    for (int row = 0; row < 3; ++row)
        QCOMPARE(types->item(row)->checkState(), Qt::Checked);

    // Theft only (the analyst unticks the other two): crimes 1, 3, 4 -> 5000 / 3 at nodes 0..2.
    shown.clear();
    {
        const QSignalBlocker quiet(types);
        types->item(1)->setCheckState(Qt::Unchecked);
    }
    types->item(2)->setCheckState(Qt::Unchecked);
    QVERIFY(waitForGrid(window.get(), shown));
    QCOMPARE(window->session()->project().filter.types, QStringList{QStringLiteral("theft")});
    compareEst(est(window.get()), {5000.0 / 3, 5000.0 / 3, 5000.0 / 3, 0});
    QCOMPARE(window->session()->result()->statistics.crimesFilteredByType, 2);
    QVERIFY(window->session()->isModified());

    // All types again, February only (inclusive): crimes 2 and 5 -> 2500 at nodes 2 and 3.
    shown.clear();
    {
        const QSignalBlocker quiet(types);
        for (int row = 0; row < 3; ++row)
            types->item(row)->setCheckState(Qt::Checked);
    }
    panel->fromEdit()->setDate(QDate(2021, 2, 1)); // no effect while unticked
    panel->toEdit()->setDate(QDate(2021, 2, 28));
    panel->fromCheck()->setChecked(true);
    panel->toCheck()->setChecked(true);
    QVERIFY(waitForGrid(window.get(), shown));
    const CrimeFilter february{{}, QStringLiteral("2021-02-01"), QStringLiteral("2021-02-28")};
    QCOMPARE(window->session()->project().filter, february);
    compareEst(est(window.get()), {0, 0, 2500, 2500});
    QCOMPARE(window->session()->result()->statistics.crimesUndated, 1);

    // Saved with the project, and restored into the panel when the project is opened again.
    QVERIFY(window->session()->saveProject(path));
    QCOMPARE(StudioProject::load(path).filter, february);
    window.reset(testing::newTestWindow({}));
    QVERIFY(QTest::qWaitForWindowExposed(window.get()));
    QSignalSpy reopened(window.get(), &MainWindow::gridShown);
    QVERIFY(window->session()->openProject(path));
    QVERIFY(waitForGrid(window.get(), reopened));
    QCOMPARE(window->scenarioDock()->filterPanel()->filter(), february);
    QVERIFY(window->scenarioDock()->filterPanel()->fromCheck()->isChecked());
    compareEst(est(window.get()), {0, 0, 2500, 2500});
    QVERIFY(!window->session()->isModified());
}

QTEST_MAIN(TestStudioCrimeFilter)
#include "TestStudioCrimeFilter.moc"
