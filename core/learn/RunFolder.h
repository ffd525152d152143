#pragma once

#include "RunSummary.h"

#include <QJsonObject>
#include <QList>
#include <QString>

#include <functional>
#include <memory>
#include <optional>

namespace patrol {

// The one reader and writer of a training run's folder (docs/training.md):
//   config.json     what was trained: scenario, learn config, seed, threads, versions, cells
//   metrics.jsonl   one record a line: "baseline", "iteration" and "evaluation" records
//   timing.jsonl    one line per iteration: where its time went
//   status.json     RunStatusMarker: running / finished / canceled / interrupted / failed
//   checkpoint.pt   the latest checkpoint; best.pt the best periodic evaluation's
// Torch-free, so the studio's run list and the CLI read runs without libtorch. Every error names
// the file (and the line for a JSON-lines file).
class RunFolder
{
public:
    explicit RunFolder(QString dir);

    const QString &path() const { return m_dir; }
    QString configPath() const;
    QString metricsPath() const;
    QString timingPath() const;
    QString statusPath() const;
    QString checkpointPath() const;
    QString bestCheckpointPath() const;
    // checkpoint.pt as it was before the last checkpoint write: --resume's fallback.
    QString previousCheckpointPath() const;

    // config.json through QSaveFile; throws PatrolError naming `context` (the flag) and the folder.
    void writeConfig(const QJsonObject &config, const QString &context) const;
    // Throws PatrolError naming the file: missing, unreadable or not a JSON object.
    QJsonObject readConfig() const;

    // One compact JSON line appended; a line that cannot be written whole is cut off again (no
    // torn record) and throws PatrolError naming the file and the reason.
    void appendMetrics(const QJsonObject &record) const;
    void appendTiming(const QJsonObject &record) const;
    // Keeps the metrics and timing lines whose "iteration" is <= `iteration` (a resume drops what
    // came after its checkpoint); rewritten atomically.
    void truncateRecords(int iteration) const;
    // Deletes metrics and timing (a new run in the folder).
    void clearRecords() const;

    // Every non-empty line of metrics.jsonl (or timing.jsonl) with its line number; a missing file
    // has none. Throws PatrolError naming the file and the line for a line that is not an object.
    void forEachMetrics(const std::function<void(const QJsonObject &, int)> &record) const;
    void forEachTiming(const std::function<void(const QJsonObject &, int)> &record) const;
    // What the training curves show: the metrics records, then the timing records with
    // "type": "timing" added. Lines that are not JSON objects (a line cut short by a crash) are
    // left out.
    QList<QJsonObject> curveRecords() const;

    // std::nullopt without a status.json; throws PatrolError for an unreadable one.
    std::optional<RunStatusMarker> readStatus() const;
    // Through QSaveFile (stamps `updated`); throws PatrolError naming the file.
    void writeStatus(const RunStatusMarker &marker) const;
    // A training session starts at `iteration`: status running, the iteration added to segments.
    RunStatusMarker beginSession(int iteration) const;
    // The session ends: `marker` (from beginSession) with this status and message, written.
    void endSession(RunStatusMarker marker, RunStatus status, const QString &message = QString()) const;

    // Removes what a killed writer leaves behind: "*.tmp" and "*.partial.*" files (hidden ones too).
    // Only safe while this process holds the folder's RunFolderLock. Returns how many went.
    int removeStaleTemporaries() const;

private:
    QString file(const char *name) const;
    QString m_dir;
};

// An exclusive flock(2) on RUN_DIR/.patrol-train.lock, holding the owner's pid: two trainings on
// one run folder interleaved their metrics and mixed one run's config with another's checkpoint.
// The kernel drops the lock when the process ends, however it ends, so a crash leaves no stale
// lock; the file itself stays (removing it would race with the next taker).
class RunFolderLock
{
public:
    // Creates the lock file if needed. Throws PatrolError naming the folder and the holder's pid
    // when another holder (another process, or another lock of this one) has it.
    // `label` starts the errors: "--out" (patrol train) or "run folder" (the studio).
    static std::shared_ptr<RunFolderLock> acquire(const QString &dir, const QString &label = QStringLiteral("--out"));
    ~RunFolderLock();
    RunFolderLock(const RunFolderLock &) = delete;
    RunFolderLock &operator=(const RunFolderLock &) = delete;

    static QString lockPath(const QString &dir);

private:
    RunFolderLock() = default;
    int m_fd = -1;
};

} // namespace patrol
