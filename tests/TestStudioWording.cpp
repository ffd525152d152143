// What a first-time user reads: plain names for the figures, the shift spelled out, one spelling
// of "canceled" in every string of the interface.
#include "TestStudioFixtures.h"
#include "TestPaths.h"

#include "studio/MainWindow.h"
#include "studio/StatisticsDock.h"
#include "studio/TeachingDock.h"
#include "studio/TeachingLesson.h"

#include <QFile>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QTest>
#include <QXmlStreamReader>

using namespace patrol;
using namespace patrol::studio;
using namespace patrol::studio::testing;

class TestStudioWording : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }
    void statisticsNameTheZoneArea();
    void lessonSpellsTheShiftOut();
    void oneSpellingOfCanceled();
};

void TestStudioWording::statisticsNameTheZoneArea()
{
    StatisticsDock dock;
    dock.setStatistics(fakeResult(50.0).statistics, {});
    const QList<QPair<QString, QString>> rows = dock.rows();
    QVERIFY(rows.size() > 2);
    QCOMPARE(rows[1].first, QStringLiteral("Zone area"));
    QCOMPARE(rows[1].second, QStringLiteral("%1 km²").arg(QLocale().toString(0.0084, 'f', 3)));
    for (const auto &row : rows)
        QVERIFY2(row.first != QStringLiteral("Extension"), qPrintable(row.first));
}

void TestStudioWording::lessonSpellsTheShiftOut()
{
    StudioOptions options;
    options.showDialogs = false;
    options.restoreWindowState = false;
    MainWindow window(options);
    const std::vector<TeachingStep> &steps = window.teachingDock()->lesson()->steps();
    QCOMPARE(steps.size(), size_t(8));
    // T = 50 steps of 10 minutes: 8 h 20 min, not "8 hours".
    QVERIFY2(steps[2].explanation.contains(QStringLiteral("50 × 10 min = 8 h 20 min")), qPrintable(steps[2].explanation));
    for (const TeachingStep &s : steps)
        QVERIFY2(!s.explanation.contains(QStringLiteral("8-hour")), qPrintable(s.explanation));
}

void TestStudioWording::oneSpellingOfCanceled()
{
    // Every interface string is in the translation file (TestStudioLanguage checks it).
    QFile file(TestPaths::sourceDir(u"/translations/patrolstudio_es.ts"));
    QVERIFY(file.open(QIODevice::ReadOnly));
    QXmlStreamReader xml(&file);
    const QRegularExpression british(QStringLiteral("cancell(ed|ing)"), QRegularExpression::CaseInsensitiveOption);
    QStringList found;
    int american = 0;
    while (!xml.atEnd()) {
        if (xml.readNext() == QXmlStreamReader::StartElement && xml.name() == QLatin1String("source")) {
            const QString text = xml.readElementText();
            if (british.match(text).hasMatch())
                found << text;
            if (text.contains(QStringLiteral("anceled")))
                ++american;
        }
    }
    QVERIFY(!xml.hasError());
    QVERIFY2(found.isEmpty(), qPrintable(found.join(QStringLiteral(" | "))));
    QVERIFY(american >= 5);
}

QTEST_MAIN(TestStudioWording)
#include "TestStudioWording.moc"
