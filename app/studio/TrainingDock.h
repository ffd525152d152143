#pragma once

#include "learn/Trainer.h"

#include <QDockWidget>
#include <QElapsedTimer>
#include <QTimer>

#include <functional>
#include <memory>
#include <optional>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTabWidget;
class QCustomPlot;

namespace patrol {
class CellTable;
struct RunSummary;
}

namespace patrol::studio {

class RunController;
class TrainingCurves;
class TrainingTask;

// The training panel: the run's settings (algorithm, preset, N, L, start mode, ν, η, α, seed,
// budget in env steps, threads), Start / Pause / Resume / Cancel, progress (env steps, rate, ETA)
// and live curves against env steps on three tabs: episode reward (mean with the min–max band),
// losses (policy, value, entropy, KL) and coverage (W3…W20 of the periodic evaluations with the
// greedy values dashed). The trainer runs on a worker thread (TrainingTask); the plots are redrawn
// on a timer, not once per record. The runs themselves are the RunController's; the panel shows
// what it announces. Zoom and pan with the wheel and drag; plots export to PNG, SVG
// and PDF.
class TrainingDock : public QDockWidget
{
    Q_OBJECT
public:
    explicit TrainingDock(RunController *runs, QWidget *parent = nullptr);
    ~TrainingDock() override;

    void setShowDialogs(bool show) { m_showDialogs = show; }

    // The settings Start would use (run folder not yet created).
    TrainerSettings settings() const;
    // Starts a new run with the panel's settings (RunController::start).
    bool startTraining();
    // The same with `adjust` applied to this run's learn config after the panel's settings (the
    // teaching lesson's short run); the panel itself is unchanged.
    bool startTrainingWith(const std::function<void(LearnConfig &)> &adjust);
    // Reopen shows a run's curves (read-only) and puts its settings in the panel; Resume continues
    // a canceled or interrupted run in its own folder, its curves continuing (RunController).
    bool reopenRun(const QString &runDir);
    bool resumeRun(const QString &runDir);
    // Copies a run's settings into the panel (Duplicate: edit them, Start makes a new run).
    void applyRunSettings(const RunSummary &run);
    // Plan Sweep…: a sweep that trains the panel's settings once per seed, planned into `folder`
    // (RunController::planSweep, which announces it). False (and errorReported) on failure.
    bool planSweep(const QList<qint64> &seeds, const QString &folder, int evaluateEpisodes = 100, quint64 evaluateSeed = 5000);
    // What each run of such a sweep trains, in words: "lean VDPPO, N 5, L 3, best start, …".
    QString settingsSummary() const;
    // Exports the current tab's plot by suffix: .png, .svg or .pdf.
    bool exportPlot(const QString &path);

    RunController *runs() const { return m_runs; }
    TrainingTask *task() const { return m_task; }
    TrainingCurves *curves() const { return m_curves; }
    QSpinBox *agentsBox() const { return m_agents; }
    QSpinBox *losBox() const { return m_los; }
    QComboBox *presetBox() const { return m_preset; }
    QComboBox *algorithmBox() const { return m_algorithm; }
    QComboBox *startBox() const { return m_start; }
    QSpinBox *budgetBox() const { return m_budget; }
    QSpinBox *seedBox() const { return m_seed; }
    QSpinBox *threadsBox() const { return m_threads; }
    QPushButton *startButton() const { return m_startButton; }
    QPushButton *pauseButton() const { return m_pauseButton; }
    QPushButton *cancelButton() const { return m_cancelButton; }
    QPushButton *sweepButton() const { return m_sweepButton; }
    QLabel *progressLabel() const { return m_progressLabel; }
    QCustomPlot *plot(int tab) const;
    QTabWidget *tabs() const { return m_tabs; }
    // How many times the plots were redrawn (for tests: they follow the timer, not the records).
    int redraws() const { return m_redraws; }
    // Learn config overrides applied on top of the preset (tests use small networks).
    void setLearnOverride(std::function<void(LearnConfig &)> override) { m_override = std::move(override); }

Q_SIGNALS:
    void errorReported(const QString &message);

private:
    void showStarted(long long stepsAtStart, long long budget);
    void showReopened(const RunSummary &run);
    void updateButtons();
    void redraw();
    void updateProgress();

    RunController *m_runs;
    TrainingTask *m_task;
    double m_stepsAtStart = 0.0; // env steps a resumed run had (the rate counts the new ones)
    long long m_budgetSteps = 0; // the shown run's budget (the greedy lines span it)
    bool m_showDialogs = true;
    std::function<void(LearnConfig &)> m_override;
    TrainingCurves *m_curves = nullptr;
    QComboBox *m_algorithm = nullptr;
    QComboBox *m_preset = nullptr;
    QSpinBox *m_agents = nullptr;
    QSpinBox *m_los = nullptr;
    QComboBox *m_start = nullptr;
    QDoubleSpinBox *m_nu = nullptr;
    QDoubleSpinBox *m_eta = nullptr;
    QDoubleSpinBox *m_alpha = nullptr;
    QSpinBox *m_seed = nullptr;
    QSpinBox *m_budget = nullptr; // thousands of env steps
    QSpinBox *m_threads = nullptr;
    QPushButton *m_startButton = nullptr;
    QPushButton *m_pauseButton = nullptr;
    QPushButton *m_cancelButton = nullptr;
    QPushButton *m_sweepButton = nullptr;
    QProgressBar *m_progress = nullptr;
    QLabel *m_progressLabel = nullptr;
    QTabWidget *m_tabs = nullptr;
    QCustomPlot *m_rewardPlot = nullptr;
    QCustomPlot *m_lossPlot = nullptr;
    QCustomPlot *m_coveragePlot = nullptr;
    QTimer m_redrawTimer;
    QElapsedTimer m_clock;
    bool m_dirty = false;
    int m_redraws = 0;
};

} // namespace patrol::studio
