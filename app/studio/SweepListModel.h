#pragma once

#include "learn/RunSummary.h"
#include "sweep/SweepRunStatus.h"

#include <QAbstractItemModel>
#include <QStringList>

#include <optional>
#include <vector>

namespace patrol::studio {

// The project's sweeps as a tree (the Runs dock's Sweeps tab): a row per sweep folder, whose
// children are its runs in manifest order with their configuration, seed, state (SweepFolder's
// done / running / partial / failed / missing) and, once started, the run's env steps and best
// W3. A sweep folder that cannot be opened stays as a row whose status says so, with the reason
// as its tooltip.
class SweepListModel : public QAbstractItemModel
{
    Q_OBJECT
public:
    enum Column { Name, Configuration, Seed, Status, EnvSteps, BestW3, ColumnCount };
    static constexpr int ValueRole = Qt::UserRole + 1; // numbers as numbers, states by name

    explicit SweepListModel(QObject *parent = nullptr);

    QModelIndex index(int row, int column, const QModelIndex &parent = {}) const override;
    QModelIndex parent(const QModelIndex &child) const override;
    int rowCount(const QModelIndex &parent = {}) const override;
    int columnCount(const QModelIndex &parent = {}) const override;
    QVariant data(const QModelIndex &index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

    // Reads every sweep again.
    void setSweeps(const QStringList &sweepDirs);
    void refresh();
    const QStringList &sweeps() const { return m_sweeps; }
    int rowOf(const QString &sweepDir) const;

    // For a sweep's row or one of its runs' rows: the sweep's folder.
    QString sweepDir(const QModelIndex &index) const;
    // A run's folder (runs/NNNN); empty for a sweep's row.
    QString runDir(const QModelIndex &index) const;
    bool isSweep(const QModelIndex &index) const { return index.isValid() && index.internalId() == 0; }
    // Why a sweep's folder could not be opened (empty when it could).
    QString error(int sweepRow) const { return m_rows[static_cast<size_t>(sweepRow)].error; }
    // How many of a sweep's runs are in `state`.
    int count(int sweepRow, SweepRunState state) const;

private:
    struct RunRow
    {
        int index = 0;
        QString dir;
        QString configuration;
        double seed = 0;
        SweepRunStatus status;
        std::optional<RunSummary> summary;
    };
    struct SweepRow
    {
        QString error;
        std::vector<RunRow> runs;
    };
    static SweepRow readSweep(const QString &dir);
    QVariant sweepData(int row, int column, int role) const;
    QVariant runData(const RunRow &run, int column, int role) const;
    QStringList m_sweeps;
    std::vector<SweepRow> m_rows;
};

} // namespace patrol::studio
