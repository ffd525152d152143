// The reference implementation's cell records (patrol grid --reference-cells).
#include "FuzzInput.h"

#include "grid/ReferenceCellImport.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    patrol::ReferenceCellRequest request;
    request.path = patrol::fuzz::writeInput(data, size, "reference.jsonl");
    request.zone = QStringLiteral("1");
    patrol::fuzz::expectOnlyPatrolErrors([&] { patrol::ReferenceCellImport::build(request); });
    return 0;
}
