#include "JsonFields.h"

#include "PatrolError.h"

#include <cmath>

namespace patrol {

JsonFields::JsonFields(const QJsonObject &object, QString context)
    : m_object(object), m_context(std::move(context))
{
}

double JsonFields::number(const char *key, double fallback) const
{
    const QJsonValue v = m_object.value(QLatin1String(key));
    if (v.isUndefined() || v.isNull())
        return fallback;
    if (!v.isDouble())
        throw PatrolError(QStringLiteral("%1: field \"%2\" must be a number").arg(m_context, QLatin1String(key)));
    return v.toDouble();
}

int JsonFields::integer(const char *key, int fallback) const
{
    const double d = number(key, fallback);
    if (!isWholeNumber(d, 1e9))
        throw PatrolError(QStringLiteral("%1: field \"%2\" must be an integer").arg(m_context, QLatin1String(key)));
    return static_cast<int>(d);
}

long long JsonFields::largeInteger(const char *key, long long fallback) const
{
    const double d = number(key, static_cast<double>(fallback));
    if (!isWholeNumber(d, 9.0e15))
        throw PatrolError(QStringLiteral("%1: field \"%2\" must be an integer").arg(m_context, QLatin1String(key)));
    return static_cast<long long>(d);
}

QString JsonFields::text(const char *key, const QString &fallback) const
{
    const QJsonValue v = m_object.value(QLatin1String(key));
    if (v.isUndefined() || v.isNull())
        return fallback;
    if (!v.isString())
        throw PatrolError(QStringLiteral("%1: field \"%2\" must be a string").arg(m_context, QLatin1String(key)));
    return v.toString();
}

QJsonArray toJsonArray(const std::vector<int> &values)
{
    QJsonArray a;
    for (int v : values)
        a.append(v);
    return a;
}

QJsonArray toJsonArray(const std::vector<double> &values)
{
    QJsonArray a;
    for (double v : values)
        a.append(v);
    return a;
}

} // namespace patrol
