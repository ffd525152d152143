#include "StudyDock.h"

#include "CellTable.h"
#include "Feedback.h"
#include "PatrolError.h"
#include "QCustomPlotSupport.h"
#include "env/PatrolGraph.h"

#include <QComboBox>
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
    m_plot->yAxis->setLabel(tr("coverage W (greedy)"));
    m_plot->yAxis->setRange(0, 1.05);
    m_plot->legend->setVisible(true);
    m_plot->legend->setFont(QFont(m_plot->font().family(), 8));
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
    layout->addWidget(m_plot, 1);
    m_knee = new QLabel(content);
    m_knee->setWordWrap(true);
    layout->addWidget(m_knee);
    setWidget(content);

    connect(m_run, &QPushButton::clicked, this, &StudyDock::runStudy);
    connect(m_cancel, &QPushButton::clicked, this, &StudyDock::cancel);
    connect(&m_watcher, &QFutureWatcher<Outcome>::finished, this, [this] {
        const Outcome outcome = m_watcher.result();
        m_running = false;
        const bool canceled = m_feedback && m_feedback->isCanceled();
        if (m_feedback)
            m_feedback->deleteLater();
        updateEnabled();
        if (canceled) {
            m_knee->setText(tr("Study cancelled."));
            Q_EMIT studyCanceled();
            return;
        }
        if (!outcome.error.isEmpty()) {
            m_knee->setText(outcome.error);
            Q_EMIT studyFailed(outcome.error);
            return;
        }
        m_result = outcome.result;
        showResult();
        Q_EMIT studyFinished();
    });
    updateEnabled();
}

StudyDock::~StudyDock()
{
    cancel();
    m_watcher.disconnect(this);
    m_watcher.waitForFinished();
}

void StudyDock::setCells(std::shared_ptr<const CellTable> cells)
{
    if (cells != m_cells)
        cancel();
    m_cells = std::move(cells);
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
    if (m_running || !m_cells || m_cells->size() == 0)
        return false;
    const PatrolCountStudyConfig c = config();
    try {
        c.validate();
    } catch (const PatrolError &e) {
        m_knee->setText(e.message());
        Q_EMIT studyFailed(e.message());
        return false;
    }
    auto *feedback = new Feedback(this);
    m_feedback = feedback;
    connect(feedback, &Feedback::progressChanged, this, [this](double p) { m_progress->setValue(qRound(p * 10.0)); });
    m_running = true;
    m_progress->setValue(0);
    updateEnabled();
    const std::shared_ptr<const CellTable> cells = m_cells;
    m_watcher.setFuture(QtConcurrent::run([cells, c, feedback]() -> Outcome {
        Outcome outcome;
        try {
            const PatrolGraph graph(*cells);
            outcome.result = PatrolCountStudy::run(graph, c, {StudyMethod::greedy()}, feedback);
        } catch (const PatrolError &e) {
            outcome.error = e.message();
        } catch (const std::exception &e) {
            outcome.error = QString::fromUtf8(e.what());
        }
        return outcome;
    }));
    return true;
}

void StudyDock::cancel()
{
    if (m_running && m_feedback)
        m_feedback->cancel();
}

void StudyDock::updateEnabled()
{
    m_run->setEnabled(!m_running && m_cells && m_cells->size() > 0);
    m_cancel->setEnabled(m_running);
}

void StudyDock::showResult()
{
    for (int i = 0; i < 8; ++i)
        m_plot->graph(i)->data()->clear();
    QStringList knees;
    if (!m_result.curves.empty()) {
        const StudyCurve &curve = m_result.curves.front();
        for (int i = 0; i < 4; ++i) {
            QVector<double> x, y;
            for (const StudyPoint &p : curve.points) {
                if (p.w[i]) {
                    x << p.agents;
                    y << *p.w[i];
                }
            }
            m_plot->graph(i)->setData(x, y, true);
            if (const std::optional<int> knee = curve.knee[i]) {
                for (const StudyPoint &p : curve.points)
                    if (p.agents == *knee && p.w[i])
                        m_plot->graph(4 + i)->setData(QVector<double>{double(*knee)}, QVector<double>{*p.w[i]}, true);
                knees << tr("%1 at N = %2").arg(QLatin1String(kNames[i])).arg(*knee);
            } else {
                knees << tr("%1: none (more patrols keep paying off)").arg(QLatin1String(kNames[i]));
            }
        }
    }
    m_plot->xAxis->setRange(m_result.config.agentCounts().empty() ? 0.5 : m_result.config.agentCounts().front() - 0.5,
                            m_result.config.agentCounts().empty() ? 10.5 : m_result.config.agentCounts().back() + 0.5);
    m_plot->replot();
    m_knee->setText(tr("Knee (circled): %1.").arg(knees.join(QStringLiteral("; "))));
}

} // namespace patrol::studio
