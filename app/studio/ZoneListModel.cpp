#include "ZoneListModel.h"

#include "PatrolError.h"
#include "grid/PointTransformer.h"

namespace patrol::studio {

ZoneListModel::ZoneListModel(QObject *parent)
    : QAbstractListModel(parent)
{
    connect(this, &QAbstractItemModel::dataChanged, this, &ZoneListModel::zonesChanged);
    connect(this, &QAbstractItemModel::rowsInserted, this, &ZoneListModel::zonesChanged);
    connect(this, &QAbstractItemModel::rowsRemoved, this, &ZoneListModel::zonesChanged);
    connect(this, &QAbstractItemModel::modelReset, this, &ZoneListModel::zonesChanged);
}

int ZoneListModel::rowCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : static_cast<int>(m_entries.size());
}

QVariant ZoneListModel::data(const QModelIndex &index, int role) const
{
    if (!checkIndex(index, CheckIndexOption::IndexIsValid | CheckIndexOption::ParentIsInvalid))
        return {};
    const ZoneEntry &e = m_entries[static_cast<size_t>(index.row())];
    switch (role) {
    case Qt::DisplayRole:
    case Qt::EditRole:
        return e.zone.name;
    case Qt::ToolTipRole:
        return e.zone.source.wkt.isEmpty() ? tr("From %1").arg(e.zone.source.path) : tr("Drawn, %n vertices", nullptr, static_cast<int>(e.ring.size()));
    default:
        return {};
    }
}

bool ZoneListModel::setData(const QModelIndex &index, const QVariant &value, int role)
{
    if (role != Qt::EditRole || !checkIndex(index, CheckIndexOption::IndexIsValid | CheckIndexOption::ParentIsInvalid))
        return false;
    const QString name = value.toString().trimmed();
    if (name.isEmpty())
        return false;
    ZoneEntry &e = m_entries[static_cast<size_t>(index.row())];
    if (e.zone.name == name)
        return true;
    e.zone.name = name;
    Q_EMIT dataChanged(index, index, {Qt::DisplayRole, Qt::EditRole});
    return true;
}

Qt::ItemFlags ZoneListModel::flags(const QModelIndex &index) const
{
    if (!index.isValid())
        return Qt::NoItemFlags;
    return Qt::ItemIsEnabled | Qt::ItemIsSelectable | Qt::ItemIsEditable | Qt::ItemNeverHasChildren;
}

std::vector<ProjectZone> ZoneListModel::projectZones() const
{
    std::vector<ProjectZone> zones;
    for (const ZoneEntry &e : m_entries)
        zones.push_back(e.zone);
    return zones;
}

void ZoneListModel::setEntries(std::vector<ZoneEntry> entries)
{
    beginResetModel();
    m_entries = std::move(entries);
    endResetModel();
}

void ZoneListModel::insertEntry(int row, ZoneEntry entry)
{
    row = std::clamp(row, 0, rowCount());
    beginInsertRows({}, row, row);
    m_entries.insert(m_entries.begin() + row, std::move(entry));
    endInsertRows();
}

void ZoneListModel::removeEntry(int row)
{
    if (row < 0 || row >= rowCount())
        return;
    beginRemoveRows({}, row, row);
    m_entries.erase(m_entries.begin() + row);
    endRemoveRows();
}

void ZoneListModel::replaceEntry(int row, ZoneEntry entry)
{
    if (row < 0 || row >= rowCount())
        return;
    m_entries[static_cast<size_t>(row)] = std::move(entry);
    Q_EMIT dataChanged(index(row), index(row));
}

ZoneEntry ZoneListModel::drawnZone(const QString &name, const std::vector<QPointF> &ring, const PointTransformer &toLonLat)
{
    const auto lonLat = toLonLat.transform(ring);
    if (!lonLat || lonLat->size() < 3)
        throw PatrolError(tr("zone \"%1\": a vertex lies outside the working CRS's area and cannot be converted to longitude/latitude").arg(name));
    QStringList points;
    for (const QPointF &p : *lonLat)
        points << QStringLiteral("%1 %2").arg(p.x(), 0, 'g', 17).arg(p.y(), 0, 'g', 17);
    points << points.first();
    ZoneEntry e;
    e.zone.name = name;
    e.zone.source.wkt = QStringLiteral("POLYGON ((%1))").arg(points.join(QStringLiteral(", ")));
    e.ring = ring;
    return e;
}

} // namespace patrol::studio
