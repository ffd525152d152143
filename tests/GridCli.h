#pragma once

// Runs the `patrol` executable for the grid CLI tests.

#include <QProcess>
#include <QString>
#include <QStringList>
#include "TestPaths.h"
#include "TestTiming.h"

namespace patrol::test {

struct CliRun
{
    int exitCode = -1;
    QString out;
    QString err;
};

inline CliRun runPatrol(const QStringList &arguments)
{
    QProcess process;
    process.start(TestPaths::binaryDir(u"/patrol"), arguments);
    CliRun run;
    if (!process.waitForFinished(patrol::testing::scaledMs(120000)))
        return run;
    run.exitCode = process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -2;
    run.out = QString::fromUtf8(process.readAllStandardOutput());
    run.err = QString::fromUtf8(process.readAllStandardError());
    return run;
}

} // namespace patrol::test
