// The window on its first start (no saved geometry) on a laptop-sized screen: it opens at about
// 90 % of the available screen, the map gets at least half its width, no dock asks for more than
// the screen, and showing the teaching dock does not grow the window past the screen.
//
// The offscreen platform's screen is set from a configuration file written before the
// application starts: 1366 x 768 unless PATROL_TEST_SCREEN says otherwise ("1920x1080").
#include "TestStudioFixtures.h"

#include "MapView.h"
#include "studio/MainWindow.h"
#include "studio/StudioMain.h"

#include <QApplication>
#include <QDockWidget>
#include <QScreen>
#include <QScrollArea>
#include <QScrollBar>
#include <QTabBar>
#include <QStandardPaths>
#include <QTemporaryFile>
#include <QTest>
#include <QTranslator>

#include <cstdlib>

using namespace patrol;
using namespace patrol::studio;
using namespace patrol::studio::testing;

namespace {

QSize testScreenSize()
{
    const QStringList parts = qEnvironmentVariable("PATROL_TEST_SCREEN", QStringLiteral("1366x768")).split(QLatin1Char('x'));
    return parts.size() == 2 ? QSize(parts[0].toInt(), parts[1].toInt()) : QSize(1366, 768);
}

} // namespace

class TestStudioFirstStart : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void initTestCase();
    void opensAtNinetyPercentOfTheScreen();
    void docksFitTheScreen_data();
    void docksFitTheScreen();
    void dockContentsFitTheirDocks_data();
    void dockContentsFitTheirDocks();
};

void TestStudioFirstStart::initTestCase()
{
    QStandardPaths::setTestModeEnabled(true);
    QCOMPARE(QGuiApplication::primaryScreen()->geometry().size(), testScreenSize());
}

void TestStudioFirstStart::opensAtNinetyPercentOfTheScreen()
{
    StudioOptions options;
    options.builder = [](const GridRequest &request, Feedback *) { return fakeResult(request.parameters.cellSize); };
    options.showDialogs = false;
    options.restoreWindowState = false; // nothing saved: the first start
    MainWindow window(options);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    const QRect available = window.screen()->availableGeometry();
    QCOMPARE(window.width(), qRound(available.width() * 0.9));
    QCOMPARE(window.height(), qRound(available.height() * 0.9));
    QVERIFY2(available.contains(window.frameGeometry()), qPrintable(QStringLiteral("%1,%2 %3x%4").arg(window.frameGeometry().x()).arg(window.frameGeometry().y()).arg(window.frameGeometry().width()).arg(window.frameGeometry().height())));
    QVERIFY2(window.mapView()->width() * 2 >= window.width(),
             qPrintable(QStringLiteral("map %1 of %2 px").arg(window.mapView()->width()).arg(window.width())));
}

void TestStudioFirstStart::docksFitTheScreen_data()
{
    QTest::addColumn<bool>("teaching");
    QTest::newRow("analyst") << false;
    QTest::newRow("teaching mode") << true;
}

void TestStudioFirstStart::docksFitTheScreen()
{
    QFETCH(bool, teaching);
    StudioOptions options;
    options.builder = [](const GridRequest &request, Feedback *) { return fakeResult(request.parameters.cellSize); };
    options.showDialogs = false;
    options.restoreWindowState = false;
    options.teaching = teaching;
    MainWindow window(options);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    const QRect available = window.screen()->availableGeometry();
    for (QDockWidget *dock : window.findChildren<QDockWidget *>()) {
        const QSize minimum = dock->minimumSizeHint().expandedTo(dock->minimumSize());
        QVERIFY2(minimum.width() <= available.width() && minimum.height() <= available.height(),
                 qPrintable(QStringLiteral("%1: %2 x %3").arg(dock->objectName()).arg(minimum.width()).arg(minimum.height())));
    }
    // The window's own minimum (the docks beside and above one another) fits too, so that no
    // dock shown later makes the window grow off the screen.
    const QSize minimum = window.minimumSizeHint();
    QVERIFY2(minimum.height() <= available.height() && minimum.width() <= available.width(),
             qPrintable(QStringLiteral("window minimum %1 x %2").arg(minimum.width()).arg(minimum.height())));
    // Teaching mode shown after the start (Help › Teaching Mode) as well as at it.
    auto *dock = window.findChild<QDockWidget *>(QStringLiteral("TeachingDock"));
    QVERIFY(dock);
    dock->show();
    dock->raise();
    QTest::qWait(50); // the layout's deferred relayout
    QVERIFY2(available.contains(window.frameGeometry()),
             qPrintable(QStringLiteral("frame %1 x %2 at %3,%4").arg(window.frameGeometry().width()).arg(window.frameGeometry().height())
                            .arg(window.frameGeometry().x()).arg(window.frameGeometry().y())));
    QVERIFY2(window.mapView()->width() * 2 >= window.width(),
             qPrintable(QStringLiteral("map %1 of %2 px").arg(window.mapView()->width()).arg(window.width())));
}

void TestStudioFirstStart::dockContentsFitTheirDocks_data()
{
    QTest::addColumn<QString>("language");
    QTest::newRow("English") << QStringLiteral("en");
    QTest::newRow("Spanish") << QStringLiteral("es"); // the longer labels
}

void TestStudioFirstStart::dockContentsFitTheirDocks()
{
    // At the first start every dock's controls fit the dock's width: nothing is cut off at the
    // right or needs a horizontal scroll bar (the vertical one is fine). With
    // PATROL_SCREENSHOT_DIR set it saves screenshot-<laptop|desktop>-<dock>[-es].png there for the
    // Training, Evaluation and Replay docks (laptop up to 1366 px wide, desktop above).
    QFETCH(QString, language);
    QTranslator translator;
    if (language != QLatin1String("en"))
        QVERIFY(installStudioTranslation(translator, language));
    StudioOptions options;
    options.builder = [](const GridRequest &request, Feedback *) { return fakeResult(request.parameters.cellSize); };
    options.showDialogs = false;
    options.restoreWindowState = false;
    MainWindow window(options);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QStringList tooWide;
    for (QDockWidget *dock : window.findChildren<QDockWidget *>()) {
        auto *scroll = qobject_cast<QScrollArea *>(dock->widget());
        if (!scroll || !scroll->widget())
            continue;
        const bool hidden = dock->isHidden();
        dock->show();
        dock->raise();
        QTest::qWait(20); // the layout's deferred relayout
        const int needed = scroll->widget()->minimumSizeHint().width();
        const int room = scroll->viewport()->width() - (scroll->verticalScrollBar()->isVisible() ? 0 : scroll->verticalScrollBar()->sizeHint().width());
        if (needed > room)
            tooWide << QStringLiteral("%1 needs %2 px, has %3").arg(dock->objectName()).arg(needed).arg(room);
        dock->setHidden(hidden); // the teaching dock: measured, then closed again as at the start
    }
    QVERIFY2(tooWide.isEmpty(), qPrintable(tooWide.join(QStringLiteral("; "))));
    // The docks' tab titles are whole (the tab bar scrolls): "Entrenamiento" and "Evaluación"
    // elided to "E…" could not be told apart.
    QStringList elided;
    int tabs = 0;
    for (QTabBar *bar : window.findChildren<QTabBar *>(Qt::FindDirectChildrenOnly)) {
        for (int i = 0; i < bar->count(); ++i, ++tabs) {
            const QString text = bar->tabText(i);
            if (bar->tabRect(i).width() < bar->fontMetrics().horizontalAdvance(text))
                elided << QStringLiteral("%1 (%2 px for %3)").arg(text).arg(bar->tabRect(i).width()).arg(bar->fontMetrics().horizontalAdvance(text));
        }
    }
    QVERIFY(tabs >= 7); // Statistics, Training, Evaluation, Audit, Patrol count, Replay, Runs at least
    QVERIFY2(elided.isEmpty(), qPrintable(elided.join(QStringLiteral("; "))));
    const QString dir = qEnvironmentVariable("PATROL_SCREENSHOT_DIR");
    if (!dir.isEmpty()) {
        const QString suffix = language == QLatin1String("en") ? QString() : QLatin1Char('-') + language;
        const QString screen = testScreenSize().width() <= 1366 ? QStringLiteral("laptop") : QStringLiteral("desktop");
        for (const char *name : {"training", "evaluation", "replay"}) {
            const QString objectName = QString::fromLatin1(name);
            auto *dock = window.findChild<QDockWidget *>(objectName.at(0).toUpper() + objectName.mid(1) + QStringLiteral("Dock"));
            QVERIFY(dock);
            dock->raise();
            QTest::qWait(200); // the queued replot of the plots
            QVERIFY(window.grab().save(QStringLiteral("%1/screenshot-%2-%3%4.png").arg(dir, screen, objectName, suffix)));
        }
    }
}

// The screen must be configured before the application connects to the platform.
int main(int argc, char **argv)
{
    const QSize screen = testScreenSize();
    QTemporaryFile config(QDir::tempPath() + QStringLiteral("/patrol-offscreen-XXXXXX.json"));
    if (!config.open())
        return 2;
    config.write(QStringLiteral(R"({"screens": [{"name": "laptop", "x": 0, "y": 0, "width": %1, "height": %2, "logicalDpi": 96}]})")
                     .arg(screen.width())
                     .arg(screen.height())
                     .toUtf8());
    config.close();
    qputenv("QT_QPA_PLATFORM", QStringLiteral("offscreen:configfile=%1").arg(config.fileName()).toUtf8());
    QApplication app(argc, argv);
    TestStudioFirstStart test;
    QTEST_SET_MAIN_SOURCE_PATH
    return QTest::qExec(&test, argc, argv);
}

#include "TestStudioFirstStart.moc"
