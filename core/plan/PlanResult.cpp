#include "PlanResult.h"

#include <QJsonArray>

namespace patrol {

QString planBoundKindName(PlanBoundKind kind)
{
    return kind == PlanBoundKind::B0 ? QStringLiteral("B0") : QStringLiteral("B1");
}

double PlanResult::w() const
{
    return topSize > 0 ? static_cast<double>(covered) / topSize : 0.0;
}

double PlanResult::boundW(double topEst) const
{
    const double denominator = config.objective == PlanObjective::Top ? static_cast<double>(topSize) : topEst;
    return denominator > 0 ? bound / denominator : 0.0;
}

QJsonObject PlanResult::toJson(double topEst) const
{
    QJsonObject o;
    o.insert(QStringLiteral("psi"), config.psi);
    o.insert(QStringLiteral("convention"), planConventionName(config.convention));
    o.insert(QStringLiteral("objective"), planObjectiveName(config.objective));
    o.insert(QStringLiteral("top"), topSize);
    o.insert(QStringLiteral("covered"), covered);
    o.insert(QStringLiteral("W"), w());
    if (config.objective == PlanObjective::Sigma)
        o.insert(QStringLiteral("value"), value);
    o.insert(QStringLiteral("bound"), bound);
    o.insert(QStringLiteral("bound_W"), boundW(topEst));
    o.insert(QStringLiteral("bound_kind"), planBoundKindName(boundKind));
    o.insert(QStringLiteral("gap"), gap);
    o.insert(QStringLiteral("optimal"), optimal);
    o.insert(QStringLiteral("seconds"), seconds);
    o.insert(QStringLiteral("time_limited"), timeLimited);
    o.insert(QStringLiteral("B0"), b0);
    o.insert(QStringLiteral("B1"), b1 ? QJsonValue(*b1) : QJsonValue(QJsonValue::Null));
    o.insert(QStringLiteral("search_iterations"), searchIterations);
    o.insert(QStringLiteral("bound_iterations"), boundIterations);
    o.insert(QStringLiteral("ng_size"), ngSize);
    QJsonArray s;
    for (int v : starts)
        s.append(v);
    o.insert(QStringLiteral("starts"), s);
    return o;
}

} // namespace patrol
