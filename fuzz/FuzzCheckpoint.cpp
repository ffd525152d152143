// Checkpoint::readState: the container, the hash and the meta record of checkpoint.pt.
#include "FuzzInput.h"

#include "learn/Checkpoint.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const QString path = patrol::fuzz::writeInput(data, size, "checkpoint.pt");
    patrol::fuzz::expectOnlyPatrolErrors([&] { patrol::Checkpoint::readState(path); });
    return 0;
}
