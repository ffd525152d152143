#include "ReplaceZoneCommand.h"

namespace patrol::studio {

ReplaceZoneCommand::ReplaceZoneCommand(ZoneListModel *model, int row, ZoneEntry after, const QString &text)
    : m_model(model), m_row(row), m_before(model->entry(row)), m_after(std::move(after))
{
    setText(text);
}

void ReplaceZoneCommand::redo()
{
    m_model->replaceEntry(m_row, m_after);
}

void ReplaceZoneCommand::undo()
{
    m_model->replaceEntry(m_row, m_before);
}

} // namespace patrol::studio
