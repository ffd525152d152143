#pragma once

#include <QDockWidget>
#include <QHash>
#include <QPointer>
#include <QStringList>
#include <QTimer>

class QLabel;
class QPushButton;
class QTabWidget;
class QTableView;
class QTreeView;

namespace patrol::studio {

class RunListModel;
class RunController;
class SweepListModel;
class SweepWindow;

// The Runs dock: every training run of the project (RunListModel: config, seed, status, best W3,
// duration), refreshed when a run starts or ends, and the one training every 2 s. Actions on the selected run:
//   Reopen     its curves (read-only) and settings in the Training dock (RunController::reopen);
//   Resume     a canceled or interrupted run continues in its folder (RunController::resume);
//   Duplicate  its settings go to the Training dock for editing; Start makes a new run;
//   Delete     after a confirmation, its folder and its entry in the project (never while it trains).
// Its Sweeps tab groups the runs of each of the project's sweeps under the sweep (SweepListModel):
//   Open Sweep…  adds a sweep folder (patrol sweep plan's, or the Training panel's Plan Sweep)
//   Show         the sweep's window (SweepWindow: table over the seeds, curves, Run Here, Merge)
//   Reopen       a run of the sweep in the Training panel, as for a single run
//   Remove       the sweep from the project; its folder stays
class RunsDock : public QDockWidget
{
    Q_OBJECT
public:
    explicit RunsDock(RunController *training, QWidget *parent = nullptr);

    // The project's runs (folders); a run the Training dock starts is added at the end.
    void setRuns(const QStringList &runDirs);
    QStringList runs() const;
    void setShowDialogs(bool show) { m_showDialogs = show; }
    void refresh();

    RunListModel *model() const { return m_model; }
    QTableView *view() const { return m_view; }
    int selectedRow() const;
    void selectRow(int row);

    // The actions on a row (the selected one from the buttons); false and errorReported on failure.
    bool reopen(int row);
    bool resume(int row);
    bool duplicate(int row);
    bool deleteRun(int row);

    QPushButton *reopenButton() const { return m_reopen; }
    QPushButton *resumeButton() const { return m_resume; }
    QPushButton *duplicateButton() const { return m_duplicate; }
    QPushButton *deleteButton() const { return m_delete; }

    // The project's sweeps (folders).
    void setSweeps(const QStringList &sweepDirs);
    QStringList sweeps() const;
    SweepListModel *sweepModel() const { return m_sweepModel; }
    QTreeView *sweepView() const { return m_sweepView; }
    QTabWidget *pages() const { return m_pages; }
    // Checks that `sweepDir` is a sweep, adds it (sweepAdded) and shows its window; false and
    // errorReported when it is not one.
    bool openSweep(const QString &sweepDir);
    // The sweep's window, made on first use and raised.
    SweepWindow *showSweep(const QString &sweepDir);
    // The window of a sweep shown before, or null.
    SweepWindow *sweepWindow(const QString &sweepDir) const;
    // Drops the sweep from the project (sweepRemoved); refused while its window trains or merges.
    bool removeSweep(const QString &sweepDir);
    // Reads the sweeps again, keeping which are expanded and the selection.
    void refreshSweeps();
    QPushButton *openSweepButton() const { return m_openSweep; }
    QPushButton *showSweepButton() const { return m_showSweep; }
    QPushButton *reopenSweepRunButton() const { return m_reopenSweepRun; }
    QPushButton *removeSweepButton() const { return m_removeSweep; }

Q_SIGNALS:
    void runDeleted(const QString &runDir);
    void sweepAdded(const QString &sweepDir);
    void sweepRemoved(const QString &sweepDir);
    void errorReported(const QString &message);

private:
    QString liveRun() const;
    void updateButtons();
    void updateSweepButtons();
    QWidget *makeSweepsPage();

    RunController *m_training;
    RunListModel *m_model = nullptr;
    QTableView *m_view = nullptr;
    QPushButton *m_reopen = nullptr;
    QPushButton *m_resume = nullptr;
    QPushButton *m_duplicate = nullptr;
    QPushButton *m_delete = nullptr;
    QLabel *m_hint = nullptr;
    QTabWidget *m_pages = nullptr;
    SweepListModel *m_sweepModel = nullptr;
    QTreeView *m_sweepView = nullptr;
    QPushButton *m_openSweep = nullptr;
    QPushButton *m_showSweep = nullptr;
    QPushButton *m_reopenSweepRun = nullptr;
    QPushButton *m_removeSweep = nullptr;
    QLabel *m_sweepHint = nullptr;
    QHash<QString, QPointer<SweepWindow>> m_sweepWindows; // by absolute folder
    bool m_showDialogs = true;
    QTimer m_liveTimer; // re-reads the run training now (env steps, best W3, duration)
};

} // namespace patrol::studio
