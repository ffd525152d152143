#pragma once

#include "CliCommand.h"

namespace patrol::cli {

// `patrol grid`: streets + crimes + zone -> cells.jsonl (+ GeoPackage, statistics JSON), or the
// same table from the reference implementation's cell records.
class GridCommand : public CliCommand
{
public:
    QString name() const override { return QStringLiteral("grid"); }
    QString summary() const override { return QStringLiteral("Build the walkable cell graph (cells.jsonl) from streets, crimes and a zone"); }
    int run(const QStringList &arguments) override;

    // The usage text of `patrol grid --help`.
    static QString helpText();
};

} // namespace patrol::cli
