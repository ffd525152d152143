#include "CliCommands.h"

namespace patrol::cli {

std::vector<CommandFactory> commandFactories()
{
    return {
    };
}

} // namespace patrol::cli
