#pragma once

// A single-node Slurm cluster for the tests, in a temporary folder: a munge key and slurm.conf
// (node localhost, 2 CPUs, proctrack/linuxproc, task/none, select/cons_tres, MpiDefault=none,
// spool, state and logs inside the folder, free TCP ports, a 10 s requeue delay), munged, `slurmctld -D` and `slurmd -D`
// as child processes. The destructor cancels every job, waits for them to end and stops the
// daemons, so a failing test leaves nothing running.

#include <QDir>
#include <QFile>
#include <QProcess>
#include <QProcessEnvironment>
#include <QStandardPaths>
#include <QString>
#include <QStringList>
#include <QTemporaryDir>
#include <QTest>

#include <memory>
#include <vector>

#include <netinet/in.h>
#include <sys/prctl.h>
#include <csignal>
#include <pwd.h>
#include <sys/socket.h>
#include <unistd.h>

namespace patrol::test {

class SlurmCluster
{
public:
    struct Result
    {
        int exitCode = -1;
        QString out;
        QString err;
    };

    // The programs the cluster needs; empty when all are installed.
    static QStringList missingPrograms()
    {
        QStringList missing;
        const QStringList sbin{QStringLiteral("/usr/sbin"), QStringLiteral("/sbin")};
        for (const char *daemon : {"munged", "slurmctld", "slurmd"})
            if (QStandardPaths::findExecutable(QLatin1String(daemon)).isEmpty()
                && QStandardPaths::findExecutable(QLatin1String(daemon), sbin).isEmpty())
                missing << QLatin1String(daemon);
        for (const char *client : {"sbatch", "squeue", "sinfo", "scontrol", "scancel"})
            if (QStandardPaths::findExecutable(QLatin1String(client)).isEmpty())
                missing << QLatin1String(client);
        return missing;
    }

    SlurmCluster() = default;
    SlurmCluster(const SlurmCluster &) = delete;
    SlurmCluster &operator=(const SlurmCluster &) = delete;
    ~SlurmCluster() { stop(); }

    // Starts the daemons and waits (up to a minute) until sinfo shows the node idle. Returns an
    // empty string, or why not (with the tail of the daemon's log).
    QString start()
    {
        if (!m_dir.isValid())
            return QStringLiteral("cannot create a temporary folder");
        for (const char *sub : {"munge", "spool", "state", "log"})
            if (!QDir(m_dir.path()).mkpath(QLatin1String(sub)))
                return QStringLiteral("cannot create %1").arg(path(QLatin1String(sub)));
        // munged refuses a key or socket folder that others can write to.
        QFile::setPermissions(path(QStringLiteral("munge")), QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner);
        QFile key(path(QStringLiteral("munge/munge.key")));
        QFile random(QStringLiteral("/dev/urandom"));
        if (!random.open(QIODevice::ReadOnly) || !key.open(QIODevice::WriteOnly) || key.write(random.read(1024)) != 1024)
            return QStringLiteral("cannot write the munge key %1").arg(key.fileName());
        key.close();
        key.setPermissions(QFile::ReadOwner);

        const passwd *user = getpwuid(geteuid());
        const QString userName = user ? QString::fromLocal8Bit(user->pw_name) : QStringLiteral("root");
        const int ctldPort = freePort(), slurmdPort = freePort();
        const QString conf = QStringLiteral(
                                 "ClusterName=patroltest\n"
                                 "SlurmctldHost=localhost\n"
                                 "SlurmctldPort=%1\n"
                                 "SlurmdPort=%2\n"
                                 "SlurmUser=%3\n"
                                 "SlurmdUser=%3\n"
                                 "AuthType=auth/munge\n"
                                 "CredType=cred/munge\n"
                                 // A requeued job waits cred_expire + 1 s, until its last launch's
                                 // credential has expired (120 s by default; 5 is the least).
                                 "AuthInfo=socket=%4,cred_expire=10\n"
                                 "MpiDefault=none\n"
                                 "ProctrackType=proctrack/linuxproc\n"
                                 "TaskPlugin=task/none\n"
                                 "SelectType=select/cons_tres\n"
                                 "SelectTypeParameters=CR_Core\n"
                                 "SchedulerType=sched/backfill\n"
                                 // Every 2 s, not 60 and 30: an eligible requeued job starts at the next pass.
                                 "SchedulerParameters=sched_interval=2,bf_interval=2\n"
                                 "JobAcctGatherType=jobacct_gather/none\n"
                                 "AccountingStorageType=accounting_storage/none\n"
                                 "StateSaveLocation=%5/state\n"
                                 "SlurmdSpoolDir=%5/spool\n"
                                 "SlurmctldPidFile=%5/slurmctld.pid\n"
                                 "SlurmdPidFile=%5/slurmd.pid\n"
                                 "SlurmctldLogFile=%5/log/slurmctld.log\n"
                                 "SlurmdLogFile=%5/log/slurmd.log\n"
                                 "ReturnToService=2\n"
                                 "MailProg=/bin/true\n"
                                 "NodeName=localhost NodeHostname=localhost NodeAddr=127.0.0.1 CPUs=2 RealMemory=1000 State=UNKNOWN\n"
                                 "PartitionName=debug Nodes=localhost Default=YES MaxTime=INFINITE State=UP\n")
                                 .arg(QString::number(ctldPort), QString::number(slurmdPort), userName, socketPath(), m_dir.path());
        QFile confFile(confPath());
        if (!confFile.open(QIODevice::WriteOnly) || confFile.write(conf.toUtf8()) != conf.toUtf8().size())
            return QStringLiteral("cannot write %1").arg(confPath());
        confFile.close();

        const QString sock = socketPath();
        if (const QString why = startDaemon(QStringLiteral("munged"),
                                            {QStringLiteral("-F"), QStringLiteral("-f"), QStringLiteral("--socket=") + sock,
                                             QStringLiteral("--key-file=") + key.fileName(),
                                             QStringLiteral("--log-file=") + path(QStringLiteral("log/munged.log")),
                                             QStringLiteral("--pid-file=") + path(QStringLiteral("munge/munged.pid")),
                                             QStringLiteral("--seed-file=") + path(QStringLiteral("munge/munged.seed"))},
                                            path(QStringLiteral("log/munged.log")));
            !why.isEmpty())
            return why;
        if (!QTest::qWaitFor([&] { return QFile::exists(sock); }, 10000))
            return QStringLiteral("munged did not create its socket %1; log: %2").arg(sock, logTail(QStringLiteral("munged")));
        if (const QString why = startDaemon(QStringLiteral("slurmctld"), {QStringLiteral("-D"), QStringLiteral("-f"), confPath()},
                                            path(QStringLiteral("log/slurmctld.log")));
            !why.isEmpty())
            return why;
        if (const QString why = startDaemon(QStringLiteral("slurmd"),
                                            {QStringLiteral("-D"), QStringLiteral("-f"), confPath(), QStringLiteral("-N"), QStringLiteral("localhost")},
                                            path(QStringLiteral("log/slurmd.log")));
            !why.isEmpty())
            return why;
        QString state;
        const bool idle = QTest::qWaitFor(
            [&] {
                state = run(QStringLiteral("sinfo"), {QStringLiteral("-h"), QStringLiteral("-N"), QStringLiteral("-o"), QStringLiteral("%T")}).out.trimmed();
                return state == QLatin1String("idle");
            },
            60000);
        if (!idle)
            return QStringLiteral("the node is not idle after 60 s (sinfo: \"%1\"); slurmctld log: %2; slurmd log: %3")
                .arg(state, logTail(QStringLiteral("slurmctld")), logTail(QStringLiteral("slurmd")));
        return QString();
    }

    // Cancels every job, waits for them to leave the queue, then stops slurmd, slurmctld, munged.
    void stop()
    {
        if (m_daemons.empty())
            return;
        run(QStringLiteral("scancel"), {QStringLiteral("--user=") + QString::fromLocal8Bit(getpwuid(geteuid())->pw_name)});
        (void)QTest::qWaitFor([&] { return run(QStringLiteral("squeue"), {QStringLiteral("-h")}).out.trimmed().isEmpty(); }, 30000);
        for (auto it = m_daemons.rbegin(); it != m_daemons.rend(); ++it) {
            QProcess &p = **it;
            p.terminate();
            if (!p.waitForFinished(15000)) {
                p.kill();
                p.waitForFinished(5000);
            }
        }
        m_daemons.clear();
    }

    QProcessEnvironment environment() const
    {
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert(QStringLiteral("SLURM_CONF"), confPath());
        return env;
    }

    // A Slurm client (or any program) with SLURM_CONF set.
    Result run(const QString &program, const QStringList &args, int timeoutMs = 60000) const
    {
        QProcess p;
        p.setProcessEnvironment(environment());
        p.start(program, args);
        Result r;
        if (!p.waitForStarted(10000))
            return r;
        if (!p.waitForFinished(timeoutMs)) {
            p.kill();
            p.waitForFinished(5000);
            return r;
        }
        r.exitCode = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -2;
        r.out = QString::fromUtf8(p.readAllStandardOutput());
        r.err = QString::fromUtf8(p.readAllStandardError());
        return r;
    }

    QString path(const QString &rest) const { return QDir(m_dir.path()).filePath(rest); }
    // The end of a daemon's log ("slurmctld", "slurmd", "munged"), for failure messages.
    QString logTail(const QString &daemon) const { return tail(path(QStringLiteral("log/%1.log").arg(daemon))); }
    QString confPath() const { return path(QStringLiteral("slurm.conf")); }

private:
    QString socketPath() const { return path(QStringLiteral("munge/munge.socket")); }

    static QString tail(const QString &file)
    {
        QFile f(file);
        if (!f.open(QIODevice::ReadOnly))
            return QStringLiteral("(no %1)").arg(file);
        const QByteArray all = f.readAll();
        return QString::fromUtf8(all.right(1500));
    }

    static int freePort()
    {
        const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
        sockaddr_in addr{};
        addr.sin_family = AF_INET;
        addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        addr.sin_port = 0;
        socklen_t len = sizeof(addr);
        int port = 0;
        if (fd >= 0 && ::bind(fd, reinterpret_cast<sockaddr *>(&addr), sizeof(addr)) == 0
            && ::getsockname(fd, reinterpret_cast<sockaddr *>(&addr), &len) == 0)
            port = ntohs(addr.sin_port);
        if (fd >= 0)
            ::close(fd);
        return port;
    }

    QString startDaemon(const QString &name, const QStringList &args, const QString &log)
    {
        QString program = QStandardPaths::findExecutable(name);
        if (program.isEmpty())
            program = QStandardPaths::findExecutable(name, {QStringLiteral("/usr/sbin"), QStringLiteral("/sbin")});
        auto p = std::make_unique<QProcess>();
        p->setProcessEnvironment(environment());
        p->setProcessChannelMode(QProcess::MergedChannels);
        p->setStandardOutputFile(path(QStringLiteral("log/%1.out").arg(name)));
        // The daemon gets SIGTERM when the test process dies in any way (a Qt Test timeout aborts
        // without running destructors).
        p->setChildProcessModifier([] { ::prctl(PR_SET_PDEATHSIG, SIGTERM); });
        p->start(program, args);
        if (!p->waitForStarted(10000))
            return QStringLiteral("cannot start %1: %2").arg(program, p->errorString());
        // A daemon that refuses its configuration exits at once.
        if (p->waitForFinished(1500))
            return QStringLiteral("%1 exited with %2 at start; output: %3; log: %4")
                .arg(name)
                .arg(p->exitCode())
                .arg(tail(path(QStringLiteral("log/%1.out").arg(name))), tail(log));
        m_daemons.push_back(std::move(p));
        return QString();
    }

    QTemporaryDir m_dir;
    std::vector<std::unique_ptr<QProcess>> m_daemons;
};

} // namespace patrol::test
