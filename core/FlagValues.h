#pragma once

#include <QString>
#include <QStringList>

namespace patrol {

// Reading command-line flag values; every error is a PatrolError naming the flag and the text.
// Shared by the CLI's commands and the trainer's argument reader (sweeps run it without the CLI).

// Consumes args[k]'s value (k then points at it); "--x: a value is required" when there is none.
QString takeFlagValue(const QStringList &args, int &k);
// A finite number.
double flagNumber(const QString &flag, const QString &text);
// An integer from `minimum` to 2e9.
int flagInt(const QString &flag, const QString &text, int minimum);

} // namespace patrol
