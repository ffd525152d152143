// Where the studio's file dialogs open: the project's folder at first, then the folder last chosen
// for the same purpose (and only that purpose), remembered in QSettings; a remembered folder that
// is gone falls back to the project's, and without a project to the home folder.
#include "studio/FileDialogFolder.h"

#include <QDir>
#include <QSettings>
#include <QTemporaryDir>
#include <QTest>

using namespace patrol::studio;

class TestFileDialogFolder : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void init()
    {
        QSettings().clear();
        FileDialogFolder::setProjectFolder({});
    }
    void projectFolderFirstThenTheLastChoice();
};

void TestFileDialogFolder::projectFolderFirstThenTheLastChoice()
{
    QTemporaryDir project, exports;
    QVERIFY(project.isValid() && exports.isValid());
    // No project: the home folder.
    QCOMPARE(FileDialogFolder::start(QStringLiteral("exportMap")), QDir::homePath());
    FileDialogFolder::setProjectFolder(project.path());
    QCOMPARE(FileDialogFolder::start(QStringLiteral("exportMap")), project.path());
    QCOMPARE(FileDialogFolder::startFile(QStringLiteral("exportMap"), QStringLiteral("map.png")), QDir(project.path()).filePath(QStringLiteral("map.png")));

    // A file chosen for one purpose: its folder is where that purpose opens next, no other.
    const QString chosen = QDir(exports.path()).filePath(QStringLiteral("map.svg"));
    FileDialogFolder::remember(QStringLiteral("exportMap"), chosen);
    QCOMPARE(FileDialogFolder::start(QStringLiteral("exportMap")), exports.path());
    QCOMPARE(FileDialogFolder::start(QStringLiteral("report")), project.path());
    // Canceled (empty): nothing changes. A folder chosen: that folder itself.
    FileDialogFolder::remember(QStringLiteral("exportMap"), QString());
    QCOMPARE(FileDialogFolder::start(QStringLiteral("exportMap")), exports.path());
    QVERIFY(QDir(exports.path()).mkdir(QStringLiteral("frames")));
    FileDialogFolder::remember(QStringLiteral("frames"), QDir(exports.path()).filePath(QStringLiteral("frames")));
    QCOMPARE(FileDialogFolder::start(QStringLiteral("frames")), QDir(exports.path()).filePath(QStringLiteral("frames")));
    // Kept across sessions: in QSettings.
    QCOMPARE(QSettings().value(QStringLiteral("fileDialogs/exportMap")).toString(), exports.path());

    // The remembered folder removed: the project's folder again.
    QVERIFY(exports.remove());
    QCOMPARE(FileDialogFolder::start(QStringLiteral("exportMap")), project.path());
}

QTEST_GUILESS_MAIN(TestFileDialogFolder)
#include "TestFileDialogFolder.moc"
