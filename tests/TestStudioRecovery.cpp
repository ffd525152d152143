#include "TestPaths.h"
#include "TestStudioFixtures.h"

#include "studio/MainWindow.h"
#include "studio/ScenarioDock.h"
#include "StudioProject.h"

#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QMenu>
#include <QProcess>
#include <QSignalSpy>
#include <QSettings>
#include <QStandardPaths>
#include <QTest>

using namespace patrol;
using namespace patrol::studio;
using namespace patrol::studio::testing;

class TestStudioRecovery : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void initTestCase();
    void autosavesUnsavedChangesToASideFile();
    void recoversAnAutosaveLeftByACrash();
    void ignoresARefusedAutosave();
    void recentProjectsAreRemembered();
    void screenshotModeNeverAsks();

private:
    std::unique_ptr<MainWindow> makeWindow(StudioOptions::Recovery recovery, int autosaveMs = 60000);
    BuildLog m_log;
};

void TestStudioRecovery::initTestCase()
{
    QStandardPaths::setTestModeEnabled(true); // QSettings and app data in a test location
    QSettings().clear();
}

std::unique_ptr<MainWindow> TestStudioRecovery::makeWindow(StudioOptions::Recovery recovery, int autosaveMs)
{
    StudioOptions options;
    options.builder = fakeBuilder(&m_log, QThread::currentThread());
    options.showDialogs = false;
    options.restoreWindowState = false;
    options.recovery = recovery;
    options.autosaveIntervalMs = autosaveMs;
    return std::make_unique<MainWindow>(options);
}

void TestStudioRecovery::autosavesUnsavedChangesToASideFile()
{
    QTemporaryDir dir;
    const QString path = writeProject(dir);
    auto window = makeWindow(StudioOptions::Recovery::Never, 50);
    QSignalSpy shown(window.get(), &MainWindow::gridShown);
    QVERIFY(window->session()->openProject(path));
    QVERIFY(shown.wait(5000));
    QVERIFY(!window->session()->isModified()); // building the grid is not an edit
    QVERIFY(!window->session()->autosave());   // nothing to save
    window->scenarioDock()->cellSizeBox()->setValue(40.0);
    QVERIFY(window->session()->isModified());
    QVERIFY(window->windowTitle().startsWith(QLatin1Char('*')));
    QSignalSpy saved(window.get()->session(), &StudioSession::autosaved);
    QVERIFY(saved.wait(5000)); // the 50 ms timer
    const QString side = path + QStringLiteral(".autosave");
    QCOMPARE(saved.at(0).at(0).toString(), side);
    QCOMPARE(StudioProject::load(side).scenario.cellSize, 40.0);
    QCOMPARE(StudioProject::load(path).scenario.cellSize, 50.0); // the project itself is untouched
    // Saving clears the modified flag and the side file.
    QVERIFY(window->session()->saveProject(path));
    QVERIFY(!window->session()->isModified());
    QVERIFY(!QFileInfo::exists(side));
    // A normal close removes the side file as well.
    window->scenarioDock()->cellSizeBox()->setValue(45.0);
    QVERIFY(window->session()->autosave());
    QVERIFY(QFileInfo::exists(side));
    window->close();
    QVERIFY(!QFileInfo::exists(side));
}

void TestStudioRecovery::recoversAnAutosaveLeftByACrash()
{
    QTemporaryDir dir;
    const QString path = writeProject(dir);
    {
        // A session that changes the project, autosaves, then "crashes" (never closes normally).
        auto crashed = makeWindow(StudioOptions::Recovery::Never);
        QVERIFY(crashed->session()->openProject(path));
        crashed->scenarioDock()->snapBox()->setValue(0.0);
        crashed->session()->zoneEditor()->renameZone(0, QStringLiteral("Renamed before the crash"));
        QVERIFY(crashed->session()->autosave());
        // Destroyed without closeEvent: like a crash, the side file stays.
    }
    QVERIFY(QFileInfo::exists(path + QStringLiteral(".autosave")));
    auto window = makeWindow(StudioOptions::Recovery::Always);
    QSignalSpy offered(window.get()->session(), &StudioSession::recoveryOffered);
    QVERIFY(window->session()->openProject(path));
    QCOMPARE(offered.count(), 1);
    QCOMPARE(offered.at(0).at(0).toString(), path + QStringLiteral(".autosave"));
    QCOMPARE(offered.at(0).at(1).toBool(), true);
    QCOMPARE(window->session()->project().scenario.snapDistance, 0.0);
    QCOMPARE(window->session()->project().zones[0].name, QStringLiteral("Renamed before the crash"));
    QCOMPARE(window->session()->projectPath(), QFileInfo(path).absoluteFilePath()); // still the project's own file
    QVERIFY(window->session()->isModified());                                      // recovered changes are unsaved
}

void TestStudioRecovery::ignoresARefusedAutosave()
{
    QTemporaryDir dir;
    const QString path = writeProject(dir);
    StudioProject other = StudioProject::load(path);
    other.name = QStringLiteral("From the autosave");
    other.save(path + QStringLiteral(".autosave"));
    auto window = makeWindow(StudioOptions::Recovery::Never);
    QSignalSpy offered(window.get()->session(), &StudioSession::recoveryOffered);
    QVERIFY(window->session()->openProject(path));
    QCOMPARE(offered.count(), 1);
    QCOMPARE(offered.at(0).at(1).toBool(), false);
    QCOMPARE(window->session()->project().name, QStringLiteral("Fake city"));
    QVERIFY(!QFileInfo::exists(path + QStringLiteral(".autosave"))); // refused: discarded
}

void TestStudioRecovery::recentProjectsAreRemembered()
{
    QSettings().remove(QStringLiteral("recentProjects"));
    QTemporaryDir a, b;
    const QString pa = QFileInfo(writeProject(a)).absoluteFilePath();
    const QString pb = QFileInfo(writeProject(b)).absoluteFilePath();
    auto window = makeWindow(StudioOptions::Recovery::Never);
    QVERIFY(window->session()->openProject(pa));
    QVERIFY(window->session()->openProject(pb));
    QCOMPARE(window->session()->recentProjects(), (QStringList{pb, pa}));
    QVERIFY(window->session()->openProject(pa));
    QCOMPARE(window->session()->recentProjects(), (QStringList{pa, pb}));
    QMenu *menu = window->findChild<QMenu *>(QStringLiteral("recentMenu"));
    QCOMPARE(menu->actions().size(), 2);
    // A new window (the next session) lists them too.
    auto next = makeWindow(StudioOptions::Recovery::Never);
    QCOMPARE(next->findChild<QMenu *>(QStringLiteral("recentMenu"))->actions().size(), 2);
}

void TestStudioRecovery::screenshotModeNeverAsks()
{
    // `patrol-studio --screenshot` with an autosave newer than the project: no recovery dialog
    // (nobody would answer it), the saved project is shot and the autosave stays for later.
    QTemporaryDir dir;
    const QString project = dir.filePath(QStringLiteral("mesa.patrolproj"));
    StudioProject mesa = StudioProject::load(TestPaths::resources(u"/samples/mesa/mesa.patrolproj"));
    mesa.save(project);
    mesa.name = QStringLiteral("Autosaved");
    mesa.save(project + QStringLiteral(".autosave"));
    const auto studio = [&](const QStringList &arguments) {
        QProcess process;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
        env.insert(QStringLiteral("XDG_CONFIG_HOME"), dir.filePath(QStringLiteral("config")));
        process.setProcessEnvironment(env);
        process.start(TestPaths::binaryDir(u"/patrol-studio"), arguments);
        const bool finished = process.waitForFinished(120000);
        if (!finished)
            process.kill();
        return std::tuple{finished, process.exitCode(), QString::fromLocal8Bit(process.readAllStandardError())};
    };
    const QString shot = dir.filePath(QStringLiteral("shot.png"));
    {
        const auto [finished, code, err] = studio({QStringLiteral("--screenshot"), shot, project});
        QVERIFY2(finished, "patrol-studio --screenshot hung (a modal dialog?)");
        QVERIFY2(code == 0, qPrintable(err));
        QVERIFY(QFileInfo(shot).size() > 0);
        QVERIFY(QFileInfo::exists(project + QStringLiteral(".autosave")));
    }
    {
        // A project that cannot be read: exit 1 and the reason on stderr.
        const QString bad = dir.filePath(QStringLiteral("bad.patrolproj"));
        QFile f(bad);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("{\"format\": ");
        f.close();
        const auto [finished, code, err] = studio({QStringLiteral("--screenshot"), shot, bad});
        QVERIFY(finished);
        QCOMPARE(code, 1);
        QVERIFY2(err.contains(QStringLiteral("patrol-studio: ")) && err.contains(bad) && err.contains(QStringLiteral("not valid JSON")), qPrintable(err));
    }
}

QTEST_MAIN(TestStudioRecovery)
#include "TestStudioRecovery.moc"
