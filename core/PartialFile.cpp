#include "PartialFile.h"

#include "PatrolError.h"
#include "SafeWrite.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>

#include <filesystem>

namespace patrol {

PartialFile::PartialFile(const QString &target, const QString &suffix)
{
    const QFileInfo info(target);
    m_target = info.absoluteFilePath();
    m_path = info.absoluteDir().filePath(QStringLiteral(".%1.%2.partial.%3").arg(info.fileName()).arg(QCoreApplication::applicationPid()).arg(suffix));
    QFile::remove(m_path); // left by a crashed write of the same process id
}

PartialFile::~PartialFile()
{
    if (!m_committed)
        QFile::remove(m_path);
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
