#pragma once

#include <QDir>
#include <QString>

namespace patrol {

// A file written beside its target under a temporary name (".<name>.<pid>.partial.<suffix>") and
// renamed onto it at the end, so that a failed write never leaves a half-written target. The
// temporary file is removed on destruction unless committed. For writers that need a path (GDAL
// drivers) rather than a QIODevice (QSaveFile).
class PartialFile
{
public:
    PartialFile(const QString &target, const QString &suffix);
    ~PartialFile();
    PartialFile(const PartialFile &) = delete;
    PartialFile &operator=(const PartialFile &) = delete;

    const QString &path() const { return m_path; }
    // For a folder entry "<prefix><pid>.…" (a temporary of a write by process pid): true when
    // that process no longer runs, so that the entry is a killed write's leftover.
    static bool isLeftByEndedProcess(const QString &entry, const QString &prefix);
    // Renames the temporary file onto the target; throws PatrolError "<context>: <reason>".
    void commit(const QString &context);

private:
    static void removeWithJournals(const QString &path);
    static void removeStalePartials(const QDir &folder, const QString &fileName);

    QString m_target;
    QString m_path;
    bool m_committed = false;
};

} // namespace patrol
