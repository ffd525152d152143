#include "studio/ComparisonTableModel.h"
#include "studio/MainWindow.h"
#include "TestPaths.h"
#include "studio/RunController.h"
#include "studio/StudioMain.h"
#include "studio/TrainingDock.h"

#include <QAction>
#include <QDateEdit>
#include <QDirIterator>
#include <QFile>
#include <QFileInfo>
#include <QRegularExpression>
#include <QSet>
#include <QSpinBox>
#include <QMenuBar>
#include <QStandardPaths>
#include <QTest>
#include <QTranslator>
#include <QXmlStreamReader>

using namespace patrol::studio;

class TestStudioLanguage : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void spanishIsComplete();
    void everySourceStringIsInTheTranslation();
    void spanishIsEmbeddedAndUsed();
    void spanishPluralsAndAbbreviations_data();
    void spanishPluralsAndAbbreviations();
    void datesAndNumbersFollowTheLanguage_data();
    void datesAndNumbersFollowTheLanguage();
};

void TestStudioLanguage::spanishIsComplete()
{
    // Every message of the .ts file has a finished translation.
    QFile file(TestPaths::sourceDir(u"/translations/patrolstudio_es.ts"));
    QVERIFY(file.open(QIODevice::ReadOnly));
    QXmlStreamReader xml(&file);
    int messages = 0, unfinished = 0;
    while (!xml.atEnd()) {
        xml.readNext();
        if (xml.isStartElement() && xml.name() == QLatin1String("message"))
            ++messages;
        if (xml.isStartElement() && xml.name() == QLatin1String("translation")) {
            const QString type = xml.attributes().value(QLatin1String("type")).toString();
            if (type == QLatin1String("unfinished"))
                ++unfinished;
        }
    }
    QVERIFY(!xml.hasError());
    QVERIFY(messages > 100);
    QCOMPARE(unfinished, 0);
}

void TestStudioLanguage::everySourceStringIsInTheTranslation()
{
    // The .ts file is only as complete as its last lupdate: check that every one-literal tr("...")
    // of the translated sources (translations/CMakeLists.txt) has a finished translation there.
    QSet<QString> translated;
    {
        QFile file(TestPaths::sourceDir(u"/translations/patrolstudio_es.ts"));
        QVERIFY(file.open(QIODevice::ReadOnly));
        QXmlStreamReader xml(&file);
        QString source;
        while (!xml.atEnd()) {
            xml.readNext();
            if (!xml.isStartElement())
                continue;
            if (xml.name() == QLatin1String("source")) {
                source = xml.readElementText();
            } else if (xml.name() == QLatin1String("translation")) {
                const QString type = xml.attributes().value(QLatin1String("type")).toString();
                const QString text = xml.readElementText(QXmlStreamReader::IncludeChildElements);
                if (type.isEmpty() && !text.trimmed().isEmpty())
                    translated.insert(source);
            }
        }
        QVERIFY(!xml.hasError());
    }
    const QRegularExpression trCall(QStringLiteral(R"re(\btr\(\s*"((?:[^"\\]|\\.)*)"\s*[,)])re"));
    QStringList missing;
    int literals = 0;
    for (const char *folder : {"/app/studio", "/app/report", "/widgets"}) {
        QDirIterator it(TestPaths::sourceDir() + QLatin1String(folder), {QStringLiteral("*.cpp"), QStringLiteral("*.h")}, QDir::Files);
        while (it.hasNext()) {
            const QString path = it.next();
            QFile file(path);
            QVERIFY(file.open(QIODevice::ReadOnly));
            const QString code = QString::fromUtf8(file.readAll());
            for (const QRegularExpressionMatch &m : trCall.globalMatch(code)) {
                QString text = m.captured(1);
                text.replace(QLatin1String("\\n"), QLatin1String("\n")).replace(QLatin1String("\\\""), QLatin1String("\""));
                ++literals;
                if (!translated.contains(text))
                    missing << QStringLiteral("%1: \"%2\"").arg(QFileInfo(path).fileName(), text);
            }
        }
    }
    QVERIFY(literals > 100);
    QVERIFY2(missing.isEmpty(), qPrintable(QStringLiteral("not translated (run the update_translations target, then translate): ") + missing.join(QStringLiteral("; "))));
}

void TestStudioLanguage::spanishIsEmbeddedAndUsed()
{
    QStandardPaths::setTestModeEnabled(true);
    QTranslator translator;
    QVERIFY(installStudioTranslation(translator, QStringLiteral("es"))); // the studio's own loading
    StudioOptions options;
    options.showDialogs = false;
    options.restoreWindowState = false;
    MainWindow window(options);
    QStringList menus;
    for (QAction *a : window.menuBar()->actions())
        menus << a->text();
    QCOMPARE(menus, (QStringList{QStringLiteral("&Archivo"), QStringLiteral("&Editar"), QStringLiteral("&Ver"), QStringLiteral("&Zona"),
                                 QStringLiteral("&Cuadrícula"), QStringLiteral("A&yuda")}));
    QCOMPARE(window.findChild<QAction *>(QStringLiteral("actionBuildGrid"))->text(), QStringLiteral("&Construir cuadrícula"));
    QCoreApplication::removeTranslator(&translator);
}

void TestStudioLanguage::spanishPluralsAndAbbreviations_data()
{
    QTest::addColumn<int>("threads");
    QTest::addColumn<QString>("shown");
    QTest::newRow("one") << 1 << QStringLiteral("1 hilo");
    QTest::newRow("two") << 2 << QStringLiteral("2 hilos");
    QTest::newRow("sixteen") << 16 << QStringLiteral("16 hilos");
}

void TestStudioLanguage::spanishPluralsAndAbbreviations()
{
    QFETCH(int, threads);
    QFETCH(QString, shown);
    QTranslator translator;
    QVERIFY(installStudioTranslation(translator, QStringLiteral("es"))); // the studio's own loading
    {
        RunController runs;
        TrainingDock dock(&runs);
        dock.threadsBox()->setValue(threads);
        QCOMPARE(dock.threadsBox()->text(), shown);
        // The line of sight, abbreviated in Spanish too ("línea de visión").
        ComparisonTableModel model;
        QCOMPARE(model.headerData(ComparisonTableModel::LosColumn, Qt::Horizontal).toString(), QStringLiteral("LdV"));
    }
    QCoreApplication::removeTranslator(&translator);
}

void TestStudioLanguage::datesAndNumbersFollowTheLanguage_data()
{
    QTest::addColumn<QString>("language");
    QTest::addColumn<QString>("thousands");
    QTest::addColumn<QString>("dateFormat");
    // Expected values written out, not asked of QLocale: CLDR's short dates for en_US and es_ES
    // (d/M/yy, M/d/yy) with the year in four digits.
    QTest::newRow("Spanish") << QStringLiteral("es") << QStringLiteral("12.345") << QStringLiteral("d/M/yyyy");
    QTest::newRow("English") << QStringLiteral("en") << QStringLiteral("12,345") << QStringLiteral("M/d/yyyy");
}

void TestStudioLanguage::datesAndNumbersFollowTheLanguage()
{
    QFETCH(QString, language);
    QFETCH(QString, thousands);
    QFETCH(QString, dateFormat);
    QStandardPaths::setTestModeEnabled(true);
    QTranslator translator;
    // English is the source language: there is no file to load, and the locale is set all the same.
    QCOMPARE(installStudioTranslation(translator, language), language == QLatin1String("es"));
    QCOMPARE(QLocale().toString(12345), thousands);
    StudioOptions options;
    options.showDialogs = false;
    options.restoreWindowState = false;
    MainWindow window(options);
    auto *shiftDate = window.findChild<QDateEdit *>(QStringLiteral("replayShiftDate"));
    QVERIFY(shiftDate);
    QCOMPARE(shiftDate->displayFormat(), dateFormat);
    shiftDate->setDate(QDate(2026, 3, 9));
    QCOMPARE(shiftDate->text(), language == QLatin1String("es") ? QStringLiteral("9/3/2026") : QStringLiteral("3/9/2026"));
    // The crime filter's dates are shown the same way (and still stored as ISO 8601).
    const QList<QDateEdit *> edits = window.findChildren<QDateEdit *>();
    QVERIFY(edits.size() >= 3);
    for (QDateEdit *edit : edits)
        QCOMPARE(edit->displayFormat(), dateFormat);
    QCoreApplication::removeTranslator(&translator);
    QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedStates));
}

QTEST_MAIN(TestStudioLanguage)
#include "TestStudioLanguage.moc"
