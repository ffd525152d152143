#pragma once

#include "eval/ComparisonTable.h"

#include <QAbstractTableModel>

#include <vector>

namespace patrol::studio {

// The comparison table of the Evaluation dock as a Qt model: one row per method × start
// × N in the paper's order (greedy first, beside the learned rows), columns Method, LoS, Start, N,
// W3, W5, W10, W20, Entropy. W is shown to 3 decimals and the entropy to 2, as printed in the paper;
// the best value of each column is bold (ComparisonTable::isBest) and a W cell's tooltip gives the
// spread of the per-episode coverage.
class ComparisonTableModel : public QAbstractTableModel
{
    Q_OBJECT
public:
    enum Column { MethodColumn, LosColumn, StartColumn, AgentsColumn, W3Column, W5Column, W10Column, W20Column, EntropyColumn, ColumnCount };
    // The unrounded-as-printed number of a value column (W or entropy), for sorting and plots.
    static constexpr int ValueRole = Qt::UserRole + 1;

    explicit ComparisonTableModel(QObject *parent = nullptr);

    const ComparisonTable &table() const { return m_table; }
    void setTable(ComparisonTable table);
    // Appends rows and re-sorts in the paper's order (the best cells of every column may change).
    void addRows(const std::vector<ComparisonRow> &rows);
    void clear();

    // The table's column (0..4: W3, W5, W10, W20, Entropy) of a model column, or -1.
    static int tableColumn(int modelColumn);

    int rowCount(const QModelIndex &parent = QModelIndex()) const override;
    int columnCount(const QModelIndex &parent = QModelIndex()) const override;
    QVariant data(const QModelIndex &index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

    // The name of a method as shown ("Greedy", "Randomised planner (95 %)" translated; a trained
    // method as it is).
    static QString methodText(const QString &method);
    // The text of a start mode as shown ("best" → tr("best")).
    static QString startText(const QString &init);
    // The tooltip of a W cell: mean, sd, min and max of the per-episode coverage.
    QString spreadToolTip(int row, int tableColumn) const;

private:
    QString displayText(const ComparisonRow &row, int column) const;
    ComparisonTable m_table;
};

} // namespace patrol::studio
