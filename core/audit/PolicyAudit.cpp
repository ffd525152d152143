#include "PolicyAudit.h"

#include <QJsonArray>

namespace patrol {

QJsonObject AuditSettings::toJson() const
{
    return {{QStringLiteral("return_time_psi"), returnTimePsi}};
}

std::optional<double> PolicyAudit::dosage(int node) const
{
    const double q = crimeShare[static_cast<size_t>(node)];
    if (q <= 0.0)
        return std::nullopt;
    return patrolShare[static_cast<size_t>(node)] / q;
}

double PolicyAudit::exposure(int node) const
{
    return crimeShare[static_cast<size_t>(node)] * (1.0 - coverage[static_cast<size_t>(node)]);
}

QJsonObject PolicyAudit::toJson() const
{
    const auto orNull = [](const std::optional<double> &v) { return v ? QJsonValue(*v) : QJsonValue(QJsonValue::Null); };
    QJsonArray areaList;
    for (const AreaShare &a : areas)
        areaList.append(a.toJson());
    QJsonObject o;
    o.insert(QStringLiteral("name"), name);
    o.insert(QStringLiteral("gini"), gini);
    o.insert(QStringLiteral("gini_generalised"), giniGeneralised);
    o.insert(QStringLiteral("dissimilarity"), dissimilarity);
    o.insert(QStringLiteral("dosage_max"), orNull(dosageMax));
    o.insert(QStringLiteral("dosage_median"), orNull(dosageMedian));
    o.insert(QStringLiteral("top3_time_share"), topTimeShare);
    o.insert(QStringLiteral("top3_crime_share"), topCrimeShare);
    o.insert(QStringLiteral("unwatched_crime"), unwatchedCrime);
    o.insert(QStringLiteral("exposure_max"), exposureMax);
    o.insert(QStringLiteral("exposure_node"), exposureNode);
    o.insert(QStringLiteral("positional_predictability"), positionalPredictability);
    o.insert(QStringLiteral("route_overlap"), orNull(routeOverlap));
    o.insert(QStringLiteral("entropy_rate"), entropyRate);
    o.insert(QStringLiteral("return_time_entropy"), returnTimeEntropy);
    o.insert(QStringLiteral("entropy"), entropy);
    o.insert(QStringLiteral("areas"), areaList);
    o.insert(QStringLiteral("feedback"), feedback ? QJsonValue(feedback->toJson()) : QJsonValue(QJsonValue::Null));
    return o;
}

} // namespace patrol
