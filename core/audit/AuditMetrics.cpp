#include "AuditMetrics.h"

#include "PatrolError.h"
#include "env/CoverageMetrics.h"
#include "env/PatrolGraph.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace patrol {

double AuditMetrics::gini(const std::vector<double> &values)
{
    const size_t n = values.size();
    double total = 0.0;
    for (double v : values)
        total += v;
    if (n == 0 || total <= 0.0)
        return 0.0;
    // Σ_i Σ_j |x_i − x_j| = 2 Σ_k (2k − n − 1) x_(k) over the ascending order, k = 1..n.
    std::vector<double> sorted = values;
    std::sort(sorted.begin(), sorted.end());
    double weighted = 0.0;
    for (size_t k = 0; k < n; ++k)
        weighted += (2.0 * static_cast<double>(k + 1) - static_cast<double>(n) - 1.0) * sorted[k];
    const double mean = total / static_cast<double>(n);
    return 2.0 * weighted / (2.0 * static_cast<double>(n) * static_cast<double>(n) * mean);
}

double AuditMetrics::generalisedGini(double gini, int64_t units, int64_t events)
{
    if (events <= 0)
        return gini;
    const double factor = std::max(1.0, static_cast<double>(units) / static_cast<double>(events));
    return factor * (gini - 1.0) + 1.0;
}

std::vector<LorenzPoint> AuditMetrics::lorenzCurve(const std::vector<double> &values)
{
    std::vector<double> sorted = values;
    std::sort(sorted.begin(), sorted.end());
    double total = 0.0;
    for (double v : sorted)
        total += v;
    const double n = static_cast<double>(sorted.size());
    std::vector<LorenzPoint> curve{{0.0, 0.0}};
    double running = 0.0;
    for (size_t k = 0; k < sorted.size(); ++k) {
        running += sorted[k];
        curve.push_back({static_cast<double>(k + 1) / n, total > 0.0 ? running / total : 0.0});
    }
    return curve;
}

double AuditMetrics::dissimilarity(const std::vector<double> &p, const std::vector<double> &q)
{
    double d = 0.0;
    for (size_t k = 0; k < std::min(p.size(), q.size()); ++k)
        d += std::abs(p[k] - q[k]);
    return 0.5 * d;
}

std::optional<double> AuditMetrics::median(std::vector<double> values)
{
    if (values.empty())
        return std::nullopt;
    std::sort(values.begin(), values.end());
    const size_t n = values.size();
    return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

std::vector<std::vector<int>> AuditMetrics::timelines(const EpisodeRun &run, RouteKind kind)
{
    std::vector<std::vector<int>> out;
    out.reserve(run.routes.size());
    for (size_t i = 0; i < run.routes.size(); ++i) {
        if (kind == RouteKind::StartAndPostStep) {
            out.push_back(run.routes[i]);
        } else {
            std::vector<int> line;
            line.reserve(run.routes[i].size() + 1);
            line.push_back(run.starts.at(i));
            line.insert(line.end(), run.routes[i].begin(), run.routes[i].end());
            out.push_back(std::move(line));
        }
    }
    return out;
}

double AuditMetrics::positionalPredictability(const std::vector<EpisodeRun> &runs, RouteKind kind, int nodeCount)
{
    if (runs.empty())
        return 0.0;
    std::vector<std::vector<std::vector<int>>> lines;
    lines.reserve(runs.size());
    for (const EpisodeRun &run : runs)
        lines.push_back(timelines(run, kind));
    const size_t patrols = lines.front().size();
    const size_t length = patrols > 0 ? lines.front().front().size() : 0;
    std::vector<int> atNode(static_cast<size_t>(nodeCount), 0);
    double sum = 0.0;
    int terms = 0;
    for (size_t i = 0; i < patrols; ++i) {
        for (size_t t = 1; t < length; ++t) {
            int most = 0;
            for (const auto &episode : lines)
                most = std::max(most, ++atNode[static_cast<size_t>(episode[i][t])]);
            for (const auto &episode : lines)
                atNode[static_cast<size_t>(episode[i][t])] = 0;
            sum += static_cast<double>(most) / static_cast<double>(lines.size());
            ++terms;
        }
    }
    return terms > 0 ? sum / terms : 0.0;
}

std::optional<double> AuditMetrics::routeOverlap(const std::vector<EpisodeRun> &runs)
{
    if (runs.size() < 2)
        return std::nullopt;
    double sum = 0.0;
    int64_t pairs = 0;
    for (size_t e = 0; e < runs.size(); ++e) {
        for (size_t f = e + 1; f < runs.size(); ++f) {
            const auto &a = runs[e].visited, &b = runs[f].visited; // ascending
            size_t i = 0, j = 0, common = 0;
            while (i < a.size() && j < b.size()) {
                if (a[i] == b[j]) {
                    ++common;
                    ++i;
                    ++j;
                } else if (a[i] < b[j]) {
                    ++i;
                } else {
                    ++j;
                }
            }
            const size_t unionSize = a.size() + b.size() - common;
            sum += unionSize > 0 ? static_cast<double>(common) / static_cast<double>(unionSize) : 1.0;
            ++pairs;
        }
    }
    return sum / static_cast<double>(pairs);
}

double AuditMetrics::entropyRate(const std::vector<EpisodeRun> &runs, RouteKind kind, int nodeCount)
{
    // n_uw in a map per source node: a route visits few of the M² pairs.
    std::vector<std::map<int, int64_t>> moves(static_cast<size_t>(nodeCount));
    int64_t total = 0;
    for (const EpisodeRun &run : runs) {
        for (const auto &line : timelines(run, kind)) {
            for (size_t t = 0; t + 1 < line.size(); ++t) {
                ++moves[static_cast<size_t>(line[t])][line[t + 1]];
                ++total;
            }
        }
    }
    if (total == 0)
        return 0.0;
    double h = 0.0;
    for (const auto &row : moves) {
        int64_t leaving = 0;
        for (const auto &[to, n] : row)
            leaving += n;
        for (const auto &[to, n] : row) {
            const double pTransition = static_cast<double>(n) / static_cast<double>(leaving);
            h -= (static_cast<double>(n) / static_cast<double>(total)) * std::log(pTransition);
        }
    }
    return h;
}

double AuditMetrics::cellReturnTimeEntropy(const std::vector<EpisodeRun> &runs, RouteKind kind, int cell, int steps)
{
    std::vector<int64_t> returns(static_cast<size_t>(steps) + 1, 0); // by return time 1..T
    int64_t samples = 0;
    for (const EpisodeRun &run : runs) {
        const auto lines = timelines(run, kind);
        int last = -1;
        const size_t length = lines.empty() ? 0 : lines.front().size();
        for (size_t t = 0; t < length; ++t) {
            const bool present = std::any_of(lines.begin(), lines.end(), [&](const std::vector<int> &l) { return l[t] == cell; });
            if (!present)
                continue;
            if (last >= 0) {
                const size_t gap = t - static_cast<size_t>(last);
                if (gap >= returns.size())
                    returns.resize(gap + 1, 0);
                ++returns[gap];
                ++samples;
            }
            last = static_cast<int>(t);
        }
    }
    if (samples == 0)
        return 0.0;
    return CoverageMetrics::entropy(returns, static_cast<double>(samples));
}

double AuditMetrics::returnTimeEntropy(const std::vector<EpisodeRun> &runs, RouteKind kind, const std::vector<int> &cells, int steps)
{
    if (cells.empty())
        return 0.0;
    double sum = 0.0;
    for (int v : cells)
        sum += cellReturnTimeEntropy(runs, kind, v, steps);
    return sum / static_cast<double>(cells.size());
}

PolicyAudit AuditMetrics::compute(const PatrolGraph &graph, const std::vector<EpisodeRun> &runs, const ScenarioConfig &scenario, RouteKind kind,
                                  bool deterministicSingleRun, const QString &name, const AuditSettings &settings)
{
    if (runs.empty())
        throw PatrolError(QStringLiteral("%1: no recorded episodes to audit").arg(name));
    const int m = graph.nodeCount();
    const std::vector<int> &zone = graph.zoneNodes();
    const int zoneCount = graph.zoneNodeCount();
    PolicyAudit a;
    a.name = name;
    a.episodes = static_cast<int>(runs.size());
    a.agents = scenario.agents;
    a.steps = scenario.steps;
    a.routes = kind;
    a.deterministicSingleRun = deterministicSingleRun;
    a.zoneNodes = zoneCount;

    // p, q and cov over C, from the counts of §6.3 and the hits of §6.2.
    const std::vector<int64_t> counts = CoverageMetrics::zoneCounts(graph, CoverageMetrics::routeOccurrences(runs, m));
    const std::vector<int> hits = CoverageMetrics::episodeHits(runs, m);
    double estTotal = 0.0;
    for (int v : zone)
        estTotal += graph.est(v);
    for (int64_t c : counts)
        a.recordedVisits += c;
    a.patrolShare.assign(static_cast<size_t>(m), 0.0);
    a.crimeShare.assign(static_cast<size_t>(m), 0.0);
    a.coverage.assign(static_cast<size_t>(m), 0.0);
    std::vector<double> p, q;
    p.reserve(zone.size());
    q.reserve(zone.size());
    for (size_t k = 0; k < zone.size(); ++k) {
        const size_t v = static_cast<size_t>(zone[k]);
        a.patrolShare[v] = a.recordedVisits > 0 ? static_cast<double>(counts[k]) / static_cast<double>(a.recordedVisits) : 0.0;
        a.crimeShare[v] = estTotal > 0.0 ? graph.est(zone[k]) / estTotal : 0.0;
        a.coverage[v] = static_cast<double>(hits[v]) / static_cast<double>(runs.size());
        p.push_back(a.patrolShare[v]);
        q.push_back(a.crimeShare[v]);
    }

    // Concentration and mismatch.
    a.lorenz = lorenzCurve(p);
    a.gini = gini(p);
    a.giniGeneralised = generalisedGini(a.gini, zoneCount, a.recordedVisits);
    a.dissimilarity = dissimilarity(p, q);
    std::vector<double> dosages;
    for (int v : zone)
        if (const auto r = a.dosage(v))
            dosages.push_back(*r);
    if (!dosages.empty())
        a.dosageMax = *std::max_element(dosages.begin(), dosages.end());
    a.dosageMedian = median(dosages);
    const auto &ranked = graph.zoneNodesByEstDescending();
    a.topSize = CoverageMetrics::topSize(zoneCount, kTopPsi);
    for (int k = 0; k < a.topSize; ++k) {
        a.topTimeShare += a.patrolShare[static_cast<size_t>(ranked[k])];
        a.topCrimeShare += a.crimeShare[static_cast<size_t>(ranked[k])];
    }
    std::vector<uint8_t> seen(static_cast<size_t>(m), 0);
    double missedSum = 0.0;
    for (const EpisodeRun &run : runs) {
        for (int v : run.visited)
            seen[static_cast<size_t>(v)] = 1;
        for (int v : zone)
            if (!seen[static_cast<size_t>(v)])
                missedSum += a.crimeShare[static_cast<size_t>(v)];
        for (int v : run.visited)
            seen[static_cast<size_t>(v)] = 0;
    }
    a.unwatchedCrimePerEpisode = missedSum / static_cast<double>(runs.size());
    for (int v : zone)
        if (hits[static_cast<size_t>(v)] == 0)
            a.unwatchedCrime += a.crimeShare[static_cast<size_t>(v)];

    // Exposure to an observer.
    for (int v : zone) {
        const double e = a.exposure(v);
        if (a.exposureNode < 0 || e > a.exposureMax) {
            a.exposureMax = e;
            a.exposureNode = v;
        }
    }
    a.positionalPredictability = positionalPredictability(runs, kind, m);
    a.routeOverlap = routeOverlap(runs);
    if (!a.routeOverlap && deterministicSingleRun)
        a.routeOverlap = 1.0; // the same route every shift
    a.entropyRate = entropyRate(runs, kind, m);
    a.returnTimeCells = CoverageMetrics::topSize(zoneCount, settings.returnTimePsi);
    a.returnTimeEntropy = returnTimeEntropy(runs, kind, std::vector<int>(ranked.begin(), ranked.begin() + a.returnTimeCells), scenario.steps);
    const CoverageResult coverage = CoverageMetrics::compute(graph, runs, scenario.agents, scenario.steps, deterministicSingleRun);
    a.entropy = deterministicSingleRun ? 0.0 : coverage.entropyFormula;
    a.entropyNormalised = zoneCount > 1 ? a.entropy / std::log(static_cast<double>(zoneCount)) : 0.0;
    return a;
}

} // namespace patrol
