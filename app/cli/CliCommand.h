#pragma once

#include <QString>
#include <QStringList>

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

// Entry point of the `patrol` executable.
int runPatrolCli(int argc, char **argv);

} // namespace patrol::cli
