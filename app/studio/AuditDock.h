#pragma once

#include "CellTable.h"
#include "StudioTask.h"
#include "audit/PolicyAudit.h"
#include "audit/TradeOffPoint.h"
#include "env/ScenarioConfig.h"
#include "plan/RandomisedPlanner.h"

#include <QDockWidget>
#include <QStringList>

#include <array>
#include <memory>
#include <vector>

class QCheckBox;
class QComboBox;
class QCustomPlot;
class QDoubleSpinBox;
class QLabel;
class QListWidget;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTableWidget;
class QTabWidget;

namespace patrol {
class Feedback;
class PatrolGraph;
}

namespace patrol::studio {

// What one press of Audit compares: the greedy from the chosen start, each trained run of the
// project and each runs file the user added, with N patrols, S episodes and R feedback rounds.
struct AuditRequest
{
    StartMode start = StartMode::Best;
    int agents = 5;              // N of the greedy (a trained run keeps its own N and L)
    int episodes = 100;          // S; the greedy from the best start plays once (§6.1)
    int feedbackRounds = 10;     // R; 0: no feedback loop
    QString feedbackPolicy = QStringLiteral("greedy"); // who re-plans each round (FeedbackPolicy::names)
    uint64_t seed = 1;           // episode k uses mt19937_64(seed + k), as patrol evaluate
    QStringList trainedRuns;     // run folders
    QStringList runsFiles;       // `patrol evaluate --runs` files
    bool randomised = false;     // also the randomised planner's drawn shifts, and the trade-off on its pool
    RandomisedPlanConfig randomisedPlan; // its settings (target: the dock's spin box)
    // Optional areas (AreaLayer::read): a polygon layer, its name and weight fields, and the
    // grid's working CRS and cell size.
    QString areasPath, areasLayer, areaField, weightField;
    int epsg = 0;
    double cellSize = 50.0;
};

// The policies of one press, audited, and what could not be audited (a run of another grid).
struct AuditOutcome
{
    std::vector<PolicyAudit> audits;
    QStringList skipped;
    std::vector<TradeOffPoint> points;   // one per audit, in the same order
    std::vector<TradeOffPoint> tradeOff; // the deterministic plan, then the mix at each kTradeOffTargets (with the randomised planner)
};

// The Audit dock: does a plan over-police a few streets, and can it be predicted? It audits the
// policies side by side on a worker thread (progress, Cancel): a table of the audit's numbers, one
// column per policy, the Lorenz curves of all policies in one plot, and the feedback loop's drift
// with and without Ensign et al.'s correction.
class AuditDock : public QDockWidget
{
    Q_OBJECT
public:
    // The coverage targets of the Trade-off tab's randomised curve, on one pool.
    static constexpr std::array<double, 4> kTradeOffTargets{0.8, 0.9, 0.95, 1.0};

    explicit AuditDock(QWidget *parent = nullptr);
    ~AuditDock() override;

    // The grid to audit on; graph: the session's graph of these cells (null: the dock builds one).
    // epsg and cellSize: the grid's working CRS and cell size, which the areas are laid over.
    void setCells(std::shared_ptr<const CellTable> cells, std::shared_ptr<const PatrolGraph> graph = nullptr, int epsg = 0, double cellSize = 50.0);
    // The areas of the next audit: each polygon of `layer` of `path`, named by nameField and
    // weighed by weightField; an empty path clears them.
    void setAreas(const QString &path, const QString &layer, const QString &nameField, const QString &weightField);
    // The project's trained runs, audited beside the greedy.
    void setTrainedRuns(const QStringList &runDirs);
    void addRunsFile(const QString &path);
    void setShowDialogs(bool show) { m_showDialogs = show; }

    AuditRequest request() const; // from the controls
    bool isRunning() const { return m_task->isRunning(); }
    const std::vector<PolicyAudit> &audits() const { return m_audits; }
    const QStringList &skipped() const { return m_skipped; }
    // The trade-off points of the last audit: each audited policy's, and the randomised planner's curve.
    const std::vector<TradeOffPoint> &tradeOffPoints() const { return m_points; }
    const std::vector<TradeOffPoint> &tradeOffCurve() const { return m_tradeOff; }
    // The report's trade-off section: each audited policy's point, the deterministic plan and the
    // curve; empty when the audit ran without the randomised planner.
    std::vector<TradeOffPoint> reportTradeOff() const;
    // The randomised planner's settings (pool and time cap; the target comes from the spin box).
    void setRandomisedConfig(const RandomisedPlanConfig &config) { m_randomisedConfig = config; }

    // The audit of one press, as the worker computes it; throws PatrolError.
    static AuditOutcome run(const CellTable &cells, const PatrolGraph &graph, const AuditRequest &request, Feedback *feedback);

    QComboBox *startCombo() const { return m_start; }
    QSpinBox *agentsSpin() const { return m_agents; }
    QSpinBox *episodesSpin() const { return m_episodes; }
    QSpinBox *roundsSpin() const { return m_rounds; }
    QComboBox *feedbackPolicyCombo() const { return m_feedbackPolicy; }
    QPushButton *auditButton() const { return m_audit; }
    QLabel *areasLabel() const { return m_areasLabel; }
    QPushButton *cancelButton() const { return m_cancel; }
    QProgressBar *progressBar() const { return m_progress; }
    QTableWidget *table() const { return m_table; }
    QCustomPlot *lorenzPlot() const { return m_lorenz; }
    QCustomPlot *driftPlot() const { return m_drift; }
    QCustomPlot *tradeOffPlot() const { return m_tradeOffPlot; }
    QComboBox *tradeOffPsiCombo() const { return m_tradeOffPsi; }
    QCheckBox *randomisedCheckBox() const { return m_randomised; }
    QDoubleSpinBox *targetSpin() const { return m_target; }
    QTabWidget *tabs() const { return m_tabs; }
    QLabel *statusLabel() const { return m_status; }
    QComboBox *mapPolicyCombo() const { return m_mapPolicy; }
    // The policy the map's Dosage and Exposure layers show (null before an audit).
    std::shared_ptr<const PolicyAudit> mapAudit() const { return m_mapAudit; }

public Q_SLOTS:
    void audit();
    void cancel();

Q_SIGNALS:
    void auditStarted();
    void progressChanged(double percent);
    void auditFinished();
    void auditFailed(const QString &message);
    void auditCanceled();
    // The policy for the map's audit layers changed (null: none).
    void mapAuditChanged(std::shared_ptr<const patrol::PolicyAudit> audit);

private:
    void browseRunsFile();
    void chooseAreas();
    void showAudits();
    void showTradeOff();
    void updateEnabled();
    void selectMapPolicy(int index);

    std::shared_ptr<const CellTable> m_cells;
    std::shared_ptr<const PatrolGraph> m_graph;
    QStringList m_trainedRuns;
    std::vector<PolicyAudit> m_audits;
    QStringList m_skipped;
    QComboBox *m_start = nullptr;
    QSpinBox *m_agents = nullptr;
    QSpinBox *m_episodes = nullptr;
    QSpinBox *m_rounds = nullptr;
    QComboBox *m_feedbackPolicy = nullptr;
    QListWidget *m_runsFiles = nullptr;
    QPushButton *m_addRuns = nullptr;
    QLabel *m_areasLabel = nullptr;
    QPushButton *m_chooseAreas = nullptr;
    QPushButton *m_clearAreas = nullptr;
    QString m_areasPath, m_areasLayer, m_areaField, m_weightField;
    int m_epsg = 0;
    double m_cellSize = 50.0;
    QPushButton *m_removeRuns = nullptr;
    QPushButton *m_audit = nullptr;
    QPushButton *m_cancel = nullptr;
    QProgressBar *m_progress = nullptr;
    QLabel *m_status = nullptr;
    QTabWidget *m_tabs = nullptr;
    QTableWidget *m_table = nullptr;
    QComboBox *m_mapPolicy = nullptr;
    std::shared_ptr<const PolicyAudit> m_mapAudit;
    QCustomPlot *m_lorenz = nullptr;
    QCustomPlot *m_drift = nullptr;
    QCustomPlot *m_tradeOffPlot = nullptr;
    QComboBox *m_tradeOffPsi = nullptr;
    QCheckBox *m_randomised = nullptr;
    QDoubleSpinBox *m_target = nullptr;
    RandomisedPlanConfig m_randomisedConfig;
    std::vector<TradeOffPoint> m_points, m_tradeOff;
    StudioTask<AuditOutcome> *m_task = nullptr;
    bool m_showDialogs = false;
};

} // namespace patrol::studio
