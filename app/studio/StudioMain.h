#pragma once

#include <QString>

namespace patrol::studio {

// The bundled Mesa sample project (in the source tree).
QString defaultProjectPath();

// Entry point of the `patrol-studio` executable.
int runStudio(int argc, char **argv);

} // namespace patrol::studio
