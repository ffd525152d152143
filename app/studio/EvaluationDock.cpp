#include "EvaluationDock.h"

#include "ComparisonTableModel.h"
#include "Feedback.h"
#include "FileDialogFolder.h"
#include "FlowLayout.h"
#include "PatrolError.h"
#include "RandomisedPlannerControls.h"
#include "env/EvaluationRunner.h"
#include "env/PatrolGraph.h"
#include "eval/PolicyChoice.h"
#include "learn/RunSummary.h"
#include "plan/PatrolPlanner.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QSplitter>
#include <QTableView>
#include <QToolButton>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>

#include <cmath>

#include "QCustomPlotSupport.h"

namespace patrol::studio {

namespace {

// One evaluation of a press of Evaluate: a policy from one start mode.
struct Job
{
    bool trained = false;
    StartMode start = StartMode::Best;
};

} // namespace

EvaluationDock::EvaluationDock(QWidget *parent)
    : QDockWidget(tr("Evaluation"), parent)
{
    setObjectName(QStringLiteral("EvaluationDock"));
    m_model = new ComparisonTableModel(this);

    auto *body = new QWidget(this);
    auto *layout = new QVBoxLayout(body);
    auto *form = new QFormLayout;
    form->setRowWrapPolicy(QFormLayout::WrapLongRows); // long labels (Spanish) must not widen the dock
    m_episodes = new QSpinBox(body);
    m_episodes->setObjectName(QStringLiteral("evaluationEpisodes"));
    m_episodes->setRange(1, 100000);
    m_episodes->setValue(100);
    m_episodes->setToolTip(tr("Episodes S per evaluation (the greedy from the best start is deterministic and runs once)"));
    form->addRow(tr("&Episodes:"), m_episodes);
    m_start = new QComboBox(body);
    m_start->setObjectName(QStringLiteral("evaluationStart"));
    m_start->addItem(tr("best"), QStringLiteral("best"));
    m_start->addItem(tr("random"), QStringLiteral("random"));
    m_start->addItem(tr("both"), QStringLiteral("both"));
    m_start->setToolTip(tr("Start positions: the N highest-σ cells, random cells, or one row of each"));
    form->addRow(tr("&Start:"), m_start);
    m_agents = new QSpinBox(body);
    m_agents->setObjectName(QStringLiteral("evaluationAgents"));
    m_agents->setRange(1, PatrolGraph::kBestStartCount);
    m_agents->setValue(5);
    m_agents->setToolTip(tr("Number of patrols N"));
    form->addRow(tr("&Patrols (N):"), m_agents);
    m_los = new QSpinBox(body);
    m_los->setObjectName(QStringLiteral("evaluationLos"));
    m_los->setRange(1, PatrolGraph::kMaxLineOfSight);
    m_los->setValue(3);
    m_los->setToolTip(tr("Line of sight L of the trained policy (the greedy always sees L = 6)"));
    form->addRow(tr("&Line of sight (L):"), m_los);
    m_projectRuns = new QComboBox(body);
    m_projectRuns->setObjectName(QStringLiteral("evaluationProjectRuns"));
    m_projectRuns->setToolTip(tr("The project's training runs: choosing one evaluates it with its own start mode, N and L"));
    m_projectRuns->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    m_projectRuns->setMinimumContentsLength(12);
    m_projectRuns->addItem(tr("None (greedy only)"));
    auto *projectRunLabel = new QLabel(tr("&Project run:"), body);
    projectRunLabel->setBuddy(m_projectRuns);
    form->addRow(projectRunLabel, m_projectRuns);
    auto *runRow = new QHBoxLayout;
    m_runDir = new QLineEdit(body);
    m_runDir->setObjectName(QStringLiteral("evaluationRunDir"));
    m_runDir->setPlaceholderText(tr("greedy only"));
    m_runDir->setToolTip(tr("Folder of a trained run (patrol train --out); empty: the greedy baseline only"));
    m_browse = new QToolButton(body);
    m_browse->setText(tr("Browse…"));
    runRow->addWidget(m_runDir);
    runRow->addWidget(m_browse);
    auto *runLabel = new QLabel(tr("&Trained run:"), body); // a layout row gets no buddy by itself
    runLabel->setBuddy(m_runDir);
    form->addRow(runLabel, runRow);
    m_best = new QCheckBox(tr("Best evaluation (best.pt)"), body);
    m_best->setObjectName(QStringLiteral("evaluationBestCheckpoint"));
    m_best->setToolTip(tr("Evaluate the run's checkpoint of its best periodic evaluation during training "
                          "instead of its latest checkpoint"));
    form->addRow(QString(), m_best);
    m_planner = new QCheckBox(tr("Planner and upper bound"), body);
    m_planner->setObjectName(QStringLiteral("evaluationPlanner"));
    m_planner->setToolTip(tr("Also plan the best routes from the same starts and prove an upper bound on W: "
                             "each policy is then shown as a share of the achievable"));
    form->addRow(QString(), m_planner);
    auto *randomised = new RandomisedPlannerControls(QStringLiteral("evaluation"),
                                                     tr("Also draw each episode's routes from a mix of near-optimal plans, as unpredictable as "
                                                        "the target coverage allows (a row \"Randomised planner\")"),
                                                     tr("Tar&get coverage:"), body);
    m_randomised = randomised->checkBox();
    m_target = randomised->targetSpin();
    form->addRow(QString(), randomised);
    m_randomisedConfig = RandomisedPlannerControls::studioConfig();
    layout->addLayout(form);

    auto *actions = new QHBoxLayout;
    m_evaluate = new QPushButton(tr("E&valuate"), body);
    m_evaluate->setObjectName(QStringLiteral("evaluateButton"));
    m_cancel = new QPushButton(tr("Cancel"), body);
    m_cancel->setObjectName(QStringLiteral("evaluationCancel"));
    m_clear = new QPushButton(tr("Clear"), body);
    m_clear->setToolTip(tr("Remove every row of the comparison table"));
    m_progress = new QProgressBar(body);
    m_progress->setRange(0, 100);
    m_progress->setValue(0);
    actions->addWidget(m_evaluate);
    actions->addWidget(m_cancel);
    actions->addStretch();
    actions->addWidget(m_clear);
    layout->addLayout(actions);
    layout->addWidget(m_progress); // a row of its own: a progress bar's minimum is its full width

    m_status = new QLabel(body);
    m_status->setWordWrap(true);
    layout->addWidget(m_status);

    auto *splitter = new QSplitter(Qt::Vertical, body);
    m_view = new QTableView(splitter);
    m_view->setObjectName(QStringLiteral("comparisonTable"));
    m_view->setModel(m_model);
    m_view->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_view->verticalHeader()->hide();
    m_view->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_plot = new QCustomPlot(splitter);
    m_plot->setObjectName(QStringLiteral("comparisonPlot"));
    m_plot->setMinimumHeight(180);
    m_plot->yAxis->setLabel(tr("Coverage index W"));
    m_plot->yAxis->setRange(0.0, 1.05);
    auto ticker = QSharedPointer<QCPAxisTickerText>::create();
    for (size_t k = 0; k < CoverageMetrics::kPsi.size(); ++k)
        ticker->addTick(static_cast<double>(k + 1), ComparisonTable::columnName(static_cast<int>(k)));
    m_plot->xAxis->setTicker(ticker);
    m_plot->xAxis->setRange(0.4, 4.6);
    m_plot->legend->setVisible(false);
    // The legend under the axes, a row per series: inside the axes it hid the W3 bars.
    m_plot->plotLayout()->addElement(1, 0, m_plot->legend);
    m_plot->plotLayout()->setRowStretchFactor(1, 0.001);
    m_plot->legend->setFont(QFont(m_plot->font().family(), 8));
    m_plot->legend->setBorderPen(Qt::NoPen);
    m_boundModel = new BoundTableModel(this);
    m_boundView = new QTableView(splitter);
    m_boundView->setObjectName(QStringLiteral("boundTable"));
    m_boundView->setModel(m_boundModel);
    m_boundView->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_boundView->verticalHeader()->hide();
    m_boundView->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_boundView->setVisible(false);
    splitter->addWidget(m_view);
    splitter->addWidget(m_boundView);
    splitter->addWidget(m_plot);
    // The tables hold a few rows: the chart gets half the height (the splitter keeps the proportions).
    splitter->setSizes({120, 120, 240});
    layout->addWidget(splitter, 1);

    auto *exports = new FlowLayout;
    exports->addWidget(new QLabel(tr("Export:"), body));
    const std::pair<ComparisonTable::Format, QString> formats[] = {
        {ComparisonTable::Format::Csv, tr("CSV…")},
        {ComparisonTable::Format::Markdown, tr("Markdown…")},
        {ComparisonTable::Format::Latex, tr("LaTeX…")},
    };
    for (const auto &[format, label] : formats) {
        auto *button = new QPushButton(label, body);
        connect(button, &QPushButton::clicked, this, [this, format] { exportAs(format); });
        m_exportButtons << button;
        exports->addWidget(button);
    }
    layout->addLayout(exports);
    setWidget(body);

    connect(m_evaluate, &QPushButton::clicked, this, &EvaluationDock::evaluate);
    connect(m_cancel, &QPushButton::clicked, this, &EvaluationDock::cancel);
    connect(m_clear, &QPushButton::clicked, this, &EvaluationDock::clearResults);
    connect(m_browse, &QToolButton::clicked, this, &EvaluationDock::browseRunDir);
    connect(m_projectRuns, &QComboBox::activated, this, &EvaluationDock::chooseProjectRun);
    connect(m_randomised, &QCheckBox::toggled, this, &EvaluationDock::updateEnabled);
    m_task = new StudioTask<EvaluationOutcome>(this);
    connect(m_task, &StudioTaskBase::progressChanged, this, [this](double p) {
        m_progress->setValue(static_cast<int>(p));
        Q_EMIT progressChanged(p);
    });
    connect(m_task, &StudioTaskBase::canceled, this, [this] {
        m_progress->setValue(0);
        m_status->setText(tr("Evaluation canceled"));
        updateEnabled();
        Q_EMIT evaluationCanceled();
    });
    connect(m_task, &StudioTaskBase::failed, this, [this](const QString &message) {
        m_progress->setValue(0);
        m_status->setText(tr("Evaluation failed: %1").arg(message));
        updateEnabled();
        Q_EMIT evaluationFailed(message);
    });
    connect(m_model, &QAbstractItemModel::modelReset, this, &EvaluationDock::updatePlot);
    connect(m_model, &QAbstractItemModel::modelReset, this, &EvaluationDock::updateEnabled);
    updateEnabled();
}

EvaluationDock::~EvaluationDock()
{
    m_task->cancelAndWait();
}

void EvaluationDock::setCells(std::shared_ptr<const CellTable> cells, std::shared_ptr<const PatrolGraph> graph)
{
    // Results of another grid no longer compare with new ones: a new grid starts a new table.
    if (cells != m_cells) {
        cancel();
        m_model->clear();
        m_boundModel->clear();
        m_boundView->setVisible(false);
    }
    m_cells = std::move(cells);
    m_graph = m_cells ? std::move(graph) : nullptr;
    updateEnabled();
}

EvaluationSettings EvaluationDock::settings() const
{
    EvaluationSettings s;
    s.episodes = m_episodes->value();
    const QString start = m_start->currentData().toString();
    if (start == QLatin1String("both"))
        s.starts = {StartMode::Random, StartMode::Best};
    else
        s.starts = {startModeFromName(start)};
    s.agents = m_agents->value();
    s.lineOfSight = m_los->value();
    s.runDir = m_runDir->text().trimmed();
    s.bestCheckpoint = m_best->isChecked();
    s.planner = m_planner->isChecked();
    s.plan = m_planConfig;
    s.randomised = m_randomised->isChecked();
    s.randomisedPlan = m_randomisedConfig;
    s.randomisedPlan.target = m_target->value();
    return s;
}

void EvaluationDock::evaluate()
{
    if (m_task->isRunning() || !m_cells)
        return;
    const EvaluationSettings s = settings();
    const std::shared_ptr<const CellTable> cells = m_cells;
    const std::shared_ptr<const PatrolGraph> graph = m_graph;
    m_task->startJob([cells, graph, s](Feedback *feedback) {
        return run(graph ? *graph : *std::make_shared<const PatrolGraph>(*cells), s, feedback);
    },
                     [this](EvaluationOutcome outcome) {
                         const std::vector<ComparisonRow> &rows = outcome.rows;
                         m_model->addRows(rows);
                         m_boundModel->addRows(outcome.bounds);
                         m_boundView->setVisible(m_boundModel->rowCount() > 0);
                         if (!outcome.plans.empty()) {
                             m_planReports = std::move(outcome.plans);
                             Q_EMIT plansReady(m_planReports);
                         }
                         if (outcome.randomised) {
                             m_randomisedReport = outcome.randomised;
                             Q_EMIT randomisedReady(m_randomisedReport);
                         }
                         m_progress->setValue(100);
                         QString status = tr("%n row(s) added", nullptr, static_cast<int>(rows.size() + outcome.bounds.size()));
                         for (const QString &error : outcome.randomisedErrors)
                             status += QLatin1Char('\n') + tr("Randomised planner: %1").arg(error);
                         m_status->setText(status);
                         updateEnabled();
                         Q_EMIT evaluationFinished();
                     });
    m_progress->setValue(0);
    m_status->setText(tr("Evaluating…"));
    updateEnabled();
    Q_EMIT evaluationStarted();
}

void EvaluationDock::cancel()
{
    m_task->cancel();
}

void EvaluationDock::clearResults()
{
    m_model->clear();
    m_boundModel->clear();
    m_boundView->setVisible(false);
    m_status->clear();
}

EvaluationOutcome EvaluationDock::run(const PatrolGraph &graph, const EvaluationSettings &settings, Feedback *feedback)
{
    EvaluationOutcome outcome;
    std::vector<ComparisonRow> &rows = outcome.rows;
    std::vector<std::array<std::optional<double>, 4>> unrounded; // each row's W, for its share of the bound
    std::vector<Job> jobs;
    for (StartMode start : settings.starts) {
        jobs.push_back({false, start});
        if (!settings.runDir.isEmpty())
            jobs.push_back({true, start});
    }
    // The planner counts as a policy counts: the greedy with its starts, a trained policy post-step.
    std::vector<PlanConvention> conventions;
    if (settings.planner) {
        conventions.push_back(PlanConvention::WithStarts);
        if (!settings.runDir.isEmpty())
            conventions.push_back(PlanConvention::PostStep);
    }
    const size_t planStages = settings.starts.size() * conventions.size() * CoverageMetrics::kPsi.size();
    const size_t randomisedStages = settings.randomised ? settings.starts.size() : 0;
    const double total = static_cast<double>(jobs.size() + planStages + randomisedStages);
    size_t stageIndex = 0;
    const auto nextStage = [&] {
        if (feedback->isCanceled())
            throw PatrolError(QStringLiteral("cancelled"));
        const double from = 100.0 * static_cast<double>(stageIndex) / total;
        ++stageIndex;
        return feedback->child(from, 100.0 * static_cast<double>(stageIndex) / total);
    };
    for (size_t j = 0; j < jobs.size(); ++j) {
        if (feedback->isCanceled())
            throw PatrolError(QStringLiteral("canceled"));
        ScenarioConfig scenario;
        scenario.agents = settings.agents;
        scenario.start = jobs[j].start;
        scenario.lineOfSight = settings.lineOfSight;
        const PolicySpec spec = jobs[j].trained
            ? PolicySpec::trained(settings.runDir, settings.bestCheckpoint ? RunCheckpoint::Best : RunCheckpoint::Latest)
            : PolicySpec::greedy();
        const PolicyChoice choice = PolicyChoice::resolve(spec, scenario, graph);
        choice.scenario.validate(graph.zoneNodeCount());
        const EvaluationRequest request = choice.evaluationRequest(settings.seed, settings.episodes);
        // Each job is one stage of the press's progress.
        const auto stage = nextStage();
        const EvaluationResult result = EvaluationRunner::run(graph, request, *choice.policy, stage.get());
        if (feedback->isCanceled())
            throw PatrolError(QStringLiteral("canceled"));
        rows.push_back(ComparisonRow::fromEvaluation(choice.method, choice.losLabel, result));
        auto &w = unrounded.emplace_back();
        for (size_t k = 0; k < w.size(); ++k)
            if (const PsiCoverage *p = result.coverage.find(CoverageMetrics::kPsi[k]))
                w[k] = p->wRaw;
        feedback->setProgress(100.0 * static_cast<double>(stageIndex) / total);
    }
    for (size_t s = 0; s < settings.starts.size(); ++s) {
        const StartMode start = settings.starts[s];
        for (PlanConvention convention : conventions) {
            PlanRequest request;
            request.scenario.agents = settings.agents;
            request.scenario.start = start;
            request.scenario.lineOfSight = settings.lineOfSight;
            request.scenario.validate(graph.zoneNodeCount());
            request.seed = settings.seed;
            // From the best start every episode starts alike: one plan, as the greedy runs once.
            request.episodes = start == StartMode::Best ? 1 : settings.episodes;
            BoundRow planner, bound;
            planner.kind = BoundRow::Kind::Planner;
            bound.kind = BoundRow::Kind::Bound;
            planner.convention = bound.convention = planConventionName(convention);
            planner.init = bound.init = startModeName(start);
            planner.agents = bound.agents = settings.agents;
            planner.episodes = bound.episodes = request.episodeCount();
            for (size_t k = 0; k < CoverageMetrics::kPsi.size(); ++k) {
                request.plan = settings.plan;
                request.plan.psi = CoverageMetrics::kPsi[k];
                request.plan.objective = PlanObjective::Top;
                request.plan.convention = convention;
                request.plan.seed = settings.seed;
                const auto stage = nextStage();
                PlanReport report = PatrolPlanner::plan(graph, request, stage.get());
                if (feedback->isCanceled())
                    throw PatrolError(QStringLiteral("cancelled"));
                if (!report.plans.empty() && report.plans.front().topSize > 0) {
                    planner.w[k] = report.meanW();
                    bound.w[k] = report.meanBoundW();
                }
                outcome.plans.push_back(std::move(report));
                feedback->setProgress(100.0 * static_cast<double>(stageIndex) / total);
            }
            outcome.bounds.push_back(planner);
            outcome.bounds.push_back(bound);
            // Each policy of this start that counts under this convention, as a share of the bound.
            for (size_t r = 0; r < rows.size(); ++r) {
                const ComparisonRow &row = rows[r];
                const bool greedy = row.losLabel == QLatin1String("Greedy");
                if (row.init != planner.init || greedy != (convention == PlanConvention::WithStarts))
                    continue;
                BoundRow share;
                share.kind = BoundRow::Kind::Share;
                share.method = row.method;
                share.losLabel = row.losLabel;
                share.convention = planner.convention;
                share.init = row.init;
                share.agents = row.agents;
                share.episodes = row.episodes;
                for (size_t k = 0; k < share.w.size(); ++k) {
                    if (unrounded[r][k] && bound.w[k] && *bound.w[k] > 0.0)
                        share.w[k] = *unrounded[r][k] / *bound.w[k];
                }
                outcome.bounds.push_back(share);
            }
        }
    }
    for (size_t s = 0; s < randomisedStages; ++s) {
        RandomisedPlanRequest request;
        request.scenario.agents = settings.agents;
        request.scenario.start = settings.starts[s];
        request.scenario.lineOfSight = settings.lineOfSight;
        request.scenario.validate(graph.zoneNodeCount());
        request.config = settings.randomisedPlan;
        request.episodes = settings.episodes;
        request.seed = settings.seed;
        const auto stage = nextStage();
        try {
            auto report = std::make_shared<const RandomisedPlanReport>(RandomisedPlanner::plan(graph, request, stage.get()));
            if (feedback->isCanceled())
                throw PatrolError(QStringLiteral("cancelled"));
            rows.push_back(randomisedRow(*report));
            outcome.randomised = std::move(report);
        } catch (const PatrolError &e) {
            if (feedback->isCanceled())
                throw;
            // A start the planner cannot mix (random starts): the other rows still count.
            outcome.randomisedErrors << e.message();
        }
        feedback->setProgress(100.0 * static_cast<double>(stageIndex) / total);
    }
    return outcome;
}

QString EvaluationDock::randomisedMethod(double target)
{
    return QStringLiteral("Randomised planner (%1 %)").arg(std::lround(100.0 * target));
}

ComparisonRow EvaluationDock::randomisedRow(const RandomisedPlanReport &report)
{
    return ComparisonRow::fromEvaluation(randomisedMethod(report.request.config.target), QStringLiteral("Mix"), report.evaluation);
}

void EvaluationDock::setRuns(const QStringList &runDirs)
{
    const QString current = m_projectRuns->currentData().toString();
    m_projectRuns->clear();
    m_projectRuns->addItem(tr("None (greedy only)"));
    for (const QString &dir : runDirs) {
        QString text = QFileInfo(dir).fileName();
        try {
            const RunSummary run = RunSummary::read(dir);
            text = tr("%1 · %2 N %3 L %4").arg(text, run.algorithmName()).arg(run.scenario.agents).arg(run.scenario.lineOfSight);
        } catch (const PatrolError &) {
            // An unreadable folder is still listed; Evaluate says what is wrong with it.
        }
        m_projectRuns->addItem(text, dir);
        m_projectRuns->setItemData(m_projectRuns->count() - 1, QDir::toNativeSeparators(dir), Qt::ToolTipRole);
    }
    const int again = m_projectRuns->findData(current);
    m_projectRuns->setCurrentIndex(again > 0 ? again : 0);
}

void EvaluationDock::chooseProjectRun(int index)
{
    const QString dir = m_projectRuns->itemData(index).toString();
    m_runDir->setText(dir);
    if (dir.isEmpty())
        return;
    try {
        const RunSummary run = RunSummary::read(dir);
        m_agents->setValue(run.scenario.agents);
        m_los->setValue(run.scenario.lineOfSight);
        const int start = m_start->findData(startModeName(run.scenario.start));
        if (start >= 0)
            m_start->setCurrentIndex(start);
    } catch (const PatrolError &) {
        // The folder stays chosen: Evaluate reports why it cannot be read.
    }
}

void EvaluationDock::browseRunDir()
{
    const QString dir = QFileDialog::getExistingDirectory(this, tr("Trained run folder"),
                                                          m_runDir->text().isEmpty() ? FileDialogFolder::start(QStringLiteral("runFolder")) : m_runDir->text());
    if (!dir.isEmpty())
        FileDialogFolder::remember(QStringLiteral("runFolder"), QFileInfo(dir).absolutePath());
    if (!dir.isEmpty())
        m_runDir->setText(dir);
}

bool EvaluationDock::exportTo(const QString &path)
{
    m_lastError.clear();
    if (m_model->table().isEmpty()) {
        m_lastError = tr("The comparison table is empty: evaluate first");
        return false;
    }
    try {
        m_model->table().write(path, ComparisonTable::formatForPath(path));
    } catch (const PatrolError &e) {
        m_lastError = e.message();
        return false;
    }
    m_status->setText(tr("Exported to %1").arg(QDir::toNativeSeparators(path)));
    return true;
}

void EvaluationDock::exportAs(ComparisonTable::Format format)
{
    if (!m_showDialogs)
        return; // tests call exportTo()
    QString filter, suffix;
    switch (format) {
    case ComparisonTable::Format::Csv:
        filter = tr("CSV (*.csv)");
        suffix = QStringLiteral(".csv");
        break;
    case ComparisonTable::Format::Markdown:
        filter = tr("Markdown (*.md)");
        suffix = QStringLiteral(".md");
        break;
    case ComparisonTable::Format::Latex:
        filter = tr("LaTeX (*.tex)");
        suffix = QStringLiteral(".tex");
        break;
    }
    QString path = QFileDialog::getSaveFileName(this, tr("Export comparison table"), FileDialogFolder::startFile(QStringLiteral("table"), QStringLiteral("comparison") + suffix), filter);
    FileDialogFolder::remember(QStringLiteral("table"), path);
    if (path.isEmpty())
        return;
    if (!path.endsWith(suffix, Qt::CaseInsensitive))
        path += suffix;
    if (!exportTo(path))
        QMessageBox::warning(this, tr("Export comparison table"), m_lastError);
}

void EvaluationDock::updatePlot()
{
    // One group per ψ (x = 1..4), one bar per row of the table, in the table's order and colours.
    m_plot->clearPlottables();
    const auto &rows = m_model->table().rows();
    const int count = static_cast<int>(rows.size());
    if (count > 0) {
        auto *group = new QCPBarsGroup(m_plot);
        group->setSpacingType(QCPBarsGroup::stAbsolute);
        group->setSpacing(1);
        const double width = 0.8 / count;
        for (int r = 0; r < count; ++r) {
            const ComparisonRow &row = rows[static_cast<size_t>(r)];
            auto *bars = new QCPBars(m_plot->xAxis, m_plot->yAxis);
            const QString method = m_model->data(m_model->index(r, ComparisonTableModel::MethodColumn)).toString();
            const QString start = ComparisonTableModel::startText(row.init);
            const bool noLos = row.losLabel == QLatin1String("Greedy") || row.losLabel == QLatin1String("Mix");
            bars->setName(noLos ? tr("%1, %2, N=%3").arg(method, start).arg(row.agents)
                                                                  : tr("%1 L=%2, %3, N=%4").arg(method, row.losLabel, start).arg(row.agents));
            const QColor colour = QColor::fromHsv((r * 360 / std::max(count, 1) + 210) % 360, 170, 210);
            bars->setBrush(colour);
            bars->setPen(colour.darker(130));
            bars->setWidth(width);
            QVector<double> keys, values;
            for (int k = 0; k < 4; ++k) {
                if (row.w[static_cast<size_t>(k)]) {
                    keys << k + 1;
                    values << *row.w[static_cast<size_t>(k)];
                }
            }
            bars->setData(keys, values, true);
            bars->setBarsGroup(group);
        }
    }
    m_plot->legend->setVisible(count > 0);
    m_plot->replot(QCustomPlot::rpQueuedReplot);
}

void EvaluationDock::updateEnabled()
{
    m_evaluate->setEnabled(!m_task->isRunning() && m_cells != nullptr);
    m_cancel->setEnabled(m_task->isRunning());
    for (QWidget *w : {static_cast<QWidget *>(m_episodes), static_cast<QWidget *>(m_start), static_cast<QWidget *>(m_agents),
                       static_cast<QWidget *>(m_los), static_cast<QWidget *>(m_runDir), static_cast<QWidget *>(m_browse),
                       static_cast<QWidget *>(m_best), static_cast<QWidget *>(m_planner),
                       static_cast<QWidget *>(m_randomised)})
        w->setEnabled(!m_task->isRunning());
    m_target->setEnabled(!m_task->isRunning() && m_randomised->isChecked());
    for (QPushButton *b : m_exportButtons)
        b->setEnabled(!m_model->table().isEmpty());
    m_clear->setEnabled(!m_task->isRunning() && !m_model->table().isEmpty());
}

} // namespace patrol::studio
