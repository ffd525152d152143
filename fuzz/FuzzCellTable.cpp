// cells.jsonl: CellTable::readJsonl, header, counts and checksum included.
#include "FuzzInput.h"

#include "CellTable.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const QString path = patrol::fuzz::writeInput(data, size, "cells.jsonl");
    patrol::fuzz::expectOnlyPatrolErrors([&] {
        QStringList notes;
        const patrol::CellTable table = patrol::CellTable::readJsonl(path, &notes);
        table.edges(true);
        table.edges(false);
    });
    return 0;
}
