#pragma once

#include <QDialog>
#include <QList>
#include <QString>

#include <optional>

class QDialogButtonBox;
class QLabel;
class QLineEdit;
class QSpinBox;

namespace patrol::studio {

// Plan Sweep… of the Training panel: the seeds to train the panel's settings with, the sweep's
// folder and the fresh episodes its merge plays. The panel plans it (RunController::planSweep).
class SweepPlanDialog : public QDialog
{
    Q_OBJECT
public:
    // `summary` says what each run trains ("lean VDPPO, N 5, L 3, …").
    SweepPlanDialog(const QString &summary, const QString &folder, QWidget *parent = nullptr);

    // "101, 102, 105-107" → 101, 102, 105, 106, 107 (commas or spaces; a-b ranges). std::nullopt and
    // `error` for anything else: a word, a negative number, a seed past 2147483647, a range that
    // runs backwards, a seed twice, none at all or more than 1000.
    static std::optional<QList<qint64>> parseSeeds(const QString &text, QString *error);

    QList<qint64> seeds() const;
    QString folder() const;
    int evaluateEpisodes() const;
    quint64 evaluateSeed() const;

    QLineEdit *seedsEdit() const { return m_seeds; }
    QLineEdit *folderEdit() const { return m_folder; }
    QLabel *errorLabel() const { return m_error; }

    void accept() override;

private:
    void updateSummary();

    QString m_summary;
    QLineEdit *m_seeds = nullptr;
    QLineEdit *m_folder = nullptr;
    QSpinBox *m_episodes = nullptr;
    QSpinBox *m_evaluateSeed = nullptr;
    QLabel *m_runs = nullptr;
    QLabel *m_error = nullptr;
};

} // namespace patrol::studio
