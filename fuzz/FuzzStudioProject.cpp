// The studio's project file (.patrolproj), as the studio and `patrol report --project` read it.
#include "FuzzInput.h"

#include "StudioProject.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const QString path = patrol::fuzz::writeInput(data, size, "project.patrolproj");
    patrol::fuzz::expectOnlyPatrolErrors([&] { patrol::studio::StudioProject::load(path); });
    return 0;
}
