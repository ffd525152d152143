#include "StudyDock.h"

#include "RandomisedPlannerControls.h"
#include "CellTable.h"
#include "ComparisonTableModel.h"
#include "EvaluationDock.h"
#include "Feedback.h"
#include "PatrolError.h"
#include "QCustomPlotSupport.h"
#include "env/PatrolGraph.h"
#include "learn/RunSummary.h"

#include <QCryptographicHash>

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>

namespace patrol::studio {

namespace {

const QColor kColours[4]{QColor(0x1f, 0x77, 0xb4), QColor(0xff, 0x7f, 0x0e), QColor(0x2c, 0xa0, 0x2c), QColor(0x94, 0x67, 0xbd)};
const char *const kNames[4]{"W3", "W5", "W10", "W20"};
// One marker shape per trained run (the colour is ψ's, as the greedy curves).
const QCPScatterStyle::ScatterShape kShapes[]{QCPScatterStyle::ssTriangle, QCPScatterStyle::ssSquare, QCPScatterStyle::ssDiamond,
                                              QCPScatterStyle::ssTriangleInverted, QCPScatterStyle::ssCross, QCPScatterStyle::ssStar};

// sha256 of the table as cells.jsonl holds it (config.json's cells.sha256 of a run trained on it).
QString cellsSha256(const CellTable &cells)
{
    return QString::fromLatin1(QCryptographicHash::hash(cells.bodyJsonl(), QCryptographicHash::Sha256).toHex());
}

} // namespace

StudyDock::StudyDock(QWidget *parent)
    : QDockWidget(tr("Patrol Count"), parent)
{
    setObjectName(QStringLiteral("StudyDock"));
    auto *content = new QWidget(this);
    auto *layout = new QVBoxLayout(content);
    auto *form = new QFormLayout;
    auto *range = new QHBoxLayout;
    m_min = new QSpinBox(content);
    m_max = new QSpinBox(content);
    m_min->setRange(1, PatrolGraph::kBestStartCount);
    m_max->setRange(2, PatrolGraph::kBestStartCount);
    m_min->setValue(1);
    m_max->setValue(10);
    m_min->setPrefix(tr("from N = "));
    m_max->setPrefix(tr("to "));
    range->addWidget(m_min);
    range->addWidget(m_max);
    form->addRow(tr("Patrols:"), range);
    m_start = new QComboBox(content);
    m_start->addItem(tr("best (highest σ)"), int(StartMode::Best));
    m_start->addItem(tr("random"), int(StartMode::Random));
    form->addRow(tr("S&tart:"), m_start);
    m_episodes = new QSpinBox(content);
    m_episodes->setRange(1, 100000);
    m_episodes->setValue(100);
    m_episodes->setToolTip(tr("Episodes per N from a random start (the greedy from the best start is deterministic: 1)"));
    form->addRow(tr("&Episodes:"), m_episodes);
    auto *randomised = new RandomisedPlannerControls(
        QStringLiteral("study"), tr("Also a curve of the randomised planner: at each N, shifts drawn from a mix of near-optimal plans"),
        tr("Tar&get coverage:"), content);
    m_randomised = randomised->checkBox();
    m_target = randomised->targetSpin();
    form->addRow(QString(), randomised);
    m_randomisedConfig = RandomisedPlannerControls::studioConfig();
    layout->addLayout(form);
    auto *buttons = new QHBoxLayout;
    m_run = new QPushButton(tr("&Run Study"), content);
    m_cancel = new QPushButton(tr("&Cancel"), content);
    buttons->addWidget(m_run);
    buttons->addWidget(m_cancel);
    buttons->addStretch();
    layout->addLayout(buttons);
    m_progress = new QProgressBar(content);
    m_progress->setRange(0, 1000);
    layout->addWidget(m_progress);
    m_plot = new QCustomPlot(content);
    m_plot->setMinimumHeight(220);
    m_plot->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
    m_plot->xAxis->setLabel(tr("patrols N"));
    m_plot->yAxis->setLabel(tr("coverage W"));
    m_plot->yAxis->setRange(0, 1.05);
    // The legend under the axes, in one row: inside them it covered the curves' tops, where
    // the coverage of many patrols nears 1.
    m_plot->legend->setVisible(true);
    m_plot->legend->setFont(QFont(m_plot->font().family(), 8));
    m_plot->legend->setBorderPen(Qt::NoPen);
    m_plot->legend->setFillOrder(QCPLayoutGrid::foColumnsFirst);
    m_plot->legend->setWrap(4);
    m_plot->plotLayout()->addElement(1, 0, m_plot->legend);
    m_plot->plotLayout()->setRowStretchFactor(1, 0.001);
    // Graphs 0..3: the curves; 4..7: their knees (one marker each).
    for (int i = 0; i < 4; ++i) {
        QCPGraph *g = m_plot->addGraph();
        g->setName(QLatin1String(kNames[i]));
        g->setPen(QPen(kColours[i], 1.8));
        g->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, 5));
    }
    for (int i = 0; i < 4; ++i) {
        QCPGraph *g = m_plot->addGraph();
        g->setName(tr("knee of %1").arg(QLatin1String(kNames[i])));
        g->setLineStyle(QCPGraph::lsNone);
        g->setPen(QPen(kColours[i], 2.0));
        g->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCircle, 14));
        g->removeFromLegend();
    }
    m_curveGraphs.push_back({m_plot->graph(0), m_plot->graph(1), m_plot->graph(2), m_plot->graph(3)});
    m_kneeGraphs.push_back({m_plot->graph(4), m_plot->graph(5), m_plot->graph(6), m_plot->graph(7)});
    layout->addWidget(m_plot, 1);
    m_knee = new QLabel(content);
    m_knee->setWordWrap(true);
    layout->addWidget(m_knee);
    setWidget(content);

    connect(m_run, &QPushButton::clicked, this, &StudyDock::runStudy);
    connect(m_cancel, &QPushButton::clicked, this, &StudyDock::cancel);
    connect(m_randomised, &QCheckBox::toggled, this, &StudyDock::updateEnabled);
    m_task = new StudioTask<Outcome>(this);
    connect(m_task, &StudioTaskBase::progressChanged, this, [this](double p) { m_progress->setValue(qRound(p * 10.0)); });
    connect(m_task, &StudioTaskBase::canceled, this, [this] {
        updateEnabled();
        m_knee->setText(tr("Study canceled."));
        Q_EMIT studyCanceled();
    });
    connect(m_task, &StudioTaskBase::failed, this, [this](const QString &message) {
        updateEnabled();
        m_knee->setText(message);
        Q_EMIT studyFailed(message);
    });
    updateEnabled();
}

StudyDock::~StudyDock()
{
    m_task->cancelAndWait();
}

void StudyDock::setCells(std::shared_ptr<const CellTable> cells, std::shared_ptr<const PatrolGraph> graph)
{
    if (cells != m_cells)
        cancel();
    m_cells = std::move(cells);
    m_graph = m_cells ? std::move(graph) : nullptr;
    updateEnabled();
}

PatrolCountStudyConfig StudyDock::config() const
{
    PatrolCountStudyConfig c;
    c.minAgents = m_min->value();
    c.maxAgents = m_max->value();
    c.scenario.start = static_cast<StartMode>(m_start->currentData().toInt());
    c.episodes = m_episodes->value();
    return c;
}

bool StudyDock::runStudy()
{
    if (m_task->isRunning() || !m_cells || m_cells->size() == 0)
        return false;
    const PatrolCountStudyConfig c = config();
    try {
        c.validate();
    } catch (const PatrolError &e) {
        m_knee->setText(e.message());
        Q_EMIT studyFailed(e.message());
        return false;
    }
    m_progress->setValue(0);
    const std::shared_ptr<const CellTable> cells = m_cells;
    const std::shared_ptr<const PatrolGraph> sharedGraph = m_graph;
    const QStringList runs = m_trainedRuns;
    std::optional<RandomisedPlanConfig> randomised;
    if (m_randomised->isChecked()) {
        randomised = m_randomisedConfig;
        randomised->target = m_target->value();
    }
    m_task->startJob([cells, sharedGraph, c, runs, randomised](Feedback *feedback) {
        Outcome outcome;
        {
            const std::shared_ptr<const PatrolGraph> ownGraph = sharedGraph ? nullptr : std::make_shared<const PatrolGraph>(*cells);
            const PatrolGraph &graph = sharedGraph ? *sharedGraph : *ownGraph;
            std::vector<StudyMethod> methods{StudyMethod::greedy()};
            // The trained runs of this grid (the cells they were trained on), with a checkpoint.
            const QString sha = runs.isEmpty() ? QString() : cellsSha256(*cells);
            for (const QString &dir : runs) {
                try {
                    const RunSummary run = RunSummary::read(dir);
                    if (!run.hasCheckpoint)
                        outcome.skipped << tr("%1: no checkpoint").arg(run.name);
                    else if (run.cellsSha256 != sha)
                        outcome.skipped << tr("%1: trained on another grid").arg(run.name);
                    else
                        methods.push_back(StudyMethod::trained(
                            QStringLiteral("%1 L=%2 N=%3 (%4)").arg(run.algorithmName()).arg(run.scenario.lineOfSight).arg(run.scenario.agents).arg(run.name),
                            run.runDir, run.scenario));
                } catch (const PatrolError &e) {
                    outcome.skipped << e.message();
                }
            }
            if (randomised)
                methods.push_back(randomisedMethod(*randomised, &outcome.skipped));
            outcome.result = PatrolCountStudy::run(graph, c, methods, feedback);
        }
        return outcome;
    }, [this](Outcome outcome) {
        updateEnabled();
        m_result = std::move(outcome.result);
        m_skipped = std::move(outcome.skipped);
        showResult();
        Q_EMIT studyFinished();
    });
    updateEnabled();
    return true;
}

StudyMethod StudyDock::randomisedMethod(const RandomisedPlanConfig &config, QStringList *skipped)
{
    StudyMethod method;
    method.name = EvaluationDock::randomisedMethod(config.target);
    method.losLabel = QStringLiteral("Mix");
    method.evaluate = [config, skipped](const ScenarioConfig &scenario, const PatrolGraph &graph, uint64_t seed, int episodes,
                                        Feedback *feedback) -> std::optional<EvaluationResult> {
        RandomisedPlanRequest request;
        request.scenario = scenario;
        request.config = config;
        request.episodes = episodes;
        request.seed = seed;
        try {
            return RandomisedPlanner::plan(graph, request, feedback).evaluation;
        } catch (const PatrolError &e) {
            if (feedback && feedback->isCanceled())
                throw;
            // Said once, not once per N.
            const QString why = tr("Randomised planner: %1").arg(e.message());
            if (skipped && !skipped->contains(why))
                skipped->append(why);
            return std::nullopt;
        }
    };
    return method;
}

void StudyDock::cancel()
{
    m_task->cancel();
}

void StudyDock::updateEnabled()
{
    m_run->setEnabled(!m_task->isRunning() && m_cells && m_cells->size() > 0);
    m_cancel->setEnabled(m_task->isRunning());
    m_randomised->setEnabled(!m_task->isRunning());
    m_target->setEnabled(!m_task->isRunning() && m_randomised->isChecked());
}

QCPGraph *StudyDock::curveGraph(int curve, int psi) const
{
    return curve >= 0 && curve < static_cast<int>(m_curveGraphs.size()) && psi >= 0 && psi < 4 ? m_curveGraphs[static_cast<size_t>(curve)][static_cast<size_t>(psi)] : nullptr;
}

QCPGraph *StudyDock::kneeGraph(int curve, int psi) const
{
    return curve >= 0 && curve < static_cast<int>(m_kneeGraphs.size()) && psi >= 0 && psi < 4 ? m_kneeGraphs[static_cast<size_t>(curve)][static_cast<size_t>(psi)] : nullptr;
}

void StudyDock::showResult()
{
    // Graphs of the trained runs of the previous study go; the greedy's (curve 0) are reused.
    for (size_t k = 1; k < m_curveGraphs.size(); ++k)
        for (int i = 0; i < 4; ++i) {
            m_plot->removeGraph(m_curveGraphs[k][static_cast<size_t>(i)]);
            m_plot->removeGraph(m_kneeGraphs[k][static_cast<size_t>(i)]);
        }
    m_curveGraphs.resize(1);
    m_kneeGraphs.resize(1);
    for (int i = 0; i < 4; ++i) {
        m_curveGraphs[0][static_cast<size_t>(i)]->data()->clear();
        m_kneeGraphs[0][static_cast<size_t>(i)]->data()->clear();
    }
    for (size_t k = 1; k < m_result.curves.size(); ++k) {
        const QCPScatterStyle::ScatterShape shape = kShapes[(k - 1) % std::size(kShapes)];
        std::array<QCPGraph *, 4> curve{}, knee{};
        for (int i = 0; i < 4; ++i) {
            QCPGraph *g = m_plot->addGraph();
            g->setPen(QPen(kColours[i], 1.4, Qt::DashLine));
            g->setScatterStyle(QCPScatterStyle(shape, kColours[i], kColours[i], 9));
            g->setName(i == 0 ? tr("%1 (W3…W20)").arg(ComparisonTableModel::methodText(m_result.curves[k].method)) : QString());
            if (i > 0)
                g->removeFromLegend();
            curve[static_cast<size_t>(i)] = g;
            QCPGraph *kg = m_plot->addGraph();
            kg->setLineStyle(QCPGraph::lsNone);
            kg->setPen(QPen(kColours[i], 2.0));
            kg->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCircle, 16));
            kg->removeFromLegend();
            knee[static_cast<size_t>(i)] = kg;
        }
        m_curveGraphs.push_back(curve);
        m_kneeGraphs.push_back(knee);
    }
    QStringList knees, trained, mixed;
    for (size_t k = 0; k < m_result.curves.size(); ++k) {
        const StudyCurve &curve = m_result.curves[k];
        QStringList values;
        for (int i = 0; i < 4; ++i) {
            QVector<double> x, y;
            for (const StudyPoint &p : curve.points) {
                if (p.w[i]) {
                    x << p.agents;
                    y << *p.w[i];
                }
            }
            m_curveGraphs[k][static_cast<size_t>(i)]->setData(x, y, true);
            if (const std::optional<int> knee = curve.knee[i]) {
                for (const StudyPoint &p : curve.points)
                    if (p.agents == *knee && p.w[i])
                        m_kneeGraphs[k][static_cast<size_t>(i)]->setData(QVector<double>{double(*knee)}, QVector<double>{*p.w[i]}, true);
                if (k == 0)
                    knees << tr("%1 at N = %2").arg(QLatin1String(kNames[i])).arg(*knee);
                else
                    values << tr("knee of %1 at N = %2").arg(QLatin1String(kNames[i])).arg(*knee);
            } else if (k == 0) {
                knees << tr("%1: none (more patrols keep paying off)").arg(QLatin1String(kNames[i]));
            }
        }
        if (k == 0)
            continue;
        if (curve.points.empty()) {
            if (curve.losLabel == QLatin1String("Mix"))
                continue; // the randomised planner's reason is among those left out
            trained << tr("%1: not in N = %2…%3").arg(curve.method).arg(m_result.config.agentCounts().front()).arg(m_result.config.agentCounts().back());
            continue;
        }
        QStringList points;
        for (const StudyPoint &p : curve.points)
            points << tr("N = %1: W3 %2").arg(p.agents).arg(p.w[0] ? QString::number(*p.w[0], 'f', 3) : tr("n/a"));
        (curve.losLabel == QLatin1String("Mix") ? mixed : trained) << ComparisonTableModel::methodText(curve.method) + QStringLiteral(": ") + (points + values).join(QStringLiteral(", "));
    }
    m_plot->xAxis->setRange(m_result.config.agentCounts().empty() ? 0.5 : m_result.config.agentCounts().front() - 0.5,
                            m_result.config.agentCounts().empty() ? 10.5 : m_result.config.agentCounts().back() + 0.5);
    m_plot->replot();
    QString text = tr("Knee (circled): %1.").arg(knees.join(QStringLiteral("; ")));
    if (!trained.isEmpty())
        text += QLatin1Char('\n') + tr("Trained runs (each at the N it was trained for): %1.").arg(trained.join(QStringLiteral("; ")));
    if (!mixed.isEmpty())
        text += QLatin1Char('\n') + mixed.join(QStringLiteral("; ")) + QLatin1Char('.');
    if (!m_skipped.isEmpty())
        text += QLatin1Char('\n') + tr("Left out: %1.").arg(m_skipped.join(QStringLiteral("; ")));
    m_knee->setText(text);
}

} // namespace patrol::studio
