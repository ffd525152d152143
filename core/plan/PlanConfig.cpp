#include "PlanConfig.h"

#include "PatrolError.h"

#include <cmath>

namespace patrol {

QString planObjectiveName(PlanObjective objective)
{
    return objective == PlanObjective::Top ? QStringLiteral("top") : QStringLiteral("sigma");
}

QString planConventionName(PlanConvention convention)
{
    return convention == PlanConvention::PostStep ? QStringLiteral("post-step") : QStringLiteral("with-starts");
}

PlanObjective planObjectiveFromName(const QString &name, const QString &flag)
{
    if (name == QLatin1String("top"))
        return PlanObjective::Top;
    if (name == QLatin1String("sigma"))
        return PlanObjective::Sigma;
    throw PatrolError(QStringLiteral("%1: expected top or sigma, got \"%2\"").arg(flag, name));
}

PlanConvention planConventionFromName(const QString &name, const QString &flag)
{
    if (name == QLatin1String("post-step"))
        return PlanConvention::PostStep;
    if (name == QLatin1String("with-starts"))
        return PlanConvention::WithStarts;
    throw PatrolError(QStringLiteral("%1: expected post-step or with-starts, got \"%2\"").arg(flag, name));
}

void PlanConfig::validate() const
{
    if (psi < 1 || psi > 100)
        throw PatrolError(QStringLiteral("plan: field \"psi\": expected a percentage 1..100, got %1").arg(psi));
    if (!(seconds > 0.0) || !std::isfinite(seconds))
        throw PatrolError(QStringLiteral("plan: field \"seconds\": expected a positive number of seconds, got %1").arg(seconds));
    if (searchIterations < 0)
        throw PatrolError(QStringLiteral("plan: field \"search_iterations\": expected an integer >= 0, got %1").arg(searchIterations));
    if (boundIterations < 0)
        throw PatrolError(QStringLiteral("plan: field \"bound_iterations\": expected an integer >= 0, got %1").arg(boundIterations));
    if (ngSize < 0 || ngSize > 12)
        throw PatrolError(QStringLiteral("plan: field \"ng_size\": expected an integer 0..12, got %1").arg(ngSize));
}

QJsonObject PlanConfig::toJson() const
{
    QJsonObject o;
    o.insert(QStringLiteral("psi"), psi);
    o.insert(QStringLiteral("objective"), planObjectiveName(objective));
    o.insert(QStringLiteral("convention"), planConventionName(convention));
    o.insert(QStringLiteral("seconds"), seconds);
    o.insert(QStringLiteral("seed"), QString::number(seed));
    o.insert(QStringLiteral("search_iterations"), searchIterations);
    o.insert(QStringLiteral("bound_iterations"), boundIterations);
    o.insert(QStringLiteral("ng_size"), ngSize);
    return o;
}

namespace {

int integerField(const QJsonObject &o, const char *key, int fallback)
{
    const QJsonValue v = o.value(QLatin1String(key));
    if (v.isUndefined())
        return fallback;
    if (!v.isDouble() || v.toDouble() != std::floor(v.toDouble()))
        throw PatrolError(QStringLiteral("plan: field \"%1\": expected an integer").arg(QLatin1String(key)));
    return v.toInt();
}

} // namespace

PlanConfig PlanConfig::fromJson(const QJsonObject &o)
{
    PlanConfig c;
    c.psi = integerField(o, "psi", c.psi);
    if (o.contains(QLatin1String("objective")))
        c.objective = planObjectiveFromName(o.value(QLatin1String("objective")).toString(), QStringLiteral("plan: field \"objective\""));
    if (o.contains(QLatin1String("convention")))
        c.convention = planConventionFromName(o.value(QLatin1String("convention")).toString(), QStringLiteral("plan: field \"convention\""));
    const QJsonValue seconds = o.value(QLatin1String("seconds"));
    if (!seconds.isUndefined()) {
        if (!seconds.isDouble())
            throw PatrolError(QStringLiteral("plan: field \"seconds\": expected a number"));
        c.seconds = seconds.toDouble();
    }
    const QJsonValue seed = o.value(QLatin1String("seed"));
    if (!seed.isUndefined()) {
        bool ok = false;
        c.seed = seed.isString() ? seed.toString().toULongLong(&ok) : static_cast<uint64_t>(seed.toInteger(-1));
        if (seed.isString() ? !ok : seed.toInteger(-1) < 0)
            throw PatrolError(QStringLiteral("plan: field \"seed\": expected a non-negative integer"));
    }
    c.searchIterations = integerField(o, "search_iterations", c.searchIterations);
    c.boundIterations = integerField(o, "bound_iterations", c.boundIterations);
    c.ngSize = integerField(o, "ng_size", c.ngSize);
    c.validate();
    return c;
}

} // namespace patrol
