#include "RunsDock.h"

#include "FlowLayout.h"
#include "RunController.h"
#include "FileDialogFolder.h"
#include "PatrolError.h"
#include "RunListModel.h"
#include "SweepListModel.h"
#include "SweepWindow.h"
#include "TrainingTask.h"
#include "learn/RunSummary.h"
#include "sweep/SweepFolder.h"

#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QTabWidget>
#include <QTableView>
#include <QTreeView>
#include <QVBoxLayout>

namespace patrol::studio {

RunsDock::RunsDock(RunController *training, QWidget *parent)
    : QDockWidget(tr("Runs"), parent), m_training(training)
{
    setObjectName(QStringLiteral("RunsDock"));
    m_pages = new QTabWidget(this);
    m_pages->setUsesScrollButtons(true);
    auto *content = new QWidget(m_pages);
    auto *layout = new QVBoxLayout(content);
    m_model = new RunListModel(this);
    m_view = new QTableView(content);
    m_view->setModel(m_model);
    m_view->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_view->setSelectionMode(QAbstractItemView::SingleSelection);
    m_view->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_view->verticalHeader()->hide();
    m_view->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_view->horizontalHeader()->setStretchLastSection(true);
    m_view->setAlternatingRowColors(true);
    layout->addWidget(m_view, 1);
    auto *buttons = new FlowLayout; // four buttons are wider than a laptop's dock: they wrap
    m_reopen = new QPushButton(tr("Re&open"), content);
    m_reopen->setToolTip(tr("Show the run's curves and settings in the Training panel"));
    m_resume = new QPushButton(tr("Res&ume"), content);
    m_resume->setToolTip(tr("Continue a canceled or interrupted run from its checkpoint, in its folder"));
    m_duplicate = new QPushButton(tr("D&uplicate…"), content);
    m_duplicate->setToolTip(tr("Copy the run's settings into the Training panel; change them and Start a new run"));
    m_delete = new QPushButton(tr("&Delete…"), content);
    m_delete->setToolTip(tr("Delete the run's folder and remove it from the project"));
    for (QPushButton *b : {m_reopen, m_resume, m_duplicate, m_delete})
        buttons->addWidget(b);
    layout->addLayout(buttons);
    m_hint = new QLabel(content);
    m_hint->setWordWrap(true);
    layout->addWidget(m_hint);
    m_pages->addTab(content, tr("Runs"));
    m_pages->addTab(makeSweepsPage(), tr("Sweeps"));
    setWidget(m_pages);

    connect(m_view->selectionModel(), &QItemSelectionModel::selectionChanged, this, &RunsDock::updateButtons);
    connect(m_model, &QAbstractItemModel::modelReset, this, &RunsDock::updateButtons);
    connect(m_model, &QAbstractItemModel::dataChanged, this, &RunsDock::updateButtons);
    connect(m_view, &QTableView::doubleClicked, this, [this](const QModelIndex &index) { reopen(index.row()); });
    connect(m_reopen, &QPushButton::clicked, this, [this] { reopen(selectedRow()); });
    connect(m_resume, &QPushButton::clicked, this, [this] { resume(selectedRow()); });
    connect(m_duplicate, &QPushButton::clicked, this, [this] { duplicate(selectedRow()); });
    connect(m_delete, &QPushButton::clicked, this, [this] { deleteRun(selectedRow()); });
    connect(m_training, &RunController::runStarted, this, [this](const QString &runDir) {
        QStringList list = runs();
        if (m_model->rowOf(runDir) < 0)
            list << runDir;
        m_model->setRuns(list, liveRun());
        selectRow(m_model->rowOf(runDir));
        m_liveTimer.start();
    });
    connect(m_training, &RunController::runFinished, this, &RunsDock::refresh);
    connect(m_training->task(), &TrainingTask::failed, this, &RunsDock::refresh);
    // The run training now: read again every 2 s, and at its first record (its config.json is
    // written by then).
    m_liveTimer.setInterval(2000);
    connect(&m_liveTimer, &QTimer::timeout, this, [this] {
        const QString live = liveRun();
        if (live.isEmpty())
            m_liveTimer.stop();
        else
            m_model->refreshRun(live);
    });
    connect(m_training->task(), &TrainingTask::recordReceived, this, [this] {
        const QString live = liveRun();
        const int row = live.isEmpty() ? -1 : m_model->rowOf(live);
        if (row >= 0 && !m_model->summary(row)) {
            m_model->refreshRun(live);
            updateButtons();
        }
    });
    updateButtons();
}

QWidget *RunsDock::makeSweepsPage()
{
    auto *page = new QWidget(m_pages);
    auto *layout = new QVBoxLayout(page);
    m_sweepModel = new SweepListModel(this);
    m_sweepView = new QTreeView(page);
    m_sweepView->setModel(m_sweepModel);
    m_sweepView->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_sweepView->setSelectionMode(QAbstractItemView::SingleSelection);
    m_sweepView->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_sweepView->setAlternatingRowColors(true);
    m_sweepView->setExpandsOnDoubleClick(false);
    m_sweepView->header()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_sweepView->header()->setStretchLastSection(true);
    layout->addWidget(m_sweepView, 1);
    auto *buttons = new FlowLayout;
    m_openSweep = new QPushButton(tr("&Open Sweep…"), page);
    m_openSweep->setToolTip(tr("Add a sweep folder (patrol sweep plan, or Plan Sweep in the Training panel) to the project"));
    m_showSweep = new QPushButton(tr("&Show…"), page);
    m_showSweep->setToolTip(tr("The sweep's table over the seeds, its curves, Run Here and Merge"));
    m_reopenSweepRun = new QPushButton(tr("Re&open Run"), page);
    m_reopenSweepRun->setToolTip(tr("Show the selected run's curves and settings in the Training panel"));
    m_removeSweep = new QPushButton(tr("&Remove"), page);
    m_removeSweep->setToolTip(tr("Remove the sweep from the project; its folder and runs stay"));
    for (QPushButton *b : {m_openSweep, m_showSweep, m_reopenSweepRun, m_removeSweep})
        buttons->addWidget(b);
    layout->addLayout(buttons);
    m_sweepHint = new QLabel(page);
    m_sweepHint->setWordWrap(true);
    layout->addWidget(m_sweepHint);

    const auto selected = [this] {
        const QModelIndexList rows = m_sweepView->selectionModel()->selectedRows();
        return rows.isEmpty() ? QModelIndex() : rows.first();
    };
    connect(m_sweepView->selectionModel(), &QItemSelectionModel::selectionChanged, this, &RunsDock::updateSweepButtons);
    connect(m_sweepModel, &QAbstractItemModel::modelReset, this, &RunsDock::updateSweepButtons);
    connect(m_sweepView, &QTreeView::doubleClicked, this, [this](const QModelIndex &index) {
        if (m_sweepModel->isSweep(index))
            showSweep(m_sweepModel->sweepDir(index));
        else
            m_training->reopen(m_sweepModel->runDir(index));
    });
    connect(m_openSweep, &QPushButton::clicked, this, [this] {
        if (!m_showDialogs)
            return;
        const QString dir = QFileDialog::getExistingDirectory(this, tr("Open Sweep"), FileDialogFolder::start(QStringLiteral("sweep")));
        if (dir.isEmpty())
            return;
        FileDialogFolder::remember(QStringLiteral("sweep"), dir);
        openSweep(dir);
    });
    connect(m_showSweep, &QPushButton::clicked, this, [this, selected] { showSweep(m_sweepModel->sweepDir(selected())); });
    connect(m_reopenSweepRun, &QPushButton::clicked, this, [this, selected] { m_training->reopen(m_sweepModel->runDir(selected())); });
    connect(m_removeSweep, &QPushButton::clicked, this, [this, selected] { removeSweep(m_sweepModel->sweepDir(selected())); });
    connect(m_training, &RunController::sweepPlanned, this, &RunsDock::openSweep);
    updateSweepButtons();
    return page;
}

void RunsDock::setSweeps(const QStringList &sweepDirs)
{
    // The windows of sweeps no longer listed (another project) go, unless they are working.
    QStringList kept;
    for (const QString &dir : sweepDirs)
        kept << QFileInfo(dir).absoluteFilePath();
    for (auto it = m_sweepWindows.begin(); it != m_sweepWindows.end();) {
        if (!kept.contains(it.key()) && (!it.value() || !it.value()->isBusy())) {
            delete it.value().data();
            it = m_sweepWindows.erase(it);
        } else {
            ++it;
        }
    }
    m_sweepModel->setSweeps(sweepDirs);
    m_sweepView->expandAll();
}

QStringList RunsDock::sweeps() const
{
    return m_sweepModel->sweeps();
}

void RunsDock::refreshSweeps()
{
    QStringList expanded;
    for (int r = 0; r < m_sweepModel->rowCount(); ++r)
        if (m_sweepView->isExpanded(m_sweepModel->index(r, 0)))
            expanded << m_sweepModel->sweeps().value(r);
    const QModelIndexList rows = m_sweepView->selectionModel()->selectedRows();
    const QString selectedSweep = rows.isEmpty() ? QString() : m_sweepModel->sweepDir(rows.first());
    const int selectedRun = rows.isEmpty() || m_sweepModel->isSweep(rows.first()) ? -1 : rows.first().row();
    m_sweepModel->refresh();
    for (const QString &dir : expanded)
        m_sweepView->expand(m_sweepModel->index(m_sweepModel->rowOf(dir), 0));
    const int sweepRow = m_sweepModel->rowOf(selectedSweep);
    if (sweepRow >= 0) {
        const QModelIndex parent = m_sweepModel->index(sweepRow, 0);
        m_sweepView->setCurrentIndex(selectedRun >= 0 ? m_sweepModel->index(selectedRun, 0, parent) : parent);
    }
    updateSweepButtons();
}

bool RunsDock::openSweep(const QString &sweepDir)
{
    const QString dir = QFileInfo(sweepDir).absoluteFilePath();
    try {
        const SweepFolder check(dir);
    } catch (const PatrolError &e) {
        Q_EMIT errorReported(tr("Open Sweep: %1").arg(e.message()));
        return false;
    }
    if (m_sweepModel->rowOf(dir) < 0) {
        m_sweepModel->setSweeps(sweeps() << dir);
        m_sweepView->expand(m_sweepModel->index(m_sweepModel->rowOf(dir), 0));
        Q_EMIT sweepAdded(dir);
    }
    m_sweepView->setCurrentIndex(m_sweepModel->index(m_sweepModel->rowOf(dir), 0));
    m_pages->setCurrentIndex(1);
    showSweep(dir);
    return true;
}

SweepWindow *RunsDock::sweepWindow(const QString &sweepDir) const
{
    return m_sweepWindows.value(QFileInfo(sweepDir).absoluteFilePath());
}

SweepWindow *RunsDock::showSweep(const QString &sweepDir)
{
    if (sweepDir.isEmpty())
        return nullptr;
    const QString dir = QFileInfo(sweepDir).absoluteFilePath();
    SweepWindow *window = m_sweepWindows.value(dir);
    if (!window) {
        window = new SweepWindow(dir, this);
        window->setWindowFlag(Qt::Window);
        m_sweepWindows.insert(dir, window);
        connect(window, &SweepWindow::errorReported, this, &RunsDock::errorReported);
        connect(window, &SweepWindow::reloaded, this, &RunsDock::refreshSweeps);
    } else {
        window->reload();
    }
    window->show();
    window->raise();
    window->activateWindow();
    return window;
}

bool RunsDock::removeSweep(const QString &sweepDir)
{
    const QString dir = QFileInfo(sweepDir).absoluteFilePath();
    const int row = m_sweepModel->rowOf(dir);
    if (row < 0)
        return false;
    if (SweepWindow *window = m_sweepWindows.value(dir); window && window->isBusy()) {
        Q_EMIT errorReported(tr("Remove %1: the sweep is training or merging in its window; cancel it first").arg(QDir::toNativeSeparators(dir)));
        return false;
    }
    if (SweepWindow *window = m_sweepWindows.take(dir))
        delete window;
    QStringList list = sweeps();
    list.removeAt(row);
    m_sweepModel->setSweeps(list);
    m_sweepView->expandAll();
    Q_EMIT sweepRemoved(dir);
    return true;
}

void RunsDock::updateSweepButtons()
{
    const QModelIndexList rows = m_sweepView->selectionModel()->selectedRows();
    const QModelIndex index = rows.isEmpty() ? QModelIndex() : rows.first();
    const bool sweepReadable = index.isValid() && m_sweepModel->error(m_sweepModel->rowOf(m_sweepModel->sweepDir(index))).isEmpty();
    const bool run = index.isValid() && !m_sweepModel->isSweep(index);
    const bool runStarted = run && m_sweepModel->data(index.siblingAtColumn(SweepListModel::Status), SweepListModel::ValueRole).toString() != QLatin1String("missing");
    m_showSweep->setEnabled(sweepReadable);
    m_reopenSweepRun->setEnabled(runStarted && !m_training->isTraining());
    m_removeSweep->setEnabled(index.isValid());
    if (m_sweepModel->rowCount() == 0)
        m_sweepHint->setText(tr("No sweeps yet: Plan Sweep in the Training panel, or Open Sweep for a folder of patrol sweep plan."));
    else if (!index.isValid())
        m_sweepHint->setText(tr("Select a sweep or one of its runs."));
    else if (!sweepReadable)
        m_sweepHint->setText(m_sweepModel->error(m_sweepModel->rowOf(m_sweepModel->sweepDir(index))));
    else
        m_sweepHint->setText(QDir::toNativeSeparators(run ? m_sweepModel->runDir(index) : m_sweepModel->sweepDir(index)));
}

void RunsDock::setRuns(const QStringList &runDirs)
{
    m_model->setRuns(runDirs, liveRun());
}

QStringList RunsDock::runs() const
{
    return m_model->runs();
}

void RunsDock::refresh()
{
    const int row = selectedRow();
    m_model->setRuns(m_model->runs(), liveRun());
    selectRow(row);
}

QString RunsDock::liveRun() const
{
    return m_training->liveRun();
}

int RunsDock::selectedRow() const
{
    const QModelIndexList rows = m_view->selectionModel()->selectedRows();
    return rows.isEmpty() ? -1 : rows.first().row();
}

void RunsDock::selectRow(int row)
{
    if (row >= 0 && row < m_model->rowCount())
        m_view->selectRow(row);
    updateButtons();
}

void RunsDock::updateButtons()
{
    const int row = selectedRow();
    const bool readable = row >= 0 && row < m_model->rowCount() && m_model->summary(row).has_value();
    const bool training = m_training->isTraining();
    const bool live = readable && m_model->summary(row)->status == RunStatus::Running;
    m_reopen->setEnabled(readable && !training);
    m_resume->setEnabled(readable && !training && m_model->summary(row)->isResumable());
    m_duplicate->setEnabled(readable);
    m_delete->setEnabled(row >= 0 && !live);
    if (row < 0)
        m_hint->setText(m_model->rowCount() == 0 ? tr("No runs yet: train one in the Training panel.") : tr("Select a run."));
    else if (!readable)
        m_hint->setText(m_model->error(row));
    else if (m_model->summary(row)->status == RunStatus::Failed)
        m_hint->setText(m_model->summary(row)->message);
    else
        m_hint->setText(QDir::toNativeSeparators(m_model->runDir(row)));
}

bool RunsDock::reopen(int row)
{
    if (row < 0 || row >= m_model->rowCount())
        return false;
    return m_training->reopen(m_model->runDir(row));
}

bool RunsDock::resume(int row)
{
    if (row < 0 || row >= m_model->rowCount())
        return false;
    return m_training->resume(m_model->runDir(row));
}

bool RunsDock::duplicate(int row)
{
    if (row < 0 || row >= m_model->rowCount() || !m_model->summary(row)) {
        Q_EMIT errorReported(tr("Duplicate: the run cannot be read"));
        return false;
    }
    m_training->duplicate(*m_model->summary(row));
    m_hint->setText(tr("The settings of %1 are in the Training panel: change them, then Start a new run.").arg(m_model->summary(row)->name));
    return true;
}

bool RunsDock::deleteRun(int row)
{
    if (row < 0 || row >= m_model->rowCount())
        return false;
    const QString dir = m_model->runDir(row);
    const QString live = liveRun();
    if (!live.isEmpty() && QFileInfo(live).absoluteFilePath() == QFileInfo(dir).absoluteFilePath()) {
        Q_EMIT errorReported(tr("Delete %1: the run is training; cancel it first").arg(QDir::toNativeSeparators(dir)));
        return false;
    }
    const QDir folder(dir);
    const bool exists = folder.exists();
    // Only a trainer's folder is deleted (a project file edited by hand could name any folder).
    if (exists && !folder.exists(QStringLiteral("config.json")) && !folder.exists(QStringLiteral("cells.jsonl"))) {
        Q_EMIT errorReported(tr("Delete %1: not a run folder (no config.json or cells.jsonl); left as it is").arg(QDir::toNativeSeparators(dir)));
        return false;
    }
    if (m_showDialogs
        && QMessageBox::question(this, tr("Delete Run"),
                                 tr("Delete the run %1 and its folder?\n%2\nIts checkpoint and metrics cannot be recovered.")
                                     .arg(QFileInfo(dir).fileName(), QDir::toNativeSeparators(dir)),
                                 QMessageBox::Yes | QMessageBox::No, QMessageBox::No)
               != QMessageBox::Yes)
        return false;
    if (exists && !QDir(dir).removeRecursively()) {
        Q_EMIT errorReported(tr("Delete %1: the folder could not be removed entirely").arg(QDir::toNativeSeparators(dir)));
        refresh();
        return false;
    }
    QStringList list = runs();
    list.removeAt(row);
    m_model->setRuns(list, live);
    m_training->forget(dir);
    Q_EMIT runDeleted(dir);
    return true;
}

} // namespace patrol::studio
