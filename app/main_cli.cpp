#include "cli/CliCommand.h"

int main(int argc, char **argv)
{
    return patrol::cli::runPatrolCli(argc, argv);
}
