#pragma once

#include "CliCommand.h"

#include "env/EvaluationRunner.h"
#include "eval/PolicySpec.h"
#include "env/ScenarioConfig.h"

#include <QJsonArray>

#include <memory>
#include <optional>

namespace patrol {
class PatrolGraph;
}

namespace patrol::cli {

// `patrol evaluate`: S episodes of a policy, one paper-layout results row, optional JSON outputs.
class EvaluateCommand : public CliCommand
{
public:
    QString name() const override { return QStringLiteral("evaluate"); }
    QString summary() const override { return QStringLiteral("Evaluate a policy: coverage index W3..W20, entropy, PAI*"); }
    int run(const QStringList &arguments) override;

    static QString usage();

    // --policy greedy|random|RUN_DIR with --checkpoint FILE, --best and --argmax (which need a run
    // folder, and --best excludes --checkpoint). Throws PatrolError naming the flag.
    static PolicySpec policySpec(const QString &policy, const QString &checkpoint, bool best, bool argmax);

    // Shared by evaluate, trace and bench env: consumes args[k] (and its value) when it is one of
    // --agents --los --init --nu --alpha --alpha-plus --eta --phi --no-skip-node-zero; returns
    // whether it did. Throws PatrolError naming the flag for a bad value.
    static bool parseScenarioFlag(const QStringList &args, int &k, ScenarioConfig &scenario);
    static QString takeValue(const QStringList &args, int &k);
    static int toInt(const QString &flag, const QString &text, int minimum);
    static double toNumber(const QString &flag, const QString &text);

    // Reads --starts: a JSON list of lists of node ids, N per episode.
    // Reads a JSON file that must hold a non-empty list; errors name the flag and the file.
    static QJsonArray readJsonList(const QString &flag, const QString &path, const QString &expected);
    static std::vector<std::vector<int>> readStarts(const QString &path, int agents, int nodes);

    // The results row in the layout of the paper's tables: LoS, Init, N, W3, W5, W10, W20, Entropy.
    // format: "md", "csv" or "latex"; header adds the column names.
    static QString formatRow(const EvaluationResult &result, const QString &losLabel, const QString &format, bool header);
};

// Writes a JSON object through QSaveFile; throws PatrolError naming the flag and file.
void writeJsonFile(const QString &flag, const QString &path, const QJsonObject &object);

} // namespace patrol::cli
