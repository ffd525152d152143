#include "TeamOrienteeringSearch.h"

#include "Feedback.h"
#include "PatrolError.h"
#include "PlanInstance.h"

#include <algorithm>

namespace patrol {

TeamOrienteeringSearch::TeamOrienteeringSearch(const PlanInstance &instance, uint64_t seed)
    : m_instance(instance), m_rng(seed)
{
}

int TeamOrienteeringSearch::insertionDelta(int agent, const std::vector<int> &route, int pos, int target) const
{
    const int inf = PlanInstance::kUnreachable;
    const int in = pos == 0 ? m_instance.fromStart(agent, target) : m_instance.between(route[static_cast<size_t>(pos - 1)], target);
    if (in >= inf)
        return inf;
    if (pos == static_cast<int>(route.size()))
        return in;
    const int out = m_instance.between(target, route[static_cast<size_t>(pos)]);
    const int old = pos == 0 ? m_instance.fromStart(agent, route.front()) : m_instance.between(route[static_cast<size_t>(pos - 1)], route[static_cast<size_t>(pos)]);
    if (out >= inf)
        return inf;
    return in + out - old;
}

int TeamOrienteeringSearch::totalSteps(const Routes &routes) const
{
    int total = 0;
    for (size_t i = 0; i < routes.size(); ++i)
        total += m_instance.routeSteps(static_cast<int>(i), routes[i]);
    return total;
}

void TeamOrienteeringSearch::markRouted(const Routes &routes)
{
    std::fill(m_routed.begin(), m_routed.end(), 0);
    for (const auto &route : routes)
        for (int k : route)
            m_routed[static_cast<size_t>(k)] = 1;
    m_steps.resize(routes.size());
    for (size_t i = 0; i < routes.size(); ++i)
        m_steps[i] = m_instance.routeSteps(static_cast<int>(i), routes[i]);
}

bool TeamOrienteeringSearch::twoOpt(Routes &routes)
{
    bool any = false;
    for (size_t i = 0; i < routes.size(); ++i) {
        auto &route = routes[i];
        bool improved = true;
        while (improved) {
            improved = false;
            const int n = static_cast<int>(route.size());
            for (int a = 0; a + 1 < n && !improved; ++a) {
                for (int b = a + 1; b < n && !improved; ++b) {
                    std::reverse(route.begin() + a, route.begin() + b + 1);
                    const int steps = m_instance.routeSteps(static_cast<int>(i), route);
                    if (steps < m_steps[i]) {
                        m_steps[i] = steps;
                        improved = any = true;
                    } else {
                        std::reverse(route.begin() + a, route.begin() + b + 1);
                    }
                }
            }
        }
    }
    return any;
}

bool TeamOrienteeringSearch::relocate(Routes &routes)
{
    // Moves one target to its cheapest place (any route) when that saves steps overall.
    bool any = false;
    const int steps = m_instance.steps();
    for (size_t i = 0; i < routes.size(); ++i) {
        for (size_t p = 0; p < routes[i].size(); ++p) {
            const int k = routes[i][p];
            std::vector<int> without = routes[i];
            without.erase(without.begin() + static_cast<ptrdiff_t>(p));
            const int withoutSteps = m_instance.routeSteps(static_cast<int>(i), without);
            const int saved = m_steps[i] - withoutSteps;
            int bestDelta = saved, bestRoute = -1, bestPos = -1;
            for (size_t j = 0; j < routes.size(); ++j) {
                const auto &r = j == i ? without : routes[j];
                const int base = j == i ? withoutSteps : m_steps[j];
                for (int q = 0; q <= static_cast<int>(r.size()); ++q) {
                    if (j == i && q == static_cast<int>(p))
                        continue;
                    const int delta = insertionDelta(static_cast<int>(j), r, q, k);
                    if (delta < bestDelta && base + delta <= steps) {
                        bestDelta = delta;
                        bestRoute = static_cast<int>(j);
                        bestPos = q;
                    }
                }
            }
            if (bestRoute < 0)
                continue;
            routes[i] = std::move(without);
            m_steps[i] = withoutSteps;
            auto &target = routes[static_cast<size_t>(bestRoute)];
            target.insert(target.begin() + bestPos, k);
            m_steps[static_cast<size_t>(bestRoute)] = m_instance.routeSteps(bestRoute, target);
            any = true;
            if (p >= routes[i].size())
                break;
        }
    }
    return any;
}

bool TeamOrienteeringSearch::insert(Routes &routes)
{
    // Cheapest feasible insertions, best prize per added step first, until nothing fits.
    bool any = false;
    const int steps = m_instance.steps();
    const int k = m_instance.targetCount();
    for (;;) {
        double bestScore = -1.0;
        int bestTarget = -1, bestRoute = -1, bestPos = -1;
        for (int t = 0; t < k; ++t) {
            if (m_routed[static_cast<size_t>(t)] || !m_instance.reachable(t))
                continue;
            for (size_t i = 0; i < routes.size(); ++i) {
                for (int q = 0; q <= static_cast<int>(routes[i].size()); ++q) {
                    const int delta = insertionDelta(static_cast<int>(i), routes[i], q, t);
                    if (m_steps[i] + delta > steps)
                        continue;
                    double score = m_instance.prize(t) / (std::max(delta, 0) + 0.1);
                    if (m_insertNoise > 0.0)
                        score *= 1.0 + m_insertNoise * std::uniform_real_distribution<double>(0.0, 1.0)(m_rng);
                    if (score > bestScore) {
                        bestScore = score;
                        bestTarget = t;
                        bestRoute = static_cast<int>(i);
                        bestPos = q;
                    }
                }
            }
        }
        if (bestTarget < 0)
            return any;
        auto &route = routes[static_cast<size_t>(bestRoute)];
        route.insert(route.begin() + bestPos, bestTarget);
        m_steps[static_cast<size_t>(bestRoute)] = m_instance.routeSteps(bestRoute, route);
        m_routed[static_cast<size_t>(bestTarget)] = 1;
        any = true;
    }
}

bool TeamOrienteeringSearch::swapUnrouted(Routes &routes)
{
    // Replaces a routed target by an unrouted one when that gains prize, or saves steps at equal prize.
    bool any = false;
    const int steps = m_instance.steps();
    const int k = m_instance.targetCount();
    for (size_t i = 0; i < routes.size(); ++i) {
        for (size_t p = 0; p < routes[i].size(); ++p) {
            const int old = routes[i][p];
            int bestTarget = -1, bestSteps = m_steps[i];
            double bestPrize = m_instance.prize(old);
            for (int t = 0; t < k; ++t) {
                if (m_routed[static_cast<size_t>(t)] || !m_instance.reachable(t))
                    continue;
                routes[i][p] = t;
                const int s = m_instance.routeSteps(static_cast<int>(i), routes[i]);
                const double prize = m_instance.prize(t);
                if (s <= steps && (prize > bestPrize + 1e-12 || (prize >= bestPrize - 1e-12 && s < bestSteps))) {
                    bestTarget = t;
                    bestSteps = s;
                    bestPrize = prize;
                }
            }
            routes[i][p] = bestTarget >= 0 ? bestTarget : old;
            if (bestTarget >= 0) {
                m_routed[static_cast<size_t>(old)] = 0;
                m_routed[static_cast<size_t>(bestTarget)] = 1;
                m_steps[i] = bestSteps;
                any = true;
            }
        }
    }
    return any;
}

void TeamOrienteeringSearch::localSearch(Routes &routes)
{
    markRouted(routes);
    for (int round = 0; round < 1000; ++round) {
        bool changed = twoOpt(routes);
        changed = relocate(routes) || changed;
        changed = insert(routes) || changed;
        changed = swapUnrouted(routes) || changed;
        if (!changed)
            break;
    }
}

void TeamOrienteeringSearch::shake(Routes &routes, int length)
{
    for (auto &route : routes) {
        if (route.empty())
            continue;
        const int n = static_cast<int>(route.size());
        const int start = static_cast<int>(m_rng() % static_cast<uint64_t>(n));
        const int count = std::min(length, n);
        std::vector<int> kept;
        for (int j = 0; j < n; ++j) {
            const int offset = (j - start + n) % n;
            if (offset >= count)
                kept.push_back(route[static_cast<size_t>(j)]);
        }
        route = std::move(kept);
    }
}

std::vector<std::vector<int>> TeamOrienteeringSearch::walksOf(const Routes &routes) const
{
    std::vector<std::vector<int>> walks;
    walks.reserve(routes.size());
    for (size_t i = 0; i < routes.size(); ++i)
        walks.push_back(m_instance.expand(static_cast<int>(i), routes[i]));
    return walks;
}

TeamOrienteeringSearch::Outcome TeamOrienteeringSearch::run(int iterations, const QElapsedTimer &clock, double secondsLimit, double target,
                                                            Feedback *feedback)
{
    const int n = m_instance.agents();
    m_routed.assign(static_cast<size_t>(m_instance.targetCount()), 0);
    Routes current(static_cast<size_t>(n));
    localSearch(current);

    Outcome best;
    best.routes = current;
    best.walks = walksOf(current);
    best.value = m_instance.coverage(best.walks);
    double currentValue = best.value;
    int currentSteps = totalSteps(current);

    int length = 1;
    const auto longest = [](const Routes &r) {
        size_t l = 0;
        for (const auto &route : r)
            l = std::max(l, route.size());
        return static_cast<int>(l);
    };
    for (int it = 0; it < iterations; ++it) {
        if (best.value >= target - 1e-9)
            break;
        if (canceled(feedback))
            throw PatrolError(QStringLiteral("plan: cancelled"));
        if (clock.elapsed() > secondsLimit * 1000.0) {
            best.timeLimited = true;
            break;
        }
        best.iterations = it + 1;
        if (feedback)
            feedback->setProgress(100.0 * std::max(static_cast<double>(it) / iterations, clock.elapsed() / (secondsLimit * 1000.0)));
        Routes candidate = current;
        shake(candidate, length);
        localSearch(candidate);
        auto walks = walksOf(candidate);
        const double value = m_instance.coverage(walks);
        const int steps = totalSteps(candidate);
        if (value > best.value + 1e-9) {
            best.routes = candidate;
            best.walks = std::move(walks);
            best.value = value;
        }
        if (value > currentValue + 1e-9 || (value >= currentValue - 1e-9 && steps < currentSteps)) {
            current = std::move(candidate);
            currentValue = value;
            currentSteps = steps;
            length = 1;
        } else if (++length > std::max(2, longest(current) / 2 + 1)) {
            length = 1;
            current = best.routes; // restart from the best
            currentValue = best.value;
            currentSteps = totalSteps(current);
        }
    }
    return best;
}

} // namespace patrol
