#pragma once

#include "grid/VectorLayerInfo.h"

#include <QDialog>

#include <vector>

class QTreeWidget;

namespace patrol::studio {

// The layer chooser for multi-layer files: one row per layer with its geometry type, feature count
// and CRS; the first layer of the wanted kind is preselected.
class OpenLayerDialog : public QDialog
{
    Q_OBJECT
public:
    OpenLayerDialog(const QString &path, const std::vector<VectorLayerInfo> &layers, VectorLayerInfo::Kind wanted, QWidget *parent = nullptr);

    QTreeWidget *layerList() const { return m_list; }
    // The chosen layer's name (empty when none is selected).
    QString selectedLayer() const;

private:
    QTreeWidget *m_list = nullptr;
};

} // namespace patrol::studio
