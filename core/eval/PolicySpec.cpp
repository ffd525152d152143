#include "PolicySpec.h"

namespace patrol {

PolicySpec PolicySpec::greedy()
{
    return PolicySpec{};
}

PolicySpec PolicySpec::random()
{
    PolicySpec s;
    s.kind = Kind::Random;
    return s;
}

PolicySpec PolicySpec::trained(const QString &runDir, RunCheckpoint which, bool argmax)
{
    PolicySpec s;
    s.kind = Kind::Trained;
    s.runDir = runDir;
    s.which = which;
    s.argmax = argmax;
    return s;
}

QJsonObject PolicySpec::toJson() const
{
    QJsonObject o;
    switch (kind) {
    case Kind::Greedy:
        o.insert(QStringLiteral("kind"), QStringLiteral("greedy"));
        break;
    case Kind::Random:
        o.insert(QStringLiteral("kind"), QStringLiteral("random"));
        break;
    case Kind::Trained:
        o.insert(QStringLiteral("kind"), QStringLiteral("trained"));
        o.insert(QStringLiteral("run"), runDir);
        if (!checkpoint.isEmpty())
            o.insert(QStringLiteral("checkpoint"), checkpoint);
        o.insert(QStringLiteral("best"), which == RunCheckpoint::Best);
        o.insert(QStringLiteral("argmax"), argmax);
        break;
    }
    return o;
}

} // namespace patrol
