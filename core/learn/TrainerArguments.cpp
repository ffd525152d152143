#include "TrainerArguments.h"

#include "FlagValues.h"
#include "PatrolError.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cmath>

namespace patrol {

namespace {

// A budget is a whole number of env steps that the iteration count can hold: 9e18 would overflow.
long long flagEnvSteps(const QString &flag, const QString &text)
{
    const double v = flagNumber(flag, text);
    if (v < 1 || v > static_cast<double>(LearnConfig::kMaxEnvSteps) || v != std::floor(v))
        throw PatrolError(QStringLiteral("%1: expected a whole number of env steps from 1 to %2, got \"%3\"")
                              .arg(flag)
                              .arg(LearnConfig::kMaxEnvSteps)
                              .arg(text));
    return static_cast<long long>(v);
}

} // namespace

TrainerSettings trainerSettingsFromArguments(const QStringList &args, bool requireOut)
{
    TrainerSettings s;
    s.scenario.start = StartMode::Best;
    QString preset = QStringLiteral("lean");
    for (int k = 0; k < args.size(); ++k)
        if (args[k] == QLatin1String("--preset"))
            preset = takeFlagValue(args, k);
    s.learn = LearnConfig::fromPreset(preset);
    QStringList overrides;
    for (int k = 0; k < args.size(); ++k) {
        const QString a = args[k];
        if (a == QLatin1String("--preset"))
            ++k;
        else if (a == QLatin1String("--cells"))
            s.cellsPath = takeFlagValue(args, k);
        else if (a == QLatin1String("--out"))
            s.runDir = takeFlagValue(args, k);
        else if (a == QLatin1String("--algo"))
            s.learn.algorithm = learnAlgorithmFromString(takeFlagValue(args, k), QStringLiteral("--algo"));
        else if (a == QLatin1String("--mixer"))
            s.learn.mixer = valueMixerFromString(takeFlagValue(args, k), QStringLiteral("--mixer"));
        else if (a == QLatin1String("--agents"))
            s.scenario.agents = flagInt(a, takeFlagValue(args, k), 1);
        else if (a == QLatin1String("--los"))
            s.scenario.lineOfSight = flagInt(a, takeFlagValue(args, k), -1);
        else if (a == QLatin1String("--init"))
            s.scenario.start = startModeFromName(takeFlagValue(args, k), QStringLiteral("--init"));
        else if (a == QLatin1String("--nu"))
            s.scenario.nu = flagNumber(a, takeFlagValue(args, k));
        else if (a == QLatin1String("--alpha"))
            s.scenario.alpha = flagNumber(a, takeFlagValue(args, k));
        else if (a == QLatin1String("--eta"))
            s.scenario.eta = flagNumber(a, takeFlagValue(args, k));
        else if (a == QLatin1String("--env-steps")) {
            s.learn.totalEnvSteps = flagEnvSteps(a, takeFlagValue(args, k));
            s.budgetGiven = true;
        } else if (a == QLatin1String("--episodes"))
            s.learn.episodesPerIteration = flagInt(a, takeFlagValue(args, k), 1);
        else if (a == QLatin1String("--epochs"))
            s.learn.epochs = flagInt(a, takeFlagValue(args, k), 1);
        else if (a == QLatin1String("--lr")) {
            const QString text = takeFlagValue(args, k);
            s.learn.learningRate = flagNumber(a, text);
            if (!(s.learn.learningRate > 0))
                throw PatrolError(QStringLiteral("--lr: expected a learning rate > 0, got \"%1\"").arg(text));
        } else if (a == QLatin1String("--eval-every"))
            s.learn.evaluationEvery = flagInt(a, takeFlagValue(args, k), 1);
        else if (a == QLatin1String("--checkpoint-every"))
            s.learn.checkpointEvery = flagInt(a, takeFlagValue(args, k), 1);
        else if (a == QLatin1String("--seed"))
            s.seed = static_cast<unsigned long long>(flagInt(a, takeFlagValue(args, k), 0));
        else if (a == QLatin1String("--threads"))
            s.threads = flagInt(a, takeFlagValue(args, k), 1);
        else if (a == QLatin1String("--thread-split"))
            s.threadSplit = threadSplitFromString(takeFlagValue(args, k), a);
        else if (a == QLatin1String("--resume")) {
            s.resume = true; // `--resume RUN_DIR` or `--out RUN_DIR --resume`
            if (k + 1 < args.size() && !args[k + 1].startsWith(QLatin1String("--")))
                s.runDir = args[++k];
        }
        else if (a == QLatin1String("--set"))
            overrides << takeFlagValue(args, k);
        else if (a == QLatin1String("--json") || a == QLatin1String("--iterations"))
            ++k; // bench options, handled by the caller
        else
            throw PatrolError(QStringLiteral("%1: unknown option").arg(a));
    }
    if (!overrides.isEmpty()) {
        // Applied after the other flags, through the config's own JSON reader (same checks).
        QJsonObject o = s.learn.toJson();
        for (const QString &kv : overrides) {
            const auto eq = kv.indexOf(QLatin1Char('='));
            if (eq <= 0)
                throw PatrolError(QStringLiteral("--set %1: expected KEY=JSON").arg(kv));
            const QString key = kv.left(eq);
            if (key == QLatin1String("total_env_steps"))
                s.budgetGiven = true;
            if (!o.contains(key))
                throw PatrolError(QStringLiteral("--set %1: unknown learn-config key \"%2\"").arg(kv, key));
            const QByteArray wrapped = "[" + kv.mid(eq + 1).toUtf8() + "]";
            QJsonParseError error{};
            const auto doc = QJsonDocument::fromJson(wrapped, &error);
            QJsonValue value;
            if (doc.isArray() && doc.array().size() == 1)
                value = doc.array().at(0);
            else
                value = kv.mid(eq + 1); // a bare word is a string (e.g. --set mixer=qmix)
            o[key] = value;
        }
        s.learn = LearnConfig::fromJson(o);
    }
    if (s.learn.totalEnvSteps < 1)
        throw PatrolError(QStringLiteral("--env-steps: expected a positive number"));
    if (s.cellsPath.isEmpty())
        throw PatrolError(QStringLiteral("--cells: a cells.jsonl file is required"));
    if (requireOut && s.runDir.isEmpty())
        throw PatrolError(QStringLiteral("--out: a run folder is required"));
    return s;
}

} // namespace patrol
