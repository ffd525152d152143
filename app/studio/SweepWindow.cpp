#include "SweepWindow.h"

#include "FileDialogFolder.h"
#include "FlowLayout.h"
#include "PatrolPalette.h"
#include "PlotFile.h"
#include "QCustomPlotSupport.h"
#include "StudioTask.h"
#include "sweep/SweepFolder.h"
#include "sweep/SweepMerge.h"
#include "sweep/SweepRunner.h"

#include <QComboBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QTabWidget>
#include <QTableWidget>
#include <QVBoxLayout>

#include <cmath>

namespace patrol::studio {

SweepWindow::SweepWindow(const QString &sweepDir, QWidget *parent)
    : QDialog(parent), m_dir(QFileInfo(sweepDir).absoluteFilePath())
{
    setObjectName(QStringLiteral("SweepWindow"));
    setWindowTitle(tr("Sweep %1").arg(QFileInfo(m_dir).fileName()));
    setModal(false);
    m_mergeTask = new StudioTask<SweepMerge>(this);
    m_runTask = new StudioTask<int>(this);
    // A canceled Run Here has checkpointed its run: what it finished still counts.
    m_runTask->setCancelYieldsResult(true);

    auto *layout = new QVBoxLayout(this);
    auto *path = new QLabel(QDir::toNativeSeparators(m_dir), this);
    path->setTextInteractionFlags(Qt::TextSelectableByMouse);
    path->setWordWrap(true);
    layout->addWidget(path);
    m_status = new QLabel(this);
    m_status->setWordWrap(true);
    layout->addWidget(m_status);
    auto *buttons = new FlowLayout;
    m_runButton = new QPushButton(tr("&Run Here"), this);
    m_runButton->setToolTip(tr("Train the sweep's missing and partial runs on this computer, one after another"));
    m_cancelButton = new QPushButton(tr("&Cancel"), this);
    m_cancelButton->setToolTip(tr("Stop the run training now at its next iteration; it resumes from its checkpoint"));
    m_mergeButton = new QPushButton(tr("&Merge"), this);
    m_mergeButton->setToolTip(tr("Evaluate every done run's best checkpoint on fresh episodes and write the table (merged.csv, .md, .tex, .json)"));
    m_refreshButton = new QPushButton(tr("Re&fresh"), this);
    m_refreshButton->setToolTip(tr("Read the sweep folder again (runs trained elsewhere, a cluster's results)"));
    for (QPushButton *b : {m_runButton, m_cancelButton, m_mergeButton, m_refreshButton})
        buttons->addWidget(b);
    layout->addLayout(buttons);
    m_busy = new QProgressBar(this);
    m_busy->setRange(0, 0);
    m_busy->setVisible(false);
    layout->addWidget(m_busy);

    m_tabs = new QTabWidget(this);
    auto *tablePage = new QWidget(m_tabs);
    auto *tableLayout = new QVBoxLayout(tablePage);
    m_table = new QTableWidget(tablePage);
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->verticalHeader()->hide();
    m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_table->setAlternatingRowColors(true);
    tableLayout->addWidget(m_table, 1);
    m_tableNote = new QLabel(tablePage);
    m_tableNote->setWordWrap(true);
    tableLayout->addWidget(m_tableNote);
    m_tabs->addTab(tablePage, tr("Table"));

    auto *curvePage = new QWidget(m_tabs);
    auto *curveLayout = new QVBoxLayout(curvePage);
    auto *curveRow = new QHBoxLayout;
    curveRow->addWidget(new QLabel(tr("Curve:"), curvePage));
    m_metric = new QComboBox(curvePage);
    m_metric->addItem(tr("Mean episode reward"), int(Reward));
    m_metric->addItem(tr("W3 of the periodic evaluations"), int(CoverageW3));
    curveRow->addWidget(m_metric, 1);
    auto *savePlotButton = new QPushButton(tr("Save &Plot…"), curvePage);
    curveRow->addWidget(savePlotButton);
    curveLayout->addLayout(curveRow);
    m_plot = new QCustomPlot(curvePage);
    m_plot->setMinimumHeight(220);
    m_plot->xAxis->setLabel(tr("env steps"));
    m_plot->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
    // The legend under the axes: inside them it hides the curves' ends.
    m_plot->plotLayout()->addElement(1, 0, m_plot->legend);
    m_plot->plotLayout()->setRowStretchFactor(1, 0.001);
    m_plot->legend->setVisible(true);
    m_plot->legend->setFont(QFont(m_plot->font().family(), 8));
    m_plot->legend->setBorderPen(Qt::NoPen);
    curveLayout->addWidget(m_plot, 1);
    auto *caption = new QLabel(tr("Lines: the mean over the configuration's seeds. Bands: the lowest to the highest seed. Dashed: the greedy baseline."), curvePage);
    caption->setWordWrap(true);
    curveLayout->addWidget(caption);
    m_tabs->addTab(curvePage, tr("Curves"));
    layout->addWidget(m_tabs, 1);
    resize(900, 620);

    connect(m_runButton, &QPushButton::clicked, this, &SweepWindow::runHere);
    connect(m_cancelButton, &QPushButton::clicked, this, &SweepWindow::cancelRun);
    connect(m_mergeButton, &QPushButton::clicked, this, &SweepWindow::merge);
    connect(m_refreshButton, &QPushButton::clicked, this, &SweepWindow::reload);
    connect(m_metric, &QComboBox::currentIndexChanged, this, &SweepWindow::drawCurves);
    connect(savePlotButton, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getSaveFileName(this, tr("Save Plot"), FileDialogFolder::startFile(QStringLiteral("plot"), QStringLiteral("sweep-curves.png")),
                                                          tr("PNG image (*.png);;SVG image (*.svg);;PDF (*.pdf)"));
        if (path.isEmpty())
            return;
        FileDialogFolder::remember(QStringLiteral("plot"), path);
        savePlot(path);
    });
    for (StudioTaskBase *task : {static_cast<StudioTaskBase *>(m_mergeTask), static_cast<StudioTaskBase *>(m_runTask)}) {
        connect(task, &StudioTaskBase::failed, this, [this](const QString &message) {
            updateButtons();
            reload();
            Q_EMIT errorReported(message);
        });
        connect(task, &StudioTaskBase::canceled, this, [this] {
            updateButtons();
            reload();
        });
    }
    connect(m_runTask, &StudioTaskBase::failed, this, &SweepWindow::runEnded);
    connect(m_runTask, &StudioTaskBase::canceled, this, &SweepWindow::runEnded);
    m_pollTimer.setInterval(2000);
    connect(&m_pollTimer, &QTimer::timeout, this, &SweepWindow::reload);
    reload();
    updateButtons();
}

SweepWindow::~SweepWindow()
{
    // The tasks' handlers use this window's widgets: no job may end after them.
    m_runTask->cancelAndWait();
    m_mergeTask->cancelAndWait();
}

bool SweepWindow::isBusy() const
{
    return m_runTask->isRunning() || m_mergeTask->isRunning();
}

void SweepWindow::updateButtons()
{
    const bool running = m_runTask->isRunning();
    m_runButton->setEnabled(!isBusy());
    m_mergeButton->setEnabled(!isBusy());
    m_cancelButton->setEnabled(running);
    m_busy->setVisible(isBusy());
    if (running)
        m_pollTimer.start();
    else
        m_pollTimer.stop();
}

bool SweepWindow::reload()
{
    try {
        const SweepFolder sweep(m_dir);
        const std::vector<SweepRunStatus> statuses = sweep.statuses();
        int counts[5] = {};
        for (const SweepRunStatus &s : statuses)
            ++counts[static_cast<int>(s.state)];
        QStringList parts;
        parts << tr("%n run(s)", nullptr, static_cast<int>(statuses.size())) << tr("%1 done").arg(counts[int(SweepRunState::Done)]);
        if (const int n = counts[int(SweepRunState::Running)])
            parts << tr("%1 running").arg(n);
        if (const int n = counts[int(SweepRunState::Partial)])
            parts << tr("%1 partial").arg(n);
        if (const int n = counts[int(SweepRunState::Failed)])
            parts << tr("%1 failed").arg(n);
        if (const int n = counts[int(SweepRunState::Missing)])
            parts << tr("%1 missing").arg(n);
        m_status->setText(parts.join(QStringLiteral(", ")));
        std::optional<SweepMerge> merged;
        const QString mergedPath = QDir(m_dir).filePath(QStringLiteral("merged.json"));
        if (QFileInfo::exists(mergedPath))
            merged = SweepMerge::read(mergedPath);
        showTable(merged, counts[int(SweepRunState::Done)]);
        m_curves = SweepCurves::read(sweep);
    } catch (const PatrolError &e) {
        m_status->setText(e.message());
        m_curves.clear();
        drawCurves();
        Q_EMIT errorReported(e.message());
        return false;
    }
    drawCurves();
    Q_EMIT reloaded();
    return true;
}

void SweepWindow::showTable(const std::optional<SweepMerge> &merge, int doneRuns)
{
    m_table->clear();
    if (!merge) {
        m_table->setRowCount(0);
        m_table->setColumnCount(0);
        m_tableNote->setText(doneRuns > 0 ? tr("Not merged yet: Merge evaluates the %n done run(s) on fresh episodes.", nullptr, doneRuns)
                                          : tr("No run is done yet: Run Here, or run the sweep with patrol sweep run or on a cluster."));
        return;
    }
    const QStringList header = merge->tableHeader();
    m_table->setColumnCount(static_cast<int>(header.size()));
    m_table->setHorizontalHeaderLabels(header);
    m_table->setRowCount(static_cast<int>(merge->rows().size()));
    for (size_t r = 0; r < merge->rows().size(); ++r) {
        const QStringList cells = merge->tableCells(merge->rows()[r]);
        for (qsizetype c = 0; c < cells.size(); ++c) {
            auto *item = new QTableWidgetItem(cells[c]);
            if (c >= header.size() - 5 || header[c] == QLatin1String("N") || header[c] == QLatin1String("Seeds"))
                item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
            m_table->setItem(static_cast<int>(r), static_cast<int>(c), item);
        }
    }
    QString note = tr("Mean ± sd [min, max] over the seeds; each seed's best checkpoint on %n fresh episode(s)", nullptr, merge->evaluateEpisodes())
                   + tr(" of seed %1.").arg(static_cast<qint64>(merge->evaluateSeed()));
    const int merged = static_cast<int>(merge->runs().size());
    if (doneRuns > merged)
        note += QLatin1Char(' ') + tr("%n run(s) finished since this merge: Merge again to include them.", nullptr, doneRuns - merged);
    else if (!merge->missing().isEmpty())
        note += QLatin1Char(' ') + tr("%n run(s) were not done when merged.", nullptr, static_cast<int>(merge->missing().size()));
    m_tableNote->setText(note);
}

void SweepWindow::drawCurves()
{
    const Metric metric = static_cast<Metric>(m_metric->currentData().toInt());
    m_plot->clearGraphs();
    m_plot->yAxis->setLabel(metric == Reward ? tr("mean episode reward") : tr("W3 (periodic evaluation)"));
    for (size_t g = 0; g < m_curves.size(); ++g) {
        const SweepCurveGroup &group = m_curves[g];
        const SweepCurveSeries &s = metric == Reward ? group.reward : group.w3;
        const QColor colour = PatrolPalette::colour(static_cast<int>(g));
        const QString name = group.label.isEmpty() ? tr("mean of %n seed(s)", nullptr, static_cast<int>(group.seeds.size()))
                                                   : tr("%1 (%n seed(s))", nullptr, static_cast<int>(group.seeds.size())).arg(group.label);
        QColor bandColour = colour;
        bandColour.setAlpha(50);
        QCPGraph *high = m_plot->addGraph();
        QCPGraph *low = m_plot->addGraph();
        high->setData(s.steps, s.max, true);
        low->setData(s.steps, s.min, true);
        for (QCPGraph *band : {high, low}) {
            band->setPen(QPen(bandColour));
            band->removeFromLegend();
        }
        high->setBrush(bandColour);
        high->setChannelFillGraph(low);
        QCPGraph *mean = m_plot->addGraph();
        mean->setName(name);
        mean->setPen(QPen(colour, 2));
        mean->setData(s.steps, s.mean, true);
    }
    // The greedy's W3 dashed: one grey line when every configuration shares its scenario (and so
    // its greedy), else one line per configuration in its colour.
    if (metric == CoverageW3) {
        bool shared = true;
        for (const SweepCurveGroup &group : m_curves)
            shared = shared && group.greedyW3 == m_curves.front().greedyW3;
        for (size_t g = 0; g < m_curves.size(); ++g) {
            const SweepCurveGroup &group = m_curves[g];
            if (!std::isfinite(group.greedyW3) || group.w3.isEmpty() || (shared && g > 0))
                continue;
            QCPGraph *greedy = m_plot->addGraph();
            const bool own = !shared && !group.label.isEmpty();
            greedy->setName(own ? tr("greedy") + QStringLiteral(" (%1)").arg(group.label) : tr("greedy"));
            greedy->setPen(QPen(shared ? QColor(Qt::darkGray) : PatrolPalette::colour(static_cast<int>(g)), 1, Qt::DashLine));
            greedy->setData(QVector<double>{group.w3.steps.front(), group.w3.steps.back()}, QVector<double>{group.greedyW3, group.greedyW3}, true);
        }
    }
    m_plot->rescaleAxes();
    if (metric == CoverageW3)
        m_plot->yAxis->setRange(0.0, 1.05);
    m_plot->replot();
}

void SweepWindow::merge()
{
    if (isBusy())
        return;
    const QString dir = m_dir;
    m_mergeTask->startJob(
        [dir](Feedback *feedback) {
            const SweepFolder sweep(dir);
            SweepMerge merged = SweepMerge::evaluate(sweep, feedback);
            merged.write(dir);
            return merged;
        },
        [this](SweepMerge) {
            updateButtons();
            reload();
            m_tabs->setCurrentIndex(0);
            Q_EMIT merged();
        });
    updateButtons();
}

void SweepWindow::runHere()
{
    if (isBusy())
        return;
    const QString dir = m_dir;
    m_runTask->startJob(
        [dir](Feedback *feedback) {
            const SweepFolder sweep(dir);
            int trained = 0;
            for (const SweepRunStatus &status : sweep.statuses()) {
                if (!status.needsRun())
                    continue;
                if (feedback->isCanceled())
                    break;
                SweepRunner::Options options;
                options.feedback = feedback;
                const SweepRunReport report = SweepRunner::runOne(sweep, status.index, options);
                if (report.outcome == SweepRunOutcome::Interrupted)
                    break;
                ++trained;
            }
            return trained;
        },
        [this](int) {
            updateButtons();
            reload();
            Q_EMIT runEnded();
        });
    updateButtons();
    reload();
}

void SweepWindow::cancelRun()
{
    m_runTask->cancel();
}

bool SweepWindow::savePlot(const QString &path)
{
    const bool ok = PlotFile::save(m_plot, path);
    if (!ok)
        Q_EMIT errorReported(PlotFile::errorText(path));
    return ok;
}

} // namespace patrol::studio
