#pragma once

#include "eval/ComparisonTable.h"
#include "plan/BoundRow.h"

#include <QAbstractTableModel>

#include <array>
#include <optional>
#include <vector>

namespace patrol::studio {

// The Evaluation dock's planner table: the plan's W, the upper bound's W and each policy's share
// of the bound (W_policy / W_bound, the same starts and the convention the policy counts under),
// columns Row, W3, W5, W10, W20, Counting, Start, N, to 3 decimals: the numbers next to their
// label, so that a narrow dock shows them first.
class BoundTableModel : public QAbstractTableModel
{
    Q_OBJECT
public:
    enum Column { RowColumn, W3Column, W5Column, W10Column, W20Column, ConventionColumn, StartColumn, AgentsColumn, ColumnCount };
    static constexpr int ValueRole = Qt::UserRole + 1; // the unrounded number of a W cell

    explicit BoundTableModel(QObject *parent = nullptr);

    const std::vector<BoundRow> &rows() const { return m_rows; }
    void addRows(const std::vector<BoundRow> &rows);
    void clear();

    // The row's label as shown: "Planner", "Upper bound", "Greedy: share of achievable".
    static QString rowText(const BoundRow &row);
    static QString conventionText(const QString &convention);

    int rowCount(const QModelIndex &parent = QModelIndex()) const override;
    int columnCount(const QModelIndex &parent = QModelIndex()) const override;
    QVariant data(const QModelIndex &index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

private:
    std::vector<BoundRow> m_rows;
};

} // namespace patrol::studio
