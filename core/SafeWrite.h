#pragma once

#include <QByteArray>
#include <QString>

class QSaveFile;

namespace patrol {

// Every file the project writes goes through these, so that a full disk, a quota or an I/O error
// is an error naming the file, never a silently truncated or empty file (QSaveFile::commit alone
// renames a temporary file whose buffered bytes could not be written: Qt only records that error
// for unbuffered writes).

// Writes `bytes` to `path` atomically: a temporary file beside it, written, flushed and fsync'ed,
// renamed onto `path`, then the folder fsync'ed so that the rename survives a power cut. Throws
// PatrolError "<context>: <reason>"; on failure `path` keeps its previous content.
void writeFileAtomically(const QString &path, const QByteArray &bytes, const QString &context);

// The same end for a QSaveFile the caller has opened and written to: flush, check, fsync, commit,
// fsync the folder. Throws PatrolError "<context>: <reason>"; the temporary file is discarded.
void commitSaveFile(QSaveFile &file, const QString &context);

// Appends `bytes` (one or more whole lines) to `path`, creating it. A write that cannot complete is
// undone (the file is cut back to its previous size), so no torn line is left for a reader. Throws
// PatrolError "<context>: <reason>".
void appendToFile(const QString &path, const QByteArray &bytes, const QString &context);

// fsync of the file at `path` (opened read-only) and of its folder; throws PatrolError
// "<context>: <reason>" for an I/O error. File systems that cannot sync (EINVAL) are accepted.
void syncFileAndFolder(const QString &path, const QString &context);

// The file a writer must replace for `path`: a symbolic link is followed (the file it names is
// written, the link stays), the same for every writer. Throws PatrolError "<context>: <reason>"
// when that file exists and is not a regular file (a device, FIFO, socket or folder): renaming a
// regular file over it would replace the device itself, and writing into it is no file output.
QString regularWriteTarget(const QString &path, const QString &context);

// The reason of the last failed system call (errno) in words, e.g. "No space left on device".
QString systemError(int error);

// Why a write to `path` failed when the writer (GDAL, a buffered stream) gave no reason: "No space
// left on device" when the file system holding it is full, else a generic cut-short write.
QString writeFailureReason(const QString &path);

} // namespace patrol
