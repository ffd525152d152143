#pragma once

#include "MapStyle.h"

#include <QDockWidget>

class QCheckBox;
class QListWidget;
class QSlider;
class QSpinBox;

namespace patrol::studio {

// The Layers dock: one checkable row per map layer (visibility), the opacity of the selected layer,
// and the heat map's log scale and the psi of the top-cells layer. Edits a MapStyle.
class LayersDock : public QDockWidget
{
    Q_OBJECT
public:
    explicit LayersDock(QWidget *parent = nullptr);

    void setMapStyle(const MapStyle &style);
    const MapStyle &mapStyle() const { return m_style; }

    // The list's row of a layer (the top row is the top layer).
    QListWidget *layerList() const { return m_list; }
    QSlider *opacitySlider() const { return m_opacity; }
    QCheckBox *logScaleBox() const { return m_logScale; }
    QCheckBox *crimesOverGridBox() const { return m_crimesOverGrid; }
    QSpinBox *topPsiBox() const { return m_topPsi; }
    static int rowOf(MapLayer layer);

Q_SIGNALS:
    void mapStyleChanged(const patrol::MapStyle &style);

private:
    void syncControls();
    void emitChange();
    MapLayer selectedLayer() const;

    MapStyle m_style;
    QListWidget *m_list = nullptr;
    QSlider *m_opacity = nullptr;
    QCheckBox *m_logScale = nullptr;
    QCheckBox *m_crimesOverGrid = nullptr;
    QSpinBox *m_topPsi = nullptr;
    bool m_syncing = false;
};

} // namespace patrol::studio
