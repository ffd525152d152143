// The crime filter (types and an inclusive date range): σ comes from the filtered crimes only,
// on the fixture of writeCrimeFilterFixture (GridFixture.h), where the crimes and their nodes are listed.
// est = count / total · 100 · T with T = 50 (rule j).

#include "GridFixture.h"
#include "PatrolError.h"
#include "grid/CrimeFilter.h"
#include "grid/GridBuilder.h"

#include <QTemporaryDir>
#include <QTest>

using namespace patrol;
using namespace patrol::test;

class TestCrimeFilter : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    GridRequest m_request;

private Q_SLOTS:
    void initTestCase();
    void crimeDate_data();
    void crimeDate();
    void sigmaFollowsFilter_data();
    void sigmaFollowsFilter();
    void badFilters_data();
    void badFilters();
    void jsonRoundTrip();
};

void TestCrimeFilter::initTestCase()
{
    QVERIFY(m_dir.isValid());
    m_request = writeCrimeFilterFixture(m_dir.path());
    QVERIFY(!m_request.streets.path.isEmpty());
}

void TestCrimeFilter::crimeDate_data()
{
    QTest::addColumn<QString>("text");
    QTest::addColumn<QDate>("expected"); // invalid: no date
    QTest::newRow("iso date") << "2021-03-04" << QDate(2021, 3, 4);
    QTest::newRow("iso date-time") << "2021-03-04T10:00:00" << QDate(2021, 3, 4);
    QTest::newRow("space date-time") << "2021-03-04 23:59" << QDate(2021, 3, 4);
    QTest::newRow("slashes, year first") << "2021/03/04" << QDate(2021, 3, 4);
    QTest::newRow("padded") << "  2021-12-31 " << QDate(2021, 12, 31);
    QTest::newRow("month-day-year is ambiguous") << "03/04/2021" << QDate();
    QTest::newRow("no such day") << "2021-02-30" << QDate();
    QTest::newRow("trailing digit") << "2021-03-041" << QDate();
    QTest::newRow("empty") << "" << QDate();
}

void TestCrimeFilter::crimeDate()
{
    QFETCH(QString, text);
    QFETCH(QDate, expected);
    const std::optional<QDate> d = CrimeFilter::crimeDate(text);
    QCOMPARE(d.has_value(), expected.isValid());
    if (d)
        QCOMPARE(*d, expected);
}

void TestCrimeFilter::sigmaFollowsFilter_data()
{
    QTest::addColumn<QStringList>("types");
    QTest::addColumn<QString>("from");
    QTest::addColumn<QString>("to");
    QTest::addColumn<QList<double>>("est");      // nodes 0..3
    QTest::addColumn<QList<int>>("filtered");    // out, by type, by date, undated
    QTest::addColumn<int>("kept");

    // No filter: counts 1, 1, 2, 1 of 5 -> est 1000, 1000, 2000, 1000.
    QTest::newRow("none") << QStringList() << "" << "" << QList<double>{1000, 1000, 2000, 1000} << QList<int>{0, 0, 0, 0} << 5;
    // Theft only: crimes 1, 3, 4 -> counts 1, 1, 1, 0 of 3 -> 5000 / 3 each.
    QTest::newRow("theft") << QStringList{QStringLiteral("theft")} << "" << ""
                           << QList<double>{5000.0 / 3, 5000.0 / 3, 5000.0 / 3, 0} << QList<int>{2, 2, 0, 0} << 3;
    // February, both ends inclusive: crimes 2 and 5 -> 2500 at nodes 2 and 3; 1 and 3 by date, 4 undated.
    QTest::newRow("february") << QStringList() << "2021-02-01" << "2021-02-28"
                              << QList<double>{0, 0, 2500, 2500} << QList<int>{3, 0, 2, 1} << 2;
    // Theft up to 1 February: crime 1 only -> 5000 at node 1; 2 and 5 by type, 3 by date, 4 undated.
    QTest::newRow("theft until february") << QStringList{QStringLiteral("theft")} << "" << "2021-02-01"
                                          << QList<double>{0, 5000, 0, 0} << QList<int>{4, 2, 1, 1} << 1;
    // Two types from 1 March: crime 3 (theft, 1 March 22:15 counts on its calendar day) -> 5000 at node 2.
    QTest::newRow("theft or assault from march") << QStringList{QStringLiteral("theft"), QStringLiteral("assault")} << "2021-03-01" << ""
                                                 << QList<double>{0, 0, 5000, 0} << QList<int>{4, 1, 2, 1} << 1;
}

void TestCrimeFilter::sigmaFollowsFilter()
{
    QFETCH(QStringList, types);
    QFETCH(QString, from);
    QFETCH(QString, to);
    QFETCH(QList<double>, est);
    QFETCH(QList<int>, filtered);
    QFETCH(int, kept);
    GridRequest request = m_request;
    request.filter.types = types;
    request.filter.from = from;
    request.filter.to = to;
    const GridBuildResult r = GridBuilder::build(request);
    QCOMPARE(r.cells.size(), 8);
    for (int node = 0; node < 4; ++node) {
        QCOMPARE(r.cells.cell(node).row, kRow0 + 2);
        QCOMPARE(r.cells.cell(node).col, kCol0 + node);
        QCOMPARE(r.cells.cell(node).est, est[node]);
    }
    const GridStatistics &s = r.statistics;
    QCOMPARE(s.crimePoints, 5);
    QCOMPARE(s.crimesKept, kept);
    QCOMPARE(s.crimesFilteredOut, filtered[0]);
    QCOMPARE(s.crimesFilteredByType, filtered[1]);
    QCOMPARE(s.crimesFilteredByDate, filtered[2]);
    QCOMPARE(s.crimesUndated, filtered[3]);
    QCOMPARE(s.crimesDroppedTooFar + s.crimesDroppedOutsideKept, 0);
    int filteredFates = 0;
    for (const SnappedCrime &c : r.snappedCrimes)
        filteredFates += c.fate == CrimeFate::FilteredOut ? 1 : 0;
    QCOMPARE(filteredFates, filtered[0]);
    QCOMPARE(r.warnings.filter(QStringLiteral("no readable date")).size(), filtered[3] > 0 ? 1 : 0);
}

void TestCrimeFilter::badFilters_data()
{
    QTest::addColumn<QString>("from");
    QTest::addColumn<QString>("to");
    QTest::addColumn<QString>("message");
    QTest::newRow("month 13") << "2021-13-01" << "" << "crime filter \"from\" is \"2021-13-01\"; expected a date as yyyy-MM-dd";
    QTest::newRow("day first") << "" << "31/01/2021" << "crime filter \"to\" is \"31/01/2021\"; expected a date as yyyy-MM-dd";
    QTest::newRow("reversed") << "2021-03-01" << "2021-02-01" << "crime filter \"from\" (2021-03-01) is after \"to\" (2021-02-01)";
}

void TestCrimeFilter::badFilters()
{
    QFETCH(QString, from);
    QFETCH(QString, to);
    QFETCH(QString, message);
    GridRequest request = m_request;
    request.filter.from = from;
    request.filter.to = to;
    try {
        GridBuilder::build(request);
        QFAIL("expected a PatrolError");
    } catch (const PatrolError &e) {
        QVERIFY2(e.message().contains(message), qPrintable(e.message()));
    }
}

void TestCrimeFilter::jsonRoundTrip()
{
    GridRequest request = m_request;
    request.filter.types = {QStringLiteral("theft"), QStringLiteral("robo con violencia")};
    request.filter.from = QStringLiteral("2020-01-01");
    const GridRequest back = GridRequest::fromJson(request.toJson());
    QCOMPARE(back.filter, request.filter);
    QVERIFY(!(back.filter == CrimeFilter()));
    QCOMPARE(CrimeFilter::fromJson(QJsonObject()), CrimeFilter());
}

QTEST_GUILESS_MAIN(TestCrimeFilter)
#include "TestCrimeFilter.moc"
