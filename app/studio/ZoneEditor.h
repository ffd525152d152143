#pragma once

#include "ZoneListModel.h"

#include <QObject>
#include <QPointF>
#include <QString>
#include <QStringList>

#include <vector>

class QUndoStack;

namespace patrol {
class PointTransformer;
}

namespace patrol::studio {

// Every edit of the project's zones, each an undoable command on one QUndoStack (after
// Subsurface's command facade): callers say what to change, never touch the stack or the model's
// setters themselves, so that no zone edit can bypass the history.
class ZoneEditor : public QObject
{
    Q_OBJECT
public:
    // `model` is not owned and must outlive the editor (its commands point at it).
    explicit ZoneEditor(ZoneListModel *model, QObject *parent = nullptr);
    ~ZoneEditor() override;

    ZoneListModel *model() const { return m_model; }
    QUndoStack *undoStack() const { return m_undo; }
    // Drawn and edited rings are in the working CRS of the current grid; the project keeps zones
    // in EPSG:4326, so drawing needs the grid's transformer (null: nothing shown yet).
    void setToLonLat(const PointTransformer *toLonLat) { m_toLonLat = toLonLat; }

    // A zone drawn on the map, named "Zone N" after the first free N.
    void addDrawnZone(const std::vector<QPointF> &ring);
    // A new ring for a zone (a moved or inserted vertex); the zone becomes a drawn one.
    void editRing(int row, const std::vector<QPointF> &ring, const QString &text);
    // A zone read from a polygon file (the first polygon, or the feature whose `attribute`
    // equals `value`); its outline is known once its grid is built.
    void importZone(const QString &path, const QString &attribute = {}, const QString &value = {}, const QString &layer = {});
    // One zone per value, as one undo step.
    void importZones(const QString &path, const QString &attribute, const QStringList &values, const QString &layer = {});
    void renameZone(int row, const QString &name);
    void deleteZone(int row);

Q_SIGNALS:
    // Zones were added from `row` on (the caller usually selects the first).
    void zonesAdded(int row);
    // An edit that could not be done: a missing file.
    void errorReported(const QString &message);
    // A drawn or edited ring that was refused (no CRS yet, a vertex outside the projection).
    void editRejected(const QString &message);

private:
    ZoneListModel *m_model;
    QUndoStack *m_undo;
    const PointTransformer *m_toLonLat = nullptr;
};

} // namespace patrol::studio
