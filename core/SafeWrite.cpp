#include "SafeWrite.h"

#include "PatrolError.h"

#include <QFileInfo>
#include <QSaveFile>

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <unistd.h>

namespace patrol {

namespace {

// EINVAL/ENOTSUP: the file system (or a special file) has no sync; that is not a lost write.
bool syncFailed(int fd)
{
    if (::fsync(fd) == 0)
        return false;
    return errno != EINVAL && errno != ENOTSUP && errno != EROFS;
}

void syncFolderOf(const QString &path, const QString &context)
{
    const QByteArray folder = QFileInfo(path).absolutePath().toLocal8Bit();
    const int fd = ::open(folder.constData(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0)
        return; // an unreadable folder that was writable: the rename is done, nothing to sync with
    const bool failed = syncFailed(fd);
    const int error = errno;
    ::close(fd);
    if (failed)
        throw PatrolError(QStringLiteral("%1: %2").arg(context, systemError(error)));
}

// Qt's error string for a failed buffered write is often empty or "Unknown error": errno, or a
// full disk when there is no more room, says what happened.
QString reasonOf(const QFileDevice &file, int error)
{
    if (error != 0)
        return systemError(error);
    const QString text = file.errorString();
    if (!text.isEmpty() && text != QLatin1String("Unknown error"))
        return text;
    return writeFailureReason(file.fileName());
}

} // namespace

QString regularWriteTarget(const QString &path, const QString &context)
{
    QFileInfo info(path);
    // Follow the chain of links by hand: a dangling link is written as the file it names.
    for (int depth = 0; info.isSymLink(); ++depth) {
        if (depth == 40)
            throw PatrolError(QStringLiteral("%1: too many levels of symbolic links").arg(context));
        QString next = info.symLinkTarget();
        if (next.isEmpty())
            break;
        info = QFileInfo(next);
    }
    const QString target = info.absoluteFilePath();
    struct stat st{};
    // stat() of the path itself too: /dev/stdout and /proc links lead to pipes that have no name.
    const QByteArray name = target.toLocal8Bit(), given = path.toLocal8Bit();
    if ((::stat(given.constData(), &st) == 0 && !S_ISREG(st.st_mode)) || (::stat(name.constData(), &st) == 0 && !S_ISREG(st.st_mode))) {
        const char *kind = S_ISDIR(st.st_mode) ? "a folder" : S_ISFIFO(st.st_mode) ? "a FIFO" : S_ISSOCK(st.st_mode) ? "a socket" : "a device";
        const QString what = target == QFileInfo(path).absoluteFilePath() || !info.exists() ? QStringLiteral("it is") : QStringLiteral("its link leads to %1,").arg(target);
        throw PatrolError(QStringLiteral("%1: %2 %3, not a regular file; refusing to replace it%4")
                              .arg(context, what, QLatin1String(kind),
                                   S_ISDIR(st.st_mode) ? QString() : QStringLiteral(" (write to - for the standard output)")));
    }
    return target;
}

QString systemError(int error)
{
    return QString::fromLocal8Bit(std::strerror(error));
}

QString writeFailureReason(const QString &path)
{
    struct statvfs fs{};
    const QByteArray folder = QFileInfo(path).absolutePath().toLocal8Bit();
    if (::statvfs(folder.constData(), &fs) == 0 && fs.f_bavail * fs.f_frsize < 65536)
        return systemError(ENOSPC);
    return QStringLiteral("the write was cut short (an I/O error or a quota)");
}

void commitSaveFile(QSaveFile &file, const QString &context)
{
    try {
        regularWriteTarget(file.fileName(), context);
    } catch (const PatrolError &) {
        file.cancelWriting();
        throw;
    }
    errno = 0;
    if (file.error() != QFileDevice::NoError || !file.flush()) {
        const int error = errno;
        const QString reason = reasonOf(file, error);
        file.cancelWriting();
        throw PatrolError(QStringLiteral("%1: %2").arg(context, reason));
    }
    if (file.handle() >= 0 && syncFailed(file.handle())) {
        const int error = errno;
        file.cancelWriting();
        throw PatrolError(QStringLiteral("%1: %2").arg(context, systemError(error)));
    }
    if (!file.commit())
        throw PatrolError(QStringLiteral("%1: %2").arg(context, reasonOf(file, 0)));
    syncFolderOf(file.fileName(), context);
}

void writeFileAtomically(const QString &path, const QByteArray &bytes, const QString &context)
{
    QSaveFile file(regularWriteTarget(path, context));
    if (!file.open(QIODevice::WriteOnly))
        throw PatrolError(QStringLiteral("%1: %2").arg(context, file.errorString()));
    errno = 0;
    if (file.write(bytes) != bytes.size()) {
        const QString reason = reasonOf(file, errno);
        file.cancelWriting();
        throw PatrolError(QStringLiteral("%1: %2").arg(context, reason));
    }
    commitSaveFile(file, context);
}

void appendToFile(const QString &path, const QByteArray &bytes, const QString &context)
{
    const QByteArray name = regularWriteTarget(path, context).toLocal8Bit();
    const int fd = ::open(name.constData(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0)
        throw PatrolError(QStringLiteral("%1: %2").arg(context, systemError(errno)));
    struct stat before{};
    if (::fstat(fd, &before) != 0) {
        const int error = errno;
        ::close(fd);
        throw PatrolError(QStringLiteral("%1: %2").arg(context, systemError(error)));
    }
    qint64 written = 0;
    int error = 0;
    while (written < bytes.size()) {
        const ssize_t n = ::write(fd, bytes.constData() + written, size_t(bytes.size() - written));
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0) {
            error = n < 0 ? errno : ENOSPC;
            break;
        }
        written += n;
    }
    if (error != 0) {
        // Cut the torn line off: the file ends with the last complete record, as before.
        if (written > 0 && ::ftruncate(fd, before.st_size) != 0)
            error = errno;
        ::close(fd);
        throw PatrolError(QStringLiteral("%1: %2").arg(context, systemError(error)));
    }
    if (::close(fd) != 0)
        throw PatrolError(QStringLiteral("%1: %2").arg(context, systemError(errno)));
}

void syncFileAndFolder(const QString &path, const QString &context)
{
    const QByteArray name = path.toLocal8Bit();
    const int fd = ::open(name.constData(), O_RDONLY | O_CLOEXEC);
    if (fd < 0)
        throw PatrolError(QStringLiteral("%1: %2").arg(context, systemError(errno)));
    const bool failed = syncFailed(fd);
    const int error = errno;
    ::close(fd);
    if (failed)
        throw PatrolError(QStringLiteral("%1: %2").arg(context, systemError(error)));
    syncFolderOf(path, context);
}

} // namespace patrol
