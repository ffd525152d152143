#pragma once

#include "MapViewport.h"
#include "ReplayOverlay.h"
#include "env/ScenarioConfig.h"
#include "grid/GridBuildResult.h"

#include <QDockWidget>
#include "StudioTask.h"
#include <QPointer>
#include <QTime>

#include <array>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

class QCheckBox;
class QComboBox;
class QPainter;
class QLabel;
class QListWidget;
class QPushButton;
class QSlider;
class QSpinBox;
class QDateEdit;
class QTimeEdit;
class QTimer;
class QToolButton;

namespace patrol {
struct EvaluationResult;
struct PlanReport;
struct RandomisedPlanReport;
class PatrolGraph;
class EpisodeReplay;
class Feedback;
class MapRenderer;
class MapView;
class ReplayTool;
class StreetPath;
}

namespace patrol::studio {

class ObservationBoxWidget;

// Which episode the Replay dock shows.
struct ReplaySource
{
    QString runDir;       // a trained run folder of the project; empty = the greedy baseline
    int episode = 0;      // k: the episode that patrol evaluate --seed S would record as number k
    uint64_t seed = 1;    // S (episode k's generator is seeded from (S, k), EpisodeSeed.h)
    StartMode start = StartMode::Random;
    int agents = 5;       // N of the greedy (a trained run has its own N and L)
    bool bestCheckpoint = false; // a trained run's best.pt (best periodic evaluation) instead of checkpoint.pt
    int plan = -1;        // ≥ 0: that plan of the last evaluation's planner (setPlans); runDir, seed, start and N are the plan's
    bool randomised = false; // the randomised planner's drawn episode `episode` (setRandomised)
    bool isPlan() const { return plan >= 0; }
};

// The route replay: one recorded episode of the greedy baseline or of a trained run,
// replayed over the heat map with play / pause / step / speed / a timeline slider and the clock
// time in the shift; distinct patrol colours, fading trails, cells dimmed as σ/vis falls, the Top_ψ
// cells outlined with a visited counter. Selecting a patrol (list or click on its marker) shows its
// observation window, action mask and the last reward broken into its terms. Exports the frame
// (PNG, SVG), the whole episode as PNG frames and the routes (GeoJSON, GPX, GeoPackage).
//
// Episodes are computed on a worker thread; episodeShown() says when one is on screen.
class ReplayDock : public QDockWidget
{
    Q_OBJECT
public:
    explicit ReplayDock(QWidget *parent = nullptr);
    ~ReplayDock() override;

    // The map to draw on (its renderer and viewport are also used for frame exports).
    void setMapView(MapView *view);
    // The grid shown (cells, cell size and CRS); null or an empty grid disables the dock.
    // graph: the session's graph of the result's cells, shared by the episodes; null: each
    // episode builds its own (the dock used on its own).
    void setResult(std::shared_ptr<const GridBuildResult> result, std::shared_ptr<const PatrolGraph> graph = nullptr);
    // The project's trained runs (folders), offered as sources besides the greedy.
    void setRuns(const QStringList &runDirs);
    // The planner's walks of the last evaluation (EvaluationDock::plansReady), one source per
    // plan: "Planner: ψ 10 %, post-step, best start".
    void setPlans(const std::vector<patrol::PlanReport> &plans);
    // The randomised planner's drawn episodes of the last evaluation (EvaluationDock::randomisedReady),
    // one source "Randomised planner (95 %)" whose episodes are 0..S−1; null removes it.
    void setRandomised(std::shared_ptr<const patrol::RandomisedPlanReport> report);
    bool hasRandomised() const { return m_randomised != nullptr; }
    bool hasPlan() const { return !m_plans.empty(); }
    int planCount() const { return static_cast<int>(m_plans.size()); }
    void setShowDialogs(bool show) { m_showDialogs = show; }

    ReplaySource source() const; // from the controls
    std::shared_ptr<const EpisodeReplay> replay() const { return m_replay; }
    int step() const { return m_step; }
    int selectedPatrol() const { return m_selected; }
    bool isPlaying() const;
    bool isLoading() const { return m_computeTask->isRunning(); }
    double speed() const; // steps per second
    ReplayTool *tool() const { return m_tool; }

    // "t = 12 · 2 h 00 min into the shift (10:00)"
    QString clockText(int t) const;
    // "Top 5 %: 7 / 15 visited"
    QString topText() const;
    QTime shiftStart() const;

    // Exports (atomic writes); false with lastError() on failure.
    bool exportFrame(const QString &path);          // .png or .svg, the current view and frame
    // frame_000.png … frame_050.png, written on a worker thread (the map layers are rendered once,
    // each frame adds the replay and the legend): false when it cannot start; framesExported or
    // exportFailed follow (cancelExport() stops it).
    bool exportFrames(const QString &folder);
    bool isExporting() const { return m_frameTask->isRunning(); }
    void cancelExport();
    bool exportRoutes(const QString &path);         // .geojson, .gpx or .gpkg
    QString lastError() const { return m_lastError; }

    // Widgets, for tests and the teaching walkthrough.
    QComboBox *sourceCombo() const { return m_sourceCombo; }
    QCheckBox *bestCheckBox() const { return m_best; }
    // Route exports along the streets (StreetPath) instead of straight between cell centres.
    QCheckBox *followStreetsBox() const { return m_followStreets; }
    QSpinBox *seedSpin() const { return m_seed; }
    QSpinBox *episodeSpin() const { return m_episode; }
    QComboBox *startCombo() const { return m_start; }
    QSpinBox *agentsSpin() const { return m_agents; }
    QPushButton *showButton() const { return m_show; }
    QToolButton *backButton() const { return m_back; }
    QToolButton *playButton() const { return m_play; }
    QToolButton *forwardButton() const { return m_forward; }
    QComboBox *speedCombo() const { return m_speed; }
    QSlider *slider() const { return m_slider; }
    QLabel *clockLabel() const { return m_clock; }
    QComboBox *psiCombo() const { return m_psi; }
    QLabel *topLabel() const { return m_top; }
    QSpinBox *trailSpin() const { return m_trail; }
    QListWidget *patrolList() const { return m_patrols; }
    ObservationBoxWidget *observationBox() const { return m_box; }
    QLabel *directionLabel(int direction) const { return m_directions[static_cast<size_t>(direction)]; }
    // Reward terms: 0 ratio, 1 exploration bonus, 2 low-interest penalty, 3 R', 4 Σ R', 5 R.
    QLabel *rewardLabel(int term) const { return m_rewards[static_cast<size_t>(term)]; }
    QLabel *statusLabel() const { return m_status; }

    static QString formatReward(double value);

public Q_SLOTS:
    // Computes and shows an episode (off the GUI thread); the controls follow the source.
    void showEpisode(const patrol::studio::ReplaySource &source);
    void showEpisode(); // from the controls
    // Shows a replay computed elsewhere, at t = 0.
    void showReplay(std::shared_ptr<const patrol::EpisodeReplay> replay);
    void setStep(int t);
    void stepForward();
    void stepBack();
    void play();
    void pause();
    void selectPatrol(int patrol); // -1: none
    void setPsi(int psi);           // 3, 5, 10 or 20
    void setSpeed(double stepsPerSecond);

Q_SIGNALS:
    void episodeShown();
    void episodeFailed(const QString &message);
    void stepChanged(int t);
    void patrolSelected(int patrol);
    void playingChanged(bool playing);
    void framesExported(const QString &folder, int count);
    void exportFailed(const QString &message);

private:
    // Writes frame_000.png… (on a worker thread): the frames written; throws PatrolError.
    static int writeFrames(std::shared_ptr<const MapRenderer> renderer, ReplayOverlay overlay, MapViewport viewport, QString folder,
                           QStringList captions, Feedback *feedback);
    void onFramesFailed(const QString &message);
    QStringList runDirs() const; // the trained runs among the sources
    void updateEpisodeRange();
    // The episode of `source` (on a worker thread); throws PatrolError.
    static std::shared_ptr<const EpisodeReplay> compute(std::shared_ptr<const GridBuildResult> result, std::shared_ptr<const PatrolGraph> graph,
                                                        const ReplaySource &source);
    void onComputed(std::shared_ptr<const EpisodeReplay> replay, const QString &error);
    void refresh();          // labels, list, selected-patrol panel, overlay
    void refreshPatrolPanel();
    void updateOverlay();
    void activateTool();
    void updateEnabled();
    // Start mode and N of the selected trained run.
    void followRunSettings();
    void exportFrameDialog();
    void exportFramesDialog();
    void exportRoutesDialog();
    bool fail(const QString &message);
    bool renderFrame(const QString &path, const QString &format);
    void paintFrame(QPainter &painter, const MapViewport &viewport) const;

    std::shared_ptr<const GridBuildResult> m_result;
    std::shared_ptr<const PatrolGraph> m_graph;
    std::vector<std::pair<QString, std::shared_ptr<const EvaluationResult>>> m_plans; // label, walks
    std::shared_ptr<const RandomisedPlanReport> m_randomised;
    std::shared_ptr<const EpisodeReplay> m_replay;
    QPointer<MapView> m_view;
    ReplayTool *m_tool = nullptr;
    StudioTask<std::shared_ptr<const EpisodeReplay>> *m_computeTask = nullptr;
    StudioTask<int> *m_frameTask = nullptr;
    QString m_exportFolder;
    std::optional<ReplaySource> m_pendingSource;
    int m_step = 0;
    int m_selected = -1;
    bool m_showDialogs = false;
    QString m_lastError;

    QComboBox *m_sourceCombo = nullptr;
    QCheckBox *m_best = nullptr;
    QCheckBox *m_followStreets = nullptr;
    std::unique_ptr<StreetPath> m_streetPath; // of m_result's streets, made on the first export along them
    QSpinBox *m_seed = nullptr;
    QSpinBox *m_episode = nullptr;
    QComboBox *m_start = nullptr;
    QSpinBox *m_agents = nullptr;
    QPushButton *m_show = nullptr;
    QToolButton *m_back = nullptr;
    QToolButton *m_play = nullptr;
    QToolButton *m_forward = nullptr;
    QComboBox *m_speed = nullptr;
    QSlider *m_slider = nullptr;
    QLabel *m_clock = nullptr;
    QTimeEdit *m_shiftStart = nullptr;
    QDateEdit *m_shiftDate = nullptr;
    QComboBox *m_psi = nullptr;
    QLabel *m_top = nullptr;
    QSpinBox *m_trail = nullptr;
    QListWidget *m_patrols = nullptr;
    ObservationBoxWidget *m_box = nullptr;
    QLabel *m_patrolTitle = nullptr;
    std::array<QLabel *, 9> m_directions{};
    std::array<QLabel *, 6> m_rewards{};
    QLabel *m_penaltyName = nullptr;
    QLabel *m_status = nullptr;
    QList<QPushButton *> m_exportButtons;
    QTimer *m_timer = nullptr;
};

} // namespace patrol::studio
