#include "Checkpoint.h"

#include "PatrolError.h"
#include "SafeWrite.h"
#include "PolicyModel.h"

#include <QCryptographicHash>
#include <QFile>
#include <QJsonDocument>

#include <torch/torch.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include <sys/stat.h>

namespace patrol {

namespace {

const char *const kFormat = "patrol-checkpoint";
// Version 2 stores the model and the optimizer as byte records beside "meta", with a "sha256" record
// over all three; version 1 (nested archives, no hash) is still read, without the integrity check.
const int kFormatVersion = 2;
const int kUncheckedFormatVersion = 1;
// Trained weights stay within a few units; a weight far beyond this is a damaged file, not a policy
// (10^38-sized weights evaluated "fine" before, with nonsense results).
const double kMaxWeightMagnitude = 1e6;

torch::Tensor bytesTensor(const std::string &bytes)
{
    auto t = torch::empty({static_cast<int64_t>(bytes.size())}, torch::kUInt8);
    if (!bytes.empty())
        std::memcpy(t.data_ptr<uint8_t>(), bytes.data(), bytes.size());
    return t;
}

QByteArray tensorBytes(const torch::Tensor &tensor)
{
    const auto t = tensor.contiguous();
    return QByteArray(reinterpret_cast<const char *>(t.data_ptr<uint8_t>()), static_cast<qsizetype>(t.numel()));
}

QByteArray digestOf(const QByteArray &model, const QByteArray &optimizer, const QByteArray &meta)
{
    QCryptographicHash h(QCryptographicHash::Sha256);
    h.addData(model);
    h.addData(optimizer);
    h.addData(meta);
    return h.result().toHex();
}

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
    // stat, never open, first: opening a FIFO blocks until a writer comes, and a device is no file.
    struct stat st {};
    if (::stat(QFile::encodeName(path).constData(), &st) != 0)
        throw PatrolError(QStringLiteral("checkpoint %1: file not found").arg(path));
    if (!S_ISREG(st.st_mode))
        throw PatrolError(QStringLiteral("checkpoint %1: not a regular file (a FIFO, device or folder): expected a checkpoint file").arg(path));
    torch::serialize::InputArchive archive;
    try {
        archive.load_from(path.toStdString());
    } catch (const std::exception &) {
        throw PatrolError(QStringLiteral("checkpoint %1: not a readable checkpoint (corrupt or not a patrol checkpoint file)").arg(path));
    }
    return archive;
}

// The records of a checkpoint as read: the meta JSON and, for version 2, the model and optimizer
// bytes whose SHA-256 (with meta's) matched the stored one.
struct Records
{
    CheckpointState state;
    QByteArray model;
    QByteArray optimizer;
};

Records readRecords(torch::serialize::InputArchive &archive, const QString &path)
{
    torch::Tensor meta;
    if (!archive.try_read("meta", meta) || meta.scalar_type() != torch::kUInt8)
        throw PatrolError(QStringLiteral("checkpoint %1: field \"meta\" missing: not a patrol checkpoint").arg(path));
    const QByteArray bytes = tensorBytes(meta);
    QJsonParseError error;
    const auto doc = QJsonDocument::fromJson(bytes, &error);
    if (error.error != QJsonParseError::NoError || !doc.isObject())
        throw PatrolError(QStringLiteral("checkpoint %1: field \"meta\": invalid JSON (%2)").arg(path, error.errorString()));
    const int version = doc.object().value(QStringLiteral("format_version")).toInt();
    Records r;
    if (version == kFormatVersion) {
        torch::Tensor model, optimizer, sha;
        if (!archive.try_read("model_bytes", model) || !archive.try_read("optimizer_bytes", optimizer) || !archive.try_read("sha256", sha)
            || model.scalar_type() != torch::kUInt8 || optimizer.scalar_type() != torch::kUInt8 || sha.scalar_type() != torch::kUInt8)
            throw PatrolError(QStringLiteral("checkpoint %1: records \"model_bytes\", \"optimizer_bytes\" or \"sha256\" missing (corrupt file)").arg(path));
        r.model = tensorBytes(model);
        r.optimizer = tensorBytes(optimizer);
        const QByteArray stored = tensorBytes(sha);
        const QByteArray actual = digestOf(r.model, r.optimizer, bytes);
        if (stored != actual)
            throw PatrolError(QStringLiteral("checkpoint %1: field \"sha256\" is %2 but the records hash to %3 (corrupt file: damaged on disk or edited)")
                                  .arg(path, QString::fromLatin1(stored.left(64)), QString::fromLatin1(actual)));
    }
    r.state = CheckpointState::fromJson(doc.object(), path);
    if (version == kUncheckedFormatVersion)
        r.state.notice = QStringLiteral("checkpoint %1: format_version 1 carries no SHA-256; loaded without the integrity check").arg(path);
    return r;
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
    const int version = o.value(QStringLiteral("format_version")).toInt();
    if (version != kFormatVersion && version != kUncheckedFormatVersion)
        throw PatrolError(QStringLiteral("checkpoint %1: field \"format_version\": expected %2 or %3").arg(path).arg(kUncheckedFormatVersion).arg(kFormatVersion));
    CheckpointState s;
    s.iteration = o.value(QStringLiteral("iteration")).toInt();
    s.envSteps = o.value(QStringLiteral("env_steps")).toInteger(-1);
    if (s.envSteps < 0)
        throw PatrolError(QStringLiteral("checkpoint %1: field \"env_steps\": expected a whole number >= 0").arg(path));
    s.klCoeff = o.value(QStringLiteral("kl_coeff")).toDouble();
    s.scenario = ScenarioConfig::fromJson(o.value(QStringLiteral("scenario")).toObject());
    s.learn = LearnConfig::fromJson(o.value(QStringLiteral("learn")).toObject());
    s.shape = shapeFromJson(o.value(QStringLiteral("shape")).toObject());
    s.seed = o.value(QStringLiteral("seed")).toString().toULongLong();
    s.shuffleRngState = o.value(QStringLiteral("shuffle_rng")).toString();
    s.extra = o.value(QStringLiteral("extra")).toObject();

    // Where the run stands must fit its own budget: a run of 35 iterations whose meta said 99
    // resumed as "done" before.
    const long long perIteration = static_cast<long long>(s.learn.episodesPerIteration) * s.scenario.steps;
    if (perIteration <= 0 || s.learn.totalEnvSteps <= 0)
        throw PatrolError(QStringLiteral("checkpoint %1: field \"learn\": expected episodes per iteration, steps and a budget > 0").arg(path));
    const long long total = s.learn.totalEnvSteps / perIteration + (s.learn.totalEnvSteps % perIteration != 0);
    if (s.iteration < 0 || s.iteration > total)
        throw PatrolError(QStringLiteral("checkpoint %1: field \"iteration\" is %2, expected 0 to %3 (the run's %4 env steps of %5 per iteration)")
                              .arg(path)
                              .arg(s.iteration)
                              .arg(total)
                              .arg(s.learn.totalEnvSteps)
                              .arg(perIteration));
    if (s.envSteps != s.iteration * perIteration)
        throw PatrolError(QStringLiteral("checkpoint %1: field \"env_steps\" is %2, expected %3 (iteration %4 × %5 env steps)")
                              .arg(path)
                              .arg(s.envSteps)
                              .arg(s.iteration * perIteration)
                              .arg(s.iteration)
                              .arg(perIteration));
    return s;
}

std::string Checkpoint::serialize(const CheckpointState &state, PolicyModel &model, torch::optim::Adam &optimizer)
{
    // The model and the optimizer are archived to bytes of their own, so that one SHA-256 over
    // exactly the bytes that are loaded back (with meta's) tells a damaged file from a good one.
    std::ostringstream modelStream, optimStream;
    {
        torch::serialize::OutputArchive modelArchive;
        model->save(modelArchive);
        modelArchive.save_to(modelStream);
        torch::serialize::OutputArchive optimArchive;
        optimizer.save(optimArchive);
        optimArchive.save_to(optimStream);
    }
    const std::string modelBytes = modelStream.str(), optimBytes = optimStream.str();
    const QByteArray meta = QJsonDocument(state.toJson()).toJson(QJsonDocument::Compact);
    const QByteArray sha = digestOf(QByteArray::fromRawData(modelBytes.data(), static_cast<qsizetype>(modelBytes.size())),
                                    QByteArray::fromRawData(optimBytes.data(), static_cast<qsizetype>(optimBytes.size())), meta);
    torch::serialize::OutputArchive archive;
    archive.write("model_bytes", bytesTensor(modelBytes));
    archive.write("optimizer_bytes", bytesTensor(optimBytes));
    archive.write("meta", bytesTensor(meta.toStdString()));
    archive.write("sha256", bytesTensor(sha.toStdString()));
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
    return readRecords(archive, path).state;
}

CheckpointState Checkpoint::load(const QString &path, PolicyModel &model, torch::optim::Adam *optimizer)
{
    auto archive = openArchive(path);
    Records records = readRecords(archive, path);
    try {
        torch::serialize::InputArchive modelArchive;
        torch::serialize::InputArchive optimArchive;
        if (records.state.notice.isEmpty()) {
            modelArchive.load_from(records.model.constData(), static_cast<size_t>(records.model.size()));
            if (optimizer)
                optimArchive.load_from(records.optimizer.constData(), static_cast<size_t>(records.optimizer.size()));
        } else {
            archive.read("model", modelArchive);
            if (optimizer)
                archive.read("optimizer", optimArchive);
        }
        model->load(modelArchive);
        if (optimizer)
            optimizer->load(optimArchive);
    } catch (const PatrolError &) {
        throw;
    } catch (const std::exception &) {
        throw PatrolError(QStringLiteral("checkpoint %1: tensors do not match the network of preset \"%2\" (corrupt file or another configuration)")
                              .arg(path, records.state.learn.preset));
    }
    // A hash only proves the file is what was written; the weights must also be usable. NaN, Inf
    // or absurd magnitudes evaluated with exit 0 and plausible-looking numbers before.
    torch::NoGradGuard noGrad;
    const auto check = [&](const std::string &name, const torch::Tensor &t) {
        if (!t.is_floating_point() || t.numel() == 0)
            return;
        if (!torch::isfinite(t).all().item<bool>())
            throw PatrolError(QStringLiteral("checkpoint %1: tensor \"%2\" holds NaN or Inf: expected finite weights (corrupt or diverged run)")
                                  .arg(path, QString::fromStdString(name)));
        const double largest = t.abs().max().item<double>();
        if (largest > kMaxWeightMagnitude)
            throw PatrolError(QStringLiteral("checkpoint %1: tensor \"%2\" holds a weight of magnitude %3: expected at most %4 (corrupt or diverged run)")
                                  .arg(path, QString::fromStdString(name))
                                  .arg(largest, 0, 'g', 3)
                                  .arg(kMaxWeightMagnitude, 0, 'g', 3));
    };
    for (const auto &p : model->named_parameters())
        check(p.key(), p.value());
    for (const auto &b : model->named_buffers())
        check(b.key(), b.value());
    return records.state;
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
