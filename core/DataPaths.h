#pragma once

#include <QString>

namespace patrol {

// Where the programs find what they ship with: <prefix>/share/patrolstudio beside the executable's
// <prefix>/bin. The build tree stages the same layout (build/<preset>/share/patrolstudio), so a
// program run from the build and an installed one read their resources the same way, and neither
// looks into the source tree.
class DataPaths
{
public:
    // <directory of the running executable>/../share/patrolstudio (cleaned, not resolved).
    static QString sharedDataDir();
    // The bundled Mesa sample project (its streets, crimes and zone lie beside it).
    static QString sampleProjectPath();
    // The Mesa cells of the reference implementation, which the benchmarks run on.
    static QString benchmarkCellsPath();
    static QString sampleDataDir(); // the folder of the sample project
    // The user guide: the README (Markdown) with the screenshots it shows under docs/ beside it.
    static QString userGuidePath();
};

} // namespace patrol
