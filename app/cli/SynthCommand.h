#pragma once

#include "CliCommand.h"

namespace patrol {
struct SyntheticCityConfig;
}

namespace patrol::cli {

// `patrol synth`: writes a synthetic city (streets, crimes, zone) to one GeoPackage, for classes
// and tests without any data files (teaching mode).
class SynthCommand : public CliCommand
{
public:
    QString name() const override { return QStringLiteral("synth"); }
    QString summary() const override { return QStringLiteral("Write a synthetic city (street lattice, hotspot crimes, zone) to a GeoPackage"); }
    int run(const QStringList &arguments) override;

    static QString usage();
    // The config the flags describe (preset first, then --config, then single flags); throws
    // PatrolError naming the flag. Sets outPath and json from --out and --json.
    static SyntheticCityConfig parse(const QStringList &arguments, QString &outPath, bool &json);
};

} // namespace patrol::cli
