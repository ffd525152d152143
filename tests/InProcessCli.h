#pragma once

// Runs one `patrol` sub-command inside the test process, with file descriptors 1 and 2 redirected
// into files of a scratch folder, so a test sees exactly what the command prints.

#include "cli/CliCommand.h"

#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QString>
#include <QStringList>

#include <cstdio>
#include <fcntl.h>
#include <unistd.h>

namespace patrol::test {

struct InProcessRun
{
    int code = -1;
    QString out;
    QString err;
};

inline InProcessRun runInProcess(const QString &scratchDir, const QStringList &args)
{
    const QDir dir(scratchDir);
    const QString outPath = dir.filePath(QStringLiteral("stdout.txt")), errPath = dir.filePath(QStringLiteral("stderr.txt"));
    std::fflush(stdout);
    std::fflush(stderr);
    const int savedOut = dup(1), savedErr = dup(2);
    const int outFd = open(outPath.toLocal8Bit().constData(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int errFd = open(errPath.toLocal8Bit().constData(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(outFd, 1);
    dup2(errFd, 2);
    InProcessRun r;
    for (auto &command : cli::allCommands())
        if (command->name() == args.first())
            r.code = command->run(args.mid(1));
    std::fflush(stdout);
    std::fflush(stderr);
    dup2(savedOut, 1);
    dup2(savedErr, 2);
    for (int fd : {outFd, errFd, savedOut, savedErr})
        close(fd);
    QFile o(outPath), e(errPath);
    if (o.open(QIODevice::ReadOnly))
        r.out = QString::fromUtf8(o.readAll());
    if (e.open(QIODevice::ReadOnly))
        r.err = QString::fromUtf8(e.readAll());
    return r;
}

// The JSON object in `path` (empty when it cannot be read: the test's comparisons then fail).
inline QJsonObject readJsonObject(const QString &path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    return QJsonDocument::fromJson(f.readAll()).object();
}

} // namespace patrol::test
