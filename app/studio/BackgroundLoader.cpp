#include "BackgroundLoader.h"

#include "PatrolError.h"
#include "grid/GridBuildResult.h"

#include <QtConcurrent/QtConcurrentRun>

#include <algorithm>
#include <limits>

namespace patrol::studio {

BackgroundLoader::BackgroundLoader(QObject *parent) : QObject(parent)
{
    connect(&m_watcher, &QFutureWatcher<std::vector<Entry>>::finished, this, &BackgroundLoader::onFinished);
}

BackgroundLoader::~BackgroundLoader()
{
    m_watcher.waitForFinished();
}

void BackgroundLoader::setSources(std::vector<BackgroundSource> sources)
{
    m_sources = std::move(sources);
    update();
}

void BackgroundLoader::setPlace(int epsg, const QRectF &area)
{
    m_epsg = epsg;
    m_area = area;
    update();
}

void BackgroundLoader::waitForFinished()
{
    while (m_reading) {
        m_watcher.waitForFinished();
        onFinished(); // the queued finished signal then finds nothing new
    }
}

QRectF BackgroundLoader::areaAround(const GridBuildResult &result)
{
    double minX = std::numeric_limits<double>::infinity(), minY = minX, maxX = -minX, maxY = -minX;
    const auto add = [&](const std::vector<QPointF> &points) {
        for (const QPointF &p : points) {
            minX = std::min(minX, p.x());
            maxX = std::max(maxX, p.x());
            minY = std::min(minY, p.y());
            maxY = std::max(maxY, p.y());
        }
    };
    for (const StreetFeature &street : result.streets)
        for (const auto &part : street.parts)
            add(part);
    for (const auto &ring : result.zone.rings)
        add(ring);
    if (!(minX <= maxX))
        return {};
    const double mx = std::max(1000.0, (maxX - minX) / 2), my = std::max(1000.0, (maxY - minY) / 2);
    return QRectF(QPointF(minX - mx, minY - my), QPointF(maxX + mx, maxY + my));
}

const BackgroundLoader::Entry *BackgroundLoader::cached(const BackgroundSource &source) const
{
    for (const Entry &e : m_cache)
        if (e.path == source.path && e.layer == source.layer && e.epsg == m_epsg && (m_area.isNull() || e.area.contains(m_area)))
            return &e;
    return nullptr;
}

void BackgroundLoader::update()
{
    std::vector<MapBackground> shown;
    std::vector<Entry> pending;
    for (const BackgroundSource &source : m_sources) {
        MapBackground b{source, nullptr, {}};
        if (m_epsg <= 0) {
            b.error = tr("Shown once the streets are loaded: they set the map's coordinate system");
        } else if (const Entry *e = cached(source)) {
            b.layer = e->read;
            b.error = e->error;
        } else if (std::none_of(pending.begin(), pending.end(), [&](const Entry &p) { return p.path == source.path && p.layer == source.layer; })) {
            pending.push_back({source.path, source.layer, m_epsg, m_area, nullptr, {}});
        }
        shown.push_back(std::move(b));
    }
    // Only what the sources still use is kept.
    std::erase_if(m_cache, [&](const Entry &e) {
        return std::none_of(m_sources.begin(), m_sources.end(), [&](const BackgroundSource &s) { return s.path == e.path && s.layer == e.layer; });
    });
    m_backgrounds = std::move(shown);
    Q_EMIT backgroundsChanged();
    if (pending.empty() || m_reading)
        return; // a running read calls update() again when it ends
    m_reading = true;
    m_watcher.setFuture(QtConcurrent::run([pending = std::move(pending)]() mutable {
        for (Entry &e : pending) {
            BackgroundSource source;
            source.path = e.path;
            source.layer = e.layer;
            try {
                e.read = std::make_shared<const BackgroundLayer>(BackgroundLayer::read(source, e.epsg, e.area));
            } catch (const PatrolError &error) {
                e.error = error.message();
            } catch (const std::exception &error) {
                e.error = QStringLiteral("background layer %1: %2").arg(e.path, QString::fromLocal8Bit(error.what()));
            }
        }
        return pending;
    }));
}

void BackgroundLoader::onFinished()
{
    // The future's state, not the watcher's: the watcher learns of the end through an event, and
    // the CLI waits without an event loop.
    if (!m_reading || !m_watcher.future().isFinished())
        return;
    m_reading = false;
    for (Entry &e : m_watcher.future().result()) {
        std::erase_if(m_cache, [&](const Entry &c) { return c.path == e.path && c.layer == e.layer; });
        if (!e.error.isEmpty())
            Q_EMIT loadFailed(e.path, e.error);
        m_cache.push_back(std::move(e));
    }
    update();
}

} // namespace patrol::studio
