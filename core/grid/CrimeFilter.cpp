#include "CrimeFilter.h"

#include "PatrolError.h"

#include <QJsonArray>

namespace patrol {

namespace {

QDate isoDate(const QString &text)
{
    return QDate::fromString(text, Qt::ISODate);
}

} // namespace

void CrimeFilter::validate(const QString &where) const
{
    for (const auto &[value, field] : {std::pair{from, "from"}, std::pair{to, "to"}}) {
        if (!value.isEmpty() && !isoDate(value).isValid())
            throw PatrolError(QStringLiteral("%1: crime filter \"%2\" is \"%3\"; expected a date as yyyy-MM-dd (for example 2021-01-31)")
                                  .arg(where, QLatin1String(field), value));
    }
    if (!from.isEmpty() && !to.isEmpty() && isoDate(from) > isoDate(to))
        throw PatrolError(QStringLiteral("%1: crime filter \"from\" (%2) is after \"to\" (%3); expected from <= to").arg(where, from, to));
}

std::optional<QDate> CrimeFilter::crimeDate(const QString &text)
{
    const QString t = text.trimmed();
    if (t.size() < 10)
        return std::nullopt;
    QString head = t.left(10);
    head.replace(QLatin1Char('/'), QLatin1Char('-'));
    if (t.size() > 10 && t.at(10) != QLatin1Char('T') && t.at(10) != QLatin1Char(' '))
        return std::nullopt;
    const QDate d = isoDate(head);
    if (!d.isValid())
        return std::nullopt;
    return d;
}

CrimeFilter::Verdict CrimeFilter::judge(const CrimeRecord &crime) const
{
    if (!types.isEmpty() && !types.contains(crime.type))
        return Verdict::OtherType;
    if (!hasDateRange())
        return Verdict::Accepted;
    const std::optional<QDate> d = crimeDate(crime.dateTime);
    if (!d)
        return Verdict::Undated;
    if ((!from.isEmpty() && *d < isoDate(from)) || (!to.isEmpty() && *d > isoDate(to)))
        return Verdict::OutsideDates;
    return Verdict::Accepted;
}

QJsonObject CrimeFilter::toJson() const
{
    return {{QStringLiteral("types"), QJsonArray::fromStringList(types)},
            {QStringLiteral("from"), from},
            {QStringLiteral("to"), to}};
}

CrimeFilter CrimeFilter::fromJson(const QJsonObject &object)
{
    CrimeFilter f;
    for (const QJsonValue &t : object.value(QLatin1String("types")).toArray())
        f.types << t.toString();
    f.from = object.value(QLatin1String("from")).toString();
    f.to = object.value(QLatin1String("to")).toString();
    return f;
}

} // namespace patrol
