#include "SweepRunner.h"

#include "Feedback.h"
#include "PatrolError.h"
#include "SweepFolder.h"
#include "learn/RunFolder.h"
#include "learn/TrainerArguments.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>

namespace patrol {

QString toString(SweepRunOutcome outcome)
{
    switch (outcome) {
    case SweepRunOutcome::Skipped: return QStringLiteral("skipped");
    case SweepRunOutcome::Finished: return QStringLiteral("finished");
    case SweepRunOutcome::Interrupted: return QStringLiteral("interrupted");
    }
    return QString();
}

SweepRunReport SweepRunner::runOne(const SweepFolder &sweep, int index, const Options &options)
{
    SweepRunReport report;
    const SweepEntry &entry = sweep.entry(index);
    if (sweep.isDone(index))
        return report;
    const QString dir = sweep.runDir(index);
    const RunFolder folder(dir);
    if (QFileInfo::exists(dir) && !sweep.runMatchesEntry(index)) {
        // A run of another configuration (the sweep was planned again): it cannot be resumed.
        const auto lock = RunFolderLock::acquire(dir);
        for (const QString &file : {folder.checkpointPath(), folder.previousCheckpointPath(), folder.bestCheckpointPath(), folder.configPath(), folder.metricsPath(),
                                    folder.timingPath(), folder.statusPath(), sweep.doneMarkerPath(index)})
            if (QFileInfo::exists(file) && !QFile::remove(file))
                throw PatrolError(QStringLiteral("%1: cannot remove the file of an earlier configuration").arg(file));
    }
    report.resumed = QFileInfo::exists(folder.checkpointPath());
    if (!report.resumed)
        sweep.writeEntry(index);

    QStringList args = entry.trainArguments(sweep.spec().set);
    args << QStringLiteral("--cells") << sweep.spec().cellsPath << QStringLiteral("--out") << dir << QStringLiteral("--threads")
         << QString::number(std::max(1, options.threads));
    if (report.resumed)
        args << QStringLiteral("--resume");
    TrainerSettings settings = trainerSettingsFromArguments(args, true);
    tuneForTraining(settings.intraOpThreads());
    Trainer trainer(settings);
    report.startIteration = trainer.iteration();
    if (options.recordCallback)
        trainer.setRecordCallback(options.recordCallback);
    if (options.started)
        options.started(trainer, report.resumed);

    const RunStatusMarker marker = folder.beginSession(trainer.iteration());
    try {
        report.result = trainer.run(options.feedback);
    } catch (const std::exception &e) {
        const PatrolError *patrolError = dynamic_cast<const PatrolError *>(&e);
        try {
            folder.endSession(marker, RunStatus::Failed, patrolError ? patrolError->message() : QString::fromLocal8Bit(e.what()).section(QLatin1Char('\n'), 0, 0));
        } catch (const PatrolError &) {
            // The training error is the one to report.
        }
        throw;
    }
    folder.endSession(marker, report.result.canceled ? RunStatus::Canceled : RunStatus::Finished);
    if (report.result.canceled) {
        report.outcome = SweepRunOutcome::Interrupted;
        return report;
    }
    sweep.writeDone(index, QJsonObject{{QStringLiteral("index"), index},
                                       {QStringLiteral("iterations"), report.result.iterations},
                                       {QStringLiteral("env_steps"), static_cast<double>(report.result.envSteps)},
                                       {QStringLiteral("best_checkpoint"), QFileInfo(report.result.bestCheckpointPath).fileName()}});
    report.outcome = SweepRunOutcome::Finished;
    return report;
}

} // namespace patrol
