#pragma once

#include "CliCommand.h"

namespace patrol::cli {

using CommandFactory = std::function<std::unique_ptr<CliCommand>()>;

// Factories of the sub-commands; each command lives in its own file.
std::vector<CommandFactory> commandFactories();

} // namespace patrol::cli
