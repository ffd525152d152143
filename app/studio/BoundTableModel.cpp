#include "BoundTableModel.h"

#include "ComparisonTableModel.h"
#include "env/CoverageMetrics.h"

namespace patrol::studio {

BoundTableModel::BoundTableModel(QObject *parent)
    : QAbstractTableModel(parent)
{
}

void BoundTableModel::addRows(const std::vector<BoundRow> &rows)
{
    if (rows.empty())
        return;
    beginResetModel();
    m_rows.insert(m_rows.end(), rows.begin(), rows.end());
    endResetModel();
}

void BoundTableModel::clear()
{
    beginResetModel();
    m_rows.clear();
    endResetModel();
}

QString BoundTableModel::rowText(const BoundRow &row)
{
    switch (row.kind) {
    case BoundRow::Kind::Planner: return tr("Planner");
    case BoundRow::Kind::Bound: return tr("Upper bound");
    case BoundRow::Kind::Share: break;
    }
    const QString method = row.method == QLatin1String("Greedy") ? tr("Greedy") : row.method;
    const QString policy = row.losLabel == QLatin1String("Greedy") || row.losLabel.isEmpty() ? method
                                                                                           : tr("%1 L=%2").arg(method, row.losLabel);
    return tr("%1: share of achievable").arg(policy);
}

QString BoundTableModel::conventionText(const QString &convention)
{
    if (convention == QLatin1String("post-step"))
        return tr("post-step");
    if (convention == QLatin1String("with-starts"))
        return tr("with starts");
    return convention;
}

int BoundTableModel::rowCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : static_cast<int>(m_rows.size());
}

int BoundTableModel::columnCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant BoundTableModel::data(const QModelIndex &index, int role) const
{
    if (!checkIndex(index, CheckIndexOption::IndexIsValid | CheckIndexOption::ParentIsInvalid))
        return {};
    const BoundRow &row = m_rows[static_cast<size_t>(index.row())];
    const bool isW = index.column() >= W3Column && index.column() <= W20Column;
    const int c = index.column() - W3Column;
    if (role == Qt::DisplayRole) {
        switch (index.column()) {
        case RowColumn: return rowText(row);
        case ConventionColumn: return conventionText(row.convention);
        case StartColumn: return ComparisonTableModel::startText(row.init);
        case AgentsColumn: return QString::number(row.agents);
        default: break;
        }
        const auto &value = row.w[static_cast<size_t>(c)];
        return value ? QString::number(*value, 'f', 3) : tr("n/a");
    }
    if (role == ValueRole && isW) {
        const auto &value = row.w[static_cast<size_t>(c)];
        return value ? QVariant(*value) : QVariant();
    }
    if (role == Qt::TextAlignmentRole && (isW || index.column() == AgentsColumn))
        return QVariant::fromValue(Qt::Alignment(Qt::AlignRight | Qt::AlignVCenter));
    if (role == Qt::ToolTipRole && index.column() == RowColumn) {
        switch (row.kind) {
        case BoundRow::Kind::Planner: return tr("The best routes the planner found from the same starts");
        case BoundRow::Kind::Bound: return tr("No policy can cover more than this from the same starts");
        case BoundRow::Kind::Share: return tr("The policy's W divided by the upper bound's W (1.000: the best possible)");
        }
    }
    return {};
}

QVariant BoundTableModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal || section < 0 || section >= ColumnCount)
        return {};
    if (role == Qt::DisplayRole) {
        switch (section) {
        case RowColumn: return tr("Best possible");
        case ConventionColumn: return tr("Counting");
        case StartColumn: return tr("Start");
        case AgentsColumn: return tr("N");
        default: return ComparisonTable::columnName(section - W3Column);
        }
    }
    if (role == Qt::ToolTipRole && section == ConventionColumn)
        return tr("post-step: only the cells reached after a move count (trained policies); with starts: the start cells count too (the greedy)");
    return {};
}

} // namespace patrol::studio
