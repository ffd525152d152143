#pragma once

#include <QtGlobal>

namespace patrol::testing {

// How many times slower than a release build the suite runs: PATROL_TEST_TIME_SCALE, which the
// asan and tsan test presets set to 4 (CTest's own limits scale the same way, patrol_test_timeout);
// 1 when unset. A test's waits and its limits on elapsed time scale with it, so a sanitiser run
// fails on what the sanitiser finds, not on its own slowness.
inline int timeScale()
{
    const int scale = qEnvironmentVariableIntValue("PATROL_TEST_TIME_SCALE");
    return scale > 1 ? scale : 1;
}

inline int scaledMs(int ms)
{
    return ms * timeScale();
}

} // namespace patrol::testing
