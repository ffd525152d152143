#include "OutputSet.h"

#include "PartialFile.h"
#include "PatrolError.h"
#include "SafeWrite.h"

#include <QFile>
#include <QFileInfo>

#include <cerrno>
#include <cstdio>
#include <unistd.h>

namespace patrol {

struct OutputSet::Entry
{
    QString target; // the regular file replaced; empty for the standard output
    QString context;
    std::unique_ptr<PartialFile> temporary;
    QByteArray standardOutput;
    QString backup; // a hard link to the previous target, to put it back
    bool renamed = false;
};

OutputSet::OutputSet() = default;

OutputSet::~OutputSet()
{
    for (const auto &e : m_entries)
        if (!e->backup.isEmpty())
            QFile::remove(e->backup);
}

void OutputSet::claim(const QString &target, const QString &context)
{
    for (const auto &e : m_entries) {
        if (e->target == target)
            throw PatrolError(QStringLiteral("%1: %2 is named by two outputs of the same command").arg(context, target.isEmpty() ? QStringLiteral("-") : target));
    }
}

bool OutputSet::writesStandardOutput() const
{
    for (const auto &e : m_entries)
        if (e->target.isEmpty())
            return true;
    return false;
}

void OutputSet::add(const QString &path, const QByteArray &bytes, const QString &context)
{
    auto entry = std::make_unique<Entry>();
    entry->context = context;
    if (isStandardOutput(path)) {
        claim(QString(), context);
        entry->standardOutput = bytes;
    } else {
        entry->target = regularWriteTarget(path, context);
        claim(entry->target, context);
        if (!QFileInfo(entry->target).absoluteDir().exists())
            throw PatrolError(QStringLiteral("%1: the folder %2 does not exist").arg(context, QFileInfo(entry->target).absolutePath()));
        entry->temporary = std::make_unique<PartialFile>(entry->target, QStringLiteral("tmp"));
        appendToFile(entry->temporary->path(), bytes, context);
    }
    m_entries.push_back(std::move(entry));
}

QString OutputSet::addWrittenByName(const QString &path, const QString &suffix, const QString &context)
{
    auto entry = std::make_unique<Entry>();
    entry->context = context;
    entry->target = regularWriteTarget(path, context);
    claim(entry->target, context);
    entry->temporary = std::make_unique<PartialFile>(entry->target, suffix);
    const QString temporaryPath = entry->temporary->path();
    m_entries.push_back(std::move(entry));
    return temporaryPath;
}

void OutputSet::commit()
{
    // Everything reaches the disk before any name changes.
    for (const auto &e : m_entries)
        if (e->temporary)
            syncFileAndFolder(e->temporary->path(), e->context);
    for (const auto &e : m_entries) {
        if (!e->temporary)
            continue;
        if (QFileInfo::exists(e->target)) {
            const QFileInfo info(e->target);
            const QString backup = info.absoluteDir().filePath(QStringLiteral(".%1.%2.partial.previous").arg(info.fileName()).arg(::getpid()));
            QFile::remove(backup);
            // A file system without hard links gives no way back for this one; it is still replaced.
            if (::link(e->target.toLocal8Bit().constData(), backup.toLocal8Bit().constData()) == 0)
                e->backup = backup;
        }
        try {
            e->temporary->commit(e->context);
            e->renamed = true;
        } catch (const PatrolError &) {
            for (const auto &done : m_entries) {
                if (!done->renamed)
                    continue;
                if (!done->backup.isEmpty())
                    ::rename(done->backup.toLocal8Bit().constData(), done->target.toLocal8Bit().constData());
                else
                    QFile::remove(done->target);
                done->backup.clear();
            }
            throw;
        }
    }
    for (const auto &e : m_entries) {
        if (!e->backup.isEmpty())
            QFile::remove(e->backup);
        e->backup.clear();
    }
    for (const auto &e : m_entries) {
        if (e->temporary)
            continue;
        std::fflush(stdout);
        if (std::fwrite(e->standardOutput.constData(), 1, size_t(e->standardOutput.size()), stdout) != size_t(e->standardOutput.size()) || std::fflush(stdout) != 0)
            throw PatrolError(QStringLiteral("%1: the standard output: %2").arg(e->context, systemError(errno)));
    }
}

} // namespace patrol
