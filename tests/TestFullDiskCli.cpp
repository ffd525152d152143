// Every writer on a full disk: a small tmpfs mounted for the test and filled up. Each output must
// fail with one line naming the file and the reason, a non-zero exit and no empty or torn file
// left at the target; training must stop at the first lost record with its last checkpoint whole.
// Mounting needs root (CAP_SYS_ADMIN): without it the tests skip and say so.

#include "GridCli.h"
#include "TestLearnFixtures.h"
#include "TestPaths.h"

#include "CellTable.h"
#include "PatrolError.h"
#include "learn/Checkpoint.h"
#include "learn/RunFolder.h"
#include "learn/Trainer.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/mount.h>
#include <unistd.h>

namespace {

const QString kMesaCells = TestPaths::testData(u"/mesa-reference/cells.jsonl");

// A tmpfs of `bytes` mounted on a fresh temporary folder, unmounted on destruction (also when a
// check fails half-way: QVERIFY returns from the test function).
class TmpfsMount
{
public:
    explicit TmpfsMount(qint64 bytes)
    {
        if (!m_dir.isValid())
            return;
        const QByteArray options = "size=" + QByteArray::number(bytes);
        if (::mount("tmpfs", m_dir.path().toLocal8Bit().constData(), "tmpfs", MS_NOSUID | MS_NODEV, options.constData()) != 0)
            m_error = QString::fromLocal8Bit(std::strerror(errno));
        else
            m_mounted = true;
    }
    ~TmpfsMount()
    {
        if (m_mounted)
            ::umount2(m_dir.path().toLocal8Bit().constData(), MNT_DETACH);
    }
    bool mounted() const { return m_mounted; }
    QString error() const { return m_error; }
    QString path(const QString &name) const { return m_dir.filePath(name); }

    // Writes a filler file until the file system refuses more: every later write must fail.
    bool fill() const
    {
        const int fd = ::open(path(QStringLiteral("filler")).toLocal8Bit().constData(), O_WRONLY | O_CREAT | O_APPEND, 0644);
        if (fd < 0)
            return false;
        const QByteArray chunk(4096, 'x');
        while (::write(fd, chunk.constData(), size_t(chunk.size())) > 0) {
        }
        const bool full = errno == ENOSPC;
        ::close(fd);
        return full;
    }
    void unfill() const { QFile::remove(path(QStringLiteral("filler"))); }

private:
    QTemporaryDir m_dir;
    bool m_mounted = false;
    QString m_error;
};

#define MOUNT_OR_SKIP(mount)                                                                                       \
    if (!(mount).mounted())                                                                                        \
        QSKIP(qPrintable(QStringLiteral("cannot mount a tmpfs to fill (%1): the full-disk checks need root").arg((mount).error())));

} // namespace

class TestFullDiskCli : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void initTestCase();
    void smallOutputsFail_data();
    void smallOutputsFail();
    void appendLeavesNoTornLine();
    void trainingStopsAtTheFirstLostRecord();

private:
    QTemporaryDir m_work;
};

void TestFullDiskCli::initTestCase()
{
    QVERIFY(m_work.isValid());
    QVERIFY(QFile::exists(kMesaCells));
    QFile actions(m_work.filePath(QStringLiteral("actions.json")));
    QVERIFY(actions.open(QIODevice::WriteOnly));
    actions.write("[[0,0],[1,1]]\n");
}

void TestFullDiskCli::smallOutputsFail_data()
{
    // %FULL% is a folder on the full tmpfs, %WORK% one with room. `target` is the output that
    // cannot be written.
    const QString cells = kMesaCells;
    const QString mesa = TestPaths::sampleData(u"/mesa/");
    const QStringList grid{QStringLiteral("grid"), QStringLiteral("--streets"), mesa + QStringLiteral("streets.shp"), QStringLiteral("--crimes"),
                           mesa + QStringLiteral("crimes.shp"), QStringLiteral("--zone"), TestPaths::resources(u"/samples/mesa/zone.geojson"),
                           QStringLiteral("--quiet")};
    const QStringList evaluate{QStringLiteral("evaluate"), QStringLiteral("--cells"), cells, QStringLiteral("--policy"), QStringLiteral("greedy"),
                               QStringLiteral("--agents"), QStringLiteral("2"), QStringLiteral("--episodes"), QStringLiteral("2")};
    const QStringList study{QStringLiteral("study"), QStringLiteral("--cells"), cells, QStringLiteral("--agents"), QStringLiteral("2"),
                            QStringLiteral("--episodes"), QStringLiteral("1")};
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<QString>("target");
    QTest::newRow("evaluate --json") << (evaluate + QStringList{"--json", "%FULL%/metrics.json"}) << "metrics.json";
    QTest::newRow("evaluate --runs") << (evaluate + QStringList{"--runs", "%FULL%/runs.json"}) << "runs.json";
    QTest::newRow("study --json") << (study + QStringList{"--json", "%FULL%/study.json"}) << "study.json";
    QTest::newRow("study --csv") << (study + QStringList{"--csv", "%FULL%/study.csv"}) << "study.csv";
    QTest::newRow("study --table") << (study + QStringList{"--table", "%FULL%/study.md"}) << "study.md";
    QTest::newRow("trace --out") << QStringList{"trace", "--cells", cells, "--agents", "2", "--los", "6", "--init", "best", "--actions",
                                                "%WORK%/actions.json", "--out", "%FULL%/trace.json"}
                                 << "trace.json";
    QTest::newRow("grid --out") << (grid + QStringList{"--out", "%FULL%/cells.jsonl"}) << "cells.jsonl";
    QTest::newRow("grid --stats") << (grid + QStringList{"--out", "%WORK%/grid-cells.jsonl", "--stats", "%FULL%/stats.json"}) << "stats.json";
    QTest::newRow("grid --gpkg") << (grid + QStringList{"--out", "%WORK%/grid-cells.jsonl", "--gpkg", "%FULL%/grid.gpkg"}) << "grid.gpkg";
}

void TestFullDiskCli::smallOutputsFail()
{
    QFETCH(QStringList, args);
    QFETCH(QString, target);
    const TmpfsMount disk(64 * 1024);
    MOUNT_OR_SKIP(disk);
    QVERIFY(disk.fill());
    const QString full = disk.path(QStringLiteral("out"));
    QVERIFY(QDir().mkpath(full));
    for (QString &a : args)
        a.replace(QLatin1String("%FULL%"), full).replace(QLatin1String("%WORK%"), m_work.path());

    const auto run = patrol::test::runPatrol(args);
    QCOMPARE(run.exitCode, 1);
    // One line, naming the file and the reason; nothing printed as written.
    const QString err = run.err.trimmed();
    QVERIFY2(!err.contains(QLatin1Char('\n')), qPrintable(err));
    QVERIFY2(err.contains(target), qPrintable(err));
    QVERIFY2(err.contains(QLatin1String("No space left on device")), qPrintable(err));
    QVERIFY2(!run.out.contains(QLatin1String("wrote")), qPrintable(run.out));
    // No empty (or partial) file at the target, and no temporary file left beside it.
    QVERIFY2(QDir(full).entryList(QDir::Files | QDir::Hidden | QDir::System).isEmpty(), qPrintable(QDir(full).entryList(QDir::Files | QDir::Hidden).join(' ')));
}

void TestFullDiskCli::appendLeavesNoTornLine()
{
    // A record of about 1 KB appended until the disk is full: the one that does not fit fails with
    // the reason, and the file keeps exactly the whole records before it.
    const TmpfsMount disk(64 * 1024);
    MOUNT_OR_SKIP(disk);
    const patrol::RunFolder folder(disk.path(QString()));
    QJsonObject record{{QStringLiteral("type"), QStringLiteral("iteration")}, {QStringLiteral("pad"), QString(1000, QLatin1Char('p'))}};
    record[QStringLiteral("iteration")] = 0;
    folder.appendMetrics(record);
    QVERIFY(disk.fill());
    int appended = 1;
    QString message;
    for (int k = 1; k < 100 && message.isEmpty(); ++k) {
        record[QStringLiteral("iteration")] = k;
        try {
            folder.appendMetrics(record);
            ++appended;
        } catch (const patrol::PatrolError &e) {
            message = e.message();
        }
    }
    QVERIFY2(message.contains(folder.metricsPath()) && message.contains(QLatin1String("No space left on device")), qPrintable(message));
    // The first record's page had room for more whole records, then for a part of one only.
    QVERIFY(appended >= 2);
    QFile f(folder.metricsPath());
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QByteArray bytes = f.readAll();
    QVERIFY(bytes.endsWith('\n'));
    const QList<QByteArray> lines = bytes.trimmed().split('\n');
    QCOMPARE(lines.size(), appended);
    for (int k = 0; k < lines.size(); ++k)
        QCOMPARE(QJsonDocument::fromJson(lines[k]).object().value(QStringLiteral("iteration")).toInt(), k);
}

void TestFullDiskCli::trainingStopsAtTheFirstLostRecord()
{
    // Training into a run folder whose disk fills up after the first checkpoint: the run stops
    // with one line naming the file it could not write, every record kept is whole, and the last
    // checkpoint written is whole (a --resume starts from it once there is room).
    const TmpfsMount disk(64 * 1024 * 1024);
    MOUNT_OR_SKIP(disk);
    const QString cells = m_work.filePath(QStringLiteral("hotspot.jsonl"));
    patrol::testing::hotspotGrid().writeJsonl(cells);
    const QString runDir = disk.path(QStringLiteral("run"));
    QProcess train;
    train.start(TestPaths::binaryDir(u"/patrol"),
                {QStringLiteral("train"), QStringLiteral("--cells"), cells, QStringLiteral("--agents"), QStringLiteral("3"), QStringLiteral("--los"),
                 QStringLiteral("1"), QStringLiteral("--init"), QStringLiteral("random"), QStringLiteral("--env-steps"), QString::number(200 * 32 * 50),
                 QStringLiteral("--eval-every"), QStringLiteral("1000"), QStringLiteral("--checkpoint-every"), QStringLiteral("1"), QStringLiteral("--set"),
                 QStringLiteral("episodes_per_iteration=32"), QStringLiteral("--set"), QStringLiteral("epochs=1"), QStringLiteral("--set"),
                 QStringLiteral("minibatch_steps=800"), QStringLiteral("--set"), QStringLiteral("evaluation_episodes=4"), QStringLiteral("--out"), runDir});
    QVERIFY(train.waitForStarted());
    const QString checkpoint = patrol::Trainer::checkpointPath(runDir);
    QTRY_VERIFY_WITH_TIMEOUT(QFile::exists(checkpoint), 60000);
    QVERIFY(disk.fill());
    QVERIFY(train.waitForFinished(60000));
    QCOMPARE(train.exitStatus(), QProcess::NormalExit);
    QCOMPARE(train.exitCode(), 1);
    const QString err = QString::fromUtf8(train.readAllStandardError()).trimmed();
    QVERIFY2(!err.contains(QLatin1Char('\n')), qPrintable(err));
    QVERIFY2(err.contains(runDir) && err.contains(QLatin1String("No space left on device")), qPrintable(err));

    const patrol::RunFolder folder(runDir);
    int last = 0;
    folder.forEachMetrics([&](const QJsonObject &o, int) { last = std::max(last, o.value(QStringLiteral("iteration")).toInt()); });
    QVERIFY2(last < 200, "the run went on after the disk was full");
    const int saved = patrol::Checkpoint::readState(checkpoint).iteration;
    QVERIFY(saved >= 1 && saved <= last + 1);
    // No temporaries left; the run folder's lock file stays by design (see RunFolderLock).
    QStringList left = QDir(runDir).entryList({QStringLiteral("*.tmp"), QStringLiteral(".*")}, QDir::Files | QDir::Hidden);
    left.removeAll(QFileInfo(patrol::RunFolderLock::lockPath(runDir)).fileName());
    QVERIFY2(left.isEmpty(), qPrintable(left.join(QLatin1Char(' '))));
}

QTEST_GUILESS_MAIN(TestFullDiskCli)
#include "TestFullDiskCli.moc"
