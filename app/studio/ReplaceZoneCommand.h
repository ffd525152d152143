#pragma once

#include "ZoneListModel.h"

#include <QUndoCommand>

namespace patrol::studio {

// Replaces the zone at a row with an edited copy (a moved or inserted vertex, a new name); undo
// restores the exact previous entry, coordinates included. The model is not owned.
class ReplaceZoneCommand : public QUndoCommand
{
public:
    ReplaceZoneCommand(ZoneListModel *model, int row, ZoneEntry after, const QString &text);
    void redo() override;
    void undo() override;

private:
    ZoneListModel *m_model;
    int m_row;
    ZoneEntry m_before;
    ZoneEntry m_after;
};

} // namespace patrol::studio
