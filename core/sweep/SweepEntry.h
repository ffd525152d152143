#pragma once

#include <QByteArray>
#include <QJsonObject>
#include <QString>
#include <QStringList>

namespace patrol {

// One run of a sweep: its place in the manifest, every training parameter it gets (the spec's
// "fixed" keys and one value of each "cross" list, keyed by the names of `patrol train`'s flags)
// and the hash of its whole configuration.
struct SweepEntry
{
    int index = 0;
    QJsonObject parameters;   // e.g. {"algo": "vdppo", "seed": 101, "agents": 5, ...}
    QString configHash;       // 16 hex digits of SHA-256(cells sha256, parameters, "set" keys)

    // The parameters without "seed": the configuration the seeds of the aggregate are grouped by.
    QJsonObject configWithoutSeed() const;
    // configWithoutSeed() as compact JSON: runs with equal keys are seeds of one configuration.
    static QByteArray configKey(const QJsonObject &parameters);
    // `--algo vdppo --seed 101 ... --set entropy_coeff=0.01`: what `patrol train` would be given
    // (without --cells and --out).
    QStringList trainArguments(const QJsonObject &set) const;
    // The text of a parameter value as a flag takes it ("vdppo", "5", "0.01").
    static QString valueText(const QJsonValue &value);
    // The folder name of a run: "0007".
    QString runName() const;
};

} // namespace patrol
