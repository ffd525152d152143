#include "SweepSpec.h"

#include "PatrolError.h"
#include "learn/TrainerArguments.h"

#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>

#include <cmath>

namespace patrol {

namespace {

const QStringList kSweepSpecKeys{QStringLiteral("cells"), QStringLiteral("cross"), QStringLiteral("fixed"), QStringLiteral("set"),
                           QStringLiteral("evaluate")};

QString sweepKeyList(const QStringList &keys)
{
    return keys.join(QStringLiteral(", "));
}

QJsonObject sweepObjectAt(const QJsonObject &o, const QString &key, const QString &source)
{
    const QJsonValue v = o.value(key);
    if (v.isUndefined() || v.isNull())
        return {};
    if (!v.isObject())
        throw PatrolError(QStringLiteral("%1: \"%2\": expected an object").arg(source, key));
    return v.toObject();
}

// The value goes through `patrol train`'s own flag reader, so a sweep refuses exactly what the
// command refuses, with the spec's key in front of the flag's message.
void checkSweepParameter(const QString &source, const QString &where, const QString &key, const QJsonValue &value, const QString &cells)
{
    if (!value.isString() && !value.isDouble())
        throw PatrolError(QStringLiteral("%1: \"%2\".%3: expected a string or a number").arg(source, where, key));
    const QString flag = QStringLiteral("--") + QString(key).replace(QLatin1Char('_'), QLatin1Char('-'));
    try {
        trainerSettingsFromArguments({QStringLiteral("--cells"), cells, flag, SweepEntry::valueText(value)}, false);
    } catch (const PatrolError &e) {
        throw PatrolError(QStringLiteral("%1: \"%2\".%3: %4").arg(source, where, key, e.message()));
    }
}

} // namespace

const QStringList &SweepSpec::parameterKeys()
{
    static const QStringList keys{QStringLiteral("algo"),      QStringLiteral("preset"),   QStringLiteral("mixer"),
                                  QStringLiteral("agents"),    QStringLiteral("los"),      QStringLiteral("init"),
                                  QStringLiteral("nu"),        QStringLiteral("alpha"),    QStringLiteral("eta"),
                                  QStringLiteral("env_steps"), QStringLiteral("episodes"), QStringLiteral("epochs"),
                                  QStringLiteral("lr"),        QStringLiteral("eval_every"), QStringLiteral("checkpoint_every"),
                                  QStringLiteral("seed")};
    return keys;
}

SweepSpec SweepSpec::read(const QString &path)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        throw PatrolError(QStringLiteral("%1: cannot read the sweep spec: %2").arg(path, file.errorString()));
    QJsonParseError error{};
    const QJsonDocument doc = QJsonDocument::fromJson(file.readAll(), &error);
    if (error.error != QJsonParseError::NoError)
        throw PatrolError(QStringLiteral("%1: not JSON (%2 at offset %3)").arg(path, error.errorString()).arg(error.offset));
    if (!doc.isObject())
        throw PatrolError(QStringLiteral("%1: expected a JSON object with \"cells\" and \"cross\"").arg(path));
    return fromJson(doc.object(), path, QFileInfo(path).absolutePath());
}

SweepSpec SweepSpec::fromJson(const QJsonObject &o, const QString &source, const QString &baseDir)
{
    for (auto it = o.begin(); it != o.end(); ++it)
        if (!kSweepSpecKeys.contains(it.key()))
            throw PatrolError(QStringLiteral("%1: unknown key \"%2\" (expected %3)").arg(source, it.key(), sweepKeyList(kSweepSpecKeys)));
    SweepSpec spec;
    const QJsonValue cells = o.value(QStringLiteral("cells"));
    if (!cells.isString() || cells.toString().isEmpty())
        throw PatrolError(QStringLiteral("%1: \"cells\": expected the path of a cells.jsonl file").arg(source));
    spec.cellsPath = QDir::cleanPath(QDir(baseDir).absoluteFilePath(cells.toString()));
    if (!QFileInfo(spec.cellsPath).isFile())
        throw PatrolError(QStringLiteral("%1: \"cells\": no such file %2").arg(source, spec.cellsPath));

    spec.cross = sweepObjectAt(o, QStringLiteral("cross"), source);
    spec.fixed = sweepObjectAt(o, QStringLiteral("fixed"), source);
    spec.set = sweepObjectAt(o, QStringLiteral("set"), source);
    const QStringList &known = parameterKeys();
    for (auto it = spec.cross.begin(); it != spec.cross.end(); ++it) {
        if (!known.contains(it.key()))
            throw PatrolError(QStringLiteral("%1: \"cross\": unknown key \"%2\" (expected one of %3)").arg(source, it.key(), sweepKeyList(known)));
        if (!it.value().isArray())
            throw PatrolError(QStringLiteral("%1: \"cross\".%2: expected a list of values").arg(source, it.key()));
        const QJsonArray values = it.value().toArray();
        if (values.isEmpty())
            throw PatrolError(QStringLiteral("%1: \"cross\".%2: the list is empty (a cross list needs at least one value)").arg(source, it.key()));
        for (const QJsonValue &v : values)
            checkSweepParameter(source, QStringLiteral("cross"), it.key(), v, spec.cellsPath);
        for (qsizetype a = 0; a < values.size(); ++a)
            for (qsizetype b = a + 1; b < values.size(); ++b)
                if (values[a] == values[b])
                    throw PatrolError(QStringLiteral("%1: \"cross\".%2: the value %3 is listed twice").arg(source, it.key(), SweepEntry::valueText(values[a])));
    }
    for (auto it = spec.fixed.begin(); it != spec.fixed.end(); ++it) {
        if (!known.contains(it.key()))
            throw PatrolError(QStringLiteral("%1: \"fixed\": unknown key \"%2\" (expected one of %3)").arg(source, it.key(), sweepKeyList(known)));
        if (spec.cross.contains(it.key()))
            throw PatrolError(QStringLiteral("%1: \"fixed\".%2: the key is also in \"cross\"").arg(source, it.key()));
        checkSweepParameter(source, QStringLiteral("fixed"), it.key(), it.value(), spec.cellsPath);
    }
    for (auto it = spec.set.begin(); it != spec.set.end(); ++it) {
        if (it.key() == QLatin1String("total_env_steps"))
            throw PatrolError(QStringLiteral("%1: \"set\".total_env_steps: give the budget as \"env_steps\" in \"cross\" or \"fixed\"").arg(source));
        const QByteArray json = QJsonDocument(QJsonArray{it.value()}).toJson(QJsonDocument::Compact);
        try {
            trainerSettingsFromArguments({QStringLiteral("--cells"), spec.cellsPath, QStringLiteral("--set"),
                                          it.key() + QLatin1Char('=') + QString::fromUtf8(json.mid(1, json.size() - 2))},
                                         false);
        } catch (const PatrolError &e) {
            throw PatrolError(QStringLiteral("%1: \"set\".%2: %3").arg(source, it.key(), e.message()));
        }
    }
    const QJsonObject evaluate = sweepObjectAt(o, QStringLiteral("evaluate"), source);
    for (auto it = evaluate.begin(); it != evaluate.end(); ++it) {
        const double v = it.value().toDouble(-1.0);
        const bool whole = it.value().isDouble() && v == std::floor(v) && v <= 2e9;
        if (it.key() == QLatin1String("episodes")) {
            if (!whole || v < 1)
                throw PatrolError(QStringLiteral("%1: \"evaluate\".episodes: expected a whole number >= 1").arg(source));
            spec.evaluateEpisodes = static_cast<int>(v);
        } else if (it.key() == QLatin1String("seed")) {
            if (!whole || v < 0)
                throw PatrolError(QStringLiteral("%1: \"evaluate\".seed: expected a whole number >= 0").arg(source));
            spec.evaluateSeed = static_cast<uint64_t>(v);
        } else {
            throw PatrolError(QStringLiteral("%1: \"evaluate\": unknown key \"%2\" (expected episodes, seed)").arg(source, it.key()));
        }
    }
    return spec;
}

SweepSpec SweepSpec::fromTrainerSettings(const TrainerSettings &settings, const QList<qint64> &seeds, const QString &cellsPath,
                                          int evaluateEpisodes, uint64_t evaluateSeed)
{
    QJsonObject fixed{{QStringLiteral("algo"), toString(settings.learn.algorithm)},
                      {QStringLiteral("preset"), settings.learn.preset},
                      {QStringLiteral("agents"), settings.scenario.agents},
                      {QStringLiteral("los"), settings.scenario.lineOfSight},
                      {QStringLiteral("init"), startModeName(settings.scenario.start)},
                      {QStringLiteral("nu"), settings.scenario.nu},
                      {QStringLiteral("alpha"), settings.scenario.alpha},
                      {QStringLiteral("eta"), settings.scenario.eta},
                      {QStringLiteral("env_steps"), static_cast<double>(settings.learn.totalEnvSteps)}};
    // What those flags alone give, read by the one flag reader; the rest goes as "set" keys.
    SweepEntry probe;
    probe.parameters = fixed;
    QStringList args = probe.trainArguments({});
    args << QStringLiteral("--cells") << cellsPath;
    const QJsonObject base = trainerSettingsFromArguments(args, false).learn.toJson();
    const QJsonObject wanted = settings.learn.toJson();
    QJsonObject set;
    for (auto it = wanted.begin(); it != wanted.end(); ++it)
        if (base.value(it.key()) != it.value())
            set.insert(it.key(), it.value());
    QJsonArray seedList;
    for (qint64 seed : seeds)
        seedList.append(static_cast<double>(seed));
    const QJsonObject o{{QStringLiteral("cells"), cellsPath},
                        {QStringLiteral("cross"), QJsonObject{{QStringLiteral("seed"), seedList}}},
                        {QStringLiteral("fixed"), fixed},
                        {QStringLiteral("set"), set},
                        {QStringLiteral("evaluate"), QJsonObject{{QStringLiteral("episodes"), evaluateEpisodes},
                                                                {QStringLiteral("seed"), static_cast<double>(evaluateSeed)}}}};
    return fromJson(o, QStringLiteral("the Training panel's sweep"), QFileInfo(cellsPath).absolutePath());
}

QJsonObject SweepSpec::toJson() const
{
    return QJsonObject{{QStringLiteral("cells"), cellsPath},
                       {QStringLiteral("cross"), cross},
                       {QStringLiteral("fixed"), fixed},
                       {QStringLiteral("set"), set},
                       {QStringLiteral("evaluate"), QJsonObject{{QStringLiteral("episodes"), evaluateEpisodes},
                                                               {QStringLiteral("seed"), static_cast<double>(evaluateSeed)}}}};
}

QStringList SweepSpec::varyingKeys() const
{
    QStringList keys;
    for (const QString &key : parameterKeys())
        if (cross.value(key).toArray().size() > 1)
            keys << key;
    return keys;
}

QString SweepSpec::configLabel(const QJsonObject &parameters) const
{
    QStringList parts;
    for (const QString &key : varyingKeys())
        if (key != QLatin1String("seed"))
            parts << key + QLatin1Char(' ') + SweepEntry::valueText(parameters.value(key));
    return parts.join(QStringLiteral(", "));
}

std::vector<SweepEntry> SweepSpec::entries(const QString &cellsSha256) const
{
    QStringList keys;
    for (const QString &key : parameterKeys())
        if (cross.contains(key))
            keys << key;
    std::vector<int> counter(keys.size(), 0);
    std::vector<SweepEntry> result;
    for (int index = 0;; ++index) {
        SweepEntry entry;
        entry.index = index;
        entry.parameters = fixed;
        for (qsizetype k = 0; k < keys.size(); ++k)
            entry.parameters.insert(keys[k], cross.value(keys[k]).toArray().at(counter[k]));
        // The hash covers what the run trains on: same parameters, set keys and cells = same hash.
        const QJsonObject hashed{{QStringLiteral("cells_sha256"), cellsSha256},
                                 {QStringLiteral("parameters"), entry.parameters},
                                 {QStringLiteral("set"), set}};
        entry.configHash = QString::fromLatin1(
            QCryptographicHash::hash(QJsonDocument(hashed).toJson(QJsonDocument::Compact), QCryptographicHash::Sha256).toHex().left(16));
        result.push_back(std::move(entry));
        // The next combination, the last key fastest.
        qsizetype k = keys.size() - 1;
        for (; k >= 0; --k) {
            if (++counter[k] < cross.value(keys[k]).toArray().size())
                break;
            counter[k] = 0;
        }
        if (k < 0)
            break;
    }
    return result;
}

} // namespace patrol
