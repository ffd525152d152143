#pragma once

#include <QJsonObject>
#include <QList>
#include <QString>
#include <QVector>

#include <limits>
#include <vector>

namespace patrol {

class SweepFolder;

// One training curve over the seeds of a configuration: at each env-step count that at least one
// seed has recorded, the mean, population sd, min and max of the seeds' values there and how many
// seeds had one (a sweep still running has fewer seeds at its last points).
struct SweepCurveSeries
{
    QVector<double> steps, mean, sd, min, max;
    QVector<int> seeds;

    bool isEmpty() const { return steps.isEmpty(); }
    // `perSeed`: each seed's (env steps, value) points, in any order; a repeated env-step count
    // within one seed keeps its last value (a resumed run rewrites what came after its checkpoint).
    static SweepCurveSeries aggregate(const std::vector<std::vector<std::pair<double, double>>> &perSeed);
};

// The curves of one configuration of a sweep (every parameter but the seed, grouped as
// SweepMerge groups its table): the mean episode reward of each iteration and the W3 of each
// periodic evaluation, against env steps.
struct SweepCurveGroup
{
    QJsonObject config;
    QString label;          // SweepSpec::configLabel: "algo vdppo, agents 5"; empty when only the seed varies
    QList<int> runs;        // manifest indices
    QList<double> seeds;
    SweepCurveSeries reward;
    SweepCurveSeries w3;
    // The greedy baseline's W3 in this configuration's scenario (its runs' "baseline" record),
    // NaN before any run has written one.
    double greedyW3 = std::numeric_limits<double>::quiet_NaN();
};

class SweepCurves
{
public:
    // Reads every run's metrics.jsonl (a run not started has none and adds no points). Throws
    // PatrolError naming the file and line for a record that is not a JSON object.
    static std::vector<SweepCurveGroup> read(const SweepFolder &sweep);
};

} // namespace patrol
