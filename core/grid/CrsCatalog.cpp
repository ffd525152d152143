#include "CrsCatalog.h"

#include "GdalSupport.h"

#include <QRegularExpression>

namespace patrol {

const std::vector<CrsEntry> &CrsCatalog::common()
{
    static const std::vector<CrsEntry> entries = [] {
        std::vector<int> codes{4326, 4269, 4258, 4267, 3857, 2223, 2224, 2225, 2868, 26912, 26911, 26910, 26918, 3310, 2227, 2229,
                               27700, 2154, 3035, 25829, 25830, 25831, 3003, 31467, 28992, 2056, 3067, 3006, 5070, 3577};
        for (int zone = 1; zone <= 60; ++zone) {
            codes.push_back(32600 + zone);
            codes.push_back(32700 + zone);
        }
        std::vector<CrsEntry> out;
        for (int code : codes) {
            OGRSpatialReference srs;
            CPLPushErrorHandler(CPLQuietErrorHandler);
            const OGRErr err = srs.importFromEPSG(code);
            CPLPopErrorHandler();
            if (err == OGRERR_NONE && srs.GetName())
                out.push_back({code, QString::fromUtf8(srs.GetName())});
        }
        return out;
    }();
    return entries;
}

int CrsCatalog::epsgOf(const QString &text)
{
    static const QRegularExpression re(QStringLiteral(R"(^\s*(?:EPSG\s*:\s*)?(\d{4,6})\b)"), QRegularExpression::CaseInsensitiveOption);
    const QRegularExpressionMatch m = re.match(text);
    return m.hasMatch() ? m.captured(1).toInt() : 0;
}

} // namespace patrol
