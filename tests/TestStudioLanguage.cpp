#include "studio/MainWindow.h"

#include <QAction>
#include <QFile>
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
    void spanishIsEmbeddedAndUsed();
};

void TestStudioLanguage::spanishIsComplete()
{
    // Every message of the .ts file has a finished translation.
    QFile file(QStringLiteral(PATROL_SOURCE_DIR "/translations/patrolstudio_es.ts"));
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

void TestStudioLanguage::spanishIsEmbeddedAndUsed()
{
    QStandardPaths::setTestModeEnabled(true);
    QTranslator translator;
    QVERIFY(translator.load(QLocale(QStringLiteral("es")), QStringLiteral("patrolstudio"), QStringLiteral("_"), QStringLiteral(":/i18n")));
    QVERIFY(QCoreApplication::installTranslator(&translator));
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

QTEST_MAIN(TestStudioLanguage)
#include "TestStudioLanguage.moc"
