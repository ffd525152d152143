#include "SweepCurves.h"

#include "SweepEntry.h"
#include "SweepFolder.h"
#include "learn/RunFolder.h"

#include <QHash>

#include <cmath>
#include <map>

namespace patrol {

SweepCurveSeries SweepCurveSeries::aggregate(const std::vector<std::vector<std::pair<double, double>>> &perSeed)
{
    std::map<double, std::vector<double>> byStep;
    for (const auto &points : perSeed) {
        std::map<double, double> own;
        for (const auto &[step, value] : points)
            own[step] = value;
        for (const auto &[step, value] : own)
            byStep[step].push_back(value);
    }
    SweepCurveSeries s;
    for (const auto &[step, values] : byStep) {
        double sum = 0.0, lo = values.front(), hi = values.front();
        for (double v : values) {
            sum += v;
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
        const double mean = sum / static_cast<double>(values.size());
        double squares = 0.0;
        for (double v : values)
            squares += (v - mean) * (v - mean);
        s.steps << step;
        s.mean << mean;
        s.sd << std::sqrt(squares / static_cast<double>(values.size()));
        s.min << lo;
        s.max << hi;
        s.seeds << static_cast<int>(values.size());
    }
    return s;
}

std::vector<SweepCurveGroup> SweepCurves::read(const SweepFolder &sweep)
{
    std::vector<SweepCurveGroup> groups;
    QHash<QByteArray, size_t> groupOf;
    std::vector<std::vector<std::vector<std::pair<double, double>>>> rewards, w3s;
    for (const SweepEntry &entry : sweep.entries()) {
        const QByteArray key = SweepEntry::configKey(entry.parameters);
        if (!groupOf.contains(key)) {
            groupOf.insert(key, groups.size());
            SweepCurveGroup g;
            g.config = entry.configWithoutSeed();
            g.label = sweep.spec().configLabel(g.config);
            groups.push_back(g);
            rewards.emplace_back();
            w3s.emplace_back();
        }
        const size_t g = groupOf.value(key);
        groups[g].runs << entry.index;
        groups[g].seeds << entry.parameters.value(QStringLiteral("seed")).toDouble(1.0);
        // Points of another configuration's run (the sweep re-planned since) are not this one's.
        if (!sweep.runMatchesEntry(entry.index))
            continue;
        std::vector<std::pair<double, double>> reward, w3;
        RunFolder(sweep.runDir(entry.index)).forEachMetrics([&](const QJsonObject &r, int) {
            const QString type = r.value(QStringLiteral("type")).toString();
            const double steps = r.value(QStringLiteral("env_steps")).toDouble();
            if (type == QLatin1String("iteration") && r.value(QStringLiteral("reward_mean")).isDouble())
                reward.emplace_back(steps, r.value(QStringLiteral("reward_mean")).toDouble());
            else if (type == QLatin1String("evaluation") && r.value(QStringLiteral("w3")).isDouble())
                w3.emplace_back(steps, r.value(QStringLiteral("w3")).toDouble());
            else if (type == QLatin1String("baseline") && r.value(QStringLiteral("w3")).isDouble())
                groups[g].greedyW3 = r.value(QStringLiteral("w3")).toDouble();
        });
        if (!reward.empty())
            rewards[g].push_back(std::move(reward));
        if (!w3.empty())
            w3s[g].push_back(std::move(w3));
    }
    for (size_t g = 0; g < groups.size(); ++g) {
        groups[g].reward = SweepCurveSeries::aggregate(rewards[g]);
        groups[g].w3 = SweepCurveSeries::aggregate(w3s[g]);
    }
    return groups;
}

} // namespace patrol
