#include "EnvBench.h"

#include "DataPaths.h"

#include "CellTable.h"
#include "EvaluateCommand.h"
#include "PatrolError.h"
#include "env/BatchedPatrolEnv.h"
#include "env/EvaluationRunner.h"
#include "eval/PolicyChoice.h"

#include <QJsonObject>
#include <QTextStream>

#include <algorithm>
#include <chrono>
#include <ctime>

namespace patrol::cli {

namespace {

using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point a, Clock::time_point b)
{
    return std::chrono::duration<double>(b - a).count();
}

// CPU time of this thread: on a shared machine it measures the one-thread throughput without the
// time the scheduler gives to other processes.
double threadSeconds()
{
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

} // namespace

int runEnvBench(const QStringList &args)
{
    QTextStream out(stdout);
    QTextStream err(stderr);
    if (args.contains(QLatin1String("--help")) || args.contains(QLatin1String("-h"))) {
        out << "Usage: patrol bench env [--cells cells.jsonl] [--agents 5] [--los 3] [--episodes 256]\n"
               "                        [--seconds 2] [--json bench.json]\n"
               "Steps E episodes x N agents with uniformly random valid actions (drawn outside the timed\n"
               "step calls), observations, masks and rewards included; one thread.\n";
        return 0;
    }
    try {
        ScenarioConfig scenario;
        scenario.agents = 5;
        scenario.lineOfSight = 3;
        scenario.start = StartMode::Random;
        QString cellsPath = DataPaths::benchmarkCellsPath();
        QString jsonPath;
        int episodes = 256;
        double budget = 2.0;
        for (int k = 0; k < args.size(); ++k) {
            const QString a = args[k];
            if (EvaluateCommand::parseScenarioFlag(args, k, scenario))
                continue;
            if (a == QLatin1String("--cells"))
                cellsPath = EvaluateCommand::takeValue(args, k);
            else if (a == QLatin1String("--episodes"))
                episodes = EvaluateCommand::toInt(a, EvaluateCommand::takeValue(args, k), 1);
            else if (a == QLatin1String("--seconds"))
                budget = EvaluateCommand::toNumber(a, EvaluateCommand::takeValue(args, k));
            else if (a == QLatin1String("--json"))
                jsonPath = EvaluateCommand::takeValue(args, k);
            else
                throw PatrolError(QStringLiteral("%1: unknown option (see patrol bench env --help)").arg(a));
        }
        const CellTable cells = CellTable::readJsonl(cellsPath);
        const PatrolGraph graph(cells, scenario.skipEdgesTowardNodeZero);
        BatchedPatrolEnv env(graph, scenario, episodes, 1);
        const int n = scenario.agents, d = env.observationSize();
        const size_t rows = static_cast<size_t>(episodes) * n;
        std::vector<float> obs(rows * d), masks(rows * 9);
        std::vector<double> rewards(rows);
        std::vector<int32_t> actions(rows);
        const EnvBuffers buffers{obs.data(), masks.data(), rewards.data()};

        // Valid actions per node, for a cheap random pick (xorshift) outside the timed calls.
        std::vector<int32_t> valid(static_cast<size_t>(graph.nodeCount()) * 9), validCount(static_cast<size_t>(graph.nodeCount()));
        for (int v = 0; v < graph.nodeCount(); ++v) {
            int c = 0;
            for (int a = 0; a < 9; ++a)
                if (graph.actionMask(v)[a] != 0.0f)
                    valid[static_cast<size_t>(v) * 9 + c++] = a;
            validCount[v] = c;
        }
        uint64_t x = 88172645463325252ULL;
        const auto pick = [&] {
            const int32_t *pos = env.positions();
            for (size_t r = 0; r < rows; ++r) {
                x ^= x << 13;
                x ^= x >> 7;
                x ^= x << 17;
                const int v = pos[r];
                actions[r] = valid[static_cast<size_t>(v) * 9 + static_cast<size_t>((x >> 32) % static_cast<uint64_t>(validCount[v]))];
            }
        };

        double stepTime = 0.0, resetTime = 0.0, stepCpu = 0.0;
        long long agentSteps = 0;
        int episodeRounds = 0;
        const auto start = Clock::now();
        do {
            const auto r0 = Clock::now();
            env.reset(static_cast<int64_t>(episodeRounds) * episodes, buffers);
            resetTime += seconds(r0, Clock::now());
            while (!env.done()) {
                pick();
                const double c0 = threadSeconds();
                const auto t0 = Clock::now();
                env.step(actions.data(), buffers);
                stepTime += seconds(t0, Clock::now());
                stepCpu += threadSeconds() - c0;
                agentSteps += static_cast<long long>(rows);
            }
            ++episodeRounds;
        } while (seconds(start, Clock::now()) < budget);
        const double agentStepsPerSecond = agentSteps / stepCpu;
        const double wallAgentStepsPerSecond = agentSteps / stepTime;
        const double withResets = agentSteps / (stepTime + resetTime);

        // 100 greedy episodes with N = 10 from random starts (the evaluation protocol of §5/§6.1).
        ScenarioConfig greedyScenario = scenario;
        greedyScenario.agents = 10;
        greedyScenario.start = StartMode::Random;
        const PolicyChoice greedy = PolicyChoice::greedy(greedyScenario);
        const EvaluationRequest request = greedy.evaluationRequest(1, 100);
        std::vector<double> evalTimes;
        for (int rep = 0; rep < 7; ++rep) {
            const auto t0 = Clock::now();
            const EvaluationResult result = EvaluationRunner::run(graph, request, *greedy.policy);
            evalTimes.push_back(seconds(t0, Clock::now()) * 1000.0);
        }
        std::sort(evalTimes.begin(), evalTimes.end());
        const double evalMs = evalTimes[evalTimes.size() / 2];

        out << "env: N = " << n << ", L = " << scenario.lineOfSight << ", E = " << episodes << ", D = " << d << ", M = "
            << graph.nodeCount() << ", " << agentSteps << " agent-steps\n";
        out << QStringLiteral("  %1 agent-steps/s (step calls, thread CPU time; wall clock %2, with resets %3)\n")
                   .arg(agentStepsPerSecond, 0, 'f', 0)
                   .arg(wallAgentStepsPerSecond, 0, 'f', 0)
                   .arg(withResets, 0, 'f', 0);
        out << QStringLiteral("  100 greedy episodes, N = 10 (evaluation runner, metrics included): %1 ms (median of 7)\n").arg(evalMs, 0, 'f', 2);
        if (!jsonPath.isEmpty()) {
            QJsonObject o;
            o.insert(QStringLiteral("agent_steps_per_s"), agentStepsPerSecond);
            o.insert(QStringLiteral("agent_steps_per_s_wall"), wallAgentStepsPerSecond);
            o.insert(QStringLiteral("agent_steps_per_s_wall_with_resets"), withResets);
            o.insert(QStringLiteral("timing"), QStringLiteral("agent_steps_per_s: thread CPU time of the step calls"));
            o.insert(QStringLiteral("agent_steps"), static_cast<double>(agentSteps));
            o.insert(QStringLiteral("greedy_eval_100_episodes_n10_ms"), evalMs);
            o.insert(QStringLiteral("cells"), cellsPath);
            o.insert(QStringLiteral("episodes"), episodes);
            o.insert(QStringLiteral("observation_size"), d);
            o.insert(QStringLiteral("threads"), 1);
            o.insert(QStringLiteral("scenario"), scenario.toJson());
            writeJsonFile(QStringLiteral("--json"), jsonPath, o);
        }
        return 0;
    } catch (const PatrolError &e) {
        err << "patrol bench env: " << e.message() << "\n";
        return 1;
    }
}

} // namespace patrol::cli
