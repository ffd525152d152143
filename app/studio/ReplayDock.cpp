#include "ReplayDock.h"

#include "DateDisplay.h"
#include "FileDialogFolder.h"
#include "PatrolPalette.h"

#include "Feedback.h"
#include "FlowLayout.h"
#include "MapView.h"
#include "ObservationBoxWidget.h"
#include "PatrolError.h"
#include "SafeWrite.h"
#include "ReplayOverlay.h"
#include "ReplayTool.h"
#include "env/EvaluationRunner.h"
#include "env/PatrolGraph.h"
#include "eval/EpisodeReplay.h"
#include "eval/RouteExport.h"
#include "eval/StreetPath.h"
#include "eval/PolicyChoice.h"
#include "plan/PatrolPlanner.h"
#include "plan/RandomisedPlanner.h"
#include "BoundTableModel.h"
#include "ComparisonTableModel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QListWidget>
#include <QMessageBox>
#include <QPainter>
#include <QPushButton>
#include <QSaveFile>
#include <QScrollArea>
#include <QSlider>
#include <QSpinBox>
#include <QSvgGenerator>
#include <QDateEdit>
#include <QTimeEdit>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>

#include <cmath>

namespace patrol::studio {

namespace {

QIcon colourIcon(const QColor &colour)
{
    QPixmap pixmap(14, 14);
    pixmap.fill(Qt::transparent);
    QPainter p(&pixmap);
    p.setRenderHint(QPainter::Antialiasing);
    p.setPen(QPen(Qt::white, 1.5));
    p.setBrush(colour);
    p.drawEllipse(QRectF(1, 1, 12, 12));
    return QIcon(pixmap);
}

// The scenario a trained run was trained with (RUN_DIR/config.json, written by the trainer).
ScenarioConfig runScenario(const QString &runDir)
{
    const QString path = runDir + QStringLiteral("/config.json");
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        throw PatrolError(QStringLiteral("%1: cannot read the run's settings (%2)").arg(path, f.errorString()));
    const QJsonObject o = QJsonDocument::fromJson(f.readAll()).object();
    if (!o.value(QStringLiteral("scenario")).isObject())
        throw PatrolError(QStringLiteral("%1: field \"scenario\" is missing").arg(path));
    return ScenarioConfig::fromJson(o.value(QStringLiteral("scenario")).toObject());
}

} // namespace

ReplayDock::ReplayDock(QWidget *parent)
    : QDockWidget(tr("Replay"), parent)
{
    setObjectName(QStringLiteral("ReplayDock"));
    auto *body = new QWidget(this);
    auto *layout = new QVBoxLayout(body);

    // Source.
    auto *sourceBox = new QGroupBox(tr("Episode"), body);
    auto *grid = new QGridLayout(sourceBox);
    const auto label = [sourceBox](const QString &text, QWidget *buddy) {
        auto *l = new QLabel(text, sourceBox);
        l->setBuddy(buddy);
        return l;
    };
    m_sourceCombo = new QComboBox(sourceBox);
    m_sourceCombo->setObjectName(QStringLiteral("replaySource"));
    m_sourceCombo->addItem(tr("Greedy baseline"), QString());
    m_sourceCombo->setToolTip(tr("Replay the greedy baseline or a trained run of the project"));
    grid->addWidget(label(tr("&Policy:"), m_sourceCombo), 0, 0);
    grid->addWidget(m_sourceCombo, 0, 1, 1, 3);
    m_start = new QComboBox(sourceBox);
    m_start->addItem(tr("random"), QStringLiteral("random"));
    m_start->addItem(tr("best"), QStringLiteral("best"));
    m_start->setToolTip(tr("Start positions: random zone cells, or the N highest-σ cells"));
    grid->addWidget(label(tr("&Start:"), m_start), 1, 0);
    grid->addWidget(m_start, 1, 1);
    m_agents = new QSpinBox(sourceBox);
    m_agents->setRange(1, PatrolGraph::kBestStartCount);
    m_agents->setValue(5);
    m_agents->setToolTip(tr("Number of patrols N of the greedy (a trained run has its own)"));
    grid->addWidget(label(tr("&N:"), m_agents), 1, 2);
    grid->addWidget(m_agents, 1, 3);
    m_seed = new QSpinBox(sourceBox);
    m_seed->setRange(0, 1000000000);
    m_seed->setValue(1);
    m_seed->setToolTip(tr("Seed S of the evaluation (as patrol evaluate --seed)"));
    // Seed and episode on rows of their own: beside each other and the start they made the box
    // wider than a laptop's dock.
    grid->addWidget(label(tr("S&eed:"), m_seed), 2, 0);
    grid->addWidget(m_seed, 2, 1, 1, 3);
    m_episode = new QSpinBox(sourceBox);
    m_episode->setRange(0, 99999);
    m_episode->setToolTip(tr("Episode k of that evaluation (episode k draws from seed S + k)"));
    grid->addWidget(label(tr("E&pisode:"), m_episode), 3, 0);
    grid->addWidget(m_episode, 3, 1, 1, 3);
    m_best = new QCheckBox(tr("Best evaluation (best.pt)"), sourceBox);
    m_best->setObjectName(QStringLiteral("replayBestCheckpoint"));
    m_best->setToolTip(tr("Replay the run's checkpoint of its best periodic evaluation during training "
                          "instead of its latest checkpoint"));
    grid->addWidget(m_best, 4, 1, 1, 3);
    m_show = new QPushButton(tr("Sho&w episode"), sourceBox);
    m_show->setObjectName(QStringLiteral("replayShow"));
    grid->addWidget(m_show, 5, 0, 1, 4);
    grid->setColumnStretch(1, 1);
    grid->setColumnStretch(3, 1);
    layout->addWidget(sourceBox);

    // Transport and timeline.
    auto *transport = new QHBoxLayout;
    m_back = new QToolButton(body);
    m_back->setObjectName(QStringLiteral("replayBack"));
    m_back->setText(QStringLiteral("◀"));
    m_back->setToolTip(tr("Step back"));
    m_back->setAutoRepeat(true);
    m_play = new QToolButton(body);
    m_play->setObjectName(QStringLiteral("replayPlay"));
    m_play->setText(tr("Play"));
    m_play->setCheckable(true);
    m_play->setToolTip(tr("Play or pause the episode"));
    m_forward = new QToolButton(body);
    m_forward->setObjectName(QStringLiteral("replayForward"));
    m_forward->setText(QStringLiteral("▶"));
    m_forward->setToolTip(tr("Step forward"));
    m_forward->setAutoRepeat(true);
    m_speed = new QComboBox(body);
    m_speed->setObjectName(QStringLiteral("replaySpeed"));
    for (double s : {0.5, 1.0, 2.0, 4.0, 8.0, 16.0})
        m_speed->addItem(tr("%1 steps/s").arg(s), s);
    m_speed->setCurrentIndex(2);
    m_speed->setToolTip(tr("Playback speed"));
    transport->addWidget(m_back);
    transport->addWidget(m_play);
    transport->addWidget(m_forward);
    transport->addWidget(m_speed);
    transport->addStretch();
    layout->addLayout(transport);
    m_slider = new QSlider(Qt::Horizontal, body);
    m_slider->setObjectName(QStringLiteral("replaySlider"));
    m_slider->setRange(0, 50);
    m_slider->setPageStep(6);
    m_slider->setTickPosition(QSlider::TicksBelow);
    m_slider->setTickInterval(6); // one hour
    m_slider->setToolTip(tr("Timeline: one step is 10 minutes of the shift"));
    layout->addWidget(m_slider);
    auto *clockRow = new QHBoxLayout;
    m_clock = new QLabel(body);
    m_clock->setObjectName(QStringLiteral("replayClock"));
    QFont clockFont = m_clock->font();
    clockFont.setBold(true);
    m_clock->setFont(clockFont);
    m_shiftStart = new QTimeEdit(QTime(8, 0), body);
    m_shiftStart->setDisplayFormat(QStringLiteral("HH:mm"));
    m_shiftStart->setToolTip(tr("Clock time at which the shift starts"));
    m_shiftDate = new QDateEdit(QDate::currentDate(), body);
    m_shiftDate->setObjectName(QStringLiteral("replayShiftDate"));
    m_shiftDate->setCalendarPopup(true);
    m_shiftDate->setDisplayFormat(dateDisplayFormat());
    m_shiftDate->setToolTip(tr("Date of the shift, for the times in the exported routes (local time of this computer)"));
    m_shiftStart->setObjectName(QStringLiteral("replayShiftStart"));
    // The clock on a line of its own, the shift's start under it: side by side they were wider
    // than the dock.
    m_clock->setWordWrap(true);
    layout->addWidget(m_clock);
    clockRow->addWidget(new QLabel(tr("shift starts"), body));
    clockRow->addWidget(m_shiftDate);
    clockRow->addWidget(m_shiftStart);
    clockRow->addStretch();
    layout->addLayout(clockRow);

    // Map options and the Top_ψ counter.
    auto *options = new FlowLayout;
    m_psi = new QComboBox(body);
    m_psi->setObjectName(QStringLiteral("replayPsi"));
    for (int psi : {3, 5, 10, 20})
        m_psi->addItem(tr("Top %1 %").arg(psi), psi);
    m_psi->setCurrentIndex(1);
    m_psi->setToolTip(tr("The ψ % cells of highest σ, outlined on the map (solid once visited)"));
    m_top = new QLabel(body);
    m_top->setObjectName(QStringLiteral("replayTop"));
    m_trail = new QSpinBox(body);
    m_trail->setRange(0, 50);
    m_trail->setValue(8);
    m_trail->setSuffix(tr(" steps"));
    m_trail->setToolTip(tr("Length of the fading trails"));
    options->addWidget(m_psi);
    options->addWidget(m_top);
    auto *trailRow = new QHBoxLayout;
    trailRow->addWidget(new QLabel(tr("Trail:"), body));
    trailRow->addWidget(m_trail);
    options->addLayout(trailRow);
    layout->addLayout(options);

    // Patrols and the selected patrol's panel.
    m_patrols = new QListWidget(body);
    m_patrols->setObjectName(QStringLiteral("replayPatrols"));
    m_patrols->setMaximumHeight(100);
    m_patrols->setToolTip(tr("Select a patrol (or click its marker on the map) to see what it observes"));
    layout->addWidget(m_patrols);
    m_patrolTitle = new QLabel(body);
    m_patrolTitle->setWordWrap(true);
    layout->addWidget(m_patrolTitle);
    m_box = new ObservationBoxWidget(body);
    m_box->setMinimumHeight(200);
    m_box->setMaximumHeight(250);
    layout->addWidget(m_box, 1);
    auto *side = new FlowLayout; // the reward box goes under the mask where the dock is narrow
    auto *maskBox = new QGroupBox(tr("Action mask"), body);
    auto *maskGrid = new QGridLayout(maskBox);
    maskGrid->setSpacing(2);
    const QString names[9] = {tr("NW"), tr("N"), tr("NE"), tr("W"), tr("stay"), tr("E"), tr("SW"), tr("S"), tr("SE")};
    for (int d = 0; d < 9; ++d) {
        auto *label = new QLabel(names[d], maskBox);
        label->setObjectName(QStringLiteral("replayDirection%1").arg(d));
        label->setAlignment(Qt::AlignCenter);
        label->setMinimumSize(34, 24);
        label->setFrameShape(QFrame::StyledPanel);
        maskGrid->addWidget(label, d / 3, d % 3);
        m_directions[static_cast<size_t>(d)] = label;
    }
    side->addWidget(maskBox);
    auto *rewardBox = new QGroupBox(tr("Last reward"), body);
    auto *rewardForm = new QFormLayout(rewardBox);
    const QString terms[6] = {tr("Ratio (σ/vis)/η:"), tr("Exploration bonus:"), tr("Low-interest penalty:"), tr("Own reward R′:"),
                              tr("Cooperative sum ΣR′:"), tr("Reward R = R′ + ΣR′:")};
    for (int k = 0; k < 6; ++k) {
        auto *value = new QLabel(rewardBox);
        value->setObjectName(QStringLiteral("replayReward%1").arg(k));
        value->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
        auto *name = new QLabel(terms[k], rewardBox);
        if (k == 2)
            m_penaltyName = name;
        if (k == 5) {
            QFont bold = value->font();
            bold.setBold(true);
            value->setFont(bold);
        }
        rewardForm->addRow(name, value);
        m_rewards[static_cast<size_t>(k)] = value;
    }
    side->addWidget(rewardBox);
    layout->addLayout(side);

    // Exports.
    auto *exports = new FlowLayout;
    exports->addWidget(new QLabel(tr("Export:"), body));
    const std::pair<QString, void (ReplayDock::*)()> buttons[] = {
        {tr("Frame…"), &ReplayDock::exportFrameDialog},
        {tr("Frames…"), &ReplayDock::exportFramesDialog},
        {tr("Routes…"), &ReplayDock::exportRoutesDialog},
    };
    for (const auto &[label, slot] : buttons) {
        auto *button = new QPushButton(label, body);
        connect(button, &QPushButton::clicked, this, slot);
        m_exportButtons << button;
        exports->addWidget(button);
    }
    m_exportButtons[0]->setToolTip(tr("The current frame as PNG or SVG"));
    m_exportButtons[1]->setToolTip(tr("The whole episode as PNG frames (frame_000.png …) in a folder"));
    m_exportButtons[2]->setToolTip(tr("The routes as GeoJSON, GPX or GeoPackage lines in lon/lat, with per-step times"));
    m_followStreets = new QCheckBox(tr("along the streets"), body);
    m_followStreets->setObjectName(QStringLiteral("replayFollowStreets"));
    m_followStreets->setToolTip(tr("Exported route lines run along the street that joins each pair of cells, not straight from cell centre to cell centre"));
    exports->addWidget(m_followStreets);
    layout->addLayout(exports);
    m_status = new QLabel(body);
    m_status->setWordWrap(true);
    layout->addWidget(m_status);

    auto *scroll = new QScrollArea(this);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setWidget(body);
    setWidget(scroll);

    m_timer = new QTimer(this);
    connect(m_timer, &QTimer::timeout, this, [this] {
        if (!m_replay || m_step >= m_replay->frameCount() - 1)
            pause();
        else
            stepForward();
    });
    connect(m_show, &QPushButton::clicked, this, qOverload<>(&ReplayDock::showEpisode));
    connect(m_back, &QToolButton::clicked, this, &ReplayDock::stepBack);
    connect(m_forward, &QToolButton::clicked, this, &ReplayDock::stepForward);
    connect(m_play, &QToolButton::toggled, this, [this](bool on) { on ? play() : pause(); });
    connect(m_slider, &QSlider::valueChanged, this, &ReplayDock::setStep);
    connect(m_speed, &QComboBox::currentIndexChanged, this, [this] { setSpeed(speed()); });
    connect(m_psi, &QComboBox::currentIndexChanged, this, [this] { setPsi(m_psi->currentData().toInt()); });
    connect(m_trail, &QSpinBox::valueChanged, this, &ReplayDock::updateOverlay);
    connect(m_shiftStart, &QTimeEdit::timeChanged, this, &ReplayDock::refresh);
    connect(m_patrols, &QListWidget::currentRowChanged, this, &ReplayDock::selectPatrol);
    connect(m_sourceCombo, &QComboBox::currentIndexChanged, this, &ReplayDock::followRunSettings);
    connect(m_sourceCombo, &QComboBox::currentIndexChanged, this, &ReplayDock::updateEnabled);
    m_computeTask = new StudioTask<std::shared_ptr<const EpisodeReplay>>(this);
    connect(m_computeTask, &StudioTaskBase::failed, this, [this](const QString &message) { onComputed(nullptr, message); });
    m_frameTask = new StudioTask<int>(this);
    connect(m_frameTask, &StudioTaskBase::progressChanged, this, [this](double p) {
        m_status->setText(tr("Writing frames… %1 %").arg(static_cast<int>(p)));
    });
    connect(m_frameTask, &StudioTaskBase::failed, this, &ReplayDock::onFramesFailed);
    connect(m_frameTask, &StudioTaskBase::canceled, this, [this] { onFramesFailed(tr("frames export %1: canceled").arg(m_exportFolder)); });
    refresh();
    updateEnabled();
}

ReplayDock::~ReplayDock()
{
    m_computeTask->cancelAndWait();
    m_frameTask->cancelAndWait();
    if (m_view && m_view->tool() == m_tool)
        m_view->setTool(nullptr);
}

void ReplayDock::setMapView(MapView *view)
{
    if (m_view == view)
        return;
    if (m_view && m_tool && m_view->tool() == m_tool)
        m_view->setTool(nullptr);
    delete m_tool;
    m_tool = nullptr;
    m_view = view;
    if (view) {
        m_tool = new ReplayTool(view);
        connect(m_tool, &ReplayTool::patrolClicked, this, &ReplayDock::selectPatrol);
        updateOverlay();
    }
}

void ReplayDock::setResult(std::shared_ptr<const GridBuildResult> result, std::shared_ptr<const PatrolGraph> graph)
{
    if (result && result->cells.size() == 0)
        result = nullptr;
    if (result != m_result) {
        pause();
        m_pendingSource.reset();
        m_streetPath.reset();
        // A replay belongs to its grid.
        if (m_replay && m_view && m_view->tool() == m_tool)
            m_view->setTool(nullptr);
        m_replay.reset();
        m_selected = -1;
        m_step = 0;
    }
    m_result = std::move(result);
    m_graph = m_result ? std::move(graph) : nullptr;
    if (m_result) {
        const int zone = m_result->cells.zoneNodeCount();
        m_agents->setMaximum(std::max(1, std::min(PatrolGraph::kBestStartCount, zone)));
    }
    refresh();
    updateEnabled();
}

namespace {
// The source combo's data of the planner's plan k: ":planner:k" (a run folder is never called so).
const QString kPlannerPrefix = QStringLiteral(":planner:");
QString plannerSource(int plan)
{
    return kPlannerPrefix + QString::number(plan);
}
// The source combo's data of the randomised planner's drawn episodes.
const QString kRandomisedSource = QStringLiteral(":randomised");
} // namespace

void ReplayDock::setRandomised(std::shared_ptr<const RandomisedPlanReport> report)
{
    m_randomised = std::move(report);
    setRuns(runDirs());
}

void ReplayDock::updateEpisodeRange()
{
    // The randomised planner drew S episodes: 0..S−1.
    const bool randomised = m_sourceCombo->currentData().toString() == kRandomisedSource && m_randomised;
    m_episode->setMaximum(randomised ? std::max(0, static_cast<int>(m_randomised->evaluation.runs.size()) - 1) : 99999);
}

QStringList ReplayDock::runDirs() const
{
    QStringList runs;
    for (int i = 0; i < m_sourceCombo->count(); ++i) {
        const QString data = m_sourceCombo->itemData(i).toString();
        if (!data.isEmpty() && !data.startsWith(kPlannerPrefix) && data != kRandomisedSource)
            runs.append(data);
    }
    return runs;
}

void ReplayDock::setPlans(const std::vector<PlanReport> &plans)
{
    m_plans.clear();
    for (const PlanReport &report : plans) {
        const QString label = tr("Planner: ψ %1 %, %2, %3 start")
                                  .arg(report.request.plan.psi)
                                  .arg(BoundTableModel::conventionText(planConventionName(report.request.plan.convention)),
                                       ComparisonTableModel::startText(startModeName(report.request.scenario.start)));
        m_plans.emplace_back(label, std::make_shared<const EvaluationResult>(report.evaluation));
    }
    setRuns(runDirs());
}

void ReplayDock::setRuns(const QStringList &runDirs)
{
    const QString current = m_sourceCombo->currentData().toString();
    const QSignalBlocker block(m_sourceCombo);
    while (m_sourceCombo->count() > 1)
        m_sourceCombo->removeItem(1);
    for (size_t k = 0; k < m_plans.size(); ++k)
        m_sourceCombo->addItem(m_plans[k].first, plannerSource(static_cast<int>(k)));
    if (m_randomised)
        m_sourceCombo->addItem(tr("Randomised planner (%1 %)").arg(std::lround(100.0 * m_randomised->request.config.target)), kRandomisedSource);
    for (const QString &dir : runDirs)
        m_sourceCombo->addItem(tr("Trained: %1").arg(QFileInfo(dir).fileName()), dir);
    const int index = m_sourceCombo->findData(current);
    m_sourceCombo->setCurrentIndex(index >= 0 ? index : 0);
    updateEpisodeRange();
    updateEnabled();
}

ReplaySource ReplayDock::source() const
{
    ReplaySource s;
    s.runDir = m_sourceCombo->currentData().toString();
    if (s.runDir.startsWith(kPlannerPrefix)) {
        s.plan = QStringView(s.runDir).mid(kPlannerPrefix.size()).toInt();
        s.runDir.clear();
    } else if (s.runDir == kRandomisedSource) {
        s.randomised = true;
        s.runDir.clear();
    }
    s.bestCheckpoint = !s.runDir.isEmpty() && m_best->isChecked();
    s.episode = m_episode->value();
    s.seed = static_cast<uint64_t>(m_seed->value());
    s.start = startModeFromName(m_start->currentData().toString());
    s.agents = m_agents->value();
    return s;
}

bool ReplayDock::isPlaying() const
{
    return m_timer->isActive();
}

double ReplayDock::speed() const
{
    return m_speed->currentData().toDouble();
}

QTime ReplayDock::shiftStart() const
{
    return m_shiftStart->time();
}

QString ReplayDock::clockText(int t) const
{
    const int minutes = EpisodeReplay::minutesIntoShift(t);
    const QTime clock = shiftStart().addSecs(60 * minutes);
    return tr("t = %1 · %2 h %3 min into the shift (%4)")
        .arg(t)
        .arg(minutes / 60)
        .arg(minutes % 60, 2, 10, QLatin1Char('0'))
        .arg(clock.toString(QStringLiteral("HH:mm")));
}

QString ReplayDock::topText() const
{
    const int psi = m_psi->currentData().toInt();
    const int q = EpisodeReplay::psiIndex(psi);
    if (!m_replay || q < 0)
        return tr("Top %1 %: no episode").arg(psi);
    return tr("Top %1 %: %2 / %3 visited").arg(psi).arg(m_replay->frame(m_step).topVisited[static_cast<size_t>(q)]).arg(m_replay->topCells(q).size());
}

QString ReplayDock::formatReward(double value)
{
    // Enough decimals for the spec's numbers (53.75, −12.1, 0.4), no trailing zeros.
    QString text = QString::number(value, 'f', 4);
    while (text.contains(QLatin1Char('.')) && (text.endsWith(QLatin1Char('0')) || text.endsWith(QLatin1Char('.'))))
        text.chop(1);
    if (text == QLatin1String("-0"))
        text = QStringLiteral("0");
    return text.replace(QLatin1Char('-'), QChar(0x2212));
}

void ReplayDock::followRunSettings()
{
    const QString runDir = m_sourceCombo->currentData().toString();
    updateEpisodeRange();
    if (runDir.isEmpty() || runDir.startsWith(kPlannerPrefix) || runDir == kRandomisedSource)
        return;
    try {
        // A trained run is replayed as it was trained unless the user changes it.
        const ScenarioConfig scenario = runScenario(runDir);
        m_start->setCurrentIndex(m_start->findData(startModeName(scenario.start)));
        m_agents->setValue(scenario.agents);
    } catch (const PatrolError &) {
        // An unreadable run says so when its episode is computed.
    }
}

void ReplayDock::showEpisode()
{
    showEpisode(source());
}

void ReplayDock::showEpisode(const ReplaySource &source)
{
    if (!m_result) {
        fail(tr("Replay: build a grid first"));
        Q_EMIT episodeFailed(m_lastError);
        return;
    }
    if (m_computeTask->isRunning()) {
        m_pendingSource = source; // shown once the running computation is done
        return;
    }
    // The controls follow the source (the walkthrough calls this directly).
    {
        const QSignalBlocker b1(m_sourceCombo), b2(m_seed), b3(m_episode), b4(m_start), b5(m_agents), b6(m_best);
        const QString key = source.randomised ? kRandomisedSource : source.isPlan() ? plannerSource(source.plan) : source.runDir;
        const int index = m_sourceCombo->findData(key);
        if (index < 0 && !source.runDir.isEmpty() && !source.isPlan() && !source.randomised)
            m_sourceCombo->addItem(tr("Trained: %1").arg(QFileInfo(source.runDir).fileName()), source.runDir);
        m_sourceCombo->setCurrentIndex(std::max(0, m_sourceCombo->findData(key)));
        updateEpisodeRange();
        m_seed->setValue(static_cast<int>(source.seed));
        m_episode->setValue(source.episode);
        m_start->setCurrentIndex(m_start->findData(startModeName(source.start)));
        m_agents->setValue(source.agents);
        m_best->setChecked(source.bestCheckpoint);
    }
    pause();
    if (source.isPlan() || source.randomised) {
        // The plan's walks (or the mix's drawn episodes) are already recorded: no policy to run.
        if (source.randomised ? !m_randomised : source.plan >= planCount()) {
            fail(source.randomised ? tr("Replay: no randomised plan yet: evaluate with the randomised planner first")
                                   : tr("Replay: no plan yet: evaluate with the planner first"));
            Q_EMIT episodeFailed(m_lastError);
            return;
        }
        const EvaluationResult &plan = source.randomised ? m_randomised->evaluation : *m_plans[static_cast<size_t>(source.plan)].second;
        if (source.episode < 0 || source.episode >= static_cast<int>(plan.runs.size())) {
            fail(tr("Replay: the plan has %n episode(s)", nullptr, static_cast<int>(plan.runs.size())));
            Q_EMIT episodeFailed(m_lastError);
            return;
        }
        try {
            const std::shared_ptr<const PatrolGraph> graph = m_graph ? m_graph : std::make_shared<const PatrolGraph>(m_result->cells);
            showReplay(std::make_shared<const EpisodeReplay>(graph, plan.scenario, plan.runs[static_cast<size_t>(source.episode)],
                                                             plan.routes, QStringLiteral("plan"), plan.policy));
        } catch (const PatrolError &e) {
            fail(tr("Replay failed: %1").arg(e.message()));
            updateEnabled();
            Q_EMIT episodeFailed(e.message());
        }
        return;
    }
    m_status->setText(tr("Computing the episode…"));
    const std::shared_ptr<const GridBuildResult> result = m_result;
    const std::shared_ptr<const PatrolGraph> graph = m_graph;
    m_computeTask->startJob([result, graph, source](Feedback *) { return compute(result, graph, source); },
                            [this](std::shared_ptr<const EpisodeReplay> replay) { onComputed(std::move(replay), QString()); });
    updateEnabled();
}

std::shared_ptr<const EpisodeReplay> ReplayDock::compute(std::shared_ptr<const GridBuildResult> result, std::shared_ptr<const PatrolGraph> graph,
                                                         const ReplaySource &source)
{
    {
        if (!graph)
            graph = std::make_shared<const PatrolGraph>(result->cells);
        ScenarioConfig scenario;
        PolicySpec spec = PolicySpec::greedy();
        if (source.runDir.isEmpty()) {
            scenario.agents = source.agents;
        } else {
            scenario = runScenario(source.runDir);
            spec = PolicySpec::trained(source.runDir, source.bestCheckpoint ? RunCheckpoint::Best : RunCheckpoint::Latest);
        }
        scenario.start = source.start;
        const PolicyChoice choice = PolicyChoice::resolve(spec, scenario, *graph);
        choice.scenario.validate(graph->zoneNodeCount());
        // Episode k of seed S alone: the episode patrol evaluate --seed S records as number k.
        EvaluationRequest request = choice.evaluationRequest(source.seed, 1);
        request.firstEpisode = source.episode;
        EvaluationResult evaluation = EvaluationRunner::run(*graph, request, *choice.policy);
        EpisodeRun run = evaluation.runs.front();
        return std::make_shared<const EpisodeReplay>(graph, evaluation.scenario, run, evaluation.routes, QStringLiteral("episode"), evaluation.policy);
    }
}

void ReplayDock::onComputed(std::shared_ptr<const EpisodeReplay> replay, const QString &error)
{
    if (m_pendingSource) {
        // Another episode was asked for meanwhile: that one is what the user wants to see.
        const ReplaySource next = *std::exchange(m_pendingSource, std::nullopt);
        showEpisode(next);
        return;
    }
    if (!error.isEmpty()) {
        fail(tr("Replay failed: %1").arg(error));
        updateEnabled();
        Q_EMIT episodeFailed(error);
        return;
    }
    showReplay(std::move(replay));
}

void ReplayDock::showReplay(std::shared_ptr<const EpisodeReplay> replay)
{
    pause();
    m_replay = std::move(replay);
    m_step = 0;
    m_selected = -1;
    {
        const QSignalBlocker block(m_patrols);
        m_patrols->clear();
        if (m_replay)
            for (int i = 0; i < m_replay->agents(); ++i)
                m_patrols->addItem(new QListWidgetItem(colourIcon(PatrolPalette::colour(i)), QString()));
    }
    {
        const QSignalBlocker block(m_slider);
        m_slider->setRange(0, m_replay ? m_replay->frameCount() - 1 : 50);
        m_slider->setValue(0);
    }
    if (m_replay) {
        const QString who = m_sourceCombo->currentIndex() > 0 ? m_sourceCombo->currentText() : tr("Greedy baseline");
        m_status->setText(tr("%1, %2 start, N = %3, L = %4, episode %5")
                              .arg(who, startModeName(m_replay->scenario().start))
                              .arg(m_replay->agents())
                              .arg(m_replay->scenario().lineOfSight)
                              .arg(m_replay->run().episode));
    }
    activateTool();
    refresh();
    updateEnabled();
    if (m_replay)
        Q_EMIT episodeShown();
}

void ReplayDock::setStep(int t)
{
    if (!m_replay)
        return;
    t = std::clamp(t, 0, m_replay->frameCount() - 1);
    if (t == m_step && m_slider->value() == t)
        return;
    m_step = t;
    {
        const QSignalBlocker block(m_slider);
        m_slider->setValue(t);
    }
    activateTool();
    refresh();
    Q_EMIT stepChanged(t);
}

void ReplayDock::stepForward()
{
    setStep(m_step + 1);
}

void ReplayDock::stepBack()
{
    setStep(m_step - 1);
}

void ReplayDock::play()
{
    if (!m_replay) {
        const QSignalBlocker block(m_play);
        m_play->setChecked(false);
        return;
    }
    if (m_step >= m_replay->frameCount() - 1)
        setStep(0); // from the start again
    m_timer->start(static_cast<int>(std::lround(1000.0 / speed())));
    {
        const QSignalBlocker block(m_play);
        m_play->setChecked(true);
        m_play->setText(tr("Pause"));
    }
    Q_EMIT playingChanged(true);
}

void ReplayDock::pause()
{
    const bool was = m_timer->isActive();
    m_timer->stop();
    {
        const QSignalBlocker block(m_play);
        m_play->setChecked(false);
        m_play->setText(tr("Play"));
    }
    if (was)
        Q_EMIT playingChanged(false);
}

void ReplayDock::setSpeed(double stepsPerSecond)
{
    int best = 0;
    for (int k = 0; k < m_speed->count(); ++k)
        if (std::abs(m_speed->itemData(k).toDouble() - stepsPerSecond) < std::abs(m_speed->itemData(best).toDouble() - stepsPerSecond))
            best = k;
    {
        const QSignalBlocker block(m_speed);
        m_speed->setCurrentIndex(best);
    }
    if (m_timer->isActive())
        m_timer->setInterval(static_cast<int>(std::lround(1000.0 / speed())));
}

void ReplayDock::setPsi(int psi)
{
    const int index = m_psi->findData(psi);
    if (index < 0)
        return;
    {
        const QSignalBlocker block(m_psi);
        m_psi->setCurrentIndex(index);
    }
    refresh();
}

void ReplayDock::selectPatrol(int patrol)
{
    if (!m_replay || patrol < 0 || patrol >= m_replay->agents())
        patrol = -1;
    const bool changed = patrol != m_selected;
    m_selected = patrol;
    activateTool();
    {
        const QSignalBlocker block(m_patrols);
        m_patrols->setCurrentRow(patrol);
    }
    refresh();
    if (changed)
        Q_EMIT patrolSelected(patrol);
}

void ReplayDock::refresh()
{
    m_clock->setText(clockText(m_step));
    m_top->setText(topText());
    if (m_replay) {
        const ReplayFrame &f = m_replay->frame(m_step);
        for (int i = 0; i < m_replay->agents() && i < m_patrols->count(); ++i) {
            const ReplayPatrol &p = f.patrols[static_cast<size_t>(i)];
            const bool zone = m_replay->graph().isZone(p.node);
            m_patrols->item(i)->setText(tr("Patrol %1 — node %2%3, reward %4")
                                            .arg(i + 1)
                                            .arg(p.node)
                                            .arg(zone ? QString() : tr(" (outside the zone)"))
                                            .arg(m_step > 0 ? formatReward(p.reward.total) : QStringLiteral("–")));
        }
    }
    refreshPatrolPanel();
    updateOverlay();
}

void ReplayDock::refreshPatrolPanel()
{
    const bool has = m_replay && m_selected >= 0;
    if (!has) {
        m_patrolTitle->setText(m_replay ? tr("Select a patrol to see its observation window, action mask and reward.") : QString());
        m_box->clear();
        for (QLabel *label : m_directions) {
            label->setEnabled(true);
            label->setStyleSheet(QString());
        }
        for (QLabel *label : m_rewards)
            label->clear();
        return;
    }
    const ReplayPatrol &p = m_replay->frame(m_step).patrols[static_cast<size_t>(m_selected)];
    const PatrolGraph &g = m_replay->graph();
    const bool zone = g.isZone(p.node);
    m_patrolTitle->setText(tr("<b>Patrol %1</b> on node %2 (row %3, col %4), σ = %5, %6 visit(s)%7")
                               .arg(m_selected + 1)
                               .arg(p.node)
                               .arg(g.row(p.node))
                               .arg(g.col(p.node))
                               .arg(g.est(p.node), 0, 'f', 2)
                               .arg(m_replay->frame(m_step).visits[static_cast<size_t>(p.node)])
                               .arg(zone ? QString() : tr(" — outside the zone")));
    m_box->setWindow(m_replay->windowRows(), m_replay->windowCols(), p.crimes, p.visits, m_replay->scenario().fullObservation());
    // The mask of the node it stands on (what it may do next); the last action is framed.
    for (int d = 0; d < 9; ++d) {
        QLabel *label = m_directions[static_cast<size_t>(d)];
        label->setEnabled(p.mask[static_cast<size_t>(d)] != 0.0f);
        label->setStyleSheet(d == p.action ? QStringLiteral("QLabel { border: 2px solid %1; font-weight: bold; }").arg(PatrolPalette::colour(m_selected).darker(120).name())
                                           : QString());
        label->setToolTip(p.mask[static_cast<size_t>(d)] != 0.0f ? tr("available") : tr("masked: no street that way"));
    }
    m_penaltyName->setText(zone ? tr("Low-interest penalty:") : tr("Outside the zone ν:"));
    if (m_step == 0) {
        for (QLabel *label : m_rewards)
            label->setText(QStringLiteral("–"));
        return;
    }
    const ReplayReward &r = p.reward;
    const double values[6] = {r.ratio, r.explorationBonus, r.lowInterestPenalty, r.individual, r.cooperativeSum, r.total};
    for (int k = 0; k < 6; ++k)
        m_rewards[static_cast<size_t>(k)]->setText(formatReward(values[k]));
}

void ReplayDock::updateOverlay()
{
    if (!m_tool)
        return;
    ReplayOverlay &overlay = m_tool->overlay();
    overlay.setReplay(m_replay);
    overlay.setCellSize(m_result ? m_result->cellSize : 50.0);
    overlay.setStep(m_step);
    overlay.setSelectedPatrol(m_selected);
    ReplayOverlayStyle style = overlay.style();
    style.psi = m_psi->currentData().toInt();
    style.trailSteps = m_trail->value();
    overlay.setStyle(style);
    overlay.setCaption(m_replay ? clockText(m_step) : QString());
    m_tool->update();
}

void ReplayDock::activateTool()
{
    // Using the replay brings its drawing back (another map tool may have replaced it).
    if (m_view && m_tool && m_replay && m_view->tool() != m_tool)
        m_view->setTool(m_tool);
}

void ReplayDock::updateEnabled()
{
    const bool ready = m_result && !m_computeTask->isRunning();
    m_show->setEnabled(ready);
    const bool greedy = m_sourceCombo->currentIndex() <= 0;
    const QString data = m_sourceCombo->currentData().toString();
    const bool planner = data.startsWith(kPlannerPrefix) || data == kRandomisedSource;
    m_agents->setEnabled(greedy);
    m_best->setEnabled(!greedy && !planner);
    const bool has = m_replay != nullptr && !m_computeTask->isRunning();
    for (QWidget *w : std::initializer_list<QWidget *>{m_back, m_play, m_forward, m_slider, m_patrols})
        w->setEnabled(has);
    for (QPushButton *b : m_exportButtons)
        b->setEnabled(has);
    if (m_frameTask->isRunning())
        m_exportButtons[1]->setEnabled(false);
}

bool ReplayDock::fail(const QString &message)
{
    m_lastError = message;
    m_status->setText(message);
    return false;
}

void ReplayDock::paintFrame(QPainter &painter, const MapViewport &viewport) const
{
    // The replay between the layers and the legend / scale bar / north arrow, which stay readable.
    const MapRenderer &renderer = m_view->renderer();
    renderer.renderBackground(painter, viewport);
    renderer.renderLayers(painter, viewport);
    m_tool->overlay().paint(painter, viewport);
    renderer.renderOverlays(painter, viewport);
}

bool ReplayDock::renderFrame(const QString &path, const QString &format)
{
    if (!m_view || !m_tool)
        return fail(tr("frame export %1: no map").arg(path));
    const MapViewport viewport = m_view->viewport();
    if (!viewport.isValid())
        return fail(tr("frame export %1: the map has no size yet").arg(path));
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        return fail(tr("frame export %1: the file cannot be written (%2)").arg(path, file.errorString()));
    if (format == QLatin1String("svg")) {
        QSvgGenerator svg;
        svg.setOutputDevice(&file);
        svg.setSize(viewport.size());
        svg.setViewBox(QRect(QPoint(0, 0), viewport.size()));
        svg.setTitle(tr("PatrolStudio replay"));
        svg.setDescription(clockText(m_step));
        QPainter painter;
        if (!painter.begin(&svg))
            return fail(tr("frame export %1: the file cannot be written").arg(path));
        paintFrame(painter, viewport);
        painter.end();
    } else {
        QImage image(viewport.size(), QImage::Format_ARGB32_Premultiplied);
        {
            QPainter painter(&image);
            paintFrame(painter, viewport);
        }
        if (!image.save(&file, "PNG"))
            return fail(tr("frame export %1: the image cannot be written").arg(path));
    }
    try {
        commitSaveFile(file, path);
    } catch (const PatrolError &e) {
        return fail(tr("frame export %1: the file cannot be written (%2)").arg(path, e.message().mid(path.size() + 2)));
    }
    return true;
}

bool ReplayDock::exportFrame(const QString &path)
{
    if (!m_replay)
        return fail(tr("frame export %1: no episode shown").arg(path));
    const QString suffix = QFileInfo(path).suffix().toLower();
    if (suffix != QLatin1String("png") && suffix != QLatin1String("svg"))
        return fail(tr("frame export %1: use .png or .svg").arg(path));
    if (!renderFrame(path, suffix))
        return false;
    m_status->setText(tr("Exported %1").arg(QDir::toNativeSeparators(path)));
    return true;
}

bool ReplayDock::exportFrames(const QString &folder)
{
    if (!m_replay)
        return fail(tr("frames export %1: no episode shown").arg(folder));
    if (m_frameTask->isRunning())
        return fail(tr("frames export %1: an export is running").arg(folder));
    if (!m_view || !m_tool || !m_view->viewport().isValid())
        return fail(tr("frames export %1: no map").arg(folder));
    if (!QDir().mkpath(folder))
        return fail(tr("frames export %1: the folder cannot be created").arg(folder));
    pause();
    QStringList captions;
    for (int t = 0; t < m_replay->frameCount(); ++t)
        captions << clockText(t);
    // Copies: the GUI may go on replaying while the frames are written.
    auto renderer = std::make_shared<const MapRenderer>(m_view->renderer());
    m_exportFolder = folder;
    m_frameTask->startJob([renderer, overlay = m_tool->overlay(), viewport = m_view->viewport(), folder, captions](Feedback *feedback) {
        return writeFrames(renderer, overlay, viewport, folder, captions, feedback);
    }, [this, folder](int count) {
        updateEnabled();
        m_status->setText(tr("Exported %n frame(s) to %1", nullptr, count).arg(QDir::toNativeSeparators(folder)));
        Q_EMIT framesExported(folder, count);
    });
    updateEnabled();
    return true;
}

void ReplayDock::cancelExport()
{
    m_frameTask->cancel();
}

int ReplayDock::writeFrames(std::shared_ptr<const MapRenderer> renderer, ReplayOverlay overlay, MapViewport viewport, QString folder,
                                QStringList captions, Feedback *feedback)
{
    // The layers do not change from frame to frame: render them once.
    QImage base(viewport.size(), QImage::Format_ARGB32_Premultiplied);
    {
        QPainter painter(&base);
        renderer->renderBackground(painter, viewport);
        renderer->renderLayers(painter, viewport);
    }
    const int count = static_cast<int>(captions.size());
    for (int t = 0; t < count; ++t) {
        if (feedback->isCanceled())
            return t;
        QImage frame = base;
        {
            QPainter painter(&frame);
            overlay.setStep(t);
            overlay.setCaption(captions[t]);
            overlay.paint(painter, viewport);
            renderer->renderOverlays(painter, viewport);
        }
        const QString path = QDir(folder).filePath(QStringLiteral("frame_%1.png").arg(t, 3, 10, QLatin1Char('0')));
        QSaveFile file(path);
        if (!file.open(QIODevice::WriteOnly) || !frame.save(&file, "PNG"))
            throw PatrolError(tr("frames export %1: the file cannot be written (%2)").arg(path, file.errorString()));
        try {
            commitSaveFile(file, path);
        } catch (const PatrolError &e) {
            throw PatrolError(tr("frames export %1: the file cannot be written (%2)").arg(path, e.message().mid(path.size() + 2)));
        }
        feedback->setProgress(100.0 * (t + 1) / count);
    }
    return count;
}

void ReplayDock::onFramesFailed(const QString &message)
{
    updateEnabled();
    fail(message);
    Q_EMIT exportFailed(message);
}

bool ReplayDock::exportRoutes(const QString &path)
{
    if (!m_replay || !m_result)
        return fail(tr("route export %1: no episode shown").arg(path));
    RouteExportSettings settings;
    settings.epsg = m_result->epsg;
    settings.cellSize = m_result->cellSize;
    settings.shiftStart = QDateTime(m_shiftDate->date(), shiftStart()); // local time, written with its UTC offset
    if (m_followStreets->isChecked()) {
        // One per grid (setResult drops it): its ways are found on first use and kept.
        if (!m_streetPath)
            m_streetPath = std::make_unique<StreetPath>(m_result->streets, m_result->cellSize);
        settings.streets = m_streetPath.get();
    }
    try {
        RouteExport::write(*m_replay, settings, path);
    } catch (const PatrolError &e) {
        return fail(e.message());
    }
    m_status->setText(tr("Exported %1").arg(QDir::toNativeSeparators(path)));
    return true;
}

void ReplayDock::exportFrameDialog()
{
    const QString path = QFileDialog::getSaveFileName(this, tr("Export frame"),
                                                      FileDialogFolder::startFile(QStringLiteral("frames"), QStringLiteral("replay-t%1.png").arg(m_step, 2, 10, QLatin1Char('0'))),
                                                      tr("PNG image (*.png);;SVG drawing (*.svg)"));
    FileDialogFolder::remember(QStringLiteral("frames"), path);
    if (!path.isEmpty() && !exportFrame(path) && m_showDialogs)
        QMessageBox::warning(this, tr("Export frame"), m_lastError);
}

void ReplayDock::exportFramesDialog()
{
    const QString folder = QFileDialog::getExistingDirectory(this, tr("Export frames into"), FileDialogFolder::start(QStringLiteral("frames")));
    FileDialogFolder::remember(QStringLiteral("frames"), folder);
    if (!folder.isEmpty() && !exportFrames(folder) && m_showDialogs)
        QMessageBox::warning(this, tr("Export frames"), m_lastError);
    else if (!folder.isEmpty() && m_showDialogs)
        connect(this, &ReplayDock::exportFailed, this, [this](const QString &message) { QMessageBox::warning(this, tr("Export frames"), message); },
                Qt::SingleShotConnection);
}

void ReplayDock::exportRoutesDialog()
{
    const QString path = QFileDialog::getSaveFileName(this, tr("Export routes"), FileDialogFolder::startFile(QStringLiteral("routes"), QStringLiteral("routes.geojson")),
                                                      tr("GeoJSON (*.geojson);;GPX (*.gpx);;GeoPackage (*.gpkg)"));
    FileDialogFolder::remember(QStringLiteral("routes"), path);
    if (!path.isEmpty() && !exportRoutes(path) && m_showDialogs)
        QMessageBox::warning(this, tr("Export routes"), m_lastError);
}

} // namespace patrol::studio
