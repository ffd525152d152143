#include "TrainCommand.h"

#include "CliCommand.h"
#include "StopSignals.h"

#include "Feedback.h"
#include "EvaluateCommand.h"
#include "PatrolError.h"
#include "learn/RunFolder.h"
#include "learn/TrainerArguments.h"

#include <QDir>

#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTextStream>

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <thread>
#include <unistd.h>

namespace patrol::cli {

namespace {

// The shell's code for a run stopped by a signal (128 + SIGINT): a script can tell it from a
// finished run (0) and resume it.
constexpr int kInterruptedExitCode = 130;

QString duration(double seconds)
{
    if (!(seconds >= 0) || seconds > 1e7)
        return QStringLiteral("--");
    const long long s = static_cast<long long>(seconds);
    if (s >= 3600)
        return QStringLiteral("%1h%2m").arg(s / 3600).arg((s % 3600) / 60, 2, 10, QLatin1Char('0'));
    return QStringLiteral("%1m%2s").arg(s / 60).arg(s % 60, 2, 10, QLatin1Char('0'));
}

} // namespace

QString TrainCommand::usage()
{
    return QStringLiteral(
        "Usage: patrol train --cells cells.jsonl --out RUN_DIR [options]\n"
        "  --algo vdppo|ippo|mappo   algorithm (vdppo)\n"
        "  --preset lean|paper       hyperparameter preset (lean)\n"
        "  --mixer qmix|vdn          VDPPO mixer (the preset's: paper qmix, lean vdn)\n"
        "  --agents N --los L        patrols (5) and line of sight (3)\n"
        "  --init best|random|hybrid start positions (best)\n"
        "  --nu -25 --alpha 5 --eta 10   reward parameters\n"
        "  --env-steps N             training budget (the preset's)\n"
        "  --episodes E              episodes per iteration (the preset's)\n"
        "  --epochs K --lr X         update epochs and Adam learning rate (the preset's)\n"
        "  --eval-every K            evaluation period in iterations (about 5 % of the run)\n"
        "  --checkpoint-every M      checkpoint period in iterations (the preset's)\n"
        "  --set KEY=JSON            any learn-config key (docs/training.md), e.g. --set gru_size=0\n"
        "                            --set encoder_layers=[128,128] --set entropy_coeff=0.02 (repeatable)\n"
        "  --seed S                  seed (1)\n"
        "  --threads T               update threads (1; see docs/training.md)\n"
        "  --thread-split S          actor-critic (actor and critic losses on two threads, T/2\n"
        "                            intra-op threads each) or intra-op (T libtorch threads) (actor-critic)\n"
        "  --resume [RUN_DIR]        continue the run (RUN_DIR or --out) from its checkpoint.pt\n"
        "                            (the run's own budget unless --env-steps is given)\n"
        "Ctrl-C, SIGTERM and SIGHUP write a checkpoint of the last complete iteration and exit with 130.\n");
}

TrainerSettings TrainCommand::parseSettings(const QStringList &args, bool requireOut)
{
    return trainerSettingsFromArguments(args, requireOut);
}

int TrainCommand::run(const QStringList &arguments)
{
    QTextStream out(stdout);
    QTextStream err(stderr);
    if (arguments.contains(QStringLiteral("--help")) || arguments.contains(QStringLiteral("-h"))) {
        out << usage();
        return 0;
    }
    try {
        auto settings = parseSettings(arguments, true);
        tuneForTraining(settings.intraOpThreads());
        Trainer trainer(settings);
        if (!trainer.resumeNotice().isEmpty()) {
            err << "patrol train: notice: " << trainer.resumeNotice() << "\n";
            err.flush();
        }
        const auto &s = trainer.settings();
        const bool tty = isatty(fileno(stdout));
        out << "patrol train: " << toString(s.learn.algorithm) << " preset " << s.learn.preset << ", N=" << s.scenario.agents
            << " L=" << s.scenario.lineOfSight << " " << startModeName(s.scenario.start) << ", "
            << s.learn.totalEnvSteps << " env steps (" << trainer.totalIterations() << " iterations), seed " << s.seed
            << ", threads " << s.threads
            << (s.resume ? QStringLiteral(", resumed at iteration %1 with %2 budget")
                               .arg(trainer.iteration())
                               .arg(s.budgetGiven ? QStringLiteral("the --env-steps") : QStringLiteral("the run's own"))
                         : QString())
            << "\n  run folder " << QFileInfo(s.runDir).absoluteFilePath() << "\n";
        out.flush();

        Feedback feedback;
        // SIGINT (Ctrl-C), SIGTERM (a scheduler, a shutdown) and SIGHUP (a closed terminal) all
        // stop the run at its last complete iteration, with a checkpoint to resume from.
        StopSignals stopSignals({SIGINT, SIGTERM, SIGHUP}, feedback);

        double lastW3 = -1.0, rate = 0.0, reward = 0.0;
        long long steps = trainer.envSteps();
        const long long total = s.learn.totalEnvSteps;
        auto printLine = [&] {
            const double eta = rate > 0 ? (total - steps) / rate : -1.0;
            QString line = QStringLiteral("%1/%2 env steps  %3 steps/s  ETA %4  reward %5  W3 %6")
                               .arg(steps).arg(total).arg(rate, 0, 'f', 0).arg(duration(eta)).arg(reward, 0, 'f', 1)
                               .arg(lastW3 < 0 ? QStringLiteral("--") : QString::number(lastW3, 'f', 3));
            if (tty)
                out << "\r" << line.leftJustified(100) << Qt::flush;
            else
                out << line << "\n" << Qt::flush;
        };
        trainer.setRecordCallback([&](const QJsonObject &r) {
            const QString type = r.value(QStringLiteral("type")).toString();
            if (type == QLatin1String("iteration")) {
                steps = r.value(QStringLiteral("env_steps")).toInteger();
                reward = r.value(QStringLiteral("reward_mean")).toDouble();
            } else if (type == QLatin1String("timing")) {
                const double now = r.value(QStringLiteral("env_steps_per_s")).toDouble();
                rate = rate > 0 ? 0.8 * rate + 0.2 * now : now;
                printLine();
            } else if (type == QLatin1String("evaluation")) {
                lastW3 = r.value(QStringLiteral("w3")).toDouble();
            } else if (type == QLatin1String("baseline")) {
                if (tty)
                    out << "\n";
                out << "greedy baseline: W3 " << r.value(QStringLiteral("w3")).toDouble() << "  W5 " << r.value(QStringLiteral("w5")).toDouble()
                    << "  W10 " << r.value(QStringLiteral("w10")).toDouble() << "  W20 " << r.value(QStringLiteral("w20")).toDouble() << "\n"
                    << Qt::flush;
            }
        });
        // status.json, as the studio writes it: running now; finished, canceled (Ctrl-C) or failed
        // at the end. A killed process leaves "running", which the run list reads as interrupted.
        const RunFolder folder(s.runDir);
        const RunStatusMarker marker = folder.beginSession(trainer.iteration());
        TrainResult result;
        try {
            result = trainer.run(&feedback);
        } catch (const std::exception &e) {
            stopSignals.release();
            const PatrolError *patrolError = dynamic_cast<const PatrolError *>(&e);
            try {
                folder.endSession(marker, RunStatus::Failed, patrolError ? patrolError->message() : errorLine(e));
            } catch (const PatrolError &) {
                // The training error is the one to report; an unwritable status.json follows from it.
            }
            throw;
        }
        stopSignals.release();
        folder.endSession(marker, result.canceled ? RunStatus::Canceled : RunStatus::Finished);
        if (tty)
            out << "\n";
        if (result.canceled) {
            out << "interrupted: checkpoint of iteration " << result.iterations << " written to " << result.checkpointPath
                << "\n  continue with: patrol train ... --out " << s.runDir << " --resume\n";
            return kInterruptedExitCode;
        }
        else
            out << "done: " << result.iterations << " iterations, " << result.envSteps << " env steps; final W3 "
                << result.lastEvaluation.w3 << " W5 " << result.lastEvaluation.w5 << " W10 " << result.lastEvaluation.w10
                << " W20 " << result.lastEvaluation.w20 << " entropy " << result.lastEvaluation.entropy << "\n  checkpoint "
                << result.checkpointPath << "\n";
        if (!result.bestCheckpointPath.isEmpty())
            out << "best evaluation: W3 " << result.bestEvaluation.w3 << " W5 " << result.bestEvaluation.w5 << " W10 "
                << result.bestEvaluation.w10 << " W20 " << result.bestEvaluation.w20 << " at iteration " << result.bestEvaluation.iteration
                << "\n  checkpoint " << result.bestCheckpointPath << " (patrol evaluate ... --policy " << s.runDir << " --best)\n";
        return 0;
    } catch (const PatrolError &e) {
        err << "patrol train: " << e.message() << "\n";
        return 1;
    } catch (const std::exception &e) {
        err << "patrol train: " << errorLine(e) << "\n";
        return 1;
    }
}

} // namespace patrol::cli
