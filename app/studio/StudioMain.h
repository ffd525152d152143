#pragma once

namespace patrol::studio {

// Entry point of the `patrol-studio` executable.
int runStudio(int argc, char **argv);

} // namespace patrol::studio
