// PartialFolder: a folder of outputs that replaces its target whole or not at all, and whose
// leftovers from a killed process are cleaned when the next write of the same target starts.

#include "PartialFolder.h"
#include "PatrolError.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

using namespace patrol;

class TestPartialFolder : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void commitReplacesTheWholeFolder_data();
    void commitReplacesTheWholeFolder();
    void failureLeavesThePreviousFolder();
    void staleFoldersOfDeadProcessesAreRemoved();
    void refusesAFileInThePlace();

private:
    static void write(const QString &path, const QByteArray &bytes);
    static QByteArray read(const QString &path);
    static QStringList hiddenEntries(const QString &folder);
};

void TestPartialFolder::write(const QString &path, const QByteArray &bytes)
{
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    QCOMPARE(f.write(bytes), bytes.size());
}

QByteArray TestPartialFolder::read(const QString &path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

QStringList TestPartialFolder::hiddenEntries(const QString &folder)
{
    QStringList names = QDir(folder).entryList(QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot);
    names.removeIf([](const QString &n) { return !n.startsWith(QLatin1Char('.')); });
    return names;
}

void TestPartialFolder::commitReplacesTheWholeFolder_data()
{
    QTest::addColumn<bool>("previous");
    QTest::newRow("new folder") << false;
    QTest::newRow("over a previous folder") << true;
}

void TestPartialFolder::commitReplacesTheWholeFolder()
{
    QFETCH(bool, previous);
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString target = dir.filePath(QStringLiteral("report_files"));
    if (previous) {
        QVERIFY(QDir().mkpath(target));
        write(target + QStringLiteral("/old-only.svg"), "old");
        write(target + QStringLiteral("/config.json"), "{\"old\": true}");
    }
    {
        PartialFolder files(target, QStringLiteral("report r.html"));
        QCOMPARE(files.target(), target);
        QVERIFY(files.path() != target);
        QCOMPARE(QFileInfo(files.path()).absolutePath(), dir.path()); // beside the target: one file system
        write(files.path() + QStringLiteral("/config.json"), "{\"new\": true}");
        // Until the commit the target is what it was.
        QCOMPARE(QFile::exists(target + QStringLiteral("/old-only.svg")), previous);
        files.commit();
    }
    QCOMPARE(read(target + QStringLiteral("/config.json")), QByteArray("{\"new\": true}"));
    QVERIFY(!QFile::exists(target + QStringLiteral("/old-only.svg"))); // the old set is gone whole
    QCOMPARE(hiddenEntries(dir.path()), QStringList()); // neither the staging nor the old folder left
}

void TestPartialFolder::failureLeavesThePreviousFolder()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString target = dir.filePath(QStringLiteral("report_files"));
    QVERIFY(QDir().mkpath(target));
    write(target + QStringLiteral("/config.json"), "old");
    try {
        PartialFolder files(target, QStringLiteral("report r.html"));
        write(files.path() + QStringLiteral("/config.json"), "half");
        throw PatrolError(QStringLiteral("the map cannot be drawn")); // a writer fails half-way
    } catch (const PatrolError &) {
    }
    QCOMPARE(read(target + QStringLiteral("/config.json")), QByteArray("old"));
    QCOMPARE(QDir(target).entryList(QDir::Files), QStringList{QStringLiteral("config.json")});
    QCOMPARE(hiddenEntries(dir.path()), QStringList());
}

void TestPartialFolder::staleFoldersOfDeadProcessesAreRemoved()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    // A process that has ended: a shell that printed its own id (the kernel does not reuse it at once).
    QProcess shell;
    shell.start(QStringLiteral("sh"), {QStringLiteral("-c"), QStringLiteral("echo $$")});
    QVERIFY(shell.waitForFinished());
    const qint64 gone = shell.readAllStandardOutput().trimmed().toLongLong();
    QVERIFY(gone > 0);
    const QString killedPartial = dir.filePath(QStringLiteral(".report_files.%1.partial").arg(gone));
    const QString killedOld = dir.filePath(QStringLiteral(".report_files.%1.old").arg(gone));
    const QString otherTarget = dir.filePath(QStringLiteral(".other_files.%1.partial").arg(gone));
    // One of a process that still runs (this one's parent) stays: it may be writing right now.
    const QString running = dir.filePath(QStringLiteral(".report_files.%1.partial").arg(QCoreApplication::applicationPid() == 1 ? 2 : 1));
    for (const QString &d : {killedPartial, killedOld, otherTarget, running}) {
        QVERIFY(QDir().mkpath(d));
        write(d + QStringLiteral("/zone-map.svg"), "partial");
    }
    PartialFolder files(dir.filePath(QStringLiteral("report_files")), QStringLiteral("report r.html"));
    QVERIFY(!QFileInfo::exists(killedPartial));
    QVERIFY(!QFileInfo::exists(killedOld));
    QVERIFY(QFileInfo::exists(otherTarget)); // another target's: not this write's business
    QVERIFY(QFileInfo::exists(running));     // pid 1 always runs
}

void TestPartialFolder::refusesAFileInThePlace()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString target = dir.filePath(QStringLiteral("report_files"));
    write(target, "a file, not a folder");
    try {
        PartialFolder files(target, QStringLiteral("report r.html"));
        QFAIL("a file in the folder's place was accepted");
    } catch (const PatrolError &e) {
        QCOMPARE(e.message(), QStringLiteral("report r.html: %1 exists and is not a folder").arg(target));
    }
    QCOMPARE(read(target), QByteArray("a file, not a folder"));
}

QTEST_GUILESS_MAIN(TestPartialFolder)
#include "TestPartialFolder.moc"
