#include "PatrolCountStudy.h"

#include "Feedback.h"
#include "PatrolError.h"
#include "env/CoverageMetrics.h"
#include "env/PatrolGraph.h"
#include "env/PatrolPolicy.h"

#include <QJsonArray>

#include <algorithm>
#include <charconv>

namespace patrol {

namespace {

// The shortest decimal that reads back as the same double (as cells.jsonl writes est).
QString shortest(double v)
{
    char buffer[64];
    const auto r = std::to_chars(buffer, buffer + sizeof buffer, v);
    return QString::fromLatin1(buffer, static_cast<qsizetype>(r.ptr - buffer));
}

} // namespace

StudyMethod StudyMethod::greedy()
{
    StudyMethod m;
    m.name = QStringLiteral("Greedy");
    m.losLabel = QStringLiteral("Greedy");
    m.make = [](const ScenarioConfig &scenario, const PatrolGraph &) -> std::optional<PolicyChoice> {
        return PolicyChoice::greedy(scenario);
    };
    return m;
}

StudyMethod StudyMethod::trained(const QString &name, const QString &runDir, const ScenarioConfig &trainedScenario)
{
    StudyMethod m;
    m.name = name;
    m.losLabel = QString::number(trainedScenario.lineOfSight);
    m.make = [runDir, trainedScenario](const ScenarioConfig &scenario, const PatrolGraph &graph) -> std::optional<PolicyChoice> {
        if (scenario.agents != trainedScenario.agents)
            return std::nullopt;
        ScenarioConfig s = trainedScenario;
        s.start = scenario.start;
        return PolicyChoice::trained(PolicySpec::trained(runDir), s, graph);
    };
    return m;
}

void PatrolCountStudyConfig::validate() const
{
    if (agentList.empty() && (minAgents < 1 || maxAgents < minAgents))
        throw PatrolError(QStringLiteral("--agents: expected a range MIN..MAX with 1 <= MIN <= MAX, got %1..%2").arg(minAgents).arg(maxAgents));
    for (size_t k = 0; k < agentList.size(); ++k) {
        if (agentList[k] < 1 || (k > 0 && agentList[k] <= agentList[k - 1]))
            throw PatrolError(QStringLiteral("--agents: expected ascending patrol counts >= 1, such as 2,5,10"));
    }
    const int largest = agentCounts().back();
    if (scenario.start != StartMode::Random && largest > PatrolGraph::kBestStartCount)
        throw PatrolError(QStringLiteral("--agents: at most %1 patrols with --init %2, got %3")
                              .arg(PatrolGraph::kBestStartCount).arg(startModeName(scenario.start)).arg(largest));
    if (episodes < 1)
        throw PatrolError(QStringLiteral("--episodes: expected an integer >= 1, got %1").arg(episodes));
}

std::vector<int> PatrolCountStudyConfig::agentCounts() const
{
    if (!agentList.empty())
        return agentList;
    std::vector<int> counts;
    for (int n = minAgents; n <= maxAgents; ++n)
        counts.push_back(n);
    return counts;
}

QJsonObject PatrolCountStudyConfig::toJson() const
{
    QJsonObject o;
    o.insert(QStringLiteral("min_agents"), minAgents);
    o.insert(QStringLiteral("max_agents"), maxAgents);
    QJsonArray counts;
    for (int n : agentCounts())
        counts.append(n);
    o.insert(QStringLiteral("agents"), counts);
    o.insert(QStringLiteral("scenario"), scenario.toJson());
    o.insert(QStringLiteral("episodes"), episodes);
    o.insert(QStringLiteral("seed"), QString::number(seed));
    return o;
}

std::optional<int> PatrolCountStudy::knee(const std::vector<int> &x, const std::vector<double> &y, double *distance)
{
    if (distance)
        *distance = 0.0;
    const size_t n = std::min(x.size(), y.size());
    if (n < 3 || x[n - 1] <= x[0] || !(y[n - 1] > y[0]))
        return std::nullopt;
    const double dx = x[n - 1] - x[0];
    const double dy = y[n - 1] - y[0];
    std::optional<int> best;
    double bestDistance = 0.0;
    for (size_t i = 1; i + 1 < n; ++i) {
        const double d = (y[i] - y[0]) / dy - (x[i] - x[0]) / dx;
        if (d > bestDistance + 1e-12) { // strictly above the chord, and the first of equals
            bestDistance = d;
            best = x[i];
        }
    }
    if (distance && best)
        *distance = bestDistance;
    return best;
}

PatrolCountStudyResult PatrolCountStudy::run(const PatrolGraph &graph, const PatrolCountStudyConfig &config,
                                             const std::vector<StudyMethod> &methods, Feedback *feedback)
{
    config.validate();
    if (methods.empty())
        throw PatrolError(QStringLiteral("--policy: the study needs at least one method"));
    PatrolCountStudyResult result;
    result.config = config;
    const std::vector<int> agentCounts = config.agentCounts();
    const int counts = static_cast<int>(agentCounts.size());
    const int total = counts * static_cast<int>(methods.size());
    int done = 0;
    if (feedback)
        feedback->setProgress(0.0);
    for (const StudyMethod &method : methods) {
        StudyCurve curve;
        curve.method = method.name;
        curve.losLabel = method.losLabel;
        for (int n : agentCounts) {
            ++done;
            if (feedback && !feedback->waitWhilePaused())
                throw PatrolError(QStringLiteral("canceled"));
            ScenarioConfig scenario = config.scenario;
            scenario.agents = n;
            if (n > graph.zoneNodeCount())
                continue; // more patrols than zone nodes: nothing to learn
            std::optional<PolicyChoice> policy;
            EvaluationRequest request;
            if (!method.evaluate) {
                policy = method.make(scenario, graph);
                if (!policy)
                    continue;
                policy->scenario.validate(graph.zoneNodeCount());
                request = policy->evaluationRequest(config.seed, config.episodes);
                // Batches of 10 episodes (the values do not depend on it), so that a cancel stops a
                // point within a tenth of its episodes.
                request.batch = 10;
            }
            EvaluationResult r;
            bool skipped = false;
            {
                // The runner reports 0..100 per point: a child feedback maps it into the study's
                // progress and receives the study's cancel.
                Feedback inner;
                QMetaObject::Connection forward;
                if (feedback) {
                    forward = QObject::connect(feedback, &Feedback::canceled, &inner, &Feedback::cancel, Qt::DirectConnection);
                    if (feedback->isCanceled())
                        inner.cancel();
                    inner.setProgressCallback([feedback, done, total](double p) { feedback->setProgress(100.0 * (done - 1 + p / 100.0) / total); });
                }
                try {
                    if (method.evaluate) {
                        std::optional<EvaluationResult> recorded = method.evaluate(scenario, graph, config.seed, config.episodes, feedback ? &inner : nullptr);
                        skipped = !recorded;
                        if (recorded)
                            r = std::move(*recorded);
                    } else {
                        r = EvaluationRunner::run(graph, request, *policy->policy, feedback ? &inner : nullptr);
                    }
                } catch (const PatrolError &) {
                    QObject::disconnect(forward);
                    if (canceled(feedback))
                        throw PatrolError(QStringLiteral("canceled"));
                    throw;
                }
                QObject::disconnect(forward);
            }
            if (skipped)
                continue;
            StudyPoint point;
            point.agents = n;
            point.episodes = r.coverage.episodes;
            for (size_t k = 0; k < CoverageMetrics::kPsi.size(); ++k) {
                if (const PsiCoverage *p = r.coverage.find(CoverageMetrics::kPsi[k])) {
                    point.w[k] = p->w;
                    point.wRaw[k] = p->wRaw;
                    point.spread[k] = p->perEpisode;
                }
            }
            point.entropy = r.coverage.entropyPaper;
            point.crimesSurveilled = r.coverage.crimesSurveilled;
            curve.points.push_back(point);
            if (feedback)
                feedback->setProgress(100.0 * done / total);
        }
        for (size_t k = 0; k < CoverageMetrics::kPsi.size(); ++k) {
            std::vector<int> xs;
            std::vector<double> ys;
            bool complete = true;
            for (const StudyPoint &p : curve.points) {
                complete = complete && p.wRaw[k].has_value();
                xs.push_back(p.agents);
                ys.push_back(p.wRaw[k].value_or(0.0));
            }
            if (complete)
                curve.knee[k] = knee(xs, ys, &curve.kneeDistance[k]);
        }
        result.curves.push_back(std::move(curve));
    }
    if (feedback)
        feedback->setProgress(100.0);
    return result;
}

QJsonObject PatrolCountStudyResult::toJson() const
{
    QJsonArray curvesJson;
    for (const StudyCurve &c : curves) {
        QJsonArray points;
        for (const StudyPoint &p : c.points) {
            QJsonObject w, raw;
            for (size_t k = 0; k < CoverageMetrics::kPsi.size(); ++k) {
                const QString key = QString::number(CoverageMetrics::kPsi[k]);
                w.insert(key, p.w[k] ? QJsonValue(*p.w[k]) : QJsonValue(QJsonValue::Null));
                raw.insert(key, p.wRaw[k] ? QJsonValue(*p.wRaw[k]) : QJsonValue(QJsonValue::Null));
            }
            points.append(QJsonObject{{QStringLiteral("agents"), p.agents},
                                      {QStringLiteral("episodes"), p.episodes},
                                      {QStringLiteral("W"), w},
                                      {QStringLiteral("W_raw"), raw},
                                      {QStringLiteral("entropy"), p.entropy},
                                      {QStringLiteral("crimes_surveilled"), p.crimesSurveilled}});
        }
        QJsonObject knees, distances;
        for (size_t k = 0; k < CoverageMetrics::kPsi.size(); ++k) {
            knees.insert(QString::number(CoverageMetrics::kPsi[k]), c.knee[k] ? QJsonValue(*c.knee[k]) : QJsonValue(QJsonValue::Null));
            distances.insert(QString::number(CoverageMetrics::kPsi[k]), c.kneeDistance[k]);
        }
        curvesJson.append(QJsonObject{{QStringLiteral("method"), c.method},
                                      {QStringLiteral("los_label"), c.losLabel},
                                      {QStringLiteral("points"), points},
                                      {QStringLiteral("knee"), knees},
                                      {QStringLiteral("knee_distance"), distances}});
    }
    return QJsonObject{{QStringLiteral("config"), config.toJson()},
                       {QStringLiteral("knee_rule"), QStringLiteral("max distance above the chord, axes scaled to [0, 1] (Kneedle without smoothing), on W_raw")},
                       {QStringLiteral("curves"), curvesJson}};
}

QString PatrolCountStudyResult::toCsv(bool header) const
{
    QString text = header ? QStringLiteral("Method,Init,N,Episodes,W3,W5,W10,W20,Entropy,W3_raw,W5_raw,W10_raw,W20_raw,Knee\n") : QString();
    for (const StudyCurve &c : curves) {
        QString method = c.method;
        if (method.contains(QLatin1Char(',')) || method.contains(QLatin1Char('"')))
            method = QLatin1Char('"') + method.replace(QLatin1Char('"'), QStringLiteral("\"\"")) + QLatin1Char('"');
        for (const StudyPoint &p : c.points) {
            QStringList cells{method, startModeName(config.scenario.start), QString::number(p.agents), QString::number(p.episodes)};
            for (const auto &w : p.w)
                cells << (w ? QString::number(*w, 'f', 3) : QStringLiteral("n/a"));
            cells << QString::number(p.entropy, 'f', 2);
            for (const auto &w : p.wRaw)
                cells << (w ? shortest(*w) : QStringLiteral("n/a"));
            QStringList knees;
            for (size_t k = 0; k < CoverageMetrics::kPsi.size(); ++k)
                if (c.knee[k] && *c.knee[k] == p.agents)
                    knees << QStringLiteral("W%1").arg(CoverageMetrics::kPsi[k]);
            cells << knees.join(QLatin1Char(';'));
            text += cells.join(QLatin1Char(',')) + QLatin1Char('\n');
        }
    }
    return text;
}

void PatrolCountStudyResult::appendTo(ComparisonTable &table) const
{
    for (const StudyCurve &c : curves) {
        for (const StudyPoint &p : c.points) {
            ComparisonRow row;
            row.method = c.method;
            row.losLabel = c.losLabel.isEmpty() ? c.method : c.losLabel;
            row.init = startModeName(config.scenario.start);
            row.agents = p.agents;
            row.episodes = p.episodes;
            row.w = p.w;
            row.spread = p.spread;
            row.entropy = p.entropy;
            table.addRow(std::move(row));
        }
    }
}

} // namespace patrol
