#include "BackgroundSource.h"

#include "JsonFields.h"
#include "PatrolError.h"

#include <QFileInfo>
#include <QRegularExpression>

namespace patrol {

QString BackgroundSource::displayName() const
{
    const QString base = isConnectionString() ? path.left(40) : QFileInfo(path).completeBaseName();
    return layer.isEmpty() ? base : QStringLiteral("%1 (%2)").arg(base, layer);
}

bool BackgroundSource::isConnectionString() const
{
    static const QRegularExpression driverPrefix(QStringLiteral("^[A-Za-z_]{2,}:"));
    return path.startsWith(QLatin1Char('<')) || path.contains(QLatin1String("://")) || driverPrefix.match(path).hasMatch();
}

QJsonObject BackgroundSource::toJson() const
{
    return QJsonObject{{QStringLiteral("path"), path},
                       {QStringLiteral("layer"), layer},
                       {QStringLiteral("visible"), visible},
                       {QStringLiteral("opacity"), opacity},
                       {QStringLiteral("colour"), colour}};
}

BackgroundSource BackgroundSource::fromJson(const QJsonObject &object, const QString &context)
{
    const JsonFields fields(object, context);
    BackgroundSource s;
    s.path = fields.text("path", QString());
    if (s.path.isEmpty())
        throw PatrolError(QStringLiteral("%1: field \"path\" must be the layer's file or GDAL connection string").arg(context));
    s.layer = fields.text("layer", QString());
    const QJsonValue visible = object.value(QLatin1String("visible"));
    if (!visible.isUndefined() && !visible.isBool())
        throw PatrolError(QStringLiteral("%1: field \"visible\" must be true or false").arg(context));
    s.visible = visible.toBool(true);
    s.opacity = fields.number("opacity", s.opacity);
    if (!(s.opacity >= 0.0 && s.opacity <= 1.0))
        throw PatrolError(QStringLiteral("%1: field \"opacity\" must be a number from 0 to 1").arg(context));
    s.colour = fields.text("colour", s.colour);
    static const QRegularExpression hex(QStringLiteral("^#[0-9a-fA-F]{6}$"));
    if (!hex.match(s.colour).hasMatch())
        throw PatrolError(QStringLiteral("%1: field \"colour\" must be a colour as #rrggbb").arg(context));
    return s;
}

} // namespace patrol
