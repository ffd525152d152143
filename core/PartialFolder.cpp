#include "PartialFolder.h"

#include "PartialFile.h"
#include "PatrolError.h"

#include <QCoreApplication>
#include <QFileInfo>

#include <filesystem>

namespace patrol {

namespace {

QString tempName(const QString &name, qint64 pid, const QString &kind)
{
    return QStringLiteral(".%1.%2.%3").arg(name).arg(pid).arg(kind);
}

void renameOrThrow(const QString &from, const QString &to, const QString &context)
{
    std::error_code error;
    std::filesystem::rename(from.toStdString(), to.toStdString(), error);
    if (error)
        throw PatrolError(QStringLiteral("%1: %2 cannot be renamed to %3: %4").arg(context, from, to, QString::fromStdString(error.message())));
}

} // namespace

PartialFolder::PartialFolder(const QString &target, const QString &context)
    : m_context(context)
{
    const QFileInfo info(target);
    m_target = info.absoluteFilePath();
    if (info.exists() && !info.isDir())
        throw PatrolError(QStringLiteral("%1: %2 exists and is not a folder").arg(context, m_target));
    const QDir parent = info.absoluteDir();
    if (!QDir().mkpath(parent.absolutePath()))
        throw PatrolError(QStringLiteral("%1: the folder %2 cannot be created").arg(context, parent.absolutePath()));
    removeStale(parent, info.fileName());
    m_path = parent.filePath(tempName(info.fileName(), QCoreApplication::applicationPid(), QStringLiteral("partial")));
    QDir(m_path).removeRecursively(); // left by a killed write of the same process id
    if (!QDir().mkpath(m_path))
        throw PatrolError(QStringLiteral("%1: the folder %2 cannot be created").arg(context, m_path));
}

PartialFolder::~PartialFolder()
{
    if (!m_committed)
        QDir(m_path).removeRecursively();
}

void PartialFolder::removeStale(const QDir &parent, const QString &name) const
{
    // ".<name>.<pid>.partial" and ".<name>.<pid>.old" of a process that no longer runs.
    const QString prefix = QStringLiteral(".%1.").arg(name);
    const QStringList entries = parent.entryList({prefix + QStringLiteral("*.partial"), prefix + QStringLiteral("*.old")},
                                                 QDir::Dirs | QDir::Hidden | QDir::NoDotAndDotDot);
    for (const QString &entry : entries)
        if (PartialFile::isLeftByEndedProcess(entry, prefix))
            QDir(parent.filePath(entry)).removeRecursively();
}

void PartialFolder::commit()
{
    const QFileInfo info(m_target);
    const QString old = info.absoluteDir().filePath(tempName(info.fileName(), QCoreApplication::applicationPid(), QStringLiteral("old")));
    const bool replacing = info.exists();
    if (replacing) {
        QDir(old).removeRecursively();
        renameOrThrow(m_target, old, m_context);
    }
    try {
        renameOrThrow(m_path, m_target, m_context);
    } catch (const PatrolError &) {
        if (replacing)
            renameOrThrow(old, m_target, m_context);
        throw;
    }
    m_committed = true;
    if (replacing)
        QDir(old).removeRecursively();
}

} // namespace patrol
