// The writers' shared rules: the outputs of one command are replaced all together or not at all,
// a target that is not a regular file (a FIFO here; a device behaves the same) is refused by every
// writer before anything is written, and a symbolic link is written through by every writer.

#include "OutputSet.h"
#include "PartialFile.h"
#include "PatrolError.h"
#include "SafeWrite.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>
#include <QTest>

#include <functional>
#include <sys/stat.h>

using namespace patrol;

namespace {

QByteArray readAll(const QString &path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray("<unreadable>");
}

void writeBytes(const QString &path, const QByteArray &bytes)
{
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
    f.write(bytes);
}

using Writer = std::function<void(const QString &path, const QByteArray &bytes)>;

} // namespace

Q_DECLARE_METATYPE(Writer)

class TestOutputSet : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void writers_data();
    void refusesNonRegularTargets_data() { writers_data(); }
    void refusesNonRegularTargets();
    void writesThroughSymlinks_data() { writers_data(); }
    void writesThroughSymlinks();
    void failedRenamePutsBackTheOthers();
    void failedStageChangesNothing();
    void twoOutputsCannotShareATarget();
};

void TestOutputSet::writers_data()
{
    QTest::addColumn<Writer>("writer");
    QTest::newRow("writeFileAtomically") << Writer([](const QString &p, const QByteArray &b) { writeFileAtomically(p, b, QStringLiteral("ctx")); });
    QTest::newRow("appendToFile") << Writer([](const QString &p, const QByteArray &b) { appendToFile(p, b, QStringLiteral("ctx")); });
    QTest::newRow("PartialFile") << Writer([](const QString &p, const QByteArray &b) {
        PartialFile partial(p, QStringLiteral("tmp"));
        QFile f(partial.path());
        if (!f.open(QIODevice::WriteOnly))
            throw PatrolError(QStringLiteral("cannot open the partial file"));
        f.write(b);
        f.close();
        partial.commit(QStringLiteral("ctx"));
    });
    QTest::newRow("OutputSet") << Writer([](const QString &p, const QByteArray &b) {
        OutputSet outputs;
        outputs.add(p, b, QStringLiteral("ctx"));
        outputs.commit();
    });
}

void TestOutputSet::refusesNonRegularTargets()
{
    QFETCH(Writer, writer);
    QTemporaryDir dir;
    const QString fifo = dir.filePath(QStringLiteral("fifo"));
    QCOMPARE(::mkfifo(fifo.toLocal8Bit().constData(), 0644), 0);
    // Directly and through a link: both refused, and the FIFO is still a FIFO.
    const QString link = dir.filePath(QStringLiteral("link"));
    QVERIFY(QFile::link(fifo, link));
    for (const QString &target : {fifo, link}) {
        try {
            writer(target, "data\n");
            QFAIL(qPrintable(QStringLiteral("%1: expected a PatrolError").arg(target)));
        } catch (const PatrolError &e) {
            QVERIFY2(e.message().contains(QStringLiteral("a FIFO, not a regular file; refusing to replace it")), qPrintable(e.message()));
        }
        struct stat st{};
        QCOMPARE(::lstat(fifo.toLocal8Bit().constData(), &st), 0);
        QVERIFY(S_ISFIFO(st.st_mode));
    }
    QVERIFY(QFileInfo(link).isSymLink());
    // Nothing was left beside them.
    QCOMPARE(QDir(dir.path()).entryList(QDir::AllEntries | QDir::Hidden | QDir::System | QDir::NoDotAndDotDot).size(), 2);
}

void TestOutputSet::writesThroughSymlinks()
{
    QFETCH(Writer, writer);
    QTemporaryDir dir;
    const QString real = dir.filePath(QStringLiteral("real.txt"));
    const QString link = dir.filePath(QStringLiteral("link.txt"));
    writeBytes(real, "old\n");
    QVERIFY(QFile::link(real, link));
    writer(link, "new\n");
    QVERIFY(QFileInfo(link).isSymLink());
    // appendToFile appends; the others replace.
    const QByteArray expected = QByteArray(QTest::currentDataTag()) == "appendToFile" ? "old\nnew\n" : "new\n";
    QCOMPARE(readAll(real), expected);
}

void TestOutputSet::failedRenamePutsBackTheOthers()
{
    QTemporaryDir dir;
    const QString a = dir.filePath(QStringLiteral("a.json")), b = dir.filePath(QStringLiteral("b.json"));
    writeBytes(a, "old a\n");
    OutputSet outputs;
    outputs.add(a, "new a\n", QStringLiteral("a"));
    outputs.add(b, "new b\n", QStringLiteral("b"));
    // b becomes a folder with a file in it after staging: its rename must fail, and a must be put back.
    QVERIFY(QDir(dir.path()).mkpath(QStringLiteral("b.json/inside")));
    try {
        outputs.commit();
        QFAIL("expected a PatrolError");
    } catch (const PatrolError &e) {
        QVERIFY2(e.message().startsWith(QStringLiteral("b: ")), qPrintable(e.message()));
    }
    QCOMPARE(readAll(a), QByteArray("old a\n"));
    QVERIFY(QFileInfo(b).isDir());
}

void TestOutputSet::failedStageChangesNothing()
{
    QTemporaryDir dir;
    const QString a = dir.filePath(QStringLiteral("a.json"));
    writeBytes(a, "old a\n");
    {
        OutputSet outputs;
        outputs.add(a, "new a\n", QStringLiteral("a"));
        QVERIFY_THROWS_EXCEPTION(PatrolError, outputs.add(dir.filePath(QStringLiteral("missing/b.json")), "b", QStringLiteral("b")));
    } // never committed
    QCOMPARE(readAll(a), QByteArray("old a\n"));
    QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden).size(), 1); // no temporary file left
}

void TestOutputSet::twoOutputsCannotShareATarget()
{
    QTemporaryDir dir;
    OutputSet outputs;
    outputs.add(QStringLiteral("-"), "x", QStringLiteral("--json -"));
    QVERIFY(outputs.writesStandardOutput());
    try {
        outputs.add(QStringLiteral("-"), "y", QStringLiteral("--runs -"));
        QFAIL("expected a PatrolError");
    } catch (const PatrolError &e) {
        QCOMPARE(e.message(), QStringLiteral("--runs -: - is named by two outputs of the same command"));
    }
}

QTEST_GUILESS_MAIN(TestOutputSet)
#include "TestOutputSet.moc"
