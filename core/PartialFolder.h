#pragma once

#include <QDir>
#include <QString>

namespace patrol {

// A folder of outputs written beside its target under a temporary name (".<name>.<pid>.partial")
// and swapped onto it at the end, so that a failed or killed write never leaves a half-filled
// folder: the target keeps its previous content until the new one is complete. The temporary
// folder is removed on destruction unless committed; those of processes that no longer run are
// removed when the next write of the same target starts.
class PartialFolder
{
public:
    // Throws PatrolError "<context>: <reason>" when the target exists and is not a folder, or the
    // temporary folder cannot be created.
    PartialFolder(const QString &target, const QString &context);
    ~PartialFolder();
    PartialFolder(const PartialFolder &) = delete;
    PartialFolder &operator=(const PartialFolder &) = delete;

    const QString &path() const { return m_path; }     // where to write the files
    const QString &target() const { return m_target; } // the name they will have
    // Puts the folder in the target's place (the previous target is removed after the swap; a
    // failed swap puts it back). Throws PatrolError "<context>: <reason>".
    void commit();

private:
    void removeStale(const QDir &parent, const QString &name) const;

    QString m_target;
    QString m_path;
    QString m_context;
    bool m_committed = false;
};

} // namespace patrol
