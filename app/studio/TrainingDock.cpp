#include "TrainingDock.h"

#include "FileDialogFolder.h"
#include "FlowLayout.h"
#include "PlotFile.h"
#include "QCustomPlotSupport.h"
#include "RunController.h"
#include "SweepPlanDialog.h"
#include "TrainingCurves.h"
#include "TrainingTask.h"
#include "learn/RunSummary.h"

#include <QComboBox>
#include <QDateTime>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QTabWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace patrol::studio {

namespace {

constexpr int kPlotMinimumHeight = 180;
constexpr int kAxesMinimumHeight = 190; // the axes, their labels and a readable plot area

// Up to four legend entries a row, as many as the plot's width holds.
void fitLegendColumns(QCustomPlot *plot)
{
    QCPLegend *legend = plot->legend;
    int widest = 0;
    for (int i = 0; i < legend->elementCount(); ++i) // the grid's cells, empty ones too
        if (QCPLayoutElement *entry = legend->elementAt(i))
            widest = std::max(widest, entry->minimumOuterSizeHint().width());
    if (widest == 0)
        return;
    const QMargins margins = legend->margins();
    const int room = plot->width() - margins.left() - margins.right();
    const int columns = std::clamp((room + legend->columnSpacing()) / (widest + legend->columnSpacing()), 1, 4);
    if (columns == legend->wrap())
        return;
    legend->setWrap(columns);
    legend->setFillOrder(QCPLayoutGrid::foColumnsFirst, true);
    // More legend rows take from the axes: the plot grows by them instead.
    plot->setMinimumHeight(std::max(kPlotMinimumHeight, kAxesMinimumHeight + legend->minimumOuterSizeHint().height()));
}

QCustomPlot *newPlot(QWidget *parent, const QString &yLabel)
{
    auto *plot = new QCustomPlot(parent);
    plot->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
    plot->xAxis->setLabel(QCoreApplication::translate("patrol::studio::TrainingDock", "env steps"));
    plot->yAxis->setLabel(yLabel);
    plot->legend->setVisible(true);
    plot->legend->setFont(QFont(plot->font().family(), 8));
    // The legend goes under the axes, four entries a row, so that it never covers a curve.
    plot->plotLayout()->addElement(1, 0, plot->legend);
    plot->plotLayout()->setRowStretchFactor(1, 0.001);
    plot->legend->setWrap(4);
    plot->legend->setFillOrder(QCPLayoutGrid::foColumnsFirst);
    plot->legend->setBorderPen(Qt::NoPen);
    plot->setMinimumHeight(kPlotMinimumHeight);
    // In a narrow dock the legend wraps to fewer entries a row instead of setting the plot's
    // (and so the dock's) minimum width: the plot's own minimum is then that of its axes.
    plot->setMinimumWidth(160);
    QObject::connect(plot, &QCustomPlot::beforeReplot, plot, [plot] { fitLegendColumns(plot); });
    return plot;
}

QCPGraph *addGraph(QCustomPlot *plot, const QString &name, const QColor &colour, Qt::PenStyle style = Qt::SolidLine)
{
    QCPGraph *g = plot->addGraph();
    g->setName(name);
    g->setPen(QPen(colour, 1.6, style));
    return g;
}

// Tableau colours, as the map's crime types.
const QColor kBlue(0x1f, 0x77, 0xb4), kOrange(0xff, 0x7f, 0x0e), kGreen(0x2c, 0xa0, 0x2c), kRed(0xd6, 0x27, 0x28), kPurple(0x94, 0x67, 0xbd);

} // namespace

TrainingDock::TrainingDock(RunController *runs, QWidget *parent)
    : QDockWidget(tr("Training"), parent), m_runs(runs), m_task(runs->task())
{
    setObjectName(QStringLiteral("TrainingDock"));
    m_curves = new TrainingCurves(this);
    auto *content = new QWidget(this);
    auto *layout = new QVBoxLayout(content);
    auto *form = new QFormLayout;
    form->setRowWrapPolicy(QFormLayout::WrapLongRows); // long labels (Spanish) must not widen the dock
    m_algorithm = new QComboBox(content);
    m_algorithm->addItem(QStringLiteral("VDPPO"), int(LearnAlgorithm::Vdppo));
    m_algorithm->addItem(QStringLiteral("IPPO"), int(LearnAlgorithm::Ippo));
    m_algorithm->addItem(QStringLiteral("MAPPO"), int(LearnAlgorithm::Mappo));
    form->addRow(tr("&Algorithm:"), m_algorithm);
    m_preset = new QComboBox(content);
    m_preset->addItem(tr("lean (for this CPU)"), QStringLiteral("lean"));
    m_preset->addItem(tr("paper (§7, slow on a CPU)"), QStringLiteral("paper"));
    form->addRow(tr("&Preset:"), m_preset);
    // The rows of several values flow onto more lines where the dock is narrow.
    auto *nl = new FlowLayout;
    m_agents = new QSpinBox(content);
    m_agents->setRange(1, 30);
    m_agents->setValue(5);
    m_agents->setPrefix(tr("N = "));
    m_los = new QSpinBox(content);
    m_los->setRange(0, 20);
    m_los->setValue(3);
    m_los->setPrefix(tr("L = "));
    nl->addWidget(m_agents);
    nl->addWidget(m_los);
    form->addRow(tr("Patrols, line of sight:"), nl);
    m_start = new QComboBox(content);
    m_start->addItem(tr("best (highest σ)"), int(StartMode::Best));
    m_start->addItem(tr("random"), int(StartMode::Random));
    form->addRow(tr("S&tart:"), m_start);
    const ScenarioConfig defaults;
    auto *rewards = new FlowLayout;
    m_nu = new QDoubleSpinBox(content);
    m_nu->setRange(-1000, 0);
    m_nu->setValue(defaults.nu);
    m_nu->setPrefix(tr("ν = "));
    m_eta = new QDoubleSpinBox(content);
    m_eta->setRange(0.1, 1000);
    m_eta->setValue(defaults.eta);
    m_eta->setPrefix(tr("η = "));
    m_alpha = new QDoubleSpinBox(content);
    m_alpha->setRange(0, 1000);
    m_alpha->setValue(defaults.alpha);
    m_alpha->setPrefix(tr("α = "));
    for (QDoubleSpinBox *b : {m_nu, m_eta, m_alpha})
        rewards->addWidget(b);
    form->addRow(tr("Reward:"), rewards);
    auto *run = new FlowLayout;
    m_seed = new QSpinBox(content);
    m_seed->setRange(0, 1000000000);
    m_seed->setValue(1);
    m_seed->setPrefix(tr("seed "));
    m_budget = new QSpinBox(content);
    m_budget->setRange(1, 1000000);
    m_budget->setValue(3000);
    m_budget->setSuffix(tr(" k steps"));
    m_budget->setToolTip(tr("Training budget in thousands of env steps (one env step moves all N patrols once)"));
    m_threads = new QSpinBox(content);
    m_threads->setRange(1, 16);
    m_threads->setValue(1);
    // The unit follows the count ("1 hilo", "2 hilos"): a numerus translation, updated with the value.
    const auto threadSuffix = [this](int n) { m_threads->setSuffix(tr(" thread(s)", "threads spin box suffix", n)); };
    threadSuffix(m_threads->value());
    connect(m_threads, &QSpinBox::valueChanged, this, threadSuffix);
    for (QSpinBox *b : {m_seed, m_budget, m_threads})
        run->addWidget(b);
    form->addRow(tr("Seed, budget, threads:"), run);
    layout->addLayout(form);

    auto *buttons = new FlowLayout;
    m_startButton = new QPushButton(tr("&Start"), content);
    m_pauseButton = new QPushButton(tr("&Pause"), content);
    m_cancelButton = new QPushButton(tr("&Cancel"), content);
    m_sweepButton = new QPushButton(tr("Plan S&weep…"), content);
    m_sweepButton->setToolTip(tr("Plan these settings with a list of seeds, to run here, with patrol sweep run or on a cluster"));
    for (QPushButton *b : {m_startButton, m_pauseButton, m_cancelButton, m_sweepButton})
        buttons->addWidget(b);
    layout->addLayout(buttons);
    m_progress = new QProgressBar(content);
    m_progress->setRange(0, 1000);
    layout->addWidget(m_progress);
    m_progressLabel = new QLabel(content);
    m_progressLabel->setWordWrap(true);
    layout->addWidget(m_progressLabel);

    m_tabs = new QTabWidget(content);
    m_rewardPlot = newPlot(m_tabs, tr("episode reward"));
    m_lossPlot = newPlot(m_tabs, tr("loss, entropy, KL"));
    m_coveragePlot = newPlot(m_tabs, tr("coverage W"));
    m_tabs->addTab(m_rewardPlot, tr("Reward"));
    m_tabs->addTab(m_lossPlot, tr("Losses"));
    m_tabs->addTab(m_coveragePlot, tr("Coverage"));
    layout->addWidget(m_tabs, 1);
    // Saving belongs to the plot: under it, as the export row of the Evaluation dock.
    auto *plotButtons = new QHBoxLayout;
    auto *exportButton = new QPushButton(tr("Save &Plot…"), content);
    plotButtons->addStretch();
    plotButtons->addWidget(exportButton);
    layout->addLayout(plotButtons);
    setWidget(content);

    // Reward: the min-max band (graph 1 filled down to graph 2), then the mean.
    QCPGraph *max = addGraph(m_rewardPlot, tr("max"), QColor(0x1f, 0x77, 0xb4, 60));
    QCPGraph *min = addGraph(m_rewardPlot, tr("min"), QColor(0x1f, 0x77, 0xb4, 60));
    max->setBrush(QColor(0x1f, 0x77, 0xb4, 40));
    max->setChannelFillGraph(min);
    addGraph(m_rewardPlot, tr("mean"), kBlue);
    addGraph(m_lossPlot, tr("policy loss"), kBlue);
    addGraph(m_lossPlot, tr("value loss"), kOrange);
    addGraph(m_lossPlot, tr("entropy"), kGreen);
    addGraph(m_lossPlot, tr("KL"), kRed);
    m_lossPlot->graph(1)->setValueAxis(m_lossPlot->yAxis2); // the value loss is orders larger
    m_lossPlot->yAxis2->setVisible(true);
    m_lossPlot->yAxis2->setLabel(tr("value loss"));
    const QColor wColours[4]{kBlue, kOrange, kGreen, kPurple};
    const QString wNames[4]{QStringLiteral("W3"), QStringLiteral("W5"), QStringLiteral("W10"), QStringLiteral("W20")};
    for (int i = 0; i < 4; ++i)
        addGraph(m_coveragePlot, wNames[i], wColours[i]);
    for (int i = 0; i < 4; ++i)
        addGraph(m_coveragePlot, tr("%1 greedy").arg(wNames[i]), wColours[i], Qt::DashLine);
    m_coveragePlot->yAxis->setRange(0, 1.05);

    m_redrawTimer.setInterval(500);
    connect(&m_redrawTimer, &QTimer::timeout, this, &TrainingDock::redraw);
    m_redrawTimer.start();
    connect(m_curves, &TrainingCurves::recordAdded, this, [this] { m_dirty = true; });
    connect(m_task, &TrainingTask::recordReceived, m_curves, &TrainingCurves::add);
    connect(m_task, &TrainingTask::progressChanged, this, [this](double percent) {
        m_progress->setValue(qRound(percent * 10.0));
        updateProgress();
    });
    connect(m_task, &TrainingTask::finished, this, [this](const TrainResult &result) {
        m_dirty = true;
        redraw();
        updateButtons();
        m_progressLabel->setText(result.canceled ? tr("Canceled after %1 env steps; the checkpoint of the last complete iteration is in %2")
                                                       .arg(QLocale().toString(result.envSteps), QDir::toNativeSeparators(m_runs->currentRunDir()))
                                                 : tr("Finished: %1 env steps, W3 %2 (greedy %3)")
                                                       .arg(QLocale().toString(result.envSteps))
                                                       .arg(result.lastEvaluation.w3, 0, 'f', 3)
                                                       .arg(result.baseline.w3, 0, 'f', 3));
    });
    connect(m_task, &TrainingTask::failed, this, [this](const QString &message) {
        updateButtons();
        m_progressLabel->setText(message);
    });
    connect(m_runs, &RunController::cellsChanged, this, &TrainingDock::updateButtons);
    connect(m_runs, &RunController::runStarted, this,
            [this](const QString &, long long stepsAtStart, long long budget) { showStarted(stepsAtStart, budget); });
    connect(m_runs, &RunController::runReopened, this, [this](const RunSummary &run) {
        showReopened(run);
        raise();
    });
    connect(m_runs, &RunController::runResumed, this, [this](const RunSummary &run) {
        applyRunSettings(run);
        raise();
    });
    connect(m_runs, &RunController::settingsOffered, this, [this](const RunSummary &run) {
        applyRunSettings(run);
        raise();
    });
    connect(m_runs, &RunController::viewedRunCleared, m_curves, &TrainingCurves::clear);
    connect(m_startButton, &QPushButton::clicked, this, &TrainingDock::startTraining);
    connect(m_pauseButton, &QPushButton::clicked, this, [this] {
        if (m_task->isPaused())
            m_task->resume();
        else
            m_task->pause();
        updateButtons();
    });
    connect(m_cancelButton, &QPushButton::clicked, m_task, &TrainingTask::cancel);
    connect(m_sweepButton, &QPushButton::clicked, this, [this] {
        if (!m_showDialogs)
            return;
        SweepPlanDialog dialog(settingsSummary(), m_runs->newSweepFolder(), this);
        if (dialog.exec() == QDialog::Accepted)
            planSweep(dialog.seeds(), dialog.folder(), dialog.evaluateEpisodes(), dialog.evaluateSeed());
    });
    connect(exportButton, &QPushButton::clicked, this, [this] {
        if (!m_showDialogs)
            return;
        const QString path = QFileDialog::getSaveFileName(this, tr("Save Plot"), FileDialogFolder::startFile(QStringLiteral("plot"), tr("training.png")),
                                                          tr("PNG image (*.png);;SVG image (*.svg);;PDF (*.pdf)"));
        FileDialogFolder::remember(QStringLiteral("plot"), path);
        if (!path.isEmpty())
            exportPlot(path);
    });
    updateButtons();
}

TrainingDock::~TrainingDock() = default;

QCustomPlot *TrainingDock::plot(int tab) const
{
    return tab == 0 ? m_rewardPlot : tab == 1 ? m_lossPlot : m_coveragePlot;
}

TrainerSettings TrainingDock::settings() const
{
    TrainerSettings s;
    s.learn = LearnConfig::fromPreset(m_preset->currentData().toString());
    s.learn.algorithm = static_cast<LearnAlgorithm>(m_algorithm->currentData().toInt());
    s.learn.totalEnvSteps = static_cast<long long>(m_budget->value()) * 1000;
    if (m_override)
        m_override(s.learn);
    s.scenario.agents = m_agents->value();
    s.scenario.lineOfSight = m_los->value();
    s.scenario.start = static_cast<StartMode>(m_start->currentData().toInt());
    s.scenario.nu = m_nu->value();
    s.scenario.eta = m_eta->value();
    s.scenario.alpha = m_alpha->value();
    s.seed = static_cast<unsigned long long>(m_seed->value());
    s.threads = m_threads->value();
    return s;
}

bool TrainingDock::planSweep(const QList<qint64> &seeds, const QString &folder, int evaluateEpisodes, quint64 evaluateSeed)
{
    return m_runs->planSweep(settings(), seeds, folder, evaluateEpisodes, evaluateSeed);
}

QString TrainingDock::settingsSummary() const
{
    const TrainerSettings s = settings();
    return tr("%1 %2, N %3, L %4, %5 start, %6 env steps each")
        .arg(s.learn.preset, toString(s.learn.algorithm).toUpper())
        .arg(s.scenario.agents)
        .arg(s.scenario.lineOfSight)
        .arg(m_start->currentText())
        .arg(QLocale().toString(s.learn.totalEnvSteps));
}

bool TrainingDock::startTraining()
{
    return startTrainingWith({});
}

bool TrainingDock::startTrainingWith(const std::function<void(LearnConfig &)> &adjust)
{
    TrainerSettings s = settings();
    if (adjust)
        adjust(s.learn);
    return m_runs->start(s);
}

void TrainingDock::applyRunSettings(const RunSummary &run)
{
    const auto select = [](QComboBox *box, const QVariant &data) {
        const int index = box->findData(data);
        if (index >= 0)
            box->setCurrentIndex(index);
    };
    select(m_algorithm, int(run.learn.algorithm));
    select(m_preset, run.learn.preset);
    select(m_start, int(run.scenario.start));
    m_agents->setValue(run.scenario.agents);
    m_los->setValue(run.scenario.lineOfSight);
    m_nu->setValue(run.scenario.nu);
    m_eta->setValue(run.scenario.eta);
    m_alpha->setValue(run.scenario.alpha);
    m_seed->setValue(static_cast<int>(std::min<unsigned long long>(run.seed, static_cast<unsigned long long>(m_seed->maximum()))));
    m_budget->setValue(static_cast<int>(std::max<long long>(1, (run.learn.totalEnvSteps + 999) / 1000)));
    m_threads->setValue(run.threads);
}

bool TrainingDock::reopenRun(const QString &runDir)
{
    return m_runs->reopen(runDir);
}

bool TrainingDock::resumeRun(const QString &runDir)
{
    return m_runs->resume(runDir);
}

void TrainingDock::showStarted(long long stepsAtStart, long long budget)
{
    m_curves->clear();
    m_dirty = true;
    m_clock.start();
    m_stepsAtStart = static_cast<double>(stepsAtStart);
    m_budgetSteps = budget;
    if (stepsAtStart == 0)
        m_progress->setValue(0);
    updateButtons();
}

void TrainingDock::showReopened(const RunSummary &run)
{
    applyRunSettings(run);
    m_curves->clear();
    m_curves->load(run.runDir);
    m_budgetSteps = run.learn.totalEnvSteps;
    m_dirty = true;
    redraw();
    m_progress->setValue(run.learn.totalEnvSteps > 0 ? static_cast<int>(std::min<long long>(1000, run.envSteps * 1000 / run.learn.totalEnvSteps)) : 0);
    m_progressLabel->setText(tr("Run %1 (read-only): %2 of %3 env steps, best W3 %4 (greedy %5). Start trains a new run with these settings.")
                                 .arg(run.name, QLocale().toString(run.envSteps), QLocale().toString(run.learn.totalEnvSteps))
                                 .arg(run.bestW3 ? QString::number(*run.bestW3, 'f', 3) : tr("n/a"))
                                 .arg(run.greedyW3 ? QString::number(*run.greedyW3, 'f', 3) : tr("n/a")));
}

void TrainingDock::updateButtons()
{
    const bool running = m_task->isRunning();
    m_startButton->setEnabled(!running && m_runs->hasCells());
    m_pauseButton->setEnabled(running);
    m_pauseButton->setText(m_task->isPaused() ? tr("&Resume") : tr("&Pause"));
    m_cancelButton->setEnabled(running);
    m_sweepButton->setEnabled(m_runs->hasCells());
}

void TrainingDock::updateProgress()
{
    if (!m_task->isRunning() || m_curves->steps.isEmpty())
        return;
    const double done = m_curves->steps.last();
    const double total = static_cast<double>(m_task->settings().learn.totalEnvSteps);
    const double elapsed = m_clock.elapsed() / 1000.0;
    const double rate = elapsed > 0.0 ? std::max(0.0, done - m_stepsAtStart) / elapsed : 0.0;
    const int eta = rate > 0.0 ? static_cast<int>((total - done) / rate) : 0;
    m_progressLabel->setText(tr("%1 of %2 env steps · %3 env-steps/s · ETA %4:%5")
                                 .arg(QLocale().toString(static_cast<qlonglong>(done)), QLocale().toString(static_cast<qlonglong>(total)))
                                 .arg(QLocale().toString(rate, 'f', 0))
                                 .arg(eta / 60)
                                 .arg(eta % 60, 2, 10, QLatin1Char('0')));
}

void TrainingDock::redraw()
{
    if (!m_dirty)
        return;
    m_dirty = false;
    ++m_redraws;
    const TrainingCurves &c = *m_curves;
    m_rewardPlot->graph(0)->setData(c.steps, c.rewardMax, true);
    m_rewardPlot->graph(1)->setData(c.steps, c.rewardMin, true);
    m_rewardPlot->graph(2)->setData(c.steps, c.rewardMean, true);
    m_lossPlot->graph(0)->setData(c.steps, c.policyLoss, true);
    m_lossPlot->graph(1)->setData(c.steps, c.valueLoss, true);
    m_lossPlot->graph(2)->setData(c.steps, c.entropy, true);
    m_lossPlot->graph(3)->setData(c.steps, c.kl, true);
    const QVector<double> *w[4]{&c.w3, &c.w5, &c.w10, &c.w20};
    for (int i = 0; i < 4; ++i) {
        m_coveragePlot->graph(i)->setData(c.evalSteps, *w[i], true);
        if (std::isfinite(c.baselineW[i]) && !c.steps.isEmpty()) {
            const double total = std::max(c.steps.last(), static_cast<double>(m_budgetSteps));
            m_coveragePlot->graph(4 + i)->setData(QVector<double>{0.0, total}, QVector<double>{c.baselineW[i], c.baselineW[i]}, true);
        } else {
            m_coveragePlot->graph(4 + i)->data()->clear();
        }
    }
    for (QCustomPlot *p : {m_rewardPlot, m_lossPlot}) {
        p->rescaleAxes();
        p->replot(QCustomPlot::rpQueuedReplot);
    }
    m_coveragePlot->xAxis->rescale();
    m_coveragePlot->replot(QCustomPlot::rpQueuedReplot);
    updateProgress();
}

bool TrainingDock::exportPlot(const QString &path)
{
    m_dirty = true;
    redraw();
    const bool ok = PlotFile::save(plot(m_tabs->currentIndex()), path);
    if (!ok)
        Q_EMIT errorReported(PlotFile::errorText(path));
    return ok;
}

} // namespace patrol::studio
