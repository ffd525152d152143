#pragma once

#include "SweepEntry.h"

#include <QJsonObject>
#include <QList>
#include <QString>
#include <QStringList>

#include <cstdint>
#include <vector>

namespace patrol {

struct TrainerSettings;

// A sweep specification (README "Running a sweep on a cluster"):
//   {"cells": "mesa-cells.jsonl",
//    "cross": {"algo": ["vdppo", "ippo"], "seed": [101, 102]},
//    "fixed": {"preset": "lean", "agents": 5, "los": 3, "init": "best", "env_steps": 20000},
//    "set": {"entropy_coeff": 0.01},
//    "evaluate": {"episodes": 100, "seed": 5000}}
// "cross" lists are crossed (every combination is one run), "fixed" keys go to every run; both use
// the names of `patrol train`'s flags (parameterKeys()). "set" holds learn-config keys, as
// `--set KEY=JSON` takes them. "evaluate" is what `patrol sweep merge` plays.
struct SweepSpec
{
    QString cellsPath;           // absolute (a relative "cells" is read from the spec's folder)
    QJsonObject cross;           // key -> non-empty list
    QJsonObject fixed;           // key -> value
    QJsonObject set;             // learn-config key -> JSON value
    int evaluateEpisodes = 100;
    uint64_t evaluateSeed = 5000;

    // Reads and checks a spec file. Throws PatrolError "<file>: <key>: <what was expected>" for an
    // unreadable file, bad JSON, an unknown key, an empty list, a value `patrol train` would refuse
    // or a missing cells file.
    static SweepSpec read(const QString &path);
    // The same checks on a parsed object; `source` names it in errors, `baseDir` resolves "cells".
    static SweepSpec fromJson(const QJsonObject &object, const QString &source, const QString &baseDir);
    // The sweep that trains `settings` (the studio's Training panel) once per seed on `cellsPath`:
    // algo, preset, N, L, init, ν, α, η and the budget as "fixed" flags, every other learn-config
    // value that differs from what those flags give as a "set" key, the seeds as the one "cross"
    // list. Each entry then trains what `settings` would with its seed. Throws PatrolError (through
    // fromJson's checks) for an empty or repeated seed list.
    static SweepSpec fromTrainerSettings(const TrainerSettings &settings, const QList<qint64> &seeds, const QString &cellsPath,
                                         int evaluateEpisodes = 100, uint64_t evaluateSeed = 5000);
    // As sweep.json holds it (cells absolute); fromJson reads it back.
    QJsonObject toJson() const;

    // Every combination of the cross lists, in the order of parameterKeys() with the last key
    // varying fastest (the seeds of one configuration are neighbours). `cellsSha256` enters every
    // entry's hash.
    std::vector<SweepEntry> entries(const QString &cellsSha256) const;
    // The cross keys whose lists hold more than one value, in parameterKeys() order.
    QStringList varyingKeys() const;
    // A configuration's name in tables and legends: its varying keys other than the seed,
    // "algo vdppo, agents 5"; empty when only the seed varies.
    QString configLabel(const QJsonObject &parameters) const;

    // The keys "cross" and "fixed" take: the names of `patrol train`'s flags.
    static const QStringList &parameterKeys();
};

} // namespace patrol
