#include "SyntheticCity.h"

#include "Feedback.h"
#include "PatrolError.h"
#include "grid/GdalSupport.h"

#include <QCoreApplication>
#include <QDate>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>

#include <cmath>
#include <filesystem>
#include <limits>
#include <numbers>
#include <random>

namespace patrol {

namespace {

// One random stream. Our own transforms of mt19937_64's output: the standard distributions are
// implementation-defined and differ between libstdc++ and libc++.
class Stream
{
public:
    Stream(uint64_t seed, uint32_t stream)
    {
        std::seed_seq sequence{static_cast<uint32_t>(seed), static_cast<uint32_t>(seed >> 32), stream};
        m_engine.seed(sequence);
    }

    double uniform() { return static_cast<double>(m_engine() >> 11) * 0x1.0p-53; } // [0, 1)

    uint64_t below(uint64_t n) // uniform in [0, n), n >= 1, without modulo bias
    {
        const uint64_t limit = std::numeric_limits<uint64_t>::max() - std::numeric_limits<uint64_t>::max() % n;
        uint64_t r = m_engine();
        while (r >= limit)
            r = m_engine();
        return r % n;
    }

    std::pair<double, double> normalPair() // Box–Muller
    {
        const double u1 = 1.0 - uniform(); // (0, 1]
        const double u2 = uniform();
        const double r = std::sqrt(-2.0 * std::log(u1));
        const double theta = 2.0 * std::numbers::pi * u2;
        return {r * std::cos(theta), r * std::sin(theta)};
    }

private:
    std::mt19937_64 m_engine;
};

// Streams of one seed; fixed numbers so adding a stream never moves another.
enum StreamId : uint32_t { BlocksStream = 1, HotspotStream = 2, CrimeStream = 3 };

struct RoadSegment
{
    QPointF a, b;
};

void checkCancel(Feedback *feedback)
{
    if (feedback && !feedback->waitWhilePaused())
        throw PatrolError(QStringLiteral("cancelled"));
}

void progress(Feedback *feedback, double percent)
{
    if (feedback)
        feedback->setProgress(percent);
}

struct TemporaryGpkg
{
    QString path;
    bool committed = false;
    ~TemporaryGpkg()
    {
        if (committed)
            return;
        QFile::remove(path);
        for (const char *suffix : {"-journal", "-wal", "-shm"})
            QFile::remove(path + QLatin1String(suffix));
    }
};

} // namespace

QString SyntheticCity::ordinal(int n)
{
    const int lastTwo = n % 100;
    const int last = n % 10;
    const char *suffix = "th";
    if (lastTwo < 11 || lastTwo > 13) {
        if (last == 1)
            suffix = "st";
        else if (last == 2)
            suffix = "nd";
        else if (last == 3)
            suffix = "rd";
    }
    return QString::number(n) + QLatin1String(suffix);
}

QString SyntheticCity::letters(int index)
{
    QString s;
    int n = index + 1; // bijective base 26
    while (n > 0) {
        --n;
        s.prepend(QChar(u'A' + n % 26));
        n /= 26;
    }
    return s;
}

std::vector<std::vector<double>> SyntheticCity::typeMixes(const SyntheticCityConfig &config)
{
    std::vector<std::vector<double>> mixes;
    const size_t types = config.crimeTypes.size();
    for (int k = -1; k < config.hotspots; ++k) {
        std::vector<double> w(types);
        double total = 0.0;
        for (size_t t = 0; t < types; ++t) {
            w[t] = config.crimeTypes[t].weight * (k >= 0 && t == static_cast<size_t>(k) % types ? config.hotspotTypeBoost : 1.0);
            total += w[t];
        }
        for (double &v : w)
            v /= total;
        mixes.push_back(std::move(w));
    }
    return mixes;
}

SyntheticCityData SyntheticCity::generateData(const SyntheticCityConfig &config, Feedback *feedback)
{
    config.validate();
    progress(feedback, 0.0);
    SyntheticCityData data;
    const int bx = config.blocksX, by = config.blocksY;
    const double s = config.blockSpacing;
    data.epsg = config.epsg;
    data.extent = QRectF(config.originX, config.originY, config.width(), config.height());
    data.zoneRect = data.extent.adjusted(config.zoneMargin, config.zoneMargin, -config.zoneMargin, -config.zoneMargin);
    data.zoneName = config.zoneName;
    const auto junction = [&](int i, int j) { return QPointF(config.originX + i * s, config.originY + j * s); };

    // Removed blocks.
    std::vector<char> removed(static_cast<size_t>(bx) * by, 0);
    if (!config.removedBlocks.empty()) {
        data.removedBlocks = config.removedBlocks;
    } else {
        Stream random(config.seed, BlocksStream);
        std::vector<int> order(static_cast<size_t>(bx) * by);
        for (size_t k = 0; k < order.size(); ++k)
            order[k] = static_cast<int>(k);
        const int count = config.removedCount();
        for (int k = 0; k < count; ++k) { // partial Fisher–Yates
            const size_t pick = k + random.below(order.size() - k);
            std::swap(order[k], order[pick]);
            data.removedBlocks.emplace_back(order[k] % bx, order[k] / bx);
        }
    }
    for (const QPoint &b : data.removedBlocks)
        removed[static_cast<size_t>(b.y()) * bx + b.x()] = 1;
    const auto isRemoved = [&](int i, int j) { return i >= 0 && i < bx && j >= 0 && j < by && removed[static_cast<size_t>(j) * bx + i]; };

    // Streets: maximal runs of kept segments, east-west lines first (south to north), then
    // north-south lines (west to east).
    std::vector<RoadSegment> kept;
    const auto addRuns = [&](int segmentCount, const QString &name, auto keptSegment, auto point) {
        SyntheticStreet current;
        for (int k = 0; k < segmentCount; ++k) {
            if (keptSegment(k)) {
                if (current.points.empty())
                    current.points.push_back(point(k));
                current.points.push_back(point(k + 1));
                kept.push_back({point(k), point(k + 1)});
            } else if (!current.points.empty()) {
                current.name = name;
                data.streets.push_back(std::move(current));
                current = SyntheticStreet{};
            }
        }
        if (!current.points.empty()) {
            current.name = name;
            data.streets.push_back(std::move(current));
        }
    };
    for (int j = 0; j <= by; ++j)
        addRuns(bx, ordinal(j + 1) + QStringLiteral(" Street"),
                [&](int i) { return !isRemoved(i, j - 1) && !isRemoved(i, j); }, [&](int i) { return junction(i, j); });
    for (int i = 0; i <= bx; ++i)
        addRuns(by, letters(i) + QStringLiteral(" Avenue"),
                [&](int j) { return !isRemoved(i - 1, j) && !isRemoved(i, j); }, [&](int j) { return junction(i, j); });
    data.streetSegments = static_cast<int>(kept.size());
    progress(feedback, 10.0);
    checkCancel(feedback);

    // Without hotspots every crime is background.
    const int background = config.hotspots == 0 ? config.crimes : static_cast<int>(std::lround(config.backgroundShare * config.crimes));
    const bool needStreets = config.hotspots > 0 || background > 0;
    if (kept.empty() && needStreets)
        throw PatrolError(QStringLiteral("synthetic city: removed_blocks (--removed): every street segment was removed; remove fewer blocks"));

    // Hotspots.
    {
        Stream random(config.seed, HotspotStream);
        double total = 0.0;
        for (int k = 0; k < config.hotspots; ++k) {
            bool placed = false;
            for (int attempt = 0; attempt < 100000 && !placed; ++attempt) {
                const RoadSegment &seg = kept[random.below(kept.size())];
                const double t = random.uniform();
                const QPointF p = seg.a + t * (seg.b - seg.a);
                if (data.zoneRect.contains(p)) {
                    data.hotspots.push_back(p);
                    placed = true;
                }
            }
            if (!placed)
                throw PatrolError(QStringLiteral("synthetic city: hotspots (--hotspots): no street lies inside the zone; lower zone_margin (--margin)"));
            data.hotspotWeights.push_back(1.0 / (k + 1));
            total += 1.0 / (k + 1);
        }
        for (double &w : data.hotspotWeights)
            w /= total;
    }

    // Crimes.
    {
        Stream random(config.seed, CrimeStream);
        data.typeWeights = SyntheticCity::typeMixes(config);
        const std::vector<std::vector<double>> &typeWeights = data.typeWeights;
        const QDate from = QDate::fromString(config.dateFrom, Qt::ISODate);
        const qint64 days = from.daysTo(QDate::fromString(config.dateTo, Qt::ISODate)) + 1;
        data.crimes.reserve(config.crimes);
        int backgroundLeft = background;
        for (int c = 0; c < config.crimes; ++c) {
            if ((c & 1023) == 0) {
                checkCancel(feedback);
                progress(feedback, 10.0 + 50.0 * c / std::max(1, config.crimes));
            }
            SyntheticCrime crime;
            // Selection sampling: exactly `background` background crimes, in random order.
            const bool isBackground = random.below(static_cast<uint64_t>(config.crimes - c)) < static_cast<uint64_t>(backgroundLeft);
            if (isBackground) {
                --backgroundLeft;
                const RoadSegment &seg = kept[random.below(kept.size())];
                crime.position = seg.a + random.uniform() * (seg.b - seg.a);
            } else {
                double u = random.uniform();
                int k = 0;
                while (k + 1 < config.hotspots && u >= data.hotspotWeights[k]) {
                    u -= data.hotspotWeights[k];
                    ++k;
                }
                crime.hotspot = k;
                const QPointF centre = data.hotspots[k];
                QPointF p;
                bool inside = false;
                for (int attempt = 0; attempt < 1000 && !inside; ++attempt) {
                    const auto [z1, z2] = random.normalPair();
                    p = centre + QPointF(config.hotspotSpread * z1, config.hotspotSpread * z2);
                    inside = data.extent.contains(p);
                }
                if (!inside) // practically never: the centre itself is inside
                    p = centre;
                crime.position = p;
            }
            // Type: the base weights, with hotspot k's own type (k mod types) boosted.
            const std::vector<double> &weights = crime.hotspot < 0 ? typeWeights[0] : typeWeights[1 + crime.hotspot];
            double u = random.uniform();
            size_t t = 0;
            while (t + 1 < weights.size() && u >= weights[t]) {
                u -= weights[t];
                ++t;
            }
            crime.type = config.crimeTypes[t].type;
            crime.date = from.addDays(static_cast<qint64>(random.below(static_cast<uint64_t>(days)))).toString(Qt::ISODate);
            data.crimes.push_back(std::move(crime));
        }
        data.backgroundCrimes = background;
    }
    progress(feedback, 60.0);
    return data;
}

SyntheticCityResult SyntheticCity::write(const SyntheticCityData &data, const QString &path, Feedback *feedback)
{
    gdal::ensureRegistered();
    if (path.isEmpty())
        throw PatrolError(QStringLiteral("synthetic city: --out: an output path is required"));
    const QFileInfo target(path);
    if (!target.absoluteDir().exists())
        throw PatrolError(QStringLiteral("%1: cannot write the synthetic city: the folder %2 does not exist").arg(path, target.absolutePath()));
    if (target.isDir())
        throw PatrolError(QStringLiteral("%1: cannot write the synthetic city: the path is a folder").arg(path));
    gdal::SpatialReferencePtr srs;
    try {
        gdal::ErrorCapture quiet; // PROJ's own message is replaced by ours
        srs = gdal::epsg(data.epsg);
    } catch (const PatrolError &) {
        throw PatrolError(QStringLiteral("synthetic city: epsg (--epsg): expected a projected CRS in metres known to PROJ, got %1").arg(data.epsg));
    }
    if (!srs->IsProjected() || std::abs(srs->GetLinearUnits() - 1.0) > 1e-9)
        throw PatrolError(QStringLiteral("synthetic city: epsg (--epsg): expected a projected CRS in metres, got EPSG:%1").arg(data.epsg));

    TemporaryGpkg temporary{target.absoluteDir().filePath(
        QStringLiteral(".%1.%2.partial.gpkg").arg(target.fileName()).arg(QCoreApplication::applicationPid()))};
    QFile::remove(temporary.path);
    GDALDriver *driver = GetGDALDriverManager()->GetDriverByName("GPKG");
    if (!driver)
        throw PatrolError(QStringLiteral("%1: cannot write the synthetic city: GDAL has no GPKG driver").arg(path));
    const auto fail = [&](const QString &what, const gdal::ErrorCapture &errors) {
        throw PatrolError(QStringLiteral("%1: cannot write the synthetic city (%2): %3").arg(path, what, errors.firstFailure()));
    };
    {
        gdal::ErrorCapture errors;
        GDALDatasetUniquePtr dataset(driver->Create(temporary.path.toUtf8().constData(), 0, 0, 0, GDT_Unknown, nullptr));
        if (!dataset)
            fail(QStringLiteral("create"), errors);
        if (dataset->StartTransaction() != OGRERR_NONE)
            fail(QStringLiteral("transaction"), errors);

        OGRLayer *streets = dataset->CreateLayer("streets", srs.get(), wkbLineString, nullptr);
        OGRFieldDefn streetName("name", OFTString);
        if (!streets || streets->CreateField(&streetName) != OGRERR_NONE)
            fail(QStringLiteral("layer streets"), errors);
        for (const SyntheticStreet &street : data.streets) {
            OGRFeature feature(streets->GetLayerDefn());
            feature.SetField("name", street.name.toUtf8().constData());
            OGRLineString line;
            for (const QPointF &p : street.points)
                line.addPoint(p.x(), p.y());
            feature.SetGeometry(&line);
            if (streets->CreateFeature(&feature) != OGRERR_NONE)
                fail(QStringLiteral("street %1").arg(street.name), errors);
        }
        progress(feedback, 65.0);

        OGRLayer *crimes = dataset->CreateLayer("crimes", srs.get(), wkbPoint, nullptr);
        OGRFieldDefn type("type", OFTString), date("date", OFTDate);
        if (!crimes || crimes->CreateField(&type) != OGRERR_NONE || crimes->CreateField(&date) != OGRERR_NONE)
            fail(QStringLiteral("layer crimes"), errors);
        for (size_t c = 0; c < data.crimes.size(); ++c) {
            if ((c & 1023) == 0) {
                checkCancel(feedback);
                progress(feedback, 65.0 + 30.0 * static_cast<double>(c) / static_cast<double>(data.crimes.size()));
            }
            const SyntheticCrime &crime = data.crimes[c];
            OGRFeature feature(crimes->GetLayerDefn());
            feature.SetField("type", crime.type.toUtf8().constData());
            const QDate d = QDate::fromString(crime.date, Qt::ISODate);
            feature.SetField(feature.GetFieldIndex("date"), d.year(), d.month(), d.day());
            OGRPoint point(crime.position.x(), crime.position.y());
            feature.SetGeometry(&point);
            if (crimes->CreateFeature(&feature) != OGRERR_NONE)
                fail(QStringLiteral("crime %1").arg(c), errors);
        }

        OGRLayer *zone = dataset->CreateLayer("zone", srs.get(), wkbPolygon, nullptr);
        OGRFieldDefn zoneName("name", OFTString);
        if (!zone || zone->CreateField(&zoneName) != OGRERR_NONE)
            fail(QStringLiteral("layer zone"), errors);
        {
            const QRectF &r = data.zoneRect;
            OGRLinearRing ring; // counter-clockwise outer ring
            ring.addPoint(r.left(), r.top());
            ring.addPoint(r.right(), r.top());
            ring.addPoint(r.right(), r.bottom());
            ring.addPoint(r.left(), r.bottom());
            ring.closeRings();
            OGRPolygon polygon;
            polygon.addRing(&ring);
            OGRFeature feature(zone->GetLayerDefn());
            feature.SetField("name", data.zoneName.toUtf8().constData());
            feature.SetGeometry(&polygon);
            if (zone->CreateFeature(&feature) != OGRERR_NONE)
                fail(QStringLiteral("zone"), errors);
        }
        if (dataset->CommitTransaction() != OGRERR_NONE)
            fail(QStringLiteral("commit"), errors);
        checkCancel(feedback);
        dataset.reset(); // closes and flushes the file
        if (errors.hasFailure())
            fail(QStringLiteral("close"), errors);
    }
    std::error_code error;
    std::filesystem::rename(temporary.path.toStdString(), target.absoluteFilePath().toStdString(), error);
    if (error)
        throw PatrolError(QStringLiteral("%1: cannot write the synthetic city: %2").arg(path, QString::fromStdString(error.message())));
    temporary.committed = true;
    progress(feedback, 100.0);

    SyntheticCityResult result;
    result.path = target.absoluteFilePath();
    result.epsg = data.epsg;
    result.extent = data.extent;
    result.zoneRect = data.zoneRect;
    result.streetFeatures = static_cast<int>(data.streets.size());
    result.streetSegments = data.streetSegments;
    result.removedBlocks = static_cast<int>(data.removedBlocks.size());
    result.crimes = static_cast<int>(data.crimes.size());
    result.backgroundCrimes = data.backgroundCrimes;
    result.hotspots = static_cast<int>(data.hotspots.size());
    result.hotspotCentres = data.hotspots;
    return result;
}

SyntheticCityResult SyntheticCity::generate(const SyntheticCityConfig &config, const QString &path, Feedback *feedback)
{
    return write(generateData(config, feedback), path, feedback);
}

GridRequest SyntheticCityResult::gridRequest() const
{
    GridRequest r;
    r.streets.path = path;
    r.streets.layer = QStringLiteral("streets");
    r.crimes.path = path;
    r.crimes.layer = QStringLiteral("crimes");
    r.crimes.typeField = QStringLiteral("type");
    r.crimes.dateField = QStringLiteral("date");
    r.zone.path = path;
    r.zone.layer = QStringLiteral("zone");
    return r;
}

QJsonObject SyntheticCityResult::toJson() const
{
    QJsonObject o;
    o.insert(QStringLiteral("path"), path);
    o.insert(QStringLiteral("epsg"), epsg);
    o.insert(QStringLiteral("extent"), QJsonArray{extent.left(), extent.top(), extent.right(), extent.bottom()});
    o.insert(QStringLiteral("zone_extent"), QJsonArray{zoneRect.left(), zoneRect.top(), zoneRect.right(), zoneRect.bottom()});
    o.insert(QStringLiteral("street_features"), streetFeatures);
    o.insert(QStringLiteral("street_segments"), streetSegments);
    o.insert(QStringLiteral("removed_blocks"), removedBlocks);
    o.insert(QStringLiteral("crimes"), crimes);
    o.insert(QStringLiteral("background_crimes"), backgroundCrimes);
    o.insert(QStringLiteral("hotspots"), hotspots);
    QJsonArray centres;
    for (const QPointF &p : hotspotCentres)
        centres.append(QJsonArray{p.x(), p.y()});
    o.insert(QStringLiteral("hotspot_centres"), centres);
    return o;
}

} // namespace patrol
