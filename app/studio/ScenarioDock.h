#pragma once

#include "grid/GridRequest.h"

#include <QDockWidget>

class QComboBox;
class QGroupBox;
class QDoubleSpinBox;
class QPushButton;
class QSpinBox;

namespace patrol::studio {

class CrimeFilterPanel;

// The Scenario dock: the zone to build and the grid parameters (cell size s, snap distance D,
// steps T), the crime filter, and a Build button.
class ScenarioDock : public QDockWidget
{
    Q_OBJECT
public:
    explicit ScenarioDock(QWidget *parent = nullptr);

    GridParameters parameters() const;
    void setParameters(const GridParameters &parameters);

    int selectedZone() const;

    QDoubleSpinBox *cellSizeBox() const { return m_cellSize; }
    QDoubleSpinBox *snapBox() const { return m_snap; }
    QSpinBox *stepsBox() const { return m_steps; }
    QComboBox *zoneBox() const { return m_zone; }
    QPushButton *buildButton() const { return m_build; }
    CrimeFilterPanel *filterPanel() const { return m_filter; }

Q_SIGNALS:
    void parametersChanged();
    void selectedZoneChanged(int index);
    void buildRequested();

private:
    QComboBox *m_zone = nullptr;
    QDoubleSpinBox *m_cellSize = nullptr;
    QDoubleSpinBox *m_snap = nullptr;
    QSpinBox *m_steps = nullptr;
    QPushButton *m_build = nullptr;
    CrimeFilterPanel *m_filter = nullptr;
    bool m_syncing = false;
};

} // namespace patrol::studio
