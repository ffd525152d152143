#pragma once

#include <QByteArray>
#include <QString>

#include <memory>
#include <vector>

namespace patrol {

class PartialFile;

// The outputs of one command, committed together: each is written in full to a temporary file
// beside its target first, and only when every one is complete are they renamed onto their names.
// A rename that fails puts back the files already replaced, so a failed command leaves all its
// previous outputs, never a mix of old and new. "-" names the standard output, written last.
class OutputSet
{
public:
    OutputSet();
    ~OutputSet();
    OutputSet(const OutputSet &) = delete;
    OutputSet &operator=(const OutputSet &) = delete;

    // True for "-", the standard output.
    static bool isStandardOutput(const QString &path) { return path == QLatin1String("-"); }

    // Stages `bytes` for `path`; `context` starts every error ("--json out.json: cannot write").
    // Throws PatrolError: the target is not a regular file, a second output names the same file or
    // "-", or the temporary file cannot be written (a full disk).
    void add(const QString &path, const QByteArray &bytes, const QString &context);
    // Stages a file that a writer fills by name (GDAL drivers): returns the temporary path to create.
    QString addWrittenByName(const QString &path, const QString &suffix, const QString &context);
    bool writesStandardOutput() const;

    // Renames every staged file onto its target, then writes the standard-output part. Throws
    // PatrolError naming the output that failed; the targets keep their previous content.
    void commit();

private:
    struct Entry;
    void claim(const QString &target, const QString &context);
    std::vector<std::unique_ptr<Entry>> m_entries;
};

} // namespace patrol
