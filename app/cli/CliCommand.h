#pragma once

#include <QString>
#include <QStringList>

#include <exception>
#include <functional>
#include <memory>
#include <vector>

namespace patrol::cli {

// One `patrol <name>` sub-command. run() gets the arguments after the command name and returns the
// process exit code; errors go to stderr as one clear line.
class CliCommand
{
public:
    virtual ~CliCommand() = default;
    virtual QString name() const = 0;
    virtual QString summary() const = 0;
    virtual int run(const QStringList &arguments) = 0;
};

// Every sub-command, in the order `patrol --help` lists them.
std::vector<std::unique_ptr<CliCommand>> allCommands();

// The first line of an exception's message: libtorch's (c10::Error) carry a stack trace after it,
// which is no use to a user. std::bad_alloc says "out of memory".
QString errorLine(const std::exception &error);

// Entry point of the `patrol` executable. Every exception a command lets through (std::bad_alloc,
// std::length_error, c10::Error, ...) ends as one line on stderr and exit code 1, never an abort.
int runPatrolCli(int argc, char **argv);

} // namespace patrol::cli
