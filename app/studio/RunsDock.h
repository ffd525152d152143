#pragma once

#include <QDockWidget>
#include <QStringList>
#include <QTimer>

class QLabel;
class QPushButton;
class QTableView;

namespace patrol::studio {

class RunListModel;
class RunController;

// The Runs dock: every training run of the project (RunListModel: config, seed, status, best W3,
// duration), refreshed when a run starts or ends, and the one training every 2 s. Actions on the selected run:
//   Reopen     its curves (read-only) and settings in the Training dock (RunController::reopen);
//   Resume     a canceled or interrupted run continues in its folder (RunController::resume);
//   Duplicate  its settings go to the Training dock for editing; Start makes a new run;
//   Delete     after a confirmation, its folder and its entry in the project (never while it trains).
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

Q_SIGNALS:
    void runDeleted(const QString &runDir);
    void errorReported(const QString &message);

private:
    QString liveRun() const;
    void updateButtons();

    RunController *m_training;
    RunListModel *m_model = nullptr;
    QTableView *m_view = nullptr;
    QPushButton *m_reopen = nullptr;
    QPushButton *m_resume = nullptr;
    QPushButton *m_duplicate = nullptr;
    QPushButton *m_delete = nullptr;
    QLabel *m_hint = nullptr;
    bool m_showDialogs = true;
    QTimer m_liveTimer; // re-reads the run training now (env steps, best W3, duration)
};

} // namespace patrol::studio
