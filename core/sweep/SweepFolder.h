#pragma once

#include "SweepEntry.h"
#include "SweepRunStatus.h"
#include "SweepSpec.h"

#include <QJsonObject>
#include <QString>

#include <vector>

namespace patrol {

// A sweep's folder:
//   sweep.json      product version, the cells' sha256, the spec (cells made absolute)
//   manifest.tsv    index, config hash, then one column per parameter
//   runs/NNNN/      one training run folder per entry (config.json, metrics.jsonl, timing.jsonl,
//                   status.json, checkpoint.pt, best.pt) plus entry.json (index, hash, parameters)
//                   and DONE (the hash, written when the run has finished its budget)
//   logs/           the Slurm tasks' output (emit-slurm)
//   merged.*        patrol sweep merge
// Every file is written atomically (core/SafeWrite.h).
class SweepFolder
{
public:
    // Opens a planned sweep: reads sweep.json (throws PatrolError naming the file and key) and
    // checks that the cells file still has the sha256 it was planned with.
    explicit SweepFolder(const QString &dir);

    // Writes sweep.json and manifest.tsv for `spec` into `dir` (created). Planning again over an
    // existing sweep keeps its runs: a run whose hash is unchanged stays done or resumable.
    static SweepFolder plan(const SweepSpec &spec, const QString &dir);

    const QString &path() const { return m_dir; }
    const SweepSpec &spec() const { return m_spec; }
    const QString &cellsSha256() const { return m_cellsSha256; }
    const std::vector<SweepEntry> &entries() const { return m_entries; }
    // Throws PatrolError naming the sweep for an index outside the manifest.
    const SweepEntry &entry(int index) const;

    QString sweepJsonPath() const;
    QString manifestPath() const;
    QString runDir(int index) const;          // runs/NNNN
    QString doneMarkerPath(int index) const;  // runs/NNNN/DONE
    QString entryPath(int index) const;       // runs/NNNN/entry.json
    QString logsDir() const;

    // The DONE marker exists and holds this entry's hash.
    bool isDone(int index) const;
    // Written last, once the run has trained its whole budget.
    void writeDone(int index, const QJsonObject &summary) const;
    // entry.json holds this entry's hash (its checkpoint belongs to this configuration).
    bool runMatchesEntry(int index) const;
    void writeEntry(int index) const;

    SweepRunStatus status(int index) const;
    std::vector<SweepRunStatus> statuses() const;

    // manifest.tsv's text for these entries.
    static QString manifestText(const SweepSpec &spec, const std::vector<SweepEntry> &entries);

private:
    SweepFolder() = default;
    QString m_dir;
    SweepSpec m_spec;
    QString m_cellsSha256;
    std::vector<SweepEntry> m_entries;
};

} // namespace patrol
