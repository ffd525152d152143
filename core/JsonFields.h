#pragma once

#include <QJsonArray>
#include <QJsonObject>
#include <QString>

#include <cmath>
#include <vector>

namespace patrol {

// Typed reads of a JSON object's optional fields: a missing or null field gives the fallback, a
// field of the wrong type throws PatrolError "<context>: field "<key>" must be <type>".
class JsonFields
{
public:
    JsonFields(const QJsonObject &object, QString context);

    double number(const char *key, double fallback) const;
    // A whole number of magnitude at most 1e9 (it fits an int).
    int integer(const char *key, int fallback) const;
    // A whole number of magnitude at most 9e15 (a double still holds it exactly).
    long long largeInteger(const char *key, long long fallback) const;
    QString text(const char *key, const QString &fallback) const;

private:
    const QJsonObject &m_object;
    QString m_context;
};

// Whether a JSON number is whole and at most `maxMagnitude` in size, so that a cast to an integer
// type is defined (1e9 for int, 9e15 for a long long a double still holds exactly).
inline bool isWholeNumber(double d, double maxMagnitude)
{
    return d == std::floor(d) && std::abs(d) <= maxMagnitude;
}

QJsonArray toJsonArray(const std::vector<int> &values);
QJsonArray toJsonArray(const std::vector<double> &values);

} // namespace patrol
