#pragma once

#include <QLocale>
#include <QString>

namespace patrol::studio {

// How the studio's date fields show a date: the locale's short format (d/M in Spanish, M/d in US
// English) with the year in four digits, since crime records span decades and "9/3/26" could be
// 1926 or 2026. Stored values stay ISO 8601 whatever is shown.
QString dateDisplayFormat(const QLocale &locale = QLocale());

} // namespace patrol::studio
