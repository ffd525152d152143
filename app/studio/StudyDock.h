#pragma once

#include "StudioTask.h"
#include "eval/PatrolCountStudy.h"
#include "plan/RandomisedPlanner.h"

#include <QDockWidget>
#include <QStringList>

#include <memory>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QCPGraph;
class QCustomPlot;
class QLabel;
class QProgressBar;
class QPushButton;
class QSpinBox;

namespace patrol {
class PatrolGraph;
class CellTable;
class Feedback;
}

namespace patrol::studio {

// "How many patrols does this zone need?": the greedy baseline for N = min..max patrols on the
// grid shown (PatrolCountStudy, on a worker thread), plotted as coverage W3…W20 against N with the
// knee of each curve marked (the point farthest above the chord, Kneedle). The project's trained
// runs on this grid (same cells.jsonl, with a checkpoint) are studied beside it, each at the N it
// was trained for (StudyMethod::trained): one curve per run, markers at its evaluable N. With
// "Randomised planner" checked, the randomised planner's drawn shifts at each N are one more curve.
class StudyDock : public QDockWidget
{
    Q_OBJECT
public:
    explicit StudyDock(QWidget *parent = nullptr);
    ~StudyDock() override;

    // graph: the session's graph of these cells, shared rather than rebuilt per job; null: the
    // dock builds one itself (a dock used on its own, as in tests).
    void setCells(std::shared_ptr<const CellTable> cells, std::shared_ptr<const PatrolGraph> graph = nullptr);
    // The project's run folders; those trained on the current grid join the next study.
    void setTrainedRuns(const QStringList &runDirs) { m_trainedRuns = runDirs; }
    const QStringList &trainedRuns() const { return m_trainedRuns; }
    // The randomised planner's settings (pool and time cap; the target comes from the spin box).
    void setRandomisedConfig(const RandomisedPlanConfig &config) { m_randomisedConfig = config; }
    // The study's method of the randomised planner at `config` (its target): at each N it plans
    // and draws the study's episodes. A start it cannot mix leaves the curve out and says why in `skipped`.
    static StudyMethod randomisedMethod(const RandomisedPlanConfig &config, QStringList *skipped);
    PatrolCountStudyConfig config() const; // from the controls
    bool isRunning() const { return m_task->isRunning(); }
    bool runStudy();
    void cancel();
    // The last finished study (empty before one).
    const PatrolCountStudyResult &result() const { return m_result; }

    QSpinBox *minBox() const { return m_min; }
    QSpinBox *maxBox() const { return m_max; }
    QComboBox *startBox() const { return m_start; }
    QSpinBox *episodesBox() const { return m_episodes; }
    QCheckBox *randomisedCheckBox() const { return m_randomised; }
    QDoubleSpinBox *targetSpin() const { return m_target; }
    QCustomPlot *plot() const { return m_plot; }
    QLabel *kneeLabel() const { return m_knee; }
    // The plotted W_ψ (psi 0..3 for W3..W20) of the result's curve `curve` (0: greedy), and the
    // marker of its knee; null when there is no such curve.
    QCPGraph *curveGraph(int curve, int psi) const;
    QCPGraph *kneeGraph(int curve, int psi) const;

Q_SIGNALS:
    void studyFinished();
    void studyFailed(const QString &message);
    void studyCanceled();

private:
    struct Outcome
    {
        PatrolCountStudyResult result;
        QStringList skipped; // trained runs left out, and why
    };
    void showResult();
    void updateEnabled();

    std::shared_ptr<const CellTable> m_cells;
    std::shared_ptr<const PatrolGraph> m_graph;
    QStringList m_trainedRuns;
    QStringList m_skipped;
    std::vector<std::array<QCPGraph *, 4>> m_curveGraphs, m_kneeGraphs; // [curve][ψ]; 0 = greedy
    PatrolCountStudyResult m_result;
    StudioTask<Outcome> *m_task = nullptr;
    QSpinBox *m_min = nullptr;
    QSpinBox *m_max = nullptr;
    QComboBox *m_start = nullptr;
    QSpinBox *m_episodes = nullptr;
    QCheckBox *m_randomised = nullptr;
    QDoubleSpinBox *m_target = nullptr;
    RandomisedPlanConfig m_randomisedConfig;
    QPushButton *m_run = nullptr;
    QPushButton *m_cancel = nullptr;
    QProgressBar *m_progress = nullptr;
    QCustomPlot *m_plot = nullptr;
    QLabel *m_knee = nullptr;
};

} // namespace patrol::studio
