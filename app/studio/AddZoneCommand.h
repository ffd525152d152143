#pragma once

#include "ZoneListModel.h"

#include <QUndoCommand>

namespace patrol::studio {

// Adds a zone at a row of the model (a drawn or imported zone). The model is not owned and must
// outlive the undo stack.
class AddZoneCommand : public QUndoCommand
{
public:
    AddZoneCommand(ZoneListModel *model, int row, ZoneEntry entry);
    void redo() override;
    void undo() override;

private:
    ZoneListModel *m_model;
    int m_row;
    ZoneEntry m_entry;
};

} // namespace patrol::studio
