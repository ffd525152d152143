#include "ZoneEditor.h"

#include "AddZoneCommand.h"
#include "PatrolError.h"
#include "RemoveZoneCommand.h"
#include "ReplaceZoneCommand.h"

#include <QFileInfo>
#include <QUndoStack>

#include <algorithm>

namespace patrol::studio {

ZoneEditor::ZoneEditor(ZoneListModel *model, QObject *parent)
    : QObject(parent), m_model(model), m_undo(new QUndoStack(this))
{
}

ZoneEditor::~ZoneEditor() = default;

void ZoneEditor::addDrawnZone(const std::vector<QPointF> &ring)
{
    if (!m_toLonLat) {
        Q_EMIT editRejected(tr("Draw zone: open the streets first (File > Open Streets), so that the studio knows where and in which CRS to draw"));
        return;
    }
    QString name;
    for (int n = m_model->rowCount() + 1;; ++n) {
        name = tr("Zone %1").arg(n);
        const auto &entries = m_model->entries();
        if (std::none_of(entries.begin(), entries.end(), [&](const ZoneEntry &e) { return e.zone.name == name; }))
            break;
    }
    try {
        const int row = m_model->rowCount();
        m_undo->push(new AddZoneCommand(m_model, row, ZoneListModel::drawnZone(name, ring, *m_toLonLat)));
        Q_EMIT zonesAdded(row);
    } catch (const PatrolError &e) {
        Q_EMIT editRejected(e.message());
    }
}

void ZoneEditor::editRing(int row, const std::vector<QPointF> &ring, const QString &text)
{
    if (row < 0 || row >= m_model->rowCount() || !m_toLonLat)
        return;
    try {
        // An edited zone is kept as a drawn one (WKT), whatever its origin.
        ZoneEntry after = ZoneListModel::drawnZone(m_model->entry(row).zone.name, ring, *m_toLonLat);
        m_undo->push(new ReplaceZoneCommand(m_model, row, std::move(after), text));
    } catch (const PatrolError &e) {
        Q_EMIT editRejected(e.message());
    }
}

void ZoneEditor::importZone(const QString &path, const QString &attribute, const QString &value, const QString &layer)
{
    if (!QFileInfo::exists(path)) {
        Q_EMIT errorReported(tr("Import zone: the file %1 does not exist").arg(path));
        return;
    }
    ZoneEntry entry;
    entry.zone.name = value.isEmpty() ? QFileInfo(path).completeBaseName() : value;
    entry.zone.source.path = QFileInfo(path).absoluteFilePath();
    entry.zone.source.attribute = attribute;
    entry.zone.source.value = value;
    entry.zone.source.layer = layer;
    const int row = m_model->rowCount();
    m_undo->push(new AddZoneCommand(m_model, row, std::move(entry)));
    Q_EMIT zonesAdded(row);
}

void ZoneEditor::importZones(const QString &path, const QString &attribute, const QStringList &values, const QString &layer)
{
    if (values.isEmpty())
        return;
    if (!QFileInfo::exists(path)) {
        Q_EMIT errorReported(tr("Import zone: the file %1 does not exist").arg(path));
        return;
    }
    // One undo step for the whole import.
    m_undo->beginMacro(tr("Import %n zone(s)", nullptr, static_cast<int>(values.size())));
    const int first = m_model->rowCount();
    for (const QString &value : values) {
        ZoneEntry entry;
        entry.zone.name = value;
        entry.zone.source.path = QFileInfo(path).absoluteFilePath();
        entry.zone.source.layer = layer;
        entry.zone.source.attribute = attribute;
        entry.zone.source.value = value;
        m_undo->push(new AddZoneCommand(m_model, m_model->rowCount(), std::move(entry)));
    }
    m_undo->endMacro();
    Q_EMIT zonesAdded(first);
}

void ZoneEditor::renameZone(int row, const QString &name)
{
    if (row < 0 || row >= m_model->rowCount() || name.trimmed().isEmpty() || m_model->entry(row).zone.name == name.trimmed())
        return;
    ZoneEntry after = m_model->entry(row);
    after.zone.name = name.trimmed();
    m_undo->push(new ReplaceZoneCommand(m_model, row, std::move(after), tr("Rename zone to “%1”").arg(name.trimmed())));
}

void ZoneEditor::deleteZone(int row)
{
    if (row < 0 || row >= m_model->rowCount())
        return;
    m_undo->push(new RemoveZoneCommand(m_model, row));
}

} // namespace patrol::studio
