#include "CoverageMetrics.h"

#include "EvaluationRunner.h"
#include "PatrolGraph.h"

#include <QJsonArray>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace patrol {

Spread Spread::of(const std::vector<double> &values)
{
    Spread s;
    if (values.empty())
        return s;
    double sum = 0.0;
    s.min = values.front();
    s.max = values.front();
    for (double v : values) {
        sum += v;
        s.min = std::min(s.min, v);
        s.max = std::max(s.max, v);
    }
    s.mean = sum / static_cast<double>(values.size());
    double sq = 0.0;
    for (double v : values)
        sq += (v - s.mean) * (v - s.mean);
    s.sd = std::sqrt(sq / static_cast<double>(values.size()));
    return s;
}

QJsonObject Spread::toJson() const
{
    return {{QStringLiteral("mean"), mean}, {QStringLiteral("sd"), sd}, {QStringLiteral("min"), min}, {QStringLiteral("max"), max}};
}

const PsiCoverage *CoverageResult::find(int value) const
{
    for (const PsiCoverage &p : psi)
        if (p.psi == value)
            return &p;
    return nullptr;
}

QJsonObject CoverageResult::toJson() const
{
    QJsonObject w, wRaw, sizes, pai, spread;
    const auto orNull = [](const std::optional<double> &v) { return v ? QJsonValue(*v) : QJsonValue(QJsonValue::Null); };
    for (const PsiCoverage &p : psi) {
        const QString key = QString::number(p.psi);
        w.insert(key, orNull(p.w));
        wRaw.insert(key, orNull(p.wRaw));
        sizes.insert(key, p.topSize);
        pai.insert(key, orNull(p.pai));
        spread.insert(key, p.perEpisode ? QJsonValue(p.perEpisode->toJson()) : QJsonValue(QJsonValue::Null));
    }
    QJsonObject o;
    o.insert(QStringLiteral("episodes"), episodes);
    o.insert(QStringLiteral("W"), w);
    o.insert(QStringLiteral("W_raw"), wRaw);
    o.insert(QStringLiteral("top_sizes"), sizes);
    o.insert(QStringLiteral("PAI_star"), pai);
    o.insert(QStringLiteral("per_episode_top_fraction"), spread);
    o.insert(QStringLiteral("entropy"), entropyPaper);
    o.insert(QStringLiteral("entropy_formula"), entropyFormula);
    o.insert(QStringLiteral("entropy_normalised"), entropyNormalised);
    o.insert(QStringLiteral("crimes_surveilled"), crimesSurveilled);
    return o;
}

int CoverageMetrics::topSize(int zoneNodes, int psi)
{
    return static_cast<int>((static_cast<int64_t>(zoneNodes) * psi) / 100);
}

double CoverageMetrics::roundTo(double value, int decimals)
{
    if (!std::isfinite(value))
        return value;
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value); // exact value, ties to even
    return std::strtod(buffer, nullptr);
}

std::optional<double> CoverageMetrics::coverageIndex(const std::vector<int> &hitsOfTop, int episodes)
{
    if (hitsOfTop.empty() || episodes <= 0)
        return std::nullopt;
    double sum = 0.0;
    for (int h : hitsOfTop)
        sum += static_cast<double>(h) / episodes;
    return sum / static_cast<double>(hitsOfTop.size());
}

double CoverageMetrics::entropy(const std::vector<int64_t> &counts, double denominator)
{
    double h = 0.0;
    for (int64_t c : counts) {
        if (c <= 0)
            continue;
        const double p = static_cast<double>(c) / denominator;
        h -= p * std::log(p);
    }
    return h;
}

double CoverageMetrics::normalisedEntropy(const std::vector<int64_t> &counts)
{
    int64_t total = 0;
    for (int64_t c : counts)
        total += std::max<int64_t>(c, 0);
    if (counts.size() < 2 || total == 0)
        return 0.0;
    return entropy(counts, static_cast<double>(total)) / std::log(static_cast<double>(counts.size()));
}

CoverageMetrics::TopCover CoverageMetrics::topCovered(const PatrolGraph &graph, const std::vector<int> &visited, int topSize)
{
    std::vector<uint8_t> inVisited(static_cast<size_t>(graph.nodeCount()), 0);
    for (int v : visited)
        inVisited[static_cast<size_t>(v)] = 1;
    TopCover cover;
    const auto &ranked = graph.zoneNodesByEstDescending();
    for (int k = 0; k < topSize && k < static_cast<int>(ranked.size()); ++k) {
        if (inVisited[static_cast<size_t>(ranked[k])]) {
            ++cover.nodes;
            cover.est += graph.est(ranked[k]);
        }
    }
    return cover;
}

double CoverageMetrics::crimesSurveilled(const std::vector<double> &est, const std::vector<int32_t> &counts)
{
    double total = 0.0;
    for (size_t v = 0; v < counts.size(); ++v) {
        for (int k = 1; k <= counts[v]; ++k)
            total += est[v] / k;
    }
    return total;
}

std::vector<int> CoverageMetrics::episodeHits(const std::vector<EpisodeRun> &runs, int nodeCount)
{
    std::vector<int> hits(static_cast<size_t>(nodeCount), 0);
    for (const EpisodeRun &run : runs)
        for (int v : run.visited)
            ++hits[static_cast<size_t>(v)];
    return hits;
}

std::vector<int64_t> CoverageMetrics::routeOccurrences(const std::vector<EpisodeRun> &runs, int nodeCount)
{
    std::vector<int64_t> occurrences(static_cast<size_t>(nodeCount), 0);
    for (const EpisodeRun &run : runs)
        for (const auto &route : run.routes)
            for (int v : route)
                ++occurrences[static_cast<size_t>(v)];
    return occurrences;
}

std::vector<int64_t> CoverageMetrics::zoneCounts(const PatrolGraph &graph, const std::vector<int64_t> &perNode)
{
    std::vector<int64_t> counts;
    counts.reserve(static_cast<size_t>(graph.zoneNodeCount()));
    for (int v : graph.zoneNodes())
        counts.push_back(perNode[static_cast<size_t>(v)]);
    return counts;
}

std::vector<int> CoverageMetrics::visitedNodes(const std::vector<std::vector<int>> &routes, int nodeCount)
{
    std::vector<uint8_t> seen(static_cast<size_t>(nodeCount), 0);
    for (const auto &route : routes)
        for (int v : route)
            seen[static_cast<size_t>(v)] = 1;
    std::vector<int> visited;
    for (int v = 0; v < nodeCount; ++v)
        if (seen[static_cast<size_t>(v)])
            visited.push_back(v);
    return visited;
}

CoverageResult CoverageMetrics::compute(const PatrolGraph &graph, const std::vector<EpisodeRun> &runs, int agents, int steps,
                                        bool deterministicSingleRun, int entropyEpisodes)
{
    CoverageResult r;
    const int episodes = static_cast<int>(runs.size());
    r.episodes = episodes;
    const int m = graph.nodeCount();
    const int zoneCount = graph.zoneNodeCount();
    const auto &ranked = graph.zoneNodesByEstDescending();

    const std::vector<int> hits = episodeHits(runs, m);

    double zoneEst = 0.0;
    for (int v : graph.zoneNodes())
        zoneEst += graph.est(v);

    for (int psi : kPsi) {
        PsiCoverage p;
        p.psi = psi;
        p.topSize = topSize(zoneCount, psi);
        if (p.topSize > 0 && episodes > 0) {
            std::vector<int> topHits;
            topHits.reserve(static_cast<size_t>(p.topSize));
            double topEst = 0.0;
            for (int k = 0; k < p.topSize; ++k) {
                topHits.push_back(hits[static_cast<size_t>(ranked[k])]);
                topEst += graph.est(ranked[k]);
            }
            p.wRaw = coverageIndex(topHits, episodes);
            p.w = roundTo(*p.wRaw, 3);
            if (zoneEst > 0)
                p.pai = (topEst / zoneEst) / (static_cast<double>(p.topSize) / zoneCount);
            std::vector<double> fractions;
            fractions.reserve(runs.size());
            for (const EpisodeRun &run : runs)
                fractions.push_back(static_cast<double>(topCovered(graph, run.visited, p.topSize).nodes) / p.topSize);
            p.perEpisode = Spread::of(fractions);
        }
        r.psi.push_back(p);
    }

    // Entropy over route occurrences, zone nodes in node order (§6.3).
    const std::vector<int64_t> counts = zoneCounts(graph, routeOccurrences(runs, m));
    r.entropyFormula = entropy(counts, static_cast<double>(entropyEpisodes) * steps * agents);
    r.entropyPaper = deterministicSingleRun ? 0.0 : roundTo(r.entropyFormula, 2);
    r.entropyNormalised = normalisedEntropy(counts);

    double crimes = 0.0;
    for (const EpisodeRun &run : runs)
        crimes += crimesSurveilled(graph.estimates(), run.counts);
    r.crimesSurveilled = episodes > 0 ? crimes / episodes : 0.0;
    return r;
}

} // namespace patrol
