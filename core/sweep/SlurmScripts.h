#pragma once

#include <QList>
#include <QString>
#include <QStringList>

#include <optional>

namespace patrol {

class SweepFolder;

// The exit code of a sweep run stopped by SIGUSR1 or SIGTERM after writing its checkpoint: 75,
// EX_TEMPFAIL of sysexits.h ("try again later"). array.sbatch requeues its task on it; a
// cluster may also list it in slurm.conf's RequeueExit.
constexpr int kSweepRequeueExitCode = 75;

// `patrol sweep emit-slurm`: array.sbatch, merge.sbatch and submit.sh in the sweep folder.
//   array.sbatch  one array task per run: --array=0-N%K, --signal=B:USR1@120, --requeue,
//                 logs/%A_%a.out; the batch shell forwards USR1/TERM to `patrol sweep run-one`,
//                 which checkpoints and exits 75, and the task requeues itself (scontrol requeue)
//   merge.sbatch  `patrol sweep merge`, submitted with --dependency=afterany on the arrays
//   submit.sh     sbatch --parsable for each array part, then the merge
// Arrays larger than MaxArraySize are split into parts of at most MaxArraySize tasks (task ids
// 0..size-1 plus the part's PATROL_SWEEP_OFFSET); each part waits for the previous one
// (afterany), so %K bounds the whole sweep.
struct SlurmOptions
{
    int maxParallel = 0;           // %K; 0: no throttle
    bool onlyMissing = false;      // only the runs that are not done and not running
    QString time;                  // --time HH:MM:SS (empty: the partition's default)
    QString partition;             // --partition
    int cpusPerTask = 1;           // --cpus-per-task, also run-one's --threads
    QStringList extraSbatch;       // more "#SBATCH ..." lines, e.g. "--mem=4G"
    QString patrolExecutable;      // absolute path of the patrol program the tasks run
    std::optional<int> maxArraySize; // the cluster's MaxArraySize (readMaxArraySize), default 1001
};

struct SlurmEmitResult
{
    QList<int> indices;            // the runs the array covers
    QList<QList<int>> parts;       // split by MaxArraySize
    QStringList files;
};

class SlurmScripts
{
public:
    // Throws PatrolError naming the option for a bad value or the file it cannot write.
    static SlurmEmitResult write(const SweepFolder &sweep, const SlurmOptions &options);
    // MaxArraySize from `scontrol show config`; nullopt when scontrol is absent or says nothing.
    static std::optional<int> readMaxArraySize();
    // "0-3", "1,4,7-9": Slurm's --array list for indices relative to `offset`.
    static QString arrayList(const QList<int> &indices, int offset);
    // Checks --time: HH:MM:SS, MM:SS, D-HH:MM:SS or minutes.
    static bool isSlurmTime(const QString &text);
};

} // namespace patrol
