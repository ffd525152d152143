// evaluate --starts (and the JSON list reader --actions shares): lists of node ids per episode.
#include "FuzzInput.h"

#include "cli/EvaluateCommand.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const QString path = patrol::fuzz::writeInput(data, size, "starts.json");
    patrol::fuzz::expectOnlyPatrolErrors([&] { patrol::cli::EvaluateCommand::readStarts(path, 3, 40); });
    return 0;
}
