#pragma once

#include "synth/SyntheticCityConfig.h"

#include <QDialog>
#include "StudioTask.h"
#include <QTimer>

#include <memory>

class QComboBox;
class QDialogButtonBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QSpinBox;

namespace patrol {
struct SyntheticCityData;
}

namespace patrol::studio {

class SyntheticCityPreview;

// File › New Synthetic City…: the parameters of a seeded synthetic city for a class (core/synth):
// the street grid (blocks east and north, spacing, share of blocks removed) and the hotspot crimes
// (hotspots, spread, crime count, seed), from the presets "classroom" and "large"; a live preview
// (generated on a worker thread a moment after each change) and the folder to generate into. The
// studio then writes <folder>/<name>.gpkg and <name>.patrolproj and builds the grid
// (MainWindow::newSyntheticCity).
class SyntheticCityDialog : public QDialog
{
    Q_OBJECT
public:
    explicit SyntheticCityDialog(QWidget *parent = nullptr);
    ~SyntheticCityDialog() override;

    // The config of the controls: the preset's, with the dialog's parameters.
    SyntheticCityConfig config() const;
    void setConfig(const SyntheticCityConfig &config);
    // "classroom" or "large" (their configs), or "custom" once a parameter is changed.
    void setPreset(const QString &name);
    QString preset() const;
    QString folder() const;
    void setFolder(const QString &folder);
    QString cityName() const;

    QSpinBox *blocksXBox() const { return m_blocksX; }
    QSpinBox *blocksYBox() const { return m_blocksY; }
    QDoubleSpinBox *spacingBox() const { return m_spacing; }
    QDoubleSpinBox *removedBox() const { return m_removed; }
    QSpinBox *hotspotsBox() const { return m_hotspots; }
    QDoubleSpinBox *spreadBox() const { return m_spread; }
    QSpinBox *crimesBox() const { return m_crimes; }
    QSpinBox *seedBox() const { return m_seed; }
    QComboBox *presetBox() const { return m_preset; }
    QLineEdit *nameEdit() const { return m_name; }
    SyntheticCityPreview *preview() const { return m_previewWidget; }
    QLabel *summaryLabel() const { return m_summary; }

Q_SIGNALS:
    void previewUpdated();

private:
    void schedulePreview();
    void startPreview();
    void showPreview(std::shared_ptr<const SyntheticCityData> data);
    void updateOk();

    SyntheticCityConfig m_base;
    bool m_applying = false;
    QComboBox *m_preset = nullptr;
    QSpinBox *m_blocksX = nullptr;
    QSpinBox *m_blocksY = nullptr;
    QDoubleSpinBox *m_spacing = nullptr;
    QDoubleSpinBox *m_removed = nullptr; // percent
    QSpinBox *m_hotspots = nullptr;
    QDoubleSpinBox *m_spread = nullptr;
    QSpinBox *m_crimes = nullptr;
    QSpinBox *m_seed = nullptr;
    QLineEdit *m_folder = nullptr;
    QLineEdit *m_name = nullptr;
    SyntheticCityPreview *m_previewWidget = nullptr;
    QLabel *m_summary = nullptr;
    QDialogButtonBox *m_buttons = nullptr;
    QTimer m_previewTimer;
    StudioTask<std::shared_ptr<const SyntheticCityData>> *m_previewTask = nullptr;
    bool m_previewAgain = false;
    QString m_previewError;
};

} // namespace patrol::studio
