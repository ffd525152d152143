#pragma once

#include "MapBackground.h"
#include "MapStyle.h"

#include <QDockWidget>

#include <vector>

class QCheckBox;
class QListWidget;
class QPushButton;
class QSlider;
class QSpinBox;

namespace patrol::studio {

// The Layers dock: one checkable row per map layer (visibility), the opacity of the selected layer,
// and the heat map's log scale and the psi of the top-cells layer, which edit a MapStyle; below
// them the background layers (rasters, tile services and extra vector layers under the heat map),
// added, removed, reordered, shown or hidden, with their opacity and (vector) colour.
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

    // The background layers as loaded (names, visibility, and what was read or why not).
    void setBackgrounds(const std::vector<MapBackground> &backgrounds);
    const std::vector<BackgroundSource> &backgroundSources() const { return m_backgroundSources; }
    // The top row is the top background layer.
    QListWidget *backgroundList() const { return m_backgroundList; }
    QSlider *backgroundOpacitySlider() const { return m_backgroundOpacity; }
    QPushButton *removeBackgroundButton() const { return m_removeBackground; }
    QPushButton *raiseBackgroundButton() const { return m_raiseBackground; }
    QPushButton *lowerBackgroundButton() const { return m_lowerBackground; }
    QPushButton *backgroundColourButton() const { return m_backgroundColour; }
    // What Add… and Add Tile Service… do after their dialogs; the new layer goes on top.
    void addBackground(const QString &path, const QString &layer = {});
    void addTileService(const QString &url);

Q_SIGNALS:
    void mapStyleChanged(const patrol::MapStyle &style);
    void backgroundsEdited(const std::vector<patrol::BackgroundSource> &sources);

private:
    void askBackground();
    void askTileService();
    void askBackgroundColour();
    // The source of the selected background row, or -1.
    int selectedBackground() const;
    void editBackgrounds(std::vector<BackgroundSource> sources, int selected);
    void syncBackgroundControls();
    void syncControls();
    void emitChange();
    MapLayer selectedLayer() const;

    MapStyle m_style;
    QListWidget *m_list = nullptr;
    QSlider *m_opacity = nullptr;
    QCheckBox *m_logScale = nullptr;
    QCheckBox *m_crimesOverGrid = nullptr;
    QSpinBox *m_topPsi = nullptr;
    std::vector<BackgroundSource> m_backgroundSources;
    QListWidget *m_backgroundList = nullptr;
    QSlider *m_backgroundOpacity = nullptr;
    QPushButton *m_removeBackground = nullptr;
    QPushButton *m_raiseBackground = nullptr;
    QPushButton *m_lowerBackground = nullptr;
    QPushButton *m_backgroundColour = nullptr;
    int m_backgroundsShown = 0; // setBackgrounds calls, to tell whether an edit was answered
    bool m_syncing = false;
};

} // namespace patrol::studio
