#pragma once

#include "ZoneListModel.h"

#include <QUndoCommand>

namespace patrol::studio {

// Deletes the zone at a row; undo puts it back at the same row. The model is not owned.
class RemoveZoneCommand : public QUndoCommand
{
public:
    RemoveZoneCommand(ZoneListModel *model, int row);
    void redo() override;
    void undo() override;

private:
    ZoneListModel *m_model;
    int m_row;
    ZoneEntry m_entry;
};

} // namespace patrol::studio
