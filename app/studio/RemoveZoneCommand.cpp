#include "RemoveZoneCommand.h"

#include <QCoreApplication>

namespace patrol::studio {

RemoveZoneCommand::RemoveZoneCommand(ZoneListModel *model, int row)
    : m_model(model), m_row(row), m_entry(model->entry(row))
{
    setText(QCoreApplication::translate("patrol::studio::RemoveZoneCommand", "Delete zone “%1”").arg(m_entry.zone.name));
}

void RemoveZoneCommand::redo()
{
    m_model->removeEntry(m_row);
}

void RemoveZoneCommand::undo()
{
    m_model->insertEntry(m_row, m_entry);
}

} // namespace patrol::studio
