#pragma once

#include "learn/RunSummary.h"

#include <QAbstractTableModel>
#include <QStringList>

#include <optional>
#include <vector>

namespace patrol::studio {

// The project's training runs as a table (the Runs dock): one row per run folder, read with
// RunSummary, newest last as the project lists them. A folder that cannot be read stays as a row
// whose status says so, with the reason as its tooltip.
class RunListModel : public QAbstractTableModel
{
    Q_OBJECT
public:
    enum Column { Name, Zone, Algorithm, Preset, Agents, LineOfSight, Start, Seed, Status, EnvSteps, BestW3, Duration, ColumnCount };
    // The raw value of a cell (numbers as numbers, the status as its name), for sorting and tests.
    static constexpr int ValueRole = Qt::UserRole + 1;

    explicit RunListModel(QObject *parent = nullptr);

    int rowCount(const QModelIndex &parent = {}) const override;
    int columnCount(const QModelIndex &parent = {}) const override;
    QVariant data(const QModelIndex &index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

    // Reads every folder again; `liveRun` is the one training now (shown as running).
    void setRuns(const QStringList &runDirs, const QString &liveRun = {});
    void refresh();
    // Reads one run again (the one training, as it goes); dataChanged for its row.
    void refreshRun(const QString &runDir);
    const QStringList &runs() const { return m_runs; }
    QString runDir(int row) const { return m_runs.value(row); }
    // The summary of a row, or std::nullopt when its folder could not be read (error(row) says why).
    const std::optional<RunSummary> &summary(int row) const { return m_rows[static_cast<size_t>(row)].summary; }
    QString error(int row) const { return m_rows[static_cast<size_t>(row)].error; }
    int rowOf(const QString &runDir) const;

    static QString statusText(RunStatus status);
    static QString durationText(double seconds);

private:
    struct Row
    {
        std::optional<RunSummary> summary;
        QString error;
        bool live = false; // training now: unreadable only until the trainer wrote config.json
    };
    Row readRow(const QString &runDir) const;
    QStringList m_runs;
    QString m_liveRun;
    std::vector<Row> m_rows;
};

} // namespace patrol::studio
