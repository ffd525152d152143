#pragma once

#include "StudioProject.h"

#include <QAbstractListModel>
#include <QPointF>

#include <vector>

namespace patrol {
class PointTransformer;
}

namespace patrol::studio {

// One zone of the project as the studio holds it: the project entry (file or WKT in EPSG:4326) and,
// once known, its outer ring in the working CRS for the map.
struct ZoneEntry
{
    ProjectZone zone;
    std::vector<QPointF> ring; // working CRS; empty until known
    friend bool operator==(const ZoneEntry &, const ZoneEntry &) = default;
};

// The project's zones as a list model (name in Display/Edit roles; renaming goes through setData).
// Edits come from undo commands; the model itself does not record history.
class ZoneListModel : public QAbstractListModel
{
    Q_OBJECT
public:
    explicit ZoneListModel(QObject *parent = nullptr);

    int rowCount(const QModelIndex &parent = {}) const override;
    QVariant data(const QModelIndex &index, int role = Qt::DisplayRole) const override;
    bool setData(const QModelIndex &index, const QVariant &value, int role = Qt::EditRole) override;
    Qt::ItemFlags flags(const QModelIndex &index) const override;

    const std::vector<ZoneEntry> &entries() const { return m_entries; }
    const ZoneEntry &entry(int row) const { return m_entries[static_cast<size_t>(row)]; }
    std::vector<ProjectZone> projectZones() const;

    void setEntries(std::vector<ZoneEntry> entries);
    void insertEntry(int row, ZoneEntry entry);
    void removeEntry(int row);
    void replaceEntry(int row, ZoneEntry entry);

    // A zone drawn on the map: its ring in the working CRS, kept in the project as a WKT polygon in
    // EPSG:4326 (closed, lon lat order). Throws PatrolError when a vertex cannot be transformed.
    static ZoneEntry drawnZone(const QString &name, const std::vector<QPointF> &ring, const PointTransformer &toLonLat);

Q_SIGNALS:
    // Any change of the zones (insert, remove, replace, rename, reset).
    void zonesChanged();

private:
    std::vector<ZoneEntry> m_entries;
};

} // namespace patrol::studio
