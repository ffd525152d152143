#include "TradeOffPoint.h"

#include "AuditMetrics.h"
#include "env/CoverageMetrics.h"
#include "env/PatrolGraph.h"

namespace patrol {

TradeOffPoint TradeOffPoint::of(const PatrolGraph &graph, const std::vector<EpisodeRun> &runs, const ScenarioConfig &scenario, RouteKind routes,
                                bool deterministicSingleRun, const QString &policy)
{
    TradeOffPoint point;
    point.policy = policy;
    const CoverageResult coverage = CoverageMetrics::compute(graph, runs, scenario.agents, scenario.steps, deterministicSingleRun);
    for (size_t k = 0; k < CoverageMetrics::kPsi.size(); ++k)
        if (const PsiCoverage *p = coverage.find(CoverageMetrics::kPsi[k]))
            point.w[k] = p->wRaw;
    point.predictability = AuditMetrics::positionalPredictability(runs, routes, graph.nodeCount());
    return point;
}

QJsonObject TradeOffPoint::toJson() const
{
    QJsonObject w;
    for (size_t k = 0; k < CoverageMetrics::kPsi.size(); ++k)
        w.insert(QString::number(CoverageMetrics::kPsi[k]), this->w[k] ? QJsonValue(*this->w[k]) : QJsonValue());
    return {{QStringLiteral("policy"), policy},
            {QStringLiteral("target"), target ? QJsonValue(*target) : QJsonValue()},
            {QStringLiteral("w"), w},
            {QStringLiteral("positional_predictability"), predictability}};
}

} // namespace patrol
