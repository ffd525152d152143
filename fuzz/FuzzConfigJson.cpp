// The JSON of a run's config: the learn config (config.json "learn", --set, presets) and the
// scenario, read and then validated as train and evaluate do.
#include "FuzzInput.h"

#include "env/ScenarioConfig.h"
#include "learn/LearnConfig.h"

#include <QJsonDocument>
#include <QJsonObject>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const QJsonObject object = QJsonDocument::fromJson(QByteArray(reinterpret_cast<const char *>(data), static_cast<qsizetype>(size))).object();
    patrol::fuzz::expectOnlyPatrolErrors([&] {
        const patrol::LearnConfig learn = patrol::LearnConfig::fromJson(object.value(QLatin1String("learn")).toObject());
        learn.validate();
    });
    patrol::fuzz::expectOnlyPatrolErrors([&] {
        const patrol::ScenarioConfig scenario = patrol::ScenarioConfig::fromJson(object.value(QLatin1String("scenario")).toObject());
        scenario.validate(40);
    });
    return 0;
}
