#pragma once

#include "MapBackground.h"
#include "grid/BackgroundSource.h"

#include <QFutureWatcher>
#include <QObject>
#include <QRectF>

#include <memory>
#include <vector>

namespace patrol {
struct GridBuildResult;
}

namespace patrol::studio {

// Reads the project's background layers for the map on a worker thread and keeps what it read:
// a new opacity, order or visibility costs nothing, and a layer is read again only for another
// working CRS or an area it does not cover. Until the streets fix the working CRS nothing can be
// placed, and each layer says so.
class BackgroundLoader : public QObject
{
    Q_OBJECT
public:
    explicit BackgroundLoader(QObject *parent = nullptr);
    ~BackgroundLoader() override;

    void setSources(std::vector<BackgroundSource> sources);
    // The map's working CRS and the area to read (epsg 0: none yet).
    void setPlace(int epsg, const QRectF &area);
    // One per source, in order; `layer` is null while it loads or when it failed (`error`).
    const std::vector<MapBackground> &backgrounds() const { return m_backgrounds; }
    bool isLoading() const { return m_reading; }
    // Blocks until the layers being read are in (for the CLI and for tests).
    void waitForFinished();

    // The area a grid's map needs backgrounds for: its streets and zone, with half their size
    // (at least 1 km) around them, so panning a little still shows them.
    static QRectF areaAround(const GridBuildResult &result);

Q_SIGNALS:
    void backgroundsChanged();
    // A layer that could not be read (its source's path), with the reason (once per read).
    void loadFailed(const QString &path, const QString &message);

private:
    struct Entry
    {
        QString path;
        QString layer;
        int epsg = 0;
        QRectF area;
        std::shared_ptr<const BackgroundLayer> read;
        QString error;
    };
    const Entry *cached(const BackgroundSource &source) const;
    void update();
    void onFinished();

    std::vector<BackgroundSource> m_sources;
    int m_epsg = 0;
    QRectF m_area;
    std::vector<Entry> m_cache;
    std::vector<MapBackground> m_backgrounds;
    QFutureWatcher<std::vector<Entry>> m_watcher;
    bool m_reading = false; // a read was started and its layers are not in yet
};

} // namespace patrol::studio
