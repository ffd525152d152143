#include "RunsDock.h"

#include "FlowLayout.h"
#include "RunController.h"
#include "RunListModel.h"
#include "TrainingTask.h"
#include "learn/RunSummary.h"

#include <QDir>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QTableView>
#include <QVBoxLayout>

namespace patrol::studio {

RunsDock::RunsDock(RunController *training, QWidget *parent)
    : QDockWidget(tr("Runs"), parent), m_training(training)
{
    setObjectName(QStringLiteral("RunsDock"));
    auto *content = new QWidget(this);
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
    setWidget(content);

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
