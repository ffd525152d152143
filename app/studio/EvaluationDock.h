#pragma once

#include "BoundTableModel.h"
#include "CellTable.h"
#include "plan/PatrolPlanner.h"
#include "plan/RandomisedPlanner.h"
#include "env/ScenarioConfig.h"
#include "eval/ComparisonTable.h"

#include <QDockWidget>
#include <QStringList>
#include "StudioTask.h"

#include <memory>
#include <vector>

class QCheckBox;
class QComboBox;
class QCustomPlot;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTableView;
class QToolButton;

namespace patrol {
class PatrolGraph;
class Feedback;
}

namespace patrol::studio {

class ComparisonTableModel;

// What one press of Evaluate runs: the greedy baseline and, when a trained run folder
// is given, its policy, from each start mode, with N patrols.
struct EvaluationSettings
{
    int episodes = 100;                     // S; the greedy from the best start is deterministic: 1
    std::vector<StartMode> starts{StartMode::Best};
    int agents = 5;                         // N
    int lineOfSight = 3;                    // L of the trained policy (the greedy always sees 6)
    QString runDir;                         // trained run folder; empty = greedy only
    bool bestCheckpoint = false;            // the run's best.pt instead of checkpoint.pt (row "VDPPO (best)")
    uint64_t seed = 1;                      // episode k seeded from (seed, k), as patrol evaluate
    bool planner = false;                   // also plan the same starts: rows Planner, Upper bound and each policy's share
    PlanConfig plan;                        // the planner's settings (psi is set per column)
    bool randomised = false;                // also the randomised planner (a mix of near-optimal plans) per start
    RandomisedPlanConfig randomisedPlan;    // its settings; target from the dock's spin box
};

// The results of one press: the comparison rows and, with the planner, its rows and plans.
struct EvaluationOutcome
{
    std::vector<ComparisonRow> rows;
    std::vector<BoundRow> bounds;
    std::vector<PlanReport> plans; // per start mode and convention, ψ = 3 first (its walks replay)
    std::shared_ptr<const RandomisedPlanReport> randomised; // the last start's mix (null: none or failed)
    QStringList randomisedErrors;  // why the randomised planner failed for a start (e.g. random starts)
};

// The Evaluation dock: evaluates the greedy baseline and a trained policy on the grid shown,
// on a worker thread (progress bar, Cancel), and collects the results in the paper's comparison
// table with a bar chart of W3..W20 and exports to CSV, Markdown and LaTeX.
class EvaluationDock : public QDockWidget
{
    Q_OBJECT
public:
    explicit EvaluationDock(QWidget *parent = nullptr);
    ~EvaluationDock() override;

    // The cell table to evaluate on (the grid shown); null disables Evaluate.
    // graph: the session's graph of these cells, shared rather than rebuilt per job; null: the
    // dock builds one itself (a dock used on its own, as in tests).
    void setCells(std::shared_ptr<const CellTable> cells, std::shared_ptr<const PatrolGraph> graph = nullptr);
    std::shared_ptr<const CellTable> cells() const { return m_cells; }

    // File dialogs and message boxes for the Export buttons (off in tests).
    void setShowDialogs(bool show) { m_showDialogs = show; }

    EvaluationSettings settings() const; // from the controls
    bool isRunning() const { return m_task->isRunning(); }
    ComparisonTableModel *model() const { return m_model; }
    BoundTableModel *boundModel() const { return m_boundModel; }
    // The planner's reports of the last press (empty without the planner).
    const std::vector<PlanReport> &planReports() const { return m_planReports; }
    // The planner's settings used by Evaluate (the time cap, iterations, seed).
    void setPlanConfig(const PlanConfig &config) { m_planConfig = config; }
    // The randomised planner's settings used by Evaluate (pool size and time cap; the target
    // comes from the spin box).
    void setRandomisedConfig(const RandomisedPlanConfig &config) { m_randomisedConfig = config; }
    // The randomised planner's report of the last press (null without it).
    std::shared_ptr<const RandomisedPlanReport> randomisedReport() const { return m_randomisedReport; }
    // The comparison row of a randomised plan: its drawn episodes counted as any policy's.
    static ComparisonRow randomisedRow(const RandomisedPlanReport &report);
    // "Randomised planner (95 %)": the method name of its row at a coverage target (data, untranslated).
    static QString randomisedMethod(double target);

    // Writes the comparison table atomically, in the format of the suffix (.csv, .md, .tex).
    // Returns false (lastError() says why) for an empty table, another suffix or a write error.
    bool exportTo(const QString &path);
    QString lastError() const { return m_lastError; }

    QSpinBox *episodesSpin() const { return m_episodes; }
    QComboBox *startCombo() const { return m_start; }
    QSpinBox *agentsSpin() const { return m_agents; }
    QSpinBox *losSpin() const { return m_los; }
    QLineEdit *runEdit() const { return m_runDir; }
    // The project's runs, as the Replay dock lists them: choosing one fills the run folder and
    // takes the run's own start mode, N and L (item 0: none, the greedy only).
    void setRuns(const QStringList &runDirs);
    QComboBox *projectRunsCombo() const { return m_projectRuns; }
    QCheckBox *bestCheckBox() const { return m_best; }
    QCheckBox *plannerCheckBox() const { return m_planner; }
    QCheckBox *randomisedCheckBox() const { return m_randomised; }
    QDoubleSpinBox *targetSpin() const { return m_target; }
    QTableView *boundView() const { return m_boundView; }
    QPushButton *evaluateButton() const { return m_evaluate; }
    QPushButton *cancelButton() const { return m_cancel; }
    QProgressBar *progressBar() const { return m_progress; }
    QTableView *tableView() const { return m_view; }
    QCustomPlot *plot() const { return m_plot; }
    QLabel *statusLabel() const { return m_status; }

public Q_SLOTS:
    void evaluate();
    void cancel();
    void clearResults();

Q_SIGNALS:
    void evaluationStarted();
    void progressChanged(double percent);
    void evaluationFinished();
    void evaluationFailed(const QString &message);
    void evaluationCanceled();
    // The planner's plans of a press are ready, one per start, convention and ψ (replayable
    // as policy "planner").
    void plansReady(const std::vector<patrol::PlanReport> &plans);
    // The randomised planner's report of a press is ready (its drawn episodes replay).
    void randomisedReady(std::shared_ptr<const patrol::RandomisedPlanReport> report);

private:
    // The rows of one press (on a worker thread); throws PatrolError.
    static EvaluationOutcome run(const PatrolGraph &graph, const EvaluationSettings &settings, Feedback *feedback);
    void browseRunDir();
    void chooseProjectRun(int index);
    void exportAs(ComparisonTable::Format format);
    void updatePlot();
    void updateEnabled();

    std::shared_ptr<const CellTable> m_cells;
    std::shared_ptr<const PatrolGraph> m_graph;
    ComparisonTableModel *m_model = nullptr;
    QSpinBox *m_episodes = nullptr;
    QComboBox *m_start = nullptr;
    QSpinBox *m_agents = nullptr;
    QSpinBox *m_los = nullptr;
    QLineEdit *m_runDir = nullptr;
    QComboBox *m_projectRuns = nullptr;
    QCheckBox *m_best = nullptr;
    QCheckBox *m_planner = nullptr;
    QCheckBox *m_randomised = nullptr;
    QDoubleSpinBox *m_target = nullptr;
    RandomisedPlanConfig m_randomisedConfig;
    std::shared_ptr<const RandomisedPlanReport> m_randomisedReport;
    BoundTableModel *m_boundModel = nullptr;
    QTableView *m_boundView = nullptr;
    PlanConfig m_planConfig;
    std::vector<PlanReport> m_planReports;
    QToolButton *m_browse = nullptr;
    QPushButton *m_evaluate = nullptr;
    QPushButton *m_cancel = nullptr;
    QPushButton *m_clear = nullptr;
    QProgressBar *m_progress = nullptr;
    QLabel *m_status = nullptr;
    QTableView *m_view = nullptr;
    QCustomPlot *m_plot = nullptr;
    QList<QPushButton *> m_exportButtons;
    StudioTask<EvaluationOutcome> *m_task = nullptr;
    bool m_showDialogs = false;
    QString m_lastError;
};

} // namespace patrol::studio
