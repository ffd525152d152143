#include "RunFolder.h"

#include "PatrolError.h"
#include "SafeWrite.h"

#include <QCoreApplication>
#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>

#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

namespace patrol {

namespace {

void writeAtomically(const QString &path, const QByteArray &bytes, const QString &what)
{
    writeFileAtomically(path, bytes, QStringLiteral("%1: cannot be written").arg(what));
}

QJsonObject readObject(const QString &path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        throw PatrolError(QStringLiteral("%1: cannot be read (%2)").arg(path, f.errorString()));
    QJsonParseError error;
    const QJsonDocument doc = QJsonDocument::fromJson(f.readAll(), &error);
    if (error.error != QJsonParseError::NoError || !doc.isObject())
        throw PatrolError(QStringLiteral("%1: expected a JSON object (%2 at offset %3)")
                              .arg(path, error.error != QJsonParseError::NoError ? error.errorString() : QStringLiteral("not an object"))
                              .arg(error.offset));
    return doc.object();
}

void appendLine(const QString &path, const QJsonObject &o)
{
    // A line that does not fit is cut off again, so the file never holds a torn record.
    appendToFile(path, QJsonDocument(o).toJson(QJsonDocument::Compact) + '\n', QStringLiteral("run folder: cannot append to %1").arg(path));
}

void forEachLine(const QString &path, const std::function<void(const QJsonObject &, int)> &line)
{
    QFile f(path);
    if (!f.exists())
        return;
    if (!f.open(QIODevice::ReadOnly))
        throw PatrolError(QStringLiteral("%1: cannot be read (%2)").arg(path, f.errorString()));
    int number = 0;
    while (!f.atEnd()) {
        const QByteArray text = f.readLine().trimmed();
        ++number;
        if (text.isEmpty())
            continue;
        const QJsonDocument doc = QJsonDocument::fromJson(text);
        if (!doc.isObject())
            throw PatrolError(QStringLiteral("%1 line %2: expected a JSON object").arg(path).arg(number));
        line(doc.object(), number);
    }
}

void truncateLines(const QString &path, int iteration)
{
    QFile f(path);
    if (!f.exists())
        return;
    if (!f.open(QIODevice::ReadOnly))
        throw PatrolError(QStringLiteral("run folder: cannot read %1").arg(path));
    QByteArray kept;
    for (const QByteArray &line : f.readAll().split('\n')) {
        if (line.trimmed().isEmpty())
            continue;
        const auto doc = QJsonDocument::fromJson(line);
        if (doc.isObject() && doc.object().value(QStringLiteral("iteration")).toInt() <= iteration)
            kept += line + '\n';
    }
    f.close();
    writeAtomically(path, kept, QStringLiteral("run folder: %1").arg(path));
}

} // namespace

RunFolder::RunFolder(QString dir)
    : m_dir(std::move(dir))
{
}

QString RunFolder::file(const char *name) const
{
    return m_dir + QLatin1Char('/') + QLatin1String(name);
}

QString RunFolder::configPath() const { return file("config.json"); }
QString RunFolder::metricsPath() const { return file("metrics.jsonl"); }
QString RunFolder::timingPath() const { return file("timing.jsonl"); }
QString RunFolder::statusPath() const { return file("status.json"); }
QString RunFolder::checkpointPath() const { return file("checkpoint.pt"); }
QString RunFolder::bestCheckpointPath() const { return file("best.pt"); }
QString RunFolder::previousCheckpointPath() const { return file("checkpoint.previous.pt"); }

void RunFolder::writeConfig(const QJsonObject &config, const QString &context) const
{
    writeFileAtomically(configPath(), QJsonDocument(config).toJson(QJsonDocument::Indented),
                        QStringLiteral("%1 %2: cannot write config.json").arg(context, m_dir));
}

QJsonObject RunFolder::readConfig() const
{
    return readObject(configPath());
}

void RunFolder::appendMetrics(const QJsonObject &record) const
{
    appendLine(metricsPath(), record);
}

void RunFolder::appendTiming(const QJsonObject &record) const
{
    appendLine(timingPath(), record);
}

void RunFolder::truncateRecords(int iteration) const
{
    truncateLines(metricsPath(), iteration);
    truncateLines(timingPath(), iteration);
}

void RunFolder::clearRecords() const
{
    QFile::remove(metricsPath());
    QFile::remove(timingPath());
}

void RunFolder::forEachMetrics(const std::function<void(const QJsonObject &, int)> &record) const
{
    forEachLine(metricsPath(), record);
}

void RunFolder::forEachTiming(const std::function<void(const QJsonObject &, int)> &record) const
{
    forEachLine(timingPath(), record);
}

QList<QJsonObject> RunFolder::curveRecords() const
{
    QList<QJsonObject> records;
    for (const QString &path : {metricsPath(), timingPath()}) {
        QFile f(path);
        if (!f.open(QIODevice::ReadOnly))
            continue;
        const bool timing = path == timingPath();
        while (!f.atEnd()) {
            const QJsonDocument doc = QJsonDocument::fromJson(f.readLine().trimmed());
            if (!doc.isObject())
                continue;
            QJsonObject record = doc.object();
            if (timing)
                record[QStringLiteral("type")] = QStringLiteral("timing");
            records << record;
        }
    }
    return records;
}

std::optional<RunStatusMarker> RunFolder::readStatus() const
{
    const QString path = statusPath();
    if (!QFile::exists(path))
        return std::nullopt;
    return RunStatusMarker::fromJson(readObject(path), path);
}

void RunFolder::writeStatus(const RunStatusMarker &marker) const
{
    RunStatusMarker stamped = marker;
    stamped.updated = QDateTime::currentDateTimeUtc().toString(Qt::ISODate);
    writeAtomically(statusPath(), QJsonDocument(stamped.toJson()).toJson(QJsonDocument::Indented), statusPath());
}

RunStatusMarker RunFolder::beginSession(int iteration) const
{
    RunStatusMarker marker = readStatus().value_or(RunStatusMarker());
    marker.status = RunStatus::Running;
    marker.message.clear();
    marker.segments << iteration;
    writeStatus(marker);
    return marker;
}

void RunFolder::endSession(RunStatusMarker marker, RunStatus status, const QString &message) const
{
    marker.status = status;
    marker.message = message;
    writeStatus(marker);
}

int RunFolder::removeStaleTemporaries() const
{
    int removed = 0;
    const QDir dir(m_dir);
    for (const QFileInfo &info : dir.entryInfoList(QDir::Files | QDir::Hidden | QDir::System | QDir::NoDotAndDotDot)) {
        const QString name = info.fileName();
        if (!name.endsWith(QLatin1String(".tmp")) && !name.contains(QLatin1String(".partial.")))
            continue;
        if (QFile::remove(info.filePath()))
            ++removed;
    }
    return removed;
}

QString RunFolderLock::lockPath(const QString &dir)
{
    return QDir(dir).filePath(QStringLiteral(".patrol-train.lock"));
}

std::shared_ptr<RunFolderLock> RunFolderLock::acquire(const QString &dir, const QString &label)
{
    const QString path = lockPath(dir);
    const QByteArray native = QFile::encodeName(path);
    // O_NOFOLLOW: a symlink planted as the lock would make us truncate whatever it points at.
    const int fd = ::open(native.constData(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0644);
    if (fd < 0)
        throw PatrolError(QStringLiteral("%1 %2: cannot open the lock file %3 (%4)").arg(label, dir, path, QString::fromLocal8Bit(std::strerror(errno))));
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
        const int error = errno;
        char buffer[32] = {};
        const ssize_t n = ::pread(fd, buffer, sizeof buffer - 1, 0);
        ::close(fd);
        if (error != EWOULDBLOCK)
            throw PatrolError(QStringLiteral("%1 %2: cannot lock %3 (%4)").arg(label, dir, path, QString::fromLocal8Bit(std::strerror(error))));
        const QByteArray pid = QByteArray(buffer, n > 0 ? int(n) : 0).trimmed();
        throw PatrolError(QStringLiteral("%1 %2: the run folder is in use by another training (pid %3, lock %4): wait for it to end, or use another folder")
                              .arg(label, dir, pid.isEmpty() ? QStringLiteral("unknown") : QString::fromLatin1(pid), path));
    }
    const QByteArray pid = QByteArray::number(QCoreApplication::applicationPid()) + '\n';
    if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, pid.constData(), size_t(pid.size()), 0) != pid.size()) {
        // The lock holds without the pid; a second taker then says "pid unknown".
    }
    std::shared_ptr<RunFolderLock> lock(new RunFolderLock);
    lock->m_fd = fd;
    return lock;
}

RunFolderLock::~RunFolderLock()
{
    if (m_fd >= 0)
        ::close(m_fd); // releases the flock
}

} // namespace patrol
