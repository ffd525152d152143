#pragma once

#include "sweep/SweepCurves.h"

#include <QDialog>
#include <QTimer>

#include <memory>
#include <optional>
#include <vector>

class QComboBox;
class QCustomPlot;
class QLabel;
class QProgressBar;
class QPushButton;
class QTableWidget;
class QTabWidget;

namespace patrol {
class SweepMerge;
}

namespace patrol::studio {

template <typename T>
class StudioTask;

// One sweep, opened from the Runs dock (Open Sweep…, or a sweep planned in the Training panel):
//   Table   the paper's table over the seeds (patrol sweep merge's merged.json: one row per
//           configuration, "mean ± sd [min, max]" for W3…W20 and the entropy); Merge evaluates
//           every done run's best checkpoint on fresh episodes in the background and writes it
//   Curves  per configuration, the mean over its seeds of the mean episode reward or of the
//           periodic evaluations' W3 against env steps, with the min–max band over the seeds and
//           the greedy's W3 dashed
// Run Here trains the sweep's missing and partial runs on this machine, one after another, in
// the background (patrol sweep run); Cancel stops the one training at its next iteration with a
// checkpoint, so Run Here or `patrol sweep run` resumes it.
class SweepWindow : public QDialog
{
    Q_OBJECT
public:
    enum Metric { Reward, CoverageW3 };

    explicit SweepWindow(const QString &sweepDir, QWidget *parent = nullptr);
    ~SweepWindow() override;

    const QString &sweepDir() const { return m_dir; }
    // Reads the folder again: the runs' states, merged.json and the curves. False (and
    // errorReported) when the folder is no longer a sweep.
    bool reload();
    void merge();
    void runHere();
    void cancelRun();
    bool isBusy() const;
    // The Curves plot by suffix: .png, .svg or .pdf.
    bool savePlot(const QString &path);

    const std::vector<SweepCurveGroup> &curves() const { return m_curves; }
    QTableWidget *table() const { return m_table; }
    QCustomPlot *plot() const { return m_plot; }
    QComboBox *metricBox() const { return m_metric; }
    QLabel *statusLabel() const { return m_status; }
    QLabel *tableNote() const { return m_tableNote; }
    QPushButton *mergeButton() const { return m_mergeButton; }
    QPushButton *runButton() const { return m_runButton; }
    QPushButton *cancelButton() const { return m_cancelButton; }
    QTabWidget *tabs() const { return m_tabs; }

Q_SIGNALS:
    void errorReported(const QString &message);
    void merged();
    // reload() read the folder (the Runs dock's tree follows).
    void reloaded();
    // Run Here ended (finished, canceled or failed): the runs' files changed.
    void runEnded();

private:
    void showTable(const std::optional<SweepMerge> &merge, int doneRuns);
    void drawCurves();
    void updateButtons();

    QString m_dir;
    std::vector<SweepCurveGroup> m_curves;
    StudioTask<SweepMerge> *m_mergeTask = nullptr;
    StudioTask<int> *m_runTask = nullptr;
    QLabel *m_status = nullptr;
    QPushButton *m_runButton = nullptr;
    QPushButton *m_cancelButton = nullptr;
    QPushButton *m_mergeButton = nullptr;
    QPushButton *m_refreshButton = nullptr;
    QProgressBar *m_busy = nullptr;
    QTabWidget *m_tabs = nullptr;
    QTableWidget *m_table = nullptr;
    QLabel *m_tableNote = nullptr;
    QComboBox *m_metric = nullptr;
    QCustomPlot *m_plot = nullptr;
    QTimer m_pollTimer; // while Run Here trains: the states and curves every 2 s
};

} // namespace patrol::studio
