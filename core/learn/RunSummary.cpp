#include "RunSummary.h"

#include "RunFolder.h"

#include "JsonFields.h"
#include "PatrolError.h"

#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QSaveFile>

#include <algorithm>
#include <cmath>
#include <functional>

namespace patrol {

namespace {

const char *const kStatusNames[]{"running", "finished", "canceled", "interrupted", "failed"};

double number(const QJsonObject &o, const char *key, const QString &path, int line)
{
    const QJsonValue v = o.value(QLatin1String(key));
    if (!v.isDouble())
        throw PatrolError(QStringLiteral("%1 line %2: field \"%3\": expected a number").arg(path).arg(line).arg(QLatin1String(key)));
    return v.toDouble();
}

// A cast of a double outside the target's range is undefined, so the range is checked first.
long long wholeNumber(const QJsonObject &o, const char *key, const QString &path, int line, double maximum)
{
    const double d = number(o, key, path, line);
    if (d < 0 || !isWholeNumber(d, maximum))
        throw PatrolError(QStringLiteral("%1 line %2: field \"%3\": expected a whole number from 0 to %4")
                              .arg(path)
                              .arg(line)
                              .arg(QLatin1String(key))
                              .arg(maximum));
    return static_cast<long long>(d);
}

int iterationNumber(const QJsonObject &o, const QString &path, int line)
{
    return static_cast<int>(wholeNumber(o, "iteration", path, line, 1e9));
}

long long envStepCount(const QJsonObject &o, const QString &path, int line)
{
    return wholeNumber(o, "env_steps", path, line, 9e15);
}

} // namespace

QString runStatusName(RunStatus status)
{
    return QLatin1String(kStatusNames[static_cast<int>(status)]);
}

RunStatus runStatusFromName(const QString &name, const QString &context)
{
    for (int k = 0; k < 5; ++k)
        if (name == QLatin1String(kStatusNames[k]))
            return static_cast<RunStatus>(k);
    throw PatrolError(QStringLiteral("%1: expected running, finished, canceled, interrupted or failed, got \"%2\"").arg(context, name));
}

QJsonObject RunStatusMarker::toJson() const
{
    QJsonArray s;
    for (int k : segments)
        s.append(k);
    QJsonObject o{{QStringLiteral("status"), runStatusName(status)}, {QStringLiteral("updated"), updated}, {QStringLiteral("segments"), s}};
    if (!message.isEmpty())
        o.insert(QStringLiteral("message"), message);
    return o;
}

RunStatusMarker RunStatusMarker::fromJson(const QJsonObject &o, const QString &file)
{
    RunStatusMarker m;
    if (!o.value(QLatin1String("status")).isString())
        throw PatrolError(QStringLiteral("%1: field \"status\": expected a string").arg(file));
    m.status = runStatusFromName(o.value(QLatin1String("status")).toString(), QStringLiteral("%1: field \"status\"").arg(file));
    m.message = o.value(QLatin1String("message")).toString();
    m.updated = o.value(QLatin1String("updated")).toString();
    const QJsonValue segments = o.value(QLatin1String("segments"));
    if (!segments.isUndefined() && !segments.isArray())
        throw PatrolError(QStringLiteral("%1: field \"segments\": expected an array of iterations").arg(file));
    for (const QJsonValue &v : segments.toArray()) {
        if (!v.isDouble() || v.toDouble() < 0)
            throw PatrolError(QStringLiteral("%1: field \"segments\": expected an array of iterations").arg(file));
        m.segments << v.toInt();
    }
    return m;
}

QString RunSummary::algorithmName() const
{
    return toString(learn.algorithm).toUpper();
}

bool RunSummary::isResumable() const
{
    return hasCheckpoint && (status == RunStatus::Canceled || status == RunStatus::Interrupted);
}

double RunSummary::duration(const RunFolder &folder, const QVector<int> &segments)
{
    const QString timingPath = folder.timingPath();
    double total = 0.0, sessionLast = 0.0, previous = -1.0;
    int session = -1;
    folder.forEachTiming([&](const QJsonObject &o, int line) {
        const int iteration = iterationNumber(o, timingPath, line);
        const double wall = number(o, "wall_s", timingPath, line);
        // The session of this line: the last segment start before it, or a drop in wall_s.
        int s = session;
        if (!segments.isEmpty()) {
            s = 0;
            for (int k = 0; k < segments.size(); ++k)
                if (segments[k] < iteration)
                    s = k;
        } else if (wall < previous) {
            ++s;
        }
        if (s != session) {
            total += sessionLast;
            session = s;
        }
        sessionLast = wall;
        previous = wall;
    });
    return total + sessionLast;
}

RunSummary RunSummary::read(const QString &runDir, bool live)
{
    RunSummary r;
    r.runDir = QFileInfo(runDir).absoluteFilePath();
    r.name = QFileInfo(runDir).fileName();
    const RunFolder folder(runDir);
    const QString configPath = folder.configPath();
    if (!QFileInfo::exists(configPath))
        throw PatrolError(QStringLiteral("%1: not a run folder (no config.json)").arg(runDir));
    const QJsonObject config = folder.readConfig();
    if (!config.value(QLatin1String("scenario")).isObject())
        throw PatrolError(QStringLiteral("%1: field \"scenario\": expected an object").arg(configPath));
    if (!config.value(QLatin1String("learn")).isObject())
        throw PatrolError(QStringLiteral("%1: field \"learn\": expected an object").arg(configPath));
    try {
        r.scenario = ScenarioConfig::fromJson(config.value(QLatin1String("scenario")).toObject());
        r.learn = LearnConfig::fromJson(config.value(QLatin1String("learn")).toObject());
    } catch (const PatrolError &e) {
        throw PatrolError(QStringLiteral("%1: %2").arg(configPath, e.message()));
    }
    bool ok = false;
    r.seed = config.value(QLatin1String("seed")).toString().toULongLong(&ok);
    if (!ok)
        throw PatrolError(QStringLiteral("%1: field \"seed\": expected an unsigned integer as a string").arg(configPath));
    r.threads = config.value(QLatin1String("threads")).toInt(1);
    r.observationSize = config.value(QLatin1String("observation_size")).toInt();
    r.cellsSha256 = config.value(QLatin1String("cells")).toObject().value(QLatin1String("sha256")).toString();
    r.cellsPath = config.value(QLatin1String("cells")).toObject().value(QLatin1String("path")).toString();
    const QJsonValue zone = config.value(QLatin1String("zone"));
    if (!zone.isUndefined() && !zone.isString())
        throw PatrolError(QStringLiteral("%1: field \"zone\": expected the zone's name as a string").arg(configPath));
    r.zoneName = zone.toString();

    const QString metricsPath = folder.metricsPath();
    folder.forEachMetrics([&](const QJsonObject &o, int line) {
        const QString type = o.value(QLatin1String("type")).toString();
        if (type == QLatin1String("iteration")) {
            r.iterations = iterationNumber(o, metricsPath, line);
            r.envSteps = envStepCount(o, metricsPath, line);
        } else if (type == QLatin1String("evaluation")) {
            const double w3 = number(o, "w3", metricsPath, line);
            ++r.evaluations;
            r.lastW3 = w3;
            if (!r.bestW3 || w3 > *r.bestW3) {
                r.bestW3 = w3;
                r.bestW3EnvSteps = envStepCount(o, metricsPath, line);
            }
        } else if (type == QLatin1String("baseline")) {
            r.greedyW3 = number(o, "w3", metricsPath, line);
        } else {
            throw PatrolError(QStringLiteral("%1 line %2: field \"type\": expected iteration, evaluation or baseline").arg(metricsPath).arg(line));
        }
    });
    const std::optional<RunStatusMarker> marker = folder.readStatus();
    r.durationSeconds = duration(folder, marker ? marker->segments : QVector<int>());
    r.hasCheckpoint = QFileInfo::exists(folder.checkpointPath());
    if (marker)
        r.message = marker->message;
    const bool budgetReached = r.iterations > 0 && r.envSteps >= r.learn.totalEnvSteps;
    if (marker && marker->status == RunStatus::Failed)
        r.status = RunStatus::Failed;
    else if (live)
        r.status = RunStatus::Running;
    else if (budgetReached || (marker && marker->status == RunStatus::Finished))
        r.status = RunStatus::Finished;
    else if (marker && marker->status == RunStatus::Canceled)
        r.status = RunStatus::Canceled;
    else
        r.status = RunStatus::Interrupted;
    return r;
}

} // namespace patrol
