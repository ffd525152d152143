#include "SweepCommand.h"

#include "EvaluateCommand.h"
#include "StopSignals.h"

#include "Feedback.h"
#include "PatrolError.h"
#include "sweep/SlurmScripts.h"
#include "sweep/SweepFolder.h"
#include "sweep/SweepMerge.h"
#include "sweep/SweepRunner.h"

#include <QDir>
#include <QFileInfo>
#include <QProcess>
#include <QTextStream>
#include <QThread>

#include <csignal>
#include <sys/prctl.h>
#include <map>
#include <memory>

namespace patrol::cli {

namespace {

// A run stopped by a signal exits with this code after its checkpoint: a scheduler requeues it.
constexpr int kRequeue = kSweepRequeueExitCode;

QString takeValue(const QStringList &args, int &k)
{
    return EvaluateCommand::takeValue(args, k);
}

int toInt(const QString &flag, const QString &text, int minimum)
{
    return EvaluateCommand::toInt(flag, text, minimum);
}

// The one positional argument (SWEEP_DIR or SPEC.json) of a sub-command.
QString positional(const QStringList &args, const QString &what)
{
    if (args.isEmpty() || args.first().startsWith(QLatin1String("--")))
        throw PatrolError(QStringLiteral("%1 is required (see patrol sweep --help)").arg(what));
    return args.first();
}

QString thisProgram()
{
    return QFileInfo(QStringLiteral("/proc/self/exe")).canonicalFilePath();
}

// The index of run-one: --index, else a scheduler's array index.
int indexFromEnvironment()
{
    const auto read = [](const char *name) -> std::optional<int> {
        const QByteArray v = qgetenv(name);
        if (v.isEmpty())
            return std::nullopt;
        bool ok = false;
        const int i = v.toInt(&ok);
        if (!ok || i < 0)
            throw PatrolError(QStringLiteral("%1=%2: expected an index >= 0").arg(QLatin1String(name), QString::fromLocal8Bit(v)));
        return i;
    };
    if (const auto task = read("SLURM_ARRAY_TASK_ID"))
        return *task + read("PATROL_SWEEP_OFFSET").value_or(0);
    if (const auto k8s = read("JOB_COMPLETION_INDEX"))
        return *k8s;
    throw PatrolError(QStringLiteral("--index: give --index I, or run it as a Slurm array task (SLURM_ARRAY_TASK_ID) or a Kubernetes "
                                     "indexed job (JOB_COMPLETION_INDEX)"));
}

} // namespace

QString SweepCommand::usage()
{
    return QStringLiteral(
        "Usage: patrol sweep <plan|run|run-one|status|merge|emit-slurm> ...\n"
        "  plan SPEC.json -o SWEEP_DIR     write sweep.json and manifest.tsv (one run per combination)\n"
        "  run SWEEP_DIR [--jobs K]        run the manifest here, K runs at a time (1), each with\n"
        "                                  cores/K update threads; done runs are skipped, partial ones resumed\n"
        "  run-one SWEEP_DIR [--index I] [--threads T]   one run into runs/NNNN; I defaults to\n"
        "                                  SLURM_ARRAY_TASK_ID (+ PATROL_SWEEP_OFFSET) or JOB_COMPLETION_INDEX,\n"
        "                                  T to SLURM_CPUS_PER_TASK or 1\n"
        "  status SWEEP_DIR                done, running, partial, failed or missing for each run\n"
        "  merge SWEEP_DIR                 evaluate each done run's best.pt on the spec's \"evaluate\" episodes;\n"
        "                                  merged.csv, merged.md, merged.tex, merged.json (mean ± sd, min, max over seeds)\n"
        "  emit-slurm SWEEP_DIR [--max-parallel K] [--only-missing] [--time HH:MM:SS] [--partition P]\n"
        "             [--cpus-per-task C] [--extra-sbatch LINE] [--max-array-size M]\n"
        "                                  array.sbatch, merge.sbatch and submit.sh (MaxArraySize from\n"
        "                                  scontrol show config unless --max-array-size)\n"
        "SIGUSR1, SIGTERM, SIGINT and SIGHUP stop a run at its last complete iteration with a checkpoint;\n"
        "run-one and run then exit with 75 (EX_TEMPFAIL: requeue me). 0: done, 1: an error.\n");
}

int SweepCommand::run(const QStringList &arguments)
{
    QTextStream out(stdout);
    QTextStream err(stderr);
    if (arguments.isEmpty() || arguments.first() == QLatin1String("--help") || arguments.first() == QLatin1String("-h")) {
        out << usage();
        return arguments.isEmpty() ? 1 : 0;
    }
    const QString sub = arguments.first();
    const QStringList rest = arguments.mid(1);
    if (rest.contains(QLatin1String("--help")) || rest.contains(QLatin1String("-h"))) {
        out << usage();
        return 0;
    }
    try {
        if (sub == QLatin1String("plan"))
            return plan(rest);
        if (sub == QLatin1String("run"))
            return runAll(rest);
        if (sub == QLatin1String("run-one"))
            return runOne(rest);
        if (sub == QLatin1String("status"))
            return status(rest);
        if (sub == QLatin1String("merge"))
            return merge(rest);
        if (sub == QLatin1String("emit-slurm"))
            return emitSlurm(rest);
        throw PatrolError(QStringLiteral("%1: unknown sub-command (expected plan, run, run-one, status, merge or emit-slurm)").arg(sub));
    } catch (const PatrolError &e) {
        err << "patrol sweep " << sub << ": " << e.message() << "\n";
        return 1;
    } catch (const std::exception &e) {
        err << "patrol sweep " << sub << ": " << errorLine(e) << "\n";
        return 1;
    }
}

int SweepCommand::plan(const QStringList &args)
{
    QTextStream out(stdout);
    const QString specPath = positional(args, QStringLiteral("SPEC.json"));
    QString dir;
    for (int k = 1; k < args.size(); ++k) {
        if (args[k] == QLatin1String("-o") || args[k] == QLatin1String("--out"))
            dir = takeValue(args, k);
        else
            throw PatrolError(QStringLiteral("%1: unknown option").arg(args[k]));
    }
    if (dir.isEmpty())
        throw PatrolError(QStringLiteral("-o: the sweep folder is required"));
    const SweepFolder sweep = SweepFolder::plan(SweepSpec::read(specPath), dir);
    int done = 0;
    for (const SweepEntry &e : sweep.entries())
        done += sweep.isDone(e.index) ? 1 : 0;
    out << "patrol sweep plan: " << sweep.entries().size() << " runs in " << QFileInfo(dir).absoluteFilePath() << " (manifest.tsv, sweep.json)";
    if (done > 0)
        out << "; " << done << " already done";
    out << "\n";
    return 0;
}

int SweepCommand::runOne(const QStringList &args)
{
    QTextStream out(stdout);
    const SweepFolder sweep(positional(args, QStringLiteral("SWEEP_DIR")));
    std::optional<int> index;
    std::optional<int> threads;
    for (int k = 1; k < args.size(); ++k) {
        if (args[k] == QLatin1String("--index"))
            index = toInt(args[k], takeValue(args, k), 0);
        else if (args[k] == QLatin1String("--threads"))
            threads = toInt(args[k], takeValue(args, k), 1);
        else
            throw PatrolError(QStringLiteral("%1: unknown option").arg(args[k]));
    }
    if (!index)
        index = indexFromEnvironment();
    if (!threads) {
        bool ok = false;
        const int slurm = qEnvironmentVariableIntValue("SLURM_CPUS_PER_TASK", &ok);
        threads = ok && slurm > 0 ? slurm : 1;
    }
    const SweepEntry &entry = sweep.entry(*index);
    if (sweep.isDone(*index)) {
        out << "patrol sweep run-one: run " << *index << " is done (DONE holds config hash " << entry.configHash << "), skipped\n";
        return 0;
    }
    Feedback feedback;
    StopSignals stopSignals({SIGUSR1, SIGTERM, SIGINT, SIGHUP}, feedback);
    SweepRunner::Options options;
    options.threads = *threads;
    options.feedback = &feedback;
    options.started = [&](const Trainer &trainer, bool resumed) {
        out << "patrol sweep run-one: run " << *index << " (" << entry.trainArguments(sweep.spec().set).join(QLatin1Char(' ')) << "), hash "
            << entry.configHash << ", threads " << *threads << ", "
            << (resumed ? QStringLiteral("resumed at iteration %1").arg(trainer.iteration()) : QStringLiteral("fresh")) << ", "
            << trainer.totalIterations() << " iterations\n  run folder " << QFileInfo(sweep.runDir(*index)).absoluteFilePath() << "\n"
            << Qt::flush;
    };
    options.recordCallback = [&](const QJsonObject &r) {
        if (r.value(QStringLiteral("type")).toString() == QLatin1String("evaluation"))
            out << "iteration " << r.value(QStringLiteral("iteration")).toInt() << ": W3 " << r.value(QStringLiteral("w3")).toDouble() << "\n"
                << Qt::flush;
    };
    const SweepRunReport report = SweepRunner::runOne(sweep, *index, options);
    stopSignals.release();
    if (report.outcome == SweepRunOutcome::Interrupted) {
        out << "patrol sweep run-one: run " << *index << " stopped by signal " << stopSignals.caught() << " at iteration "
            << report.result.iterations << "; checkpoint written, exit " << kRequeue << " (requeue to resume)\n";
        return kRequeue;
    }
    out << "patrol sweep run-one: run " << *index << " done: " << report.result.iterations << " iterations, " << report.result.envSteps
        << " env steps, best W3 " << report.result.bestEvaluation.w3 << "\n";
    return 0;
}

int SweepCommand::runAll(const QStringList &args)
{
    QTextStream out(stdout);
    const QString dir = positional(args, QStringLiteral("SWEEP_DIR"));
    const SweepFolder sweep(dir);
    int jobs = 1;
    for (int k = 1; k < args.size(); ++k) {
        if (args[k] == QLatin1String("--jobs"))
            jobs = toInt(args[k], takeValue(args, k), 1);
        else
            throw PatrolError(QStringLiteral("%1: unknown option").arg(args[k]));
    }
    // Each run is a `patrol sweep run-one` process, as on a cluster: libtorch's thread pool and the
    // malloc tuning are per process, so K runs in one process could not each get their threads, and
    // a stop signal reaches every run, which writes its own checkpoint.
    const int cores = std::max(1, QThread::idealThreadCount());
    const int threads = std::max(1, cores / jobs);
    QList<int> queue;
    int skipped = 0;
    for (const SweepEntry &e : sweep.entries()) {
        if (sweep.isDone(e.index))
            ++skipped;
        else
            queue << e.index;
    }
    out << "patrol sweep run: " << sweep.entries().size() << " runs, " << skipped << " done already, " << queue.size() << " to run, " << jobs
        << " at a time with " << threads << " thread(s) each; logs in " << QFileInfo(sweep.logsDir()).absoluteFilePath() << "\n"
        << Qt::flush;
    if (!QDir().mkpath(sweep.logsDir()))
        throw PatrolError(QStringLiteral("%1: cannot create the logs folder").arg(sweep.logsDir()));

    Feedback feedback;
    StopSignals stopSignals({SIGUSR1, SIGTERM, SIGINT, SIGHUP}, feedback);
    std::map<int, std::unique_ptr<QProcess>> running;
    int finished = 0, failed = 0, interrupted = 0;
    bool forwarded = false;
    while (!running.empty() || (!queue.isEmpty() && !feedback.isCanceled())) {
        while (!feedback.isCanceled() && static_cast<int>(running.size()) < jobs && !queue.isEmpty()) {
            const int index = queue.takeFirst();
            auto process = std::make_unique<QProcess>();
            const QString log = QDir(sweep.logsDir()).filePath(QStringLiteral("local_%1.out").arg(sweep.entry(index).runName()));
            process->setStandardOutputFile(log, QIODevice::Append);
            process->setProcessChannelMode(QProcess::MergedChannels);
            // A run outlives no `sweep run` (even a killed one): it checkpoints and stops.
            process->setChildProcessModifier([] { ::prctl(PR_SET_PDEATHSIG, SIGTERM); });
            process->start(thisProgram(), {QStringLiteral("sweep"), QStringLiteral("run-one"), dir, QStringLiteral("--index"),
                                           QString::number(index), QStringLiteral("--threads"), QString::number(threads)});
            if (!process->waitForStarted(10000))
                throw PatrolError(QStringLiteral("run %1: cannot start %2: %3").arg(index).arg(thisProgram(), process->errorString()));
            out << "run " << index << " started (" << sweep.entry(index).trainArguments(sweep.spec().set).join(QLatin1Char(' ')) << ")\n" << Qt::flush;
            running.emplace(index, std::move(process));
        }
        if (feedback.isCanceled() && !forwarded) {
            forwarded = true;
            out << "stop signal: asking " << running.size() << " run(s) to checkpoint\n" << Qt::flush;
            for (auto &[index, process] : running)
                ::kill(static_cast<pid_t>(process->processId()), SIGTERM);
        }
        for (auto it = running.begin(); it != running.end();) {
            QProcess &p = *it->second;
            if (p.state() != QProcess::NotRunning && !p.waitForFinished(static_cast<int>(200 / std::max<size_t>(1, running.size())))) {
                ++it;
                continue;
            }
            const int code = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
            if (code == 0) {
                ++finished;
                out << "run " << it->first << " done\n";
            } else if (code == kRequeue) {
                ++interrupted;
                out << "run " << it->first << " checkpointed (resume with patrol sweep run)\n";
            } else {
                ++failed;
                out << "run " << it->first << " failed (exit " << code << "; see " << QFileInfo(p.program()).fileName() << " log "
                    << QDir(sweep.logsDir()).filePath(QStringLiteral("local_%1.out").arg(sweep.entry(it->first).runName())) << ")\n";
            }
            out.flush();
            it = running.erase(it);
        }
    }
    stopSignals.release();
    out << "patrol sweep run: " << finished << " finished, " << skipped << " skipped, " << failed << " failed, " << interrupted + queue.size()
        << " left to resume\n";
    if (feedback.isCanceled())
        return kRequeue;
    return failed > 0 ? 1 : 0;
}

int SweepCommand::status(const QStringList &args)
{
    QTextStream out(stdout);
    const SweepFolder sweep(positional(args, QStringLiteral("SWEEP_DIR")));
    if (args.size() > 1)
        throw PatrolError(QStringLiteral("%1: unknown option").arg(args[1]));
    std::map<SweepRunState, int> counts;
    out << "index\tstate\tconfig_hash\tparameters\n";
    for (const SweepRunStatus &s : sweep.statuses()) {
        ++counts[s.state];
        const SweepEntry &e = sweep.entry(s.index);
        out << s.index << "\t" << toString(s.state) << "\t" << e.configHash << "\t" << e.trainArguments(sweep.spec().set).join(QLatin1Char(' '));
        if (!s.message.isEmpty())
            out << "\t" << s.message;
        out << "\n";
    }
    out << sweep.entries().size() << " runs:";
    for (SweepRunState state : {SweepRunState::Done, SweepRunState::Running, SweepRunState::Partial, SweepRunState::Failed, SweepRunState::Missing})
        out << " " << counts[state] << " " << toString(state) << (state == SweepRunState::Missing ? "" : ",");
    out << "\n";
    return 0;
}

int SweepCommand::merge(const QStringList &args)
{
    QTextStream out(stdout);
    QTextStream err(stderr);
    const SweepFolder sweep(positional(args, QStringLiteral("SWEEP_DIR")));
    if (args.size() > 1)
        throw PatrolError(QStringLiteral("%1: unknown option").arg(args[1]));
    const SweepMerge merged = SweepMerge::evaluate(sweep);
    merged.write(sweep.path());
    if (!merged.missing().isEmpty()) {
        QStringList missing;
        for (int i : merged.missing())
            missing << QString::number(i);
        err << "patrol sweep merge: warning: " << missing.size() << " run(s) not done, left out: " << missing.join(QLatin1Char(' ')) << "\n";
    }
    out << merged.toMarkdown();
    out << "written: merged.csv, merged.md, merged.tex, merged.json in " << QFileInfo(sweep.path()).absoluteFilePath() << "\n";
    return 0;
}

int SweepCommand::emitSlurm(const QStringList &args)
{
    QTextStream out(stdout);
    const SweepFolder sweep(positional(args, QStringLiteral("SWEEP_DIR")));
    SlurmOptions o;
    o.patrolExecutable = thisProgram();
    for (int k = 1; k < args.size(); ++k) {
        const QString a = args[k];
        if (a == QLatin1String("--max-parallel"))
            o.maxParallel = toInt(a, takeValue(args, k), 1);
        else if (a == QLatin1String("--only-missing"))
            o.onlyMissing = true;
        else if (a == QLatin1String("--time"))
            o.time = takeValue(args, k);
        else if (a == QLatin1String("--partition"))
            o.partition = takeValue(args, k);
        else if (a == QLatin1String("--cpus-per-task"))
            o.cpusPerTask = toInt(a, takeValue(args, k), 1);
        else if (a == QLatin1String("--extra-sbatch"))
            o.extraSbatch << takeValue(args, k);
        else if (a == QLatin1String("--max-array-size"))
            o.maxArraySize = toInt(a, takeValue(args, k), 1);
        else
            throw PatrolError(QStringLiteral("%1: unknown option").arg(a));
    }
    if (!o.maxArraySize)
        o.maxArraySize = SlurmScripts::readMaxArraySize();
    const SlurmEmitResult result = SlurmScripts::write(sweep, o);
    out << "patrol sweep emit-slurm: " << result.indices.size() << " task(s) in " << result.parts.size() << " array(s)"
        << (o.maxArraySize ? QStringLiteral(" (MaxArraySize %1)").arg(*o.maxArraySize) : QString()) << "; submit with "
        << QDir(QFileInfo(sweep.path()).absoluteFilePath()).filePath(QStringLiteral("submit.sh")) << "\n";
    return 0;
}

} // namespace patrol::cli
