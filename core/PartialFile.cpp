#include "PartialFile.h"

#include "PatrolError.h"
#include "SafeWrite.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>

#include <cerrno>
#include <filesystem>
#include <signal.h>

namespace patrol {

PartialFile::PartialFile(const QString &target, const QString &suffix)
{
    const QFileInfo info(regularWriteTarget(target, target));
    m_target = info.absoluteFilePath();
    m_path = info.absoluteDir().filePath(QStringLiteral(".%1.%2.partial.%3").arg(info.fileName()).arg(QCoreApplication::applicationPid()).arg(suffix));
    QFile::remove(m_path); // left by a crashed write of the same process id
    removeStalePartials(info.absoluteDir(), info.fileName());
}

PartialFile::~PartialFile()
{
    if (!m_committed)
        removeWithJournals(m_path);
}

void PartialFile::removeWithJournals(const QString &path)
{
    QFile::remove(path);
    // SQLite (GeoPackage) keeps its journal beside the file while a write is open.
    for (const char *journal : {"-journal", "-wal", "-shm"})
        QFile::remove(path + QLatin1String(journal));
}

void PartialFile::removeStalePartials(const QDir &folder, const QString &fileName)
{
    // ".<name>.<pid>.partial.*" of a process that no longer runs: a killed write of this target.
    const QString prefix = QStringLiteral(".%1.").arg(fileName);
    const QStringList names = folder.entryList({prefix + QStringLiteral("*.partial.*")}, QDir::Files | QDir::Hidden | QDir::System);
    for (const QString &name : names)
        if (isLeftByEndedProcess(name, prefix))
            QFile::remove(folder.filePath(name));
}

bool PartialFile::isLeftByEndedProcess(const QString &entry, const QString &prefix)
{
    bool ok = false;
    const qint64 pid = entry.mid(prefix.size()).section(QLatin1Char('.'), 0, 0).toLongLong(&ok);
    if (!ok || pid <= 0 || pid == QCoreApplication::applicationPid())
        return false;
    return ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH;
}

void PartialFile::commit(const QString &context)
{
    // The content reaches the disk before the name does: a power cut leaves the old file or the new
    // one, never a new name over unwritten blocks.
    syncFileAndFolder(m_path, context);
    std::error_code error;
    std::filesystem::rename(m_path.toStdString(), m_target.toStdString(), error);
    if (error)
        throw PatrolError(QStringLiteral("%1: %2").arg(context, QString::fromStdString(error.message())));
    m_committed = true;
    syncFileAndFolder(m_target, context);
}

} // namespace patrol
