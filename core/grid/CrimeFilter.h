#pragma once

#include "GeoData.h"

#include <QDate>
#include <QJsonObject>
#include <QString>
#include <QStringList>

#include <optional>

namespace patrol {

// Which crimes count towards σ: a set of types and an inclusive date range. An empty type list
// and empty dates mean "every crime". With a date bound set, a crime whose date is missing or
// cannot be read is left out (it is counted as undated, so the analyst sees how many).
struct CrimeFilter
{
    QStringList types; // exact, case-sensitive type values
    QString from;      // ISO 8601 date (yyyy-MM-dd), inclusive; empty: no lower bound
    QString to;        // ISO 8601 date, inclusive; empty: no upper bound

    bool isActive() const { return !types.isEmpty() || !from.isEmpty() || !to.isEmpty(); }
    bool hasDateRange() const { return !from.isEmpty() || !to.isEmpty(); }

    // Throws PatrolError naming `where` and the field when a date is not yyyy-MM-dd or from > to.
    void validate(const QString &where) const;

    enum class Verdict { Accepted, OtherType, OutsideDates, Undated };
    // validate() must have passed.
    Verdict judge(const CrimeRecord &crime) const;

    // The calendar date of a crime's date text: ISO date or date-time ("2021-03-04", "2021-03-04T10:00",
    // "2021-03-04 10:00:00"), or "yyyy/MM/dd". Other forms are ambiguous (03/04/2021) and give nothing.
    static std::optional<QDate> crimeDate(const QString &text);

    QJsonObject toJson() const;
    static CrimeFilter fromJson(const QJsonObject &object);
    friend bool operator==(const CrimeFilter &, const CrimeFilter &) = default;
};

} // namespace patrol
