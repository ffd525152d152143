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

bool BackgroundSource::isConnectionString(const QString &path)
{
    static const QRegularExpression driverPrefix(QStringLiteral("^[A-Za-z_]{2,}:"));
    return path.startsWith(QLatin1Char('<')) || path.contains(QLatin1String("://")) || driverPrefix.match(path).hasMatch();
}

QString BackgroundSource::tileServicePath(const QString &url, int maxZoom)
{
    const QString trimmed = url.trimmed();
    if (!(trimmed.contains(QLatin1String("{z}")) && trimmed.contains(QLatin1String("{x}")) && trimmed.contains(QLatin1String("{y}"))))
        return trimmed;
    QString server = trimmed;
    server.replace(QLatin1String("{z}"), QLatin1String("${z}")).replace(QLatin1String("{x}"), QLatin1String("${x}")).replace(QLatin1String("{y}"), QLatin1String("${y}"));
    server = server.toHtmlEscaped();
    // The web-mercator square of side 2 × 20 037 508.34 m, tiled from its top-left corner.
    return QStringLiteral("<GDAL_WMS><Service name=\"TMS\"><ServerUrl>%1</ServerUrl></Service>"
                          "<DataWindow><UpperLeftX>-20037508.34</UpperLeftX><UpperLeftY>20037508.34</UpperLeftY>"
                          "<LowerRightX>20037508.34</LowerRightX><LowerRightY>-20037508.34</LowerRightY>"
                          "<TileLevel>%2</TileLevel><TileCountX>1</TileCountX><TileCountY>1</TileCountY><YOrigin>top</YOrigin></DataWindow>"
                          "<Projection>EPSG:3857</Projection><BlockSizeX>256</BlockSizeX><BlockSizeY>256</BlockSizeY><BandsCount>4</BandsCount>"
                          "<ZeroBlockHttpCodes>204,404</ZeroBlockHttpCodes></GDAL_WMS>")
        .arg(server)
        .arg(maxZoom);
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
