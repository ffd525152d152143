#include "TrainingCurves.h"

#include "learn/RunFolder.h"

#include <QFile>
#include <QJsonDocument>

#include <limits>

namespace patrol::studio {

TrainingCurves::TrainingCurves(QObject *parent)
    : QObject(parent)
{
    clear();
}

void TrainingCurves::clear()
{
    for (QVector<double> *v : {&steps, &rewardMean, &rewardMin, &rewardMax, &policyLoss, &valueLoss, &entropy, &kl, &evalSteps, &w3, &w5, &w10, &w20})
        v->clear();
    for (double &b : baselineW)
        b = std::numeric_limits<double>::quiet_NaN();
    envStepsPerSecond = wallSeconds = 0.0;
    m_records = 0;
    Q_EMIT cleared();
}

bool TrainingCurves::add(const QJsonObject &r)
{
    const QString type = r.value(QLatin1String("type")).toString();
    const auto num = [&](const char *key) { return r.value(QLatin1String(key)).toDouble(); };
    if (type == QLatin1String("iteration")) {
        steps << num("env_steps");
        rewardMean << num("reward_mean");
        rewardMin << num("reward_min");
        rewardMax << num("reward_max");
        policyLoss << num("policy_loss");
        valueLoss << num("value_loss");
        entropy << num("entropy");
        kl << num("kl");
    } else if (type == QLatin1String("evaluation")) {
        evalSteps << num("env_steps");
        w3 << num("w3");
        w5 << num("w5");
        w10 << num("w10");
        w20 << num("w20");
    } else if (type == QLatin1String("baseline")) {
        baselineW[0] = num("w3");
        baselineW[1] = num("w5");
        baselineW[2] = num("w10");
        baselineW[3] = num("w20");
    } else if (type == QLatin1String("timing")) {
        envStepsPerSecond = num("env_steps_per_s");
        wallSeconds = num("wall_s");
    } else {
        return false;
    }
    ++m_records;
    Q_EMIT recordAdded(type);
    return true;
}

int TrainingCurves::load(const QString &runDir)
{
    int n = 0;
    for (const QJsonObject &record : RunFolder(runDir).curveRecords())
        n += add(record) ? 1 : 0;
    return n;
}

} // namespace patrol::studio
