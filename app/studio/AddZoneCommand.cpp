#include "AddZoneCommand.h"

#include <QCoreApplication>

namespace patrol::studio {

AddZoneCommand::AddZoneCommand(ZoneListModel *model, int row, ZoneEntry entry)
    : m_model(model), m_row(row), m_entry(std::move(entry))
{
    setText(QCoreApplication::translate("patrol::studio::AddZoneCommand", "Add zone “%1”").arg(m_entry.zone.name));
}

void AddZoneCommand::redo()
{
    m_model->insertEntry(m_row, m_entry);
}

void AddZoneCommand::undo()
{
    m_model->removeEntry(m_row);
}

} // namespace patrol::studio
