// Help › User Guide: the README staged beside the program (share/patrolstudio, as installed) is
// found through DataPaths, rendered offline from its Markdown with its screenshots, and the
// studio's Help menu opens it.

#include "DataPaths.h"
#include "studio/HelpWindow.h"
#include "studio/MainWindow.h"
#include "TestStudioFixtures.h"
#include "TestPaths.h"

#include <QAction>
#include <QFile>
#include <QStandardPaths>
#include <QTest>
#include <QTextBrowser>
#include <QTextBlock>
#include <QTextDocument>
#include <QTextImageFormat>

using namespace patrol;
using namespace patrol::studio;

class TestStudioHelp : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }
    void guideIsStagedBesideTheProgram();
    void windowRendersTheGuide_data();
    void windowRendersTheGuide();
    void missingGuideIsSaid();
    void helpMenuOpensIt();
};

void TestStudioHelp::guideIsStagedBesideTheProgram()
{
    // The tests run from build/<preset>/bin, so share/patrolstudio is the staged one: the same bytes
    // as the source README.
    const QString path = DataPaths::userGuidePath();
    QVERIFY2(path.endsWith(QStringLiteral("/share/patrolstudio/README.md")), qPrintable(path));
    QFile staged(path), source(TestPaths::sourceDir(u"/README.md"));
    QVERIFY2(staged.open(QIODevice::ReadOnly), qPrintable(path));
    QVERIFY(source.open(QIODevice::ReadOnly));
    QCOMPARE(staged.readAll(), source.readAll());
}

void TestStudioHelp::windowRendersTheGuide_data()
{
    // Headings of the README's user guide, rendered as text (no Markdown marks left).
    QTest::addColumn<QString>("heading");
    QTest::newRow("the studio") << QStringLiteral("The studio");
    QTest::newRow("walkthrough") << QStringLiteral("Walkthrough: your own data, from an empty studio to a saved project");
    QTest::newRow("teaching mode") << QStringLiteral("Teaching mode: a class demonstration in eight steps");
}

void TestStudioHelp::windowRendersTheGuide()
{
    QFETCH(QString, heading);
    HelpWindow window;
    const QString text = window.browser()->document()->toPlainText();
    const QStringList lines = text.split(QLatin1Char('\n'));
    QVERIFY2(lines.contains(heading), qPrintable(heading));
    QVERIFY(!text.contains(QStringLiteral("## ")));
    // The first screenshot the README shows loads from the staged docs/ folder.
    const QVariant image = window.browser()->loadResource(QTextDocument::ImageResource, QUrl(QStringLiteral("docs/screenshot-studio.png")));
    QVERIFY(image.isValid());
    QImage loaded;
    QVERIFY(loaded.loadFromData(image.toByteArray()));
    QCOMPARE(loaded.size(), QImage(TestPaths::sourceDir(u"/docs/screenshot-studio.png")).size());
    // Shown scaled to the guide's width, the aspect kept: 1500 x 900 px becomes 820 x 492.
    QCOMPARE(loaded.size(), QSize(1500, 900));
    bool found = false;
    for (QTextBlock block = window.browser()->document()->begin(); block.isValid() && !found; block = block.next())
        for (auto it = block.begin(); !it.atEnd(); ++it) {
            const QTextImageFormat f = it.fragment().charFormat().toImageFormat();
            if (f.isValid() && f.name() == QLatin1String("docs/screenshot-studio.png")) {
                QCOMPARE(f.width(), 820.0);
                QCOMPARE(f.height(), 492.0);
                found = true;
                break;
            }
        }
    QVERIFY(found);
}

void TestStudioHelp::missingGuideIsSaid()
{
    HelpWindow window;
    QVERIFY(!window.load(QStringLiteral("/nonexistent/README.md")));
    QVERIFY(window.browser()->toPlainText().contains(QStringLiteral("not installed")));
}

void TestStudioHelp::helpMenuOpensIt()
{
    StudioOptions options;
    options.showDialogs = false;
    options.restoreWindowState = false;
    MainWindow window(options);
    auto *guide = window.findChild<QAction *>(QStringLiteral("actionUserGuide"));
    QVERIFY(guide);
    QCOMPARE(guide->shortcut(), QKeySequence(QKeySequence::HelpContents));
    guide->trigger();
    auto *help = window.findChild<HelpWindow *>(QStringLiteral("HelpWindow"));
    QVERIFY(help);
    QVERIFY(help->isVisible());
    // Under xvfb-run with PATROL_SCREENSHOT_DIR set, as TestStudioWalkthrough does: the window's look.
    if (const QString dir = qEnvironmentVariable("PATROL_SCREENSHOT_DIR"); !dir.isEmpty())
        QVERIFY(help->grab().save(dir + QStringLiteral("/screenshot-help.png")));
    guide->trigger(); // the same window again
    QCOMPARE(window.findChildren<HelpWindow *>().size(), 1);
}

QTEST_MAIN(TestStudioHelp)
#include "TestStudioHelp.moc"
