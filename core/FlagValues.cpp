#include "FlagValues.h"

#include "PatrolError.h"

#include <cmath>

namespace patrol {

QString takeFlagValue(const QStringList &args, int &k)
{
    const QString flag = args[k];
    if (k + 1 >= args.size())
        throw PatrolError(QStringLiteral("%1: a value is required").arg(flag));
    return args[++k];
}

double flagNumber(const QString &flag, const QString &text)
{
    bool ok = false;
    const double v = text.toDouble(&ok);
    if (!ok || !std::isfinite(v))
        throw PatrolError(QStringLiteral("%1: expected a finite number, got \"%2\"").arg(flag, text));
    return v;
}

int flagInt(const QString &flag, const QString &text, int minimum)
{
    bool ok = false;
    const long long v = text.toLongLong(&ok);
    if (!ok || v < minimum || v > 2000000000LL)
        throw PatrolError(QStringLiteral("%1: expected an integer >= %2, got \"%3\"").arg(flag).arg(minimum).arg(text));
    return static_cast<int>(v);
}

} // namespace patrol
