#include "SlurmScripts.h"

#include "PatrolError.h"
#include "SafeWrite.h"
#include "SweepFolder.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QRegularExpression>

namespace patrol {

namespace {

// Single-quoted for bash.
QString slurmShellQuote(const QString &s)
{
    return QLatin1Char('\'') + QString(s).replace(QLatin1Char('\''), QStringLiteral("'\\''")) + QLatin1Char('\'');
}

void writeSlurmScript(const QString &path, const QString &text)
{
    writeFileAtomically(path, text.toUtf8(), QStringLiteral("%1: cannot write").arg(path));
    if (!QFile::setPermissions(path, QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner | QFile::ReadGroup | QFile::ExeGroup
                                         | QFile::ReadOther | QFile::ExeOther))
        throw PatrolError(QStringLiteral("%1: cannot make it executable").arg(path));
}

} // namespace

bool SlurmScripts::isSlurmTime(const QString &text)
{
    static const QRegularExpression re(QStringLiteral("^(\\d+-)?\\d+(:\\d{1,2}){0,2}$"));
    return re.match(text).hasMatch();
}

QString SlurmScripts::arrayList(const QList<int> &indices, int offset)
{
    QStringList ranges;
    for (qsizetype i = 0; i < indices.size();) {
        qsizetype j = i;
        while (j + 1 < indices.size() && indices[j + 1] == indices[j] + 1)
            ++j;
        const int a = indices[i] - offset, b = indices[j] - offset;
        ranges << (a == b ? QString::number(a) : QStringLiteral("%1-%2").arg(a).arg(b));
        i = j + 1;
    }
    return ranges.join(QLatin1Char(','));
}

std::optional<int> SlurmScripts::readMaxArraySize()
{
    QProcess scontrol;
    scontrol.start(QStringLiteral("scontrol"), {QStringLiteral("show"), QStringLiteral("config")});
    if (!scontrol.waitForStarted(5000))
        return std::nullopt;
    if (!scontrol.waitForFinished(15000) || scontrol.exitCode() != 0) {
        scontrol.kill();
        scontrol.waitForFinished(1000);
        return std::nullopt;
    }
    static const QRegularExpression re(QStringLiteral("^MaxArraySize\\s*=\\s*(\\d+)"), QRegularExpression::MultilineOption);
    const auto m = re.match(QString::fromUtf8(scontrol.readAllStandardOutput()));
    if (!m.hasMatch())
        return std::nullopt;
    const int v = m.captured(1).toInt();
    return v > 0 ? std::optional<int>(v) : std::nullopt;
}

SlurmEmitResult SlurmScripts::write(const SweepFolder &sweep, const SlurmOptions &o)
{
    if (o.maxParallel < 0)
        throw PatrolError(QStringLiteral("--max-parallel: expected a number of tasks >= 1"));
    if (o.cpusPerTask < 1)
        throw PatrolError(QStringLiteral("--cpus-per-task: expected a number of CPUs >= 1"));
    if (!o.time.isEmpty() && !isSlurmTime(o.time))
        throw PatrolError(QStringLiteral("--time: expected HH:MM:SS (or D-HH:MM:SS, MM:SS, minutes), got \"%1\"").arg(o.time));
    for (const QString &line : o.extraSbatch)
        if (line.contains(QLatin1Char('\n')) || !line.trimmed().startsWith(QLatin1Char('-')))
            throw PatrolError(QStringLiteral("--extra-sbatch: expected one sbatch option such as --mem=4G, got \"%1\"").arg(line));
    if (o.patrolExecutable.isEmpty() || !QFileInfo(o.patrolExecutable).isExecutable())
        throw PatrolError(QStringLiteral("emit-slurm: the patrol program %1 is not executable").arg(o.patrolExecutable));
    const int maxArraySize = std::max(1, o.maxArraySize.value_or(1001));

    SlurmEmitResult result;
    for (const SweepEntry &e : sweep.entries())
        if (!o.onlyMissing || sweep.status(e.index).needsRun())
            result.indices << e.index;
    // Parts: task ids must stay below MaxArraySize, so each part covers indices
    // [offset, offset + MaxArraySize).
    for (int index : result.indices) {
        const int offset = (index / maxArraySize) * maxArraySize;
        if (result.parts.isEmpty() || (result.parts.last().first() / maxArraySize) * maxArraySize != offset)
            result.parts.append(QList<int>());
        result.parts.last() << index;
    }

    const QString dir = QFileInfo(sweep.path()).absoluteFilePath();
    if (!QDir().mkpath(QDir(dir).filePath(QStringLiteral("logs"))))
        throw PatrolError(QStringLiteral("%1: cannot create the logs folder").arg(dir));
    const QString throttle = o.maxParallel > 0 ? QStringLiteral("%%1").arg(o.maxParallel) : QString();
    QString common;
    if (!o.time.isEmpty())
        common += QStringLiteral("#SBATCH --time=%1\n").arg(o.time);
    if (!o.partition.isEmpty())
        common += QStringLiteral("#SBATCH --partition=%1\n").arg(o.partition);
    common += QStringLiteral("#SBATCH --cpus-per-task=%1\n").arg(o.cpusPerTask);
    for (const QString &line : o.extraSbatch)
        common += QStringLiteral("#SBATCH %1\n").arg(line.trimmed());

    const QString firstArray = result.parts.isEmpty() ? QStringLiteral("0") : arrayList(result.parts.first(), (result.parts.first().first() / maxArraySize) * maxArraySize);
    QString array = QStringLiteral("#!/bin/bash\n"
                                   "# One task per run of the sweep %1 (patrol sweep emit-slurm).\n"
                                   "#SBATCH --job-name=patrol-sweep\n"
                                   "#SBATCH --array=%2%3\n"
                                   "#SBATCH --signal=B:USR1@120\n"
                                   "#SBATCH --requeue\n"
                                   "#SBATCH --open-mode=append\n"
                                   "#SBATCH --output=%4/logs/%A_%a.out\n")
                        .arg(dir, firstArray, throttle, dir);
    array += common;
    array += QStringLiteral(
                 "\n"
                 "# submit.sh sets PATROL_SWEEP_OFFSET for the parts of a sweep larger than MaxArraySize.\n"
                 "index=$(( ${PATROL_SWEEP_OFFSET:-0} + SLURM_ARRAY_TASK_ID ))\n"
                 "echo \"patrol sweep: run $index, task ${SLURM_ARRAY_JOB_ID}_${SLURM_ARRAY_TASK_ID}, restart ${SLURM_RESTART_COUNT:-0}, $(date -u +%FT%TZ)\"\n"
                 "%1 sweep run-one %2 --index \"$index\" --threads \"${SLURM_CPUS_PER_TASK:-%3}\" &\n"
                 "pid=$!\n"
                 "# Slurm signals the batch shell (B:USR1 before the time limit, scancel --signal=USR1 --batch):\n"
                 "# the run writes a checkpoint and exits %4.\n"
                 "trap 'kill -USR1 \"$pid\" 2>/dev/null' USR1 TERM\n"
                 "while :; do\n"
                 "    wait \"$pid\"; rc=$?\n"
                 "    if [ \"$rc\" -le 128 ] || ! kill -0 \"$pid\" 2>/dev/null; then break; fi\n"
                 "done\n"
                 "if [ \"$rc\" -gt 128 ]; then wait \"$pid\" 2>/dev/null; rc=$?; fi\n"
                 "if [ \"$rc\" -eq %4 ]; then\n"
                 "    echo \"patrol sweep: run $index checkpointed, requeueing\"\n"
                 "    scontrol requeue \"${SLURM_ARRAY_JOB_ID}_${SLURM_ARRAY_TASK_ID}\"\n"
                 "fi\n"
                 "exit \"$rc\"\n")
                 .arg(slurmShellQuote(o.patrolExecutable), slurmShellQuote(dir), QString::number(o.cpusPerTask), QString::number(kSweepRequeueExitCode));

    QString merge = QStringLiteral("#!/bin/bash\n"
                                   "# The merge of the sweep %1, after its array tasks (afterany).\n"
                                   "#SBATCH --job-name=patrol-sweep-merge\n"
                                   "#SBATCH --output=%1/logs/merge_%j.out\n")
                        .arg(dir);
    merge += common;
    merge += QStringLiteral("\nexec %1 sweep merge %2\n").arg(slurmShellQuote(o.patrolExecutable), slurmShellQuote(dir));

    QString submit = QStringLiteral("#!/bin/bash\n"
                                    "# Submits the sweep %1: the array (%2 task(s) in %3 part(s)), then the merge.\n"
                                    "set -euo pipefail\n"
                                    "cd %4\n")
                         .arg(dir, QString::number(result.indices.size()), QString::number(result.parts.size()), slurmShellQuote(dir));
    if (result.indices.isEmpty()) {
        submit += QStringLiteral("echo \"nothing to submit: every run of the sweep is done or running\"\nexit 0\n");
    } else {
        submit += QStringLiteral("deps=\"\"\nprevious=\"\"\n");
        for (const QList<int> &part : result.parts) {
            const int offset = (part.first() / maxArraySize) * maxArraySize;
            submit += QStringLiteral("id=$(sbatch --parsable --array=%1%2 --export=ALL,PATROL_SWEEP_OFFSET=%3 ${previous:+--dependency=afterany:$previous} array.sbatch)\n"
                                     "id=${id%%;*}\n"
                                     "echo \"array job $id: runs %4\"\n"
                                     "previous=$id\ndeps=\"$deps:$id\"\n")
                          .arg(arrayList(part, offset), throttle, QString::number(offset), arrayList(part, 0));
        }
        submit += QStringLiteral("merge=$(sbatch --parsable --dependency=afterany$deps merge.sbatch)\n"
                                 "merge=${merge%%;*}\n"
                                 "echo \"merge job $merge\"\n");
    }
    const QString arrayPath = QDir(dir).filePath(QStringLiteral("array.sbatch"));
    const QString mergePath = QDir(dir).filePath(QStringLiteral("merge.sbatch"));
    const QString submitPath = QDir(dir).filePath(QStringLiteral("submit.sh"));
    writeSlurmScript(arrayPath, array);
    writeSlurmScript(mergePath, merge);
    writeSlurmScript(submitPath, submit);
    result.files = QStringList{arrayPath, mergePath, submitPath};
    return result;
}

} // namespace patrol
