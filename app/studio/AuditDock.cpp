#include "AuditDock.h"

#include "FileDialogFolder.h"
#include "AuditTableRows.h"
#include "RandomisedPlannerControls.h"
#include "ZoneImportDialog.h"

#include "FlowLayout.h"

#include "Feedback.h"
#include "PatrolError.h"
#include "QCustomPlotSupport.h"
#include "audit/AreaLayer.h"
#include "audit/AuditMetrics.h"
#include "audit/FeedbackLoop.h"
#include "plan/FeedbackPolicy.h"
#include "env/CoverageMetrics.h"
#include "env/EvaluationRunner.h"
#include "env/PatrolGraph.h"
#include "eval/EpisodeReplay.h"
#include "eval/PolicyChoice.h"
#include "learn/RunSummary.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QListWidget>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QSignalBlocker>
#include <QTabWidget>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <functional>

namespace patrol::studio {

namespace {

QColor policyColour(int k, int count)
{
    return QColor::fromHsv((k * 360 / std::max(count, 1) + 210) % 360, 190, 200);
}

QCustomPlot *newAuditPlot(QWidget *parent, const QString &xLabel, const QString &yLabel)
{
    auto *plot = new QCustomPlot(parent);
    plot->xAxis->setLabel(xLabel);
    plot->yAxis->setLabel(yLabel);
    plot->legend->setVisible(true);
    plot->legend->setFont(QFont(plot->font().family(), 8));
    // The legend goes under the axes, one entry a row, so that it never covers a curve, nor
    // widens the dock with two long policy names side by side.
    plot->plotLayout()->addElement(1, 0, plot->legend);
    plot->plotLayout()->setRowStretchFactor(1, 0.001);
    plot->legend->setWrap(1);
    plot->legend->setFillOrder(QCPLayoutGrid::foColumnsFirst);
    plot->legend->setBorderPen(Qt::NoPen);
    plot->setMinimumHeight(200);
    return plot;
}

// The episodes of one policy on `graph`, with the visited sets §6.1 records.
struct AuditedRuns
{
    QString name;
    std::vector<EpisodeRun> runs;
    ScenarioConfig scenario;
    RouteKind routes = RouteKind::PostStep;
    bool deterministicSingleRun = false;
};

AuditedRuns evaluatePolicy(const PatrolGraph &graph, const PolicyChoice &choice, const QString &name, const AuditRequest &request, Feedback *feedback)
{
    choice.scenario.validate(graph.zoneNodeCount());
    const EvaluationRequest evaluation = choice.evaluationRequest(request.seed, request.episodes);
    EvaluationResult result = EvaluationRunner::run(graph, evaluation, *choice.policy, feedback);
    return {name, std::move(result.runs), result.scenario, result.routes, result.deterministicSingleRun};
}

} // namespace

AuditDock::AuditDock(QWidget *parent)
    : QDockWidget(tr("Audit"), parent)
{
    setObjectName(QStringLiteral("AuditDock"));
    auto *body = new QWidget(this);
    auto *layout = new QVBoxLayout(body);
    auto *form = new QFormLayout;
    form->setRowWrapPolicy(QFormLayout::WrapLongRows); // long labels (Spanish) must not widen the dock
    m_start = new QComboBox(body);
    m_start->setObjectName(QStringLiteral("auditStart"));
    m_start->addItem(tr("best (highest σ)"), int(StartMode::Best));
    m_start->addItem(tr("random"), int(StartMode::Random));
    m_start->setToolTip(tr("Where the patrols start: the N highest-σ cells, or random cells"));
    form->addRow(tr("&Start:"), m_start);
    m_agents = new QSpinBox(body);
    m_agents->setObjectName(QStringLiteral("auditAgents"));
    m_agents->setRange(1, PatrolGraph::kBestStartCount);
    m_agents->setValue(5);
    m_agents->setToolTip(tr("Number of patrols N of the greedy (a trained run keeps its own)"));
    form->addRow(tr("&Patrols (N):"), m_agents);
    m_episodes = new QSpinBox(body);
    m_episodes->setObjectName(QStringLiteral("auditEpisodes"));
    m_episodes->setRange(1, 100000);
    m_episodes->setValue(100);
    m_episodes->setToolTip(tr("Shifts recorded per policy (the greedy from the best start is fixed and plays once)"));
    form->addRow(tr("S&hifts:"), m_episodes);
    m_rounds = new QSpinBox(body);
    m_rounds->setObjectName(QStringLiteral("auditRounds"));
    m_rounds->setRange(0, 1000);
    m_rounds->setValue(10);
    m_rounds->setSpecialValueText(tr("off"));
    m_rounds->setToolTip(tr("Rounds of the feedback loop: each re-estimates the crime map from what the patrols saw and re-plans"));
    form->addRow(tr("&Feedback rounds:"), m_rounds);
    m_feedbackPolicy = new QComboBox(body);
    m_feedbackPolicy->setObjectName(QStringLiteral("auditFeedbackPolicy"));
    m_feedbackPolicy->addItem(tr("greedy"), QStringLiteral("greedy"));
    m_feedbackPolicy->addItem(tr("planner"), QStringLiteral("planner"));
    m_feedbackPolicy->setToolTip(tr("Who re-plans each round on the estimated map: the greedy, or the planner "
                                    "(the most estimated crime in the top 20 % cells)"));
    form->addRow(tr("Re-&planned by:"), m_feedbackPolicy);
    connect(m_rounds, &QSpinBox::valueChanged, this, [this](int rounds) { m_feedbackPolicy->setEnabled(rounds > 0); });
    m_runsFiles = new QListWidget(body);
    m_runsFiles->setObjectName(QStringLiteral("auditRunsFiles"));
    m_runsFiles->setMaximumHeight(60);
    m_runsFiles->setToolTip(tr("Recorded shifts of other policies (patrol evaluate --runs files), one column each"));
    form->addRow(tr("Runs files:"), m_runsFiles);
    auto *runsButtons = new QHBoxLayout;
    m_addRuns = new QPushButton(tr("Add…"), body);
    m_removeRuns = new QPushButton(tr("Remove"), body);
    runsButtons->addWidget(m_addRuns);
    runsButtons->addWidget(m_removeRuns);
    runsButtons->addStretch();
    form->addRow(QString(), runsButtons);
    auto *areasRow = new QHBoxLayout;
    m_areasLabel = new QLabel(tr("none"), body);
    m_areasLabel->setObjectName(QStringLiteral("auditAreas"));
    m_areasLabel->setWordWrap(true);
    m_chooseAreas = new QPushButton(tr("Choose…"), body);
    m_chooseAreas->setToolTip(tr("A polygon layer of neighbourhoods or beats with a numeric attribute such as the population"));
    m_clearAreas = new QPushButton(tr("Clear"), body);
    areasRow->addWidget(m_areasLabel, 1);
    areasRow->addWidget(m_chooseAreas);
    areasRow->addWidget(m_clearAreas);
    form->addRow(tr("Areas:"), areasRow);
    // The target's label is short: the row fits a laptop's dock (the tooltip says more).
    auto *randomised = new RandomisedPlannerControls(QStringLiteral("audit"),
                                                     tr("Also audit the shifts drawn from a mix of near-optimal plans, and plot what each "
                                                        "coverage target costs in predictability (Trade-off tab)"),
                                                     tr("Tar&get:"), body);
    m_randomised = randomised->checkBox();
    m_target = randomised->targetSpin();
    form->addRow(randomised); // the full width: on one line in a laptop's dock
    m_randomisedConfig = RandomisedPlannerControls::studioConfig();
    layout->addLayout(form);

    auto *actions = new QHBoxLayout;
    m_audit = new QPushButton(tr("A&udit"), body);
    m_audit->setObjectName(QStringLiteral("auditButton"));
    m_audit->setToolTip(tr("Audit the greedy, the project's trained runs and the runs files side by side"));
    m_cancel = new QPushButton(tr("Cancel"), body);
    m_cancel->setObjectName(QStringLiteral("auditCancel"));
    m_progress = new QProgressBar(body);
    m_progress->setRange(0, 100);
    m_progress->setValue(0);
    actions->addWidget(m_audit);
    actions->addWidget(m_cancel);
    actions->addWidget(m_progress, 1);
    layout->addLayout(actions);
    m_status = new QLabel(body);
    m_status->setWordWrap(true);
    layout->addWidget(m_status);

    auto *mapRow = new QFormLayout;
    m_mapPolicy = new QComboBox(body);
    m_mapPolicy->setObjectName(QStringLiteral("auditMapPolicy"));
    m_mapPolicy->setToolTip(tr("The policy the map's Dosage and Observer exposure layers show (Layers dock)"));
    mapRow->addRow(tr("On the &map:"), m_mapPolicy);
    layout->addLayout(mapRow);

    // Table and plots on tabs of their own: each gets the dock's full height on a 1366 x 768 screen.
    m_tabs = new QTabWidget(body);
    m_tabs->setObjectName(QStringLiteral("auditTabs"));
    m_tabs->setUsesScrollButtons(true);
    m_tabs->setElideMode(Qt::ElideRight);
    m_table = new QTableWidget(m_tabs);
    m_table->setObjectName(QStringLiteral("auditTable"));
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_table->horizontalHeader()->setMinimumSectionSize(48);
    m_table->verticalHeader()->hide();
    m_table->verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_table->setWordWrap(true);
    m_table->setMinimumHeight(160);
    m_lorenz = newAuditPlot(m_tabs, tr("share of the cells, least patrolled first"), tr("share of patrol time"));
    m_lorenz->setObjectName(QStringLiteral("auditLorenz"));
    m_lorenz->xAxis->setRange(0.0, 1.0);
    m_lorenz->yAxis->setRange(0.0, 1.0);
    m_drift = newAuditPlot(m_tabs, tr("round"), tr("drift from the true crime map"));
    m_drift->setObjectName(QStringLiteral("auditDrift"));
    m_tabs->addTab(m_table, tr("Numbers"));
    m_tabs->addTab(m_lorenz, tr("Lorenz curves"));
    m_tabs->addTab(m_drift, tr("Feedback loop"));
    auto *tradeOffPage = new QWidget(m_tabs);
    auto *tradeOffLayout = new QVBoxLayout(tradeOffPage);
    tradeOffLayout->setContentsMargins(0, 0, 0, 0);
    auto *psiRow = new FlowLayout;
    m_tradeOffPsi = new QComboBox(tradeOffPage);
    m_tradeOffPsi->setObjectName(QStringLiteral("auditTradeOffPsi"));
    for (const int psi : CoverageMetrics::kPsi)
        m_tradeOffPsi->addItem(tr("Top %1 %").arg(psi), psi);
    m_tradeOffPsi->setCurrentIndex(2); // ψ = 10
    m_tradeOffPsi->setToolTip(tr("The hot spots whose coverage W is plotted: the ψ % highest-σ cells"));
    auto *psiLabel = new QLabel(tr("Co&verage of:"), tradeOffPage);
    psiLabel->setBuddy(m_tradeOffPsi);
    psiRow->addWidget(psiLabel);
    psiRow->addWidget(m_tradeOffPsi);
    tradeOffLayout->addLayout(psiRow);
    m_tradeOffPlot = newAuditPlot(tradeOffPage, tr("Positional predictability (1 = fully predictable)"), QString());
    m_tradeOffPlot->setObjectName(QStringLiteral("auditTradeOff"));
    m_tradeOffPlot->xAxis->setRange(0.0, 1.05);
    m_tradeOffPlot->yAxis->setRange(0.0, 1.05);
    // With the ψ row as tall as the other tabs' plots: the tabs share one height, and a taller one
    // made the dock scroll at 768 px.
    m_tradeOffPlot->setMinimumHeight(170);
    tradeOffLayout->addWidget(m_tradeOffPlot, 1);
    m_tabs->addTab(tradeOffPage, tr("Trade-off"));
    m_tabs->setTabToolTip(3, tr("Coverage against predictability: each policy, the deterministic plan and the randomised "
                                "planner at coverage targets 80 % to 100 %"));
    connect(m_tradeOffPsi, &QComboBox::currentIndexChanged, this, &AuditDock::showTradeOff);
    m_tabs->setTabToolTip(1, tr("The share of patrol time the least patrolled cells get: the further below the diagonal, the more concentrated"));
    m_tabs->setTabToolTip(2, tr("The drift of a crime map re-estimated only from what the patrols saw, per round; dashed: with the correction"));
    layout->addWidget(m_tabs, 1);
    setWidget(body);

    connect(m_audit, &QPushButton::clicked, this, &AuditDock::audit);
    connect(m_cancel, &QPushButton::clicked, this, &AuditDock::cancel);
    connect(m_addRuns, &QPushButton::clicked, this, &AuditDock::browseRunsFile);
    connect(m_chooseAreas, &QPushButton::clicked, this, &AuditDock::chooseAreas);
    connect(m_clearAreas, &QPushButton::clicked, this, [this] { setAreas({}, {}, {}, {}); });
    connect(m_removeRuns, &QPushButton::clicked, this, [this] {
        delete m_runsFiles->currentItem();
        updateEnabled();
    });
    connect(m_runsFiles, &QListWidget::currentRowChanged, this, &AuditDock::updateEnabled);
    connect(m_mapPolicy, &QComboBox::currentIndexChanged, this, &AuditDock::selectMapPolicy);
    connect(m_randomised, &QCheckBox::toggled, this, &AuditDock::updateEnabled);
    m_task = new StudioTask<AuditOutcome>(this);
    connect(m_task, &StudioTaskBase::progressChanged, this, [this](double p) {
        m_progress->setValue(static_cast<int>(p));
        Q_EMIT progressChanged(p);
    });
    connect(m_task, &StudioTaskBase::canceled, this, [this] {
        m_progress->setValue(0);
        m_status->setText(tr("Audit canceled"));
        updateEnabled();
        Q_EMIT auditCanceled();
    });
    connect(m_task, &StudioTaskBase::failed, this, [this](const QString &message) {
        m_progress->setValue(0);
        m_status->setText(tr("Audit failed: %1").arg(message));
        updateEnabled();
        Q_EMIT auditFailed(message);
    });
    showAudits();
    updateEnabled();
}

AuditDock::~AuditDock()
{
    m_task->cancelAndWait();
}

void AuditDock::setCells(std::shared_ptr<const CellTable> cells, std::shared_ptr<const PatrolGraph> graph, int epsg, double cellSize)
{
    m_epsg = epsg;
    m_cellSize = cellSize;
    if (cells != m_cells) { // the audits of another grid are stale
        cancel();
        m_audits.clear();
        m_skipped.clear();
        m_points.clear();
        m_tradeOff.clear();
        showAudits();
    }
    m_cells = std::move(cells);
    m_graph = m_cells ? std::move(graph) : nullptr;
    updateEnabled();
}

void AuditDock::setAreas(const QString &path, const QString &layer, const QString &nameField, const QString &weightField)
{
    m_areasPath = path;
    m_areasLayer = layer;
    m_areaField = nameField;
    m_weightField = weightField;
    m_areasLabel->setText(path.isEmpty() ? tr("none") : tr("%1, named by %2, weighed by %3").arg(QFileInfo(path).fileName(), nameField, weightField));
    m_areasLabel->setToolTip(QDir::toNativeSeparators(path));
    updateEnabled();
}

void AuditDock::chooseAreas()
{
    if (!m_showDialogs)
        return; // tests call setAreas()
    const QString path = QFileDialog::getOpenFileName(this, tr("Audit Areas"), FileDialogFolder::start(QStringLiteral("areas")),
                                                      tr("Polygon layers (*.shp *.gpkg *.geojson *.json *.fgb *.kml *.gml);;All files (*)"));
    FileDialogFolder::remember(QStringLiteral("areas"), path);
    if (path.isEmpty())
        return;
    ZoneCatalog catalog;
    try {
        catalog = ZoneCatalog::read(path);
    } catch (const PatrolError &e) {
        Q_EMIT auditFailed(e.message());
        return;
    }
    if (ZoneImportDialog::numericFields(catalog).isEmpty()) {
        Q_EMIT auditFailed(tr("%1: no numeric attribute to weigh the areas by (e.g. a population field)").arg(path));
        return;
    }
    const QString layer = catalog.layer;
    ZoneImportDialog dialog(std::move(catalog), this, ZoneImportDialog::Purpose::Areas);
    if (dialog.exec() == QDialog::Accepted)
        setAreas(path, layer, dialog.nameField(), dialog.weightField());
}

void AuditDock::setTrainedRuns(const QStringList &runDirs)
{
    m_trainedRuns = runDirs;
}

void AuditDock::addRunsFile(const QString &path)
{
    if (!m_runsFiles->findItems(path, Qt::MatchExactly).isEmpty())
        return;
    m_runsFiles->addItem(path);
    updateEnabled();
}

AuditRequest AuditDock::request() const
{
    AuditRequest r;
    r.start = static_cast<StartMode>(m_start->currentData().toInt());
    r.agents = m_agents->value();
    r.episodes = m_episodes->value();
    r.feedbackRounds = m_rounds->value();
    r.feedbackPolicy = m_feedbackPolicy->currentData().toString();
    r.trainedRuns = m_trainedRuns;
    r.randomised = m_randomised->isChecked();
    r.randomisedPlan = m_randomisedConfig;
    r.randomisedPlan.target = m_target->value();
    for (int k = 0; k < m_runsFiles->count(); ++k)
        r.runsFiles << m_runsFiles->item(k)->text();
    r.areasPath = m_areasPath;
    r.areasLayer = m_areasLayer;
    r.areaField = m_areaField;
    r.weightField = m_weightField;
    r.epsg = m_epsg;
    r.cellSize = m_cellSize;
    return r;
}

AuditOutcome AuditDock::run(const CellTable &cells, const PatrolGraph &graph, const AuditRequest &request, Feedback *feedback)
{
    AuditOutcome outcome;
    std::optional<AreaLayer> areas;
    if (!request.areasPath.isEmpty())
        areas = AreaLayer::read(request.areasPath, request.areaField, request.weightField, cells, request.epsg, request.cellSize, request.areasLayer);
    const int policies = 1 + (request.randomised ? 1 : 0) + static_cast<int>(request.trainedRuns.size() + request.runsFiles.size());
    int stage = 0;
    // Each policy is one stage: its shifts, then its feedback loop.
    const auto auditStage = [&](AuditedRuns runs, bool evaluated) {
        const double from = 100.0 * stage / policies;
        const double to = 100.0 * (stage + 1) / policies;
        ++stage;
        if (feedback->isCanceled())
            throw PatrolError(QStringLiteral("cancelled"));
        for (EpisodeRun &run : runs.runs)
            if (run.visited.empty())
                run.visited = CoverageMetrics::visitedNodes(run.routes, graph.nodeCount());
        outcome.points.push_back(TradeOffPoint::of(graph, runs.runs, runs.scenario, runs.routes, runs.deterministicSingleRun, runs.name));
        PolicyAudit audit = AuditMetrics::compute(graph, runs.runs, runs.scenario, runs.routes, runs.deterministicSingleRun, runs.name);
        if (areas)
            audit.areas = areas->shares(audit.patrolShare, audit.crimeShare, graph.zoneNodes());
        if (request.feedbackRounds > 0 && !runs.runs.empty()) {
            FeedbackSettings settings;
            settings.rounds = request.feedbackRounds;
            settings.seed = request.seed;
            settings.policy = request.feedbackPolicy;
            const PlannedShift first{{runs.runs.front()}, runs.routes};
            const auto loop = feedback->child(evaluated ? from + 0.7 * (to - from) : from, to);
            audit.feedback = FeedbackLoop::run(cells, runs.scenario.skipEdgesTowardNodeZero,
                                               FeedbackPolicy::planner(settings.policy, runs.scenario, runs.routes), settings, &first, loop.get());
        }
        if (feedback->isCanceled())
            throw PatrolError(QStringLiteral("cancelled"));
        feedback->setProgress(to);
        outcome.audits.push_back(std::move(audit));
    };
    const auto evaluationStage = [&]() {
        const double from = 100.0 * stage / policies;
        const double to = 100.0 * (stage + 1) / policies;
        return feedback->child(from, request.feedbackRounds > 0 ? from + 0.7 * (to - from) : to);
    };

    ScenarioConfig scenario;
    scenario.agents = request.agents;
    scenario.start = request.start;
    {
        const PolicyChoice greedy = PolicyChoice::greedy(scenario);
        const QString name = request.start == StartMode::Best ? tr("Greedy, best start") : tr("Greedy, random start");
        const auto child = evaluationStage();
        auditStage(evaluatePolicy(graph, greedy, name, request, child.get()), true);
    }
    if (request.randomised) {
        RandomisedPlanRequest plan;
        plan.scenario = scenario;
        plan.config = request.randomisedPlan;
        plan.episodes = request.episodes;
        plan.seed = request.seed;
        try {
            const auto child = evaluationStage();
            const RandomisedPlanReport report = RandomisedPlanner::plan(graph, plan, child.get());
            const EvaluationResult &drawn = report.evaluation;
            const QString name = tr("Randomised planner (%1 %)").arg(std::lround(100.0 * plan.config.target));
            // The curve first: the audit stage takes the drawn episodes.
            outcome.tradeOff = RandomisedPlanner::tradeOff(graph, report, {kTradeOffTargets.begin(), kTradeOffTargets.end()});
            for (TradeOffPoint &point : outcome.tradeOff) // named as the plot and the report show them
                point.policy = point.target ? tr("Randomised planner") : tr("Deterministic plan");
            auditStage({name, drawn.runs, drawn.scenario, drawn.routes, drawn.deterministicSingleRun}, true);
        } catch (const PatrolError &e) {
            if (feedback->isCanceled())
                throw;
            outcome.skipped << tr("Randomised planner: %1").arg(e.message()); // e.g. a start it cannot mix
            ++stage;
        }
    }
    for (const QString &dir : request.trainedRuns) {
        try {
            const RunSummary summary = RunSummary::read(dir);
            ScenarioConfig trainedScenario = summary.scenario;
            trainedScenario.start = request.start;
            const PolicyChoice choice = PolicyChoice::trained(PolicySpec::trained(dir), trainedScenario, graph);
            const QString name = QStringLiteral("%1 L=%2 N=%3 (%4)").arg(summary.algorithmName()).arg(summary.scenario.lineOfSight).arg(summary.scenario.agents).arg(summary.name);
            const auto child = evaluationStage();
            auditStage(evaluatePolicy(graph, choice, name, request, child.get()), true);
        } catch (const PatrolError &e) {
            if (feedback->isCanceled())
                throw;
            outcome.skipped << e.message(); // a run of another grid or without a checkpoint
            ++stage;
        }
    }
    for (const QString &path : request.runsFiles) {
        EpisodeReplay::RunsFile file = EpisodeReplay::readRunsJson(path);
        if (file.episodes.empty())
            throw PatrolError(QStringLiteral("%1: field \"episodes\": the file records no episode").arg(path));
        for (size_t k = 0; k < file.episodes.size(); ++k)
            EpisodeReplay::checkRun(graph, file.scenario, file.episodes[k], file.routes, QStringLiteral("%1: episodes[%2]").arg(path).arg(k));
        const QString name = QStringLiteral("%1 (%2)").arg(file.policy.isEmpty() ? tr("runs") : file.policy, QFileInfo(path).completeBaseName());
        auditStage({name, std::move(file.episodes), file.scenario, file.routes, file.deterministicSingleRun}, false);
    }
    return outcome;
}

void AuditDock::audit()
{
    if (m_task->isRunning() || !m_cells || m_cells->size() == 0)
        return;
    const AuditRequest r = request();
    const std::shared_ptr<const CellTable> cells = m_cells;
    const std::shared_ptr<const PatrolGraph> graph = m_graph;
    m_task->startJob([cells, graph, r](Feedback *feedback) {
        const std::shared_ptr<const PatrolGraph> own = graph ? nullptr : std::make_shared<const PatrolGraph>(*cells);
        return run(*cells, graph ? *graph : *own, r, feedback);
    },
                     [this](AuditOutcome outcome) {
                         m_audits = std::move(outcome.audits);
                         m_skipped = std::move(outcome.skipped);
                         m_points = std::move(outcome.points);
                         m_tradeOff = std::move(outcome.tradeOff);
                         m_progress->setValue(100);
                         QString text = tr("Policies audited: %1").arg(m_audits.size());
                         if (!m_skipped.isEmpty())
                             text += QLatin1Char('\n') + tr("Not audited: %1").arg(m_skipped.join(QStringLiteral("; ")));
                         m_status->setText(text);
                         showAudits();
                         updateEnabled();
                         Q_EMIT auditFinished();
                     });
    m_progress->setValue(0);
    m_status->setText(tr("Auditing…"));
    updateEnabled();
    Q_EMIT auditStarted();
}

void AuditDock::cancel()
{
    m_task->cancel();
}

void AuditDock::browseRunsFile()
{
    if (!m_showDialogs)
        return; // tests call addRunsFile()
    const QStringList paths = QFileDialog::getOpenFileNames(this, tr("Add runs files"), FileDialogFolder::start(QStringLiteral("runsFiles")), tr("Runs files (*.json)"));
    if (!paths.isEmpty())
        FileDialogFolder::remember(QStringLiteral("runsFiles"), paths.first());
    for (const QString &path : paths)
        addRunsFile(path);
}

void AuditDock::showAudits()
{
    const bool withFeedback = std::any_of(m_audits.begin(), m_audits.end(), [](const PolicyAudit &a) { return a.feedback.has_value(); });
    const std::vector<AuditTableRows::Row> rows = AuditTableRows::rows(withFeedback, m_audits.empty() ? std::vector<AreaShare>{} : m_audits.front().areas);
    const int count = static_cast<int>(m_audits.size());
    m_table->clear();
    m_table->setRowCount(static_cast<int>(rows.size()));
    // Column 0: the label, which wraps; then one column per policy, as wide as its numbers.
    m_table->setColumnCount(count + 1);
    QStringList header{QString()};
    for (const PolicyAudit &a : m_audits) // narrow columns: the name wraps, a word a line
        header << QString(a.name).replace(QLatin1Char(' '), QLatin1Char('\n'));
    m_table->setHorizontalHeaderLabels(header);
    m_table->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
    for (int r = 0; r < static_cast<int>(rows.size()); ++r) {
        const AuditTableRows::Row &row = rows[static_cast<size_t>(r)];
        auto *label = new QTableWidgetItem(row.label);
        label->setToolTip(row.tooltip);
        m_table->setItem(r, 0, label);
        for (int c = 0; c < count; ++c) {
            auto *item = new QTableWidgetItem(row.value(m_audits[static_cast<size_t>(c)]));
            item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
            item->setToolTip(row.tooltip);
            m_table->setItem(r, c + 1, item);
        }
    }

    {
        const QSignalBlocker block(m_mapPolicy);
        m_mapPolicy->clear();
        for (const PolicyAudit &a : m_audits)
            m_mapPolicy->addItem(a.name);
    }
    selectMapPolicy(m_audits.empty() ? -1 : 0);

    m_lorenz->clearGraphs();
    QCPGraph *equality = m_lorenz->addGraph();
    equality->setName(tr("equal time on every cell"));
    equality->setPen(QPen(Qt::gray, 1.0, Qt::DashLine));
    equality->setData(QVector<double>{0.0, 1.0}, QVector<double>{0.0, 1.0});
    m_drift->clearGraphs();
    int maxRound = 1;
    double maxDrift = 0.0;
    for (int k = 0; k < count; ++k) {
        const PolicyAudit &a = m_audits[static_cast<size_t>(k)];
        const QColor colour = policyColour(k, count);
        QCPGraph *curve = m_lorenz->addGraph();
        curve->setName(tr("%1 (Gini %2)").arg(a.name, AuditTableRows::value(a.gini)));
        curve->setPen(QPen(colour, 1.8));
        QVector<double> x, y;
        for (const LorenzPoint &p : a.lorenz) {
            x << p.cellShare;
            y << p.timeShare;
        }
        curve->setData(x, y, true);
        if (!a.feedback)
            continue;
        const auto addDrift = [&](const std::vector<double> &drift, const QString &name, Qt::PenStyle style) {
            QCPGraph *g = m_drift->addGraph();
            g->setName(name);
            g->setPen(QPen(colour, 1.6, style));
            QVector<double> rx, ry;
            for (size_t r = 0; r < drift.size(); ++r) {
                rx << static_cast<double>(r);
                ry << drift[r];
                maxDrift = std::max(maxDrift, drift[r]);
            }
            g->setData(rx, ry, true);
            maxRound = std::max(maxRound, static_cast<int>(drift.size()) - 1);
        };
        addDrift(a.feedback->drift, a.name, Qt::SolidLine);
        addDrift(a.feedback->driftCorrected, tr("%1, corrected").arg(a.name), Qt::DashLine);
    }
    m_drift->xAxis->setRange(0.0, maxRound);
    m_drift->yAxis->setRange(0.0, std::max(0.05, maxDrift * 1.1));
    m_drift->legend->setVisible(m_drift->graphCount() > 0);
    m_lorenz->replot(QCustomPlot::rpQueuedReplot);
    m_drift->replot(QCustomPlot::rpQueuedReplot);
    showTradeOff();
}

void AuditDock::showTradeOff()
{
    const int psi = m_tradeOffPsi->currentData().toInt();
    const auto k = static_cast<size_t>(std::max(0, m_tradeOffPsi->currentIndex()));
    m_tradeOffPlot->clearGraphs();
    m_tradeOffPlot->clearItems();
    m_tradeOffPlot->yAxis->setLabel(tr("Coverage W%1").arg(psi));
    // Labels of points at about the same place are stacked downwards, a line each, not drawn over each other.
    std::vector<std::pair<double, double>> placed;
    const auto label = [this, &placed](double x, double y, const QString &text, const QColor &colour) {
        const auto near = std::count_if(placed.begin(), placed.end(), [x, y](const std::pair<double, double> &p) {
            return std::abs(p.first - x) < 0.3 && std::abs(p.second - y) < 0.1; // a label is wide and a line high
        });
        placed.emplace_back(x, y);
        auto *item = new QCPItemText(m_tradeOffPlot);
        item->position->setType(QCPItemPosition::ptPlotCoords);
        item->position->setCoords(x, y);
        // Right of the point, or left of it near the right edge, so that the text stays on the plot.
        const bool left = x > 0.6;
        item->setPositionAlignment((left ? Qt::AlignRight : Qt::AlignLeft) | Qt::AlignTop);
        item->setTextAlignment(left ? Qt::AlignRight : Qt::AlignLeft);
        item->setPadding(QMargins(left ? 0 : 6, 3 + 12 * static_cast<int>(near), left ? 6 : 0, 0));
        item->setText(text);
        item->setColor(colour.darker(130));
        item->setFont(QFont(m_tradeOffPlot->font().family(), 8));
        item->setClipToAxisRect(false);
    };
    const auto addPoints = [&](const std::vector<TradeOffPoint> &points, const QString &name, const QColor &colour, bool joined,
                               QCPScatterStyle::ScatterShape shape) {
        QVector<double> x, y;
        for (const TradeOffPoint &p : points) {
            if (!p.w[k])
                continue; // |Top_ψ| = 0: nothing to plot
            x << p.predictability;
            y << *p.w[k];
        }
        QCPGraph *g = m_tradeOffPlot->addGraph();
        g->setName(name);
        g->setPen(QPen(colour, 1.6));
        g->setLineStyle(joined ? QCPGraph::lsLine : QCPGraph::lsNone);
        g->setScatterStyle(QCPScatterStyle(shape, colour, colour, 8));
        g->setData(x, y, true); // the curve in the order of its targets, not sorted by x
        return g;
    };
    const int count = static_cast<int>(m_points.size());
    for (int p = 0; p < count; ++p) {
        const TradeOffPoint &point = m_points[static_cast<size_t>(p)];
        const QColor colour = policyColour(p, count);
        // Named beside its dot: the legend keeps the plan and the curve only, and the axes their height.
        addPoints({point}, point.policy, colour, false, QCPScatterStyle::ssDisc)->removeFromLegend();
        if (point.w[k])
            label(point.predictability, *point.w[k], point.policy, colour);
    }
    if (!m_tradeOff.empty()) {
        const TradeOffPoint &fixed = m_tradeOff.front();
        addPoints({fixed}, tr("Deterministic plan"), Qt::black, false, QCPScatterStyle::ssSquare);
        if (fixed.w[k])
            label(fixed.predictability, *fixed.w[k], tr("Deterministic plan"), Qt::black);
        const std::vector<TradeOffPoint> mixes(m_tradeOff.begin() + 1, m_tradeOff.end());
        const QColor mixColour(200, 80, 30);
        addPoints(mixes, tr("Randomised planner, targets 80–100 %"), mixColour, true, QCPScatterStyle::ssDiamond);
        // One label for the targets that land on the same point ("80, 90 %").
        for (size_t m = 0; m < mixes.size();) {
            size_t end = m + 1;
            const auto same = [&](const TradeOffPoint &a, const TradeOffPoint &b) {
                return a.w[k] && b.w[k] && std::abs(a.predictability - b.predictability) < 1e-3 && std::abs(*a.w[k] - *b.w[k]) < 1e-3;
            };
            while (end < mixes.size() && same(mixes[m], mixes[end]))
                ++end;
            QStringList targets;
            for (size_t j = m; j < end; ++j)
                if (mixes[j].target)
                    targets << QString::number(std::lround(100.0 * *mixes[j].target));
            if (mixes[m].w[k] && !targets.isEmpty())
                label(mixes[m].predictability, *mixes[m].w[k], tr("target %1 %").arg(targets.join(QStringLiteral(", "))), mixColour);
            m = end;
        }
    }
    m_tradeOffPlot->legend->setVisible(m_tradeOffPlot->graphCount() > 0);
    m_tradeOffPlot->replot(QCustomPlot::rpQueuedReplot);
}

std::vector<TradeOffPoint> AuditDock::reportTradeOff() const
{
    if (m_tradeOff.empty())
        return {};
    std::vector<TradeOffPoint> points = m_points;
    points.insert(points.end(), m_tradeOff.begin(), m_tradeOff.end());
    return points;
}

void AuditDock::selectMapPolicy(int index)
{
    if (m_mapPolicy->currentIndex() != index) {
        const QSignalBlocker block(m_mapPolicy);
        m_mapPolicy->setCurrentIndex(index);
    }
    std::shared_ptr<const PolicyAudit> audit;
    if (index >= 0 && index < static_cast<int>(m_audits.size()))
        audit = std::make_shared<const PolicyAudit>(m_audits[static_cast<size_t>(index)]);
    if (!audit && !m_mapAudit)
        return;
    m_mapAudit = std::move(audit);
    Q_EMIT mapAuditChanged(m_mapAudit);
}

void AuditDock::updateEnabled()
{
    const bool running = m_task->isRunning();
    m_audit->setEnabled(!running && m_cells && m_cells->size() > 0);
    m_cancel->setEnabled(running);
    for (QWidget *w : {static_cast<QWidget *>(m_start), static_cast<QWidget *>(m_agents), static_cast<QWidget *>(m_episodes),
                       static_cast<QWidget *>(m_rounds), static_cast<QWidget *>(m_addRuns), static_cast<QWidget *>(m_chooseAreas),
                       static_cast<QWidget *>(m_randomised)})
        w->setEnabled(!running);
    m_target->setEnabled(!running && m_randomised->isChecked());
    m_clearAreas->setEnabled(!running && !m_areasPath.isEmpty());
    m_removeRuns->setEnabled(!running && m_runsFiles->currentItem() != nullptr);
}

} // namespace patrol::studio
