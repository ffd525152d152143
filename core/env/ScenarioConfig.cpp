#include "ScenarioConfig.h"

#include "JsonFields.h"
#include "PatrolError.h"
#include "PatrolGraph.h"

#include <QJsonValue>

#include <cmath>

namespace patrol {

QString startModeName(StartMode mode)
{
    switch (mode) {
    case StartMode::Random: return QStringLiteral("random");
    case StartMode::Best: return QStringLiteral("best");
    case StartMode::Hybrid: return QStringLiteral("hybrid");
    }
    return QStringLiteral("random");
}

StartMode startModeFromName(const QString &name, const QString &flag)
{
    if (name == QLatin1String("random"))
        return StartMode::Random;
    if (name == QLatin1String("best"))
        return StartMode::Best;
    if (name == QLatin1String("hybrid"))
        return StartMode::Hybrid;
    throw PatrolError(QStringLiteral("%1: unknown start mode \"%2\": expected random, best or hybrid").arg(flag, name));
}

int ScenarioConfig::observationSize() const
{
    if (lineOfSight < 0)
        return -1;
    return agents + 2 * boxSide() * boxSide();
}

void ScenarioConfig::validate(int zoneNodes) const
{
    if (agents < 1)
        throw PatrolError(QStringLiteral("--agents: the number of agents must be at least 1, got %1").arg(agents));
    if (start != StartMode::Random && agents > PatrolGraph::kBestStartCount)
        throw PatrolError(QStringLiteral("--agents: at most %1 agents with --init %2 (the start list holds %1 nodes), got %3")
                              .arg(PatrolGraph::kBestStartCount)
                              .arg(startModeName(start))
                              .arg(agents));
    if (zoneNodes >= 0 && agents > zoneNodes)
        throw PatrolError(QStringLiteral("--agents: %1 agents but the zone has only %2 nodes").arg(agents).arg(zoneNodes));
    if (lineOfSight > PatrolGraph::kMaxLineOfSight)
        throw PatrolError(QStringLiteral("--los: the line of sight must be at most %1, got %2").arg(PatrolGraph::kMaxLineOfSight).arg(lineOfSight));
    if (steps < 1)
        throw PatrolError(QStringLiteral("steps: the episode length T must be at least 1, got %1").arg(steps));
    if (eta == 0.0 || !std::isfinite(eta))
        throw PatrolError(QStringLiteral("--eta: the normaliser must be a finite non-zero number"));
    // NaN would pass every comparison the rewards make: refused here, for every command alike.
    for (const auto &[flag, value] : {std::pair{"--nu", nu}, std::pair{"--alpha", alpha}, std::pair{"--alpha-plus", alphaPlusValue()},
                                      std::pair{"--phi", phi}}) {
        if (!std::isfinite(value))
            throw PatrolError(QStringLiteral("%1: expected a finite number, got %2").arg(QLatin1String(flag)).arg(value));
    }
}

QJsonObject ScenarioConfig::toJson() const
{
    QJsonObject o;
    o.insert(QStringLiteral("agents"), agents);
    o.insert(QStringLiteral("los"), lineOfSight);
    o.insert(QStringLiteral("steps"), steps);
    o.insert(QStringLiteral("init"), startModeName(start));
    o.insert(QStringLiteral("nu"), nu);
    o.insert(QStringLiteral("eta"), eta);
    o.insert(QStringLiteral("alpha"), alpha);
    o.insert(QStringLiteral("alpha_plus"), alphaPlusValue());
    o.insert(QStringLiteral("alpha_plus_default"), !alphaPlus.has_value());
    o.insert(QStringLiteral("phi"), phi);
    o.insert(QStringLiteral("skip_edges_toward_node_zero"), skipEdgesTowardNodeZero);
    return o;
}

ScenarioConfig ScenarioConfig::fromJson(const QJsonObject &o)
{
    ScenarioConfig c;
    const JsonFields f(o, QStringLiteral("scenario"));
    c.agents = f.integer("agents", c.agents);
    c.lineOfSight = f.integer("los", c.lineOfSight);
    c.steps = f.integer("steps", c.steps);
    if (o.contains(QLatin1String("init")))
        c.start = startModeFromName(o.value(QLatin1String("init")).toString(), QStringLiteral("scenario: field \"init\""));
    c.nu = f.number("nu", c.nu);
    c.eta = f.number("eta", c.eta);
    c.alpha = f.number("alpha", c.alpha);
    const bool plusDefault = o.value(QLatin1String("alpha_plus_default")).toBool(!o.contains(QLatin1String("alpha_plus")));
    if (!plusDefault)
        c.alphaPlus = f.number("alpha_plus", 10.0 * c.alpha);
    c.phi = f.number("phi", c.phi);
    const QJsonValue skip = o.value(QLatin1String("skip_edges_toward_node_zero"));
    if (!skip.isUndefined()) {
        if (!skip.isBool())
            throw PatrolError(QStringLiteral("scenario: field \"skip_edges_toward_node_zero\" must be true or false"));
        c.skipEdgesTowardNodeZero = skip.toBool();
    }
    return c;
}

} // namespace patrol
