#include "TeachingLesson.h"

#include "BoundTableModel.h"

#include "DataPaths.h"

#include "EvaluationDock.h"
#include "ReplayDock.h"
#include "RunController.h"
#include "StudioSession.h"
#include "StudioProject.h"
#include "TrainingDock.h"
#include "TrainingTask.h"
#include "ZoneEditor.h"
#include "ZoneListModel.h"
#include "PatrolError.h"
#include "synth/SyntheticCity.h"

#include <QComboBox>
#include <QDir>
#include <QFileInfo>
#include <QLineEdit>
#include <QSpinBox>
#include <QStandardPaths>

namespace patrol::studio {

namespace {

constexpr int kAgents = 5;
constexpr int kLineOfSight = 3;

} // namespace

TeachingLesson::TeachingLesson(Studio studio, QObject *parent)
    : QObject(parent), m_studio(std::move(studio))
{
    m_workFolder = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + QStringLiteral("/teaching");
    buildSteps();
    // Steps done by hand count too: a drawn or imported zone, a grid built with Ctrl+B, a training
    // started from the panel, an evaluation run from its dock.
    connect(m_studio.session->zoneModel(), &QAbstractItemModel::rowsInserted, this, [this] { markDone(TeachingStep::Id::Zone); });
    connect(m_studio.session, &StudioSession::gridChanged, this, [this](const std::shared_ptr<const GridBuildResult> &result) {
        // The docks take a new grid in an event after this one (MainWindow::showGridInDocks):
        // the next step uses them, so the step is done once they have it.
        QMetaObject::invokeMethod(this, [this, result] {
            if (result && result->cells.size() > 0)
                markDone(TeachingStep::Id::Grid);
            else if (result)
                markDone(TeachingStep::Id::Data);
        }, Qt::QueuedConnection);
    });
    connect(m_studio.session->training(), &RunController::runStarted, this, [this](const QString &runDir) { m_runDir = runDir; });
    connect(m_studio.session->training(), &RunController::runFinished, this, [this](const QString &runDir, bool canceled) {
        if (!canceled && runDir == m_runDir)
            markDone(TeachingStep::Id::Training);
    });
    // A replay the lesson asked for is done once on screen, with the first patrol selected so that
    // its observation box, action mask and reward terms show while the class steps through it.
    connect(m_studio.replay, &ReplayDock::episodeShown, this, [this] {
        if (!m_pendingReplay)
            return;
        const TeachingStep::Id step = *std::exchange(m_pendingReplay, std::nullopt);
        m_studio.replay->selectPatrol(0);
        markDone(step);
    });
    connect(m_studio.replay, &ReplayDock::episodeFailed, this, [this](const QString &message) {
        if (std::exchange(m_pendingReplay, std::nullopt))
            fail(message);
    });
    connect(m_studio.evaluation, &EvaluationDock::evaluationFinished, this, [this] {
        if (m_studio.evaluation->settings().planner) {
            if (m_studio.evaluation->boundModel()->rowCount() > 0)
                markDone(TeachingStep::Id::Bound);
            return;
        }
        if (!m_runDir.isEmpty() && m_studio.evaluation->settings().runDir == m_runDir)
            markDone(TeachingStep::Id::Comparison);
    });
}

bool TeachingLesson::mesaAvailable()
{
    try {
        const StudioProject sample = StudioProject::load(mesaProjectPath());
        return QFileInfo::exists(sample.streets.path) && QFileInfo::exists(sample.crimes.path);
    } catch (const PatrolError &) {
        return false;
    }
}

QString TeachingLesson::mesaProjectPath()
{
    return DataPaths::sampleProjectPath();
}

void TeachingLesson::buildSteps()
{
    using Id = TeachingStep::Id;
    auto step = [this](Id id, QString title, QString explanation, QString action, bool (TeachingLesson::*perform)(), bool steppable = false) {
        TeachingStep s;
        s.id = id;
        s.title = std::move(title);
        s.explanation = std::move(explanation);
        s.actionText = std::move(action);
        s.perform = [this, perform] { return (this->*perform)(); };
        s.steppable = steppable;
        m_steps.push_back(std::move(s));
    };
    step(Id::Data, tr("1. Data"),
         tr("<p>A patrol plan starts from two layers: the city's <b>streets</b> and its <b>crime records</b> "
            "(points with a date and a type).</p><p>Patrols can only walk where there are streets. Every crime "
            "is attached to the streets near it, so that busy corners weigh more than empty blocks.</p>"),
         tr("Open the data"), &TeachingLesson::openData);
    step(Id::Zone, tr("2. Patrol zone"),
         tr("<p>A <b>zone</b> is the area that one shift of N patrols covers. Here the lesson imports a zone; "
            "you can also draw your own with <i>Zone › Draw Zone</i> (Ctrl+D): click the corners, press Enter.</p>"),
         tr("Add the zone"), &TeachingLesson::openZone);
    step(Id::Grid, tr("3. Grid and heat map"),
         tr("<p>The zone is cut into <b>50 m cells</b>. Cells without a street are removed; the others become "
            "the nodes of a graph, each linked to its 8 neighbours.</p><p>The colour of a cell is its weight "
            "<b>σ</b>, the crimes expected there: the heat map. The patrols' task is to visit the hottest cells "
            "during one shift of 50 steps of 10 minutes (50 × 10 min = 8 h 20 min).</p>"),
         tr("Build the grid"), &TeachingLesson::buildGrid);
    step(Id::Greedy, tr("4. Greedy patrols"),
         tr("<p>The <b>greedy baseline</b>: at every step each patrol moves to the neighbouring cell with the most "
            "remaining crime value σ / visits. It starts on the hottest cells.</p><p>Press <b>Step</b> to move "
            "the shift on by 10 minutes. Select a patrol in the Replay panel: its <b>observation box</b> is what "
            "it sees around itself (crimes and visits), its <b>action mask</b> the moves the streets allow, and "
            "the <b>reward</b> of its last move is split into its terms.</p>"),
         tr("Show a greedy shift"), &TeachingLesson::showGreedy, true);
    step(Id::Training, tr("5. Learning to cooperate"),
         tr("<p>Now the patrols <b>learn</b> a shared policy by trial and error (VDPPO, multi-agent PPO with "
            "value decomposition). Each patrol is rewarded for reaching cells with remaining value, with a bonus "
            "for first visits and a penalty for low-value cells, plus the sum of everyone's rewards: the team "
            "term that makes them spread out.</p><p>Watch the reward curve rise in the Training panel. Its vertical "
            "axis is the reward of a whole shift, summed over all patrols and all 50 steps (the mean over the "
            "shifts played since the last point, with the lowest and highest as a band): the higher it is, the "
            "more crime value the patrols reached together. This short run takes about a minute; real plans "
            "train for longer.</p>"),
         tr("Start a short training"), &TeachingLesson::startTraining);
    step(Id::Replay, tr("6. Replay the learned routes"),
         tr("<p>The learned patrols over the same shift. Their routes change from episode to episode (the policy "
            "is stochastic): that makes them harder to predict. Step through it and compare the reward terms "
            "with the greedy's.</p>"),
         tr("Replay the trained patrols"), &TeachingLesson::showTrainedReplay, true);
    step(Id::Comparison, tr("7. Compare"),
         tr("<p>The <b>coverage index W<sub>ψ</sub></b> is the share of the top ψ % crime cells (ψ = 3, 5, 10, 20) "
            "that the patrols visited in the shift; <b>entropy</b> measures how unpredictable the routes are. "
            "The table puts the learned policy beside the greedy baseline, as in the paper.</p>"),
         tr("Evaluate both"), &TeachingLesson::compare);
    step(Id::Bound, tr("8. The best possible"),
         tr("<p>Is a W of 0.89 good? The <b>planner</b> searches the best routes the patrols could drive from the same "
            "starts and proves an <b>upper bound</b>: no routes, so no policy, can cover more of the top cells. "
            "Each policy's <b>share of achievable</b> is its W divided by the bound's: 1.000 is the best possible.</p>"),
         tr("Plan and bound"), &TeachingLesson::planBound);
}

void TeachingLesson::setSource(Source source)
{
    m_source = source;
}

void TeachingLesson::setCurrent(int step)
{
    step = std::clamp(step, 0, static_cast<int>(m_steps.size()) - 1);
    if (step == m_current)
        return;
    m_current = step;
    Q_EMIT currentChanged(step);
}

void TeachingLesson::next()
{
    setCurrent(m_current + 1);
}

void TeachingLesson::back()
{
    setCurrent(m_current - 1);
}

bool TeachingLesson::performCurrent()
{
    m_lastError.clear();
    return m_steps[m_current].perform();
}

void TeachingLesson::markDone(TeachingStep::Id id)
{
    for (size_t i = 0; i < m_steps.size(); ++i) {
        if (m_steps[i].id == id && !m_steps[i].done) {
            m_steps[i].done = true;
            Q_EMIT stepDone(static_cast<int>(i));
        }
    }
}

bool TeachingLesson::fail(const QString &message)
{
    m_lastError = message;
    Q_EMIT failed(message);
    return false;
}

QString TeachingLesson::syntheticCityPath() const
{
    return m_workFolder + QStringLiteral("/classroom-city.gpkg");
}

bool TeachingLesson::openData()
{
    StudioProject project;
    if (m_source == Source::MesaSample) {
        if (!mesaAvailable())
            return fail(tr("The Mesa sample data is missing (%1): run scripts/setup.sh, or choose the synthetic city")
                            .arg(QDir::toNativeSeparators(mesaProjectPath())));
        project = StudioProject::load(mesaProjectPath());
        project.zones.clear(); // the next step adds it
        project.name = tr("Lesson: %1").arg(project.name);
    } else {
        if (!QDir().mkpath(m_workFolder))
            return fail(tr("Cannot create the lesson folder %1").arg(QDir::toNativeSeparators(m_workFolder)));
        try {
            const SyntheticCityResult city = SyntheticCity::generate(SyntheticCityConfig::classroom(), syntheticCityPath());
            project.streets.path = city.path;
            project.streets.layer = QStringLiteral("streets");
            project.crimes.path = city.path;
            project.crimes.layer = QStringLiteral("crimes");
            project.name = tr("Lesson: synthetic city");
        } catch (const PatrolError &e) {
            return fail(e.message());
        }
    }
    if (m_studio.maySwitchProject && !m_studio.maySwitchProject())
        return false;
    m_studio.session->newProjectFrom(std::move(project));
    return true;
}

bool TeachingLesson::openZone()
{
    if (m_studio.session->project().streets.path.isEmpty())
        return fail(tr("Open the data first (step 1)"));
    if (m_studio.session->zoneModel()->rowCount() > 0) {
        markDone(TeachingStep::Id::Zone);
        return true;
    }
    if (m_source == Source::MesaSample)
        m_studio.session->zoneEditor()->importZone(QFileInfo(mesaProjectPath()).absolutePath() + QStringLiteral("/zone.geojson"));
    else
        m_studio.session->zoneEditor()->importZone(syntheticCityPath(), {}, {}, QStringLiteral("zone"));
    return m_studio.session->zoneModel()->rowCount() > 0 || fail(tr("The zone could not be added"));
}

bool TeachingLesson::buildGrid()
{
    if (m_studio.session->zoneModel()->rowCount() == 0)
        return fail(tr("Add a zone first (step 2)"));
    m_studio.session->buildGrid();
    return true;
}

bool TeachingLesson::showGreedy()
{
    if (!m_studio.session->result() || m_studio.session->result()->cells.size() == 0)
        return fail(tr("Build the grid first (step 3)"));
    ReplaySource source;
    source.start = StartMode::Best; // the greedy from the best start is the paper's baseline row
    source.agents = kAgents;
    showReplay(source, TeachingStep::Id::Greedy);
    return true;
}

void TeachingLesson::showReplay(const ReplaySource &source, TeachingStep::Id step)
{
    ReplayDock *dock = m_studio.replay;
    dock->show();
    dock->raise();
    m_pendingReplay = step;
    dock->showEpisode(source);
}

bool TeachingLesson::startTraining()
{
    TrainingDock *dock = m_studio.training;
    if (!m_studio.session->result() || m_studio.session->result()->cells.size() == 0)
        return fail(tr("Build the grid first (step 3)"));
    dock->algorithmBox()->setCurrentIndex(dock->algorithmBox()->findData(int(LearnAlgorithm::Vdppo)));
    dock->presetBox()->setCurrentIndex(dock->presetBox()->findData(QStringLiteral("lean")));
    dock->agentsBox()->setValue(kAgents);
    dock->losBox()->setValue(kLineOfSight);
    dock->startBox()->setCurrentIndex(dock->startBox()->findData(int(StartMode::Best)));
    dock->budgetBox()->setValue(static_cast<int>(std::max<long long>(1, m_trainingBudget / 1000)));
    dock->raise();
    // The lean preset's first-step exploration and exploring starts pay off over millions of steps
    // (docs/training.md); in a one-minute run they only make the best start's moves worse, so the
    // lesson trains without them.
    const auto withoutLongRunExploration = [](LearnConfig &c) {
        c.firstStepEntropyCoeff = -1.0;
        c.exploringStarts = 0.0;
    };
    return dock->startTrainingWith(withoutLongRunExploration) || fail(tr("The training could not start"));
}

bool TeachingLesson::showTrainedReplay()
{
    if (m_runDir.isEmpty())
        return fail(tr("Train a policy first (step 5)"));
    if (m_studio.session->training()->isTraining())
        return fail(tr("Wait for the training to finish (step 5)"));
    ReplaySource source;
    source.runDir = m_runDir;
    source.start = StartMode::Best;
    source.agents = kAgents;
    showReplay(source, TeachingStep::Id::Replay);
    return true;
}

bool TeachingLesson::compare()
{
    if (m_runDir.isEmpty())
        return fail(tr("Train a policy first (step 5)"));
    if (m_studio.session->training()->isTraining())
        return fail(tr("Wait for the training to finish (step 5)"));
    return evaluateFromBestStart(false);
}

bool TeachingLesson::planBound()
{
    if (!m_studio.session->result() || m_studio.session->result()->cells.size() == 0)
        return fail(tr("Build the grid first (step 3)"));
    if (m_studio.session->training()->isTraining())
        return fail(tr("Wait for the training to finish (step 5)"));
    // The greedy, the lesson's trained policy when there is one, and the plan from the same best start.
    return evaluateFromBestStart(true);
}

bool TeachingLesson::evaluateFromBestStart(bool withPlanner)
{
    EvaluationDock *dock = m_studio.evaluation;
    dock->runEdit()->setText(m_runDir);
    dock->agentsSpin()->setValue(kAgents);
    dock->losSpin()->setValue(kLineOfSight);
    dock->startCombo()->setCurrentIndex(dock->startCombo()->findData(QStringLiteral("best")));
    dock->plannerCheckBox()->setChecked(withPlanner);
    dock->raise();
    dock->clearResults();
    dock->evaluate();
    return dock->isRunning() || fail(tr("The evaluation could not start"));
}

void TeachingLesson::stepEnvironment()
{
    m_studio.replay->pause();
    m_studio.replay->stepForward();
}

void TeachingLesson::stepEnvironmentBack()
{
    m_studio.replay->pause();
    m_studio.replay->stepBack();
}

} // namespace patrol::studio
