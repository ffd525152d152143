#include "Checkpoint.h"

#include "PatrolError.h"
#include "SafeWrite.h"
#include "PolicyModel.h"

#include <QFile>
#include <QJsonDocument>

#include <torch/torch.h>

#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

namespace patrol {

namespace {

const char *const kFormat = "patrol-checkpoint";
const int kFormatVersion = 1;

QJsonObject shapeToJson(const ModelShape &s)
{
    QJsonObject o;
    o[QStringLiteral("agents")] = s.agents;
    o[QStringLiteral("observation_size")] = s.observationSize;
    o[QStringLiteral("node_count")] = s.nodeCount;
    o[QStringLiteral("max_est")] = s.maxEst;
    o[QStringLiteral("steps")] = s.steps;
    return o;
}

ModelShape shapeFromJson(const QJsonObject &o)
{
    ModelShape s;
    s.agents = o.value(QStringLiteral("agents")).toInt();
    s.observationSize = o.value(QStringLiteral("observation_size")).toInt();
    s.nodeCount = o.value(QStringLiteral("node_count")).toInt();
    s.maxEst = o.value(QStringLiteral("max_est")).toDouble();
    s.steps = o.value(QStringLiteral("steps")).toInt();
    return s;
}

torch::serialize::InputArchive openArchive(const QString &path)
{
    if (!QFile::exists(path))
        throw PatrolError(QStringLiteral("checkpoint %1: file not found").arg(path));
    torch::serialize::InputArchive archive;
    try {
        archive.load_from(path.toStdString());
    } catch (const std::exception &) {
        throw PatrolError(QStringLiteral("checkpoint %1: not a readable checkpoint (corrupt or not a patrol checkpoint file)").arg(path));
    }
    return archive;
}

CheckpointState readMeta(torch::serialize::InputArchive &archive, const QString &path)
{
    torch::Tensor meta;
    if (!archive.try_read("meta", meta) || meta.scalar_type() != torch::kUInt8)
        throw PatrolError(QStringLiteral("checkpoint %1: field \"meta\" missing: not a patrol checkpoint").arg(path));
    meta = meta.contiguous();
    const QByteArray bytes(reinterpret_cast<const char *>(meta.data_ptr<uint8_t>()), static_cast<int>(meta.numel()));
    QJsonParseError error;
    const auto doc = QJsonDocument::fromJson(bytes, &error);
    if (error.error != QJsonParseError::NoError || !doc.isObject())
        throw PatrolError(QStringLiteral("checkpoint %1: field \"meta\": invalid JSON (%2)").arg(path, error.errorString()));
    return CheckpointState::fromJson(doc.object(), path);
}

} // namespace

QJsonObject CheckpointState::toJson() const
{
    QJsonObject o;
    o[QStringLiteral("format")] = QString::fromLatin1(kFormat);
    o[QStringLiteral("format_version")] = kFormatVersion;
    o[QStringLiteral("iteration")] = iteration;
    o[QStringLiteral("env_steps")] = static_cast<double>(envSteps);
    o[QStringLiteral("kl_coeff")] = klCoeff;
    o[QStringLiteral("scenario")] = scenario.toJson();
    o[QStringLiteral("learn")] = learn.toJson();
    o[QStringLiteral("shape")] = shapeToJson(shape);
    o[QStringLiteral("seed")] = QString::number(seed);
    o[QStringLiteral("shuffle_rng")] = shuffleRngState;
    o[QStringLiteral("extra")] = extra;
    return o;
}

CheckpointState CheckpointState::fromJson(const QJsonObject &o, const QString &path)
{
    if (o.value(QStringLiteral("format")).toString() != QLatin1String(kFormat))
        throw PatrolError(QStringLiteral("checkpoint %1: field \"format\": expected \"%2\"").arg(path, QLatin1String(kFormat)));
    if (o.value(QStringLiteral("format_version")).toInt() != kFormatVersion)
        throw PatrolError(QStringLiteral("checkpoint %1: field \"format_version\": expected %2").arg(path).arg(kFormatVersion));
    CheckpointState s;
    s.iteration = o.value(QStringLiteral("iteration")).toInt();
    s.envSteps = static_cast<long long>(o.value(QStringLiteral("env_steps")).toDouble());
    s.klCoeff = o.value(QStringLiteral("kl_coeff")).toDouble();
    s.scenario = ScenarioConfig::fromJson(o.value(QStringLiteral("scenario")).toObject());
    s.learn = LearnConfig::fromJson(o.value(QStringLiteral("learn")).toObject());
    s.shape = shapeFromJson(o.value(QStringLiteral("shape")).toObject());
    s.seed = o.value(QStringLiteral("seed")).toString().toULongLong();
    s.shuffleRngState = o.value(QStringLiteral("shuffle_rng")).toString();
    s.extra = o.value(QStringLiteral("extra")).toObject();
    return s;
}

std::string Checkpoint::serialize(const CheckpointState &state, PolicyModel &model, torch::optim::Adam &optimizer)
{
    torch::serialize::OutputArchive archive;
    torch::serialize::OutputArchive modelArchive;
    model->save(modelArchive);
    archive.write("model", modelArchive);
    torch::serialize::OutputArchive optimArchive;
    optimizer.save(optimArchive);
    archive.write("optimizer", optimArchive);
    const QByteArray meta = QJsonDocument(state.toJson()).toJson(QJsonDocument::Compact);
    auto metaTensor = torch::empty({meta.size()}, torch::kUInt8);
    std::memcpy(metaTensor.data_ptr<uint8_t>(), meta.constData(), static_cast<size_t>(meta.size()));
    archive.write("meta", metaTensor);
    std::ostringstream stream;
    archive.save_to(stream);
    return stream.str();
}

void Checkpoint::writeAtomically(const QString &path, const std::string &bytes)
{
    // A temporary name of this process's own beside the target (QSaveFile), flushed, checked and
    // fsync'ed before the rename: the previous checkpoint stays whole until the new one is.
    writeFileAtomically(path, QByteArray::fromRawData(bytes.data(), static_cast<qsizetype>(bytes.size())),
                        QStringLiteral("checkpoint %1: cannot write").arg(path));
}

void Checkpoint::save(const QString &path, const CheckpointState &state, PolicyModel &model, torch::optim::Adam &optimizer)
{
    writeAtomically(path, serialize(state, model, optimizer));
}

CheckpointState Checkpoint::readState(const QString &path)
{
    auto archive = openArchive(path);
    return readMeta(archive, path);
}

CheckpointState Checkpoint::load(const QString &path, PolicyModel &model, torch::optim::Adam *optimizer)
{
    auto archive = openArchive(path);
    auto state = readMeta(archive, path);
    try {
        torch::serialize::InputArchive modelArchive;
        archive.read("model", modelArchive);
        model->load(modelArchive);
        if (optimizer) {
            torch::serialize::InputArchive optimArchive;
            archive.read("optimizer", optimArchive);
            optimizer->load(optimArchive);
        }
    } catch (const PatrolError &) {
        throw;
    } catch (const std::exception &) {
        throw PatrolError(QStringLiteral("checkpoint %1: tensors do not match the network of preset \"%2\" (corrupt file or another configuration)")
                              .arg(path, state.learn.preset));
    }
    return state;
}

void Checkpoint::validate(const CheckpointState &state, const ScenarioConfig &scenario, int observationSize,
                          const QString &preset, const QString &path)
{
    auto mismatch = [&](const QString &field, const QString &have, const QString &want) {
        throw PatrolError(QStringLiteral("checkpoint %1: field \"%2\" is %3 but the scenario has %4 (checkpoint from another scenario)")
                              .arg(path, field, have, want));
    };
    if (state.scenario.agents != scenario.agents)
        mismatch(QStringLiteral("agents (N)"), QString::number(state.scenario.agents), QString::number(scenario.agents));
    if (state.scenario.lineOfSight != scenario.lineOfSight)
        mismatch(QStringLiteral("line of sight (L)"), QString::number(state.scenario.lineOfSight), QString::number(scenario.lineOfSight));
    if (state.shape.observationSize != observationSize)
        mismatch(QStringLiteral("observation size (D)"), QString::number(state.shape.observationSize), QString::number(observationSize));
    if (state.scenario.steps != scenario.steps)
        mismatch(QStringLiteral("steps (T)"), QString::number(state.scenario.steps), QString::number(scenario.steps));
    if (!preset.isEmpty() && state.learn.preset != preset)
        mismatch(QStringLiteral("preset"), state.learn.preset, preset);
}

} // namespace patrol
