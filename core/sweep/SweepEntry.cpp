#include "SweepEntry.h"

#include <QJsonArray>
#include <QJsonDocument>

namespace patrol {

QJsonObject SweepEntry::configWithoutSeed() const
{
    QJsonObject o = parameters;
    o.remove(QStringLiteral("seed"));
    return o;
}

QByteArray SweepEntry::configKey(const QJsonObject &parameters)
{
    QJsonObject o = parameters;
    o.remove(QStringLiteral("seed"));
    return QJsonDocument(o).toJson(QJsonDocument::Compact);
}

QString SweepEntry::valueText(const QJsonValue &value)
{
    if (value.isString())
        return value.toString();
    // The shortest text that reads back as the same number (0.01, not 0.01000000000000000021).
    const QByteArray wrapped = QJsonDocument(QJsonArray{value}).toJson(QJsonDocument::Compact);
    return QString::fromUtf8(wrapped.mid(1, wrapped.size() - 2));
}

QStringList SweepEntry::trainArguments(const QJsonObject &set) const
{
    QStringList args;
    for (auto it = parameters.begin(); it != parameters.end(); ++it)
        args << QStringLiteral("--") + QString(it.key()).replace(QLatin1Char('_'), QLatin1Char('-')) << valueText(it.value());
    for (auto it = set.begin(); it != set.end(); ++it) {
        const QByteArray json = QJsonDocument(QJsonArray{it.value()}).toJson(QJsonDocument::Compact);
        args << QStringLiteral("--set") << it.key() + QLatin1Char('=') + QString::fromUtf8(json.mid(1, json.size() - 2));
    }
    return args;
}

QString SweepEntry::runName() const
{
    return QStringLiteral("%1").arg(index, 4, 10, QLatin1Char('0'));
}

} // namespace patrol
