#include "ComparisonTableModel.h"

#include <QFont>
#include <QRegularExpression>

namespace patrol::studio {

ComparisonTableModel::ComparisonTableModel(QObject *parent)
    : QAbstractTableModel(parent)
{
}

void ComparisonTableModel::setTable(ComparisonTable table)
{
    beginResetModel();
    m_table = std::move(table);
    m_table.sortPaperOrder();
    endResetModel();
}

void ComparisonTableModel::addRows(const std::vector<ComparisonRow> &rows)
{
    if (rows.empty())
        return;
    // A reset rather than an insert: the paper order interleaves the new rows and the bold cells
    // of every column can move.
    beginResetModel();
    for (const ComparisonRow &row : rows)
        m_table.addRow(row);
    m_table.sortPaperOrder();
    endResetModel();
}

void ComparisonTableModel::clear()
{
    setTable(ComparisonTable());
}

int ComparisonTableModel::tableColumn(int modelColumn)
{
    return modelColumn >= W3Column && modelColumn <= EntropyColumn ? modelColumn - W3Column : -1;
}

int ComparisonTableModel::rowCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : static_cast<int>(m_table.rows().size());
}

int ComparisonTableModel::columnCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : ColumnCount;
}

QString ComparisonTableModel::startText(const QString &init)
{
    if (init == QLatin1String("best"))
        return tr("best");
    if (init == QLatin1String("random"))
        return tr("random");
    if (init == QLatin1String("hybrid"))
        return tr("hybrid");
    return init;
}

QString ComparisonTableModel::spreadToolTip(int row, int column) const
{
    if (row < 0 || row >= rowCount() || column < 0 || column > 3)
        return QString();
    const ComparisonRow &r = m_table.rows()[static_cast<size_t>(row)];
    const auto &spread = r.spread[static_cast<size_t>(column)];
    if (!spread)
        return r.w[static_cast<size_t>(column)] ? QString() : tr("n/a: Top_%1 is empty").arg(CoverageMetrics::kPsi[static_cast<size_t>(column)]);
    // The same numbers as ComparisonTable::spreadText, translated.
    return tr("mean %1, sd %2, min %3, max %4 over %n episode(s)", nullptr, r.episodes)
        .arg(QString::number(spread->mean, 'f', 3), QString::number(spread->sd, 'f', 3), QString::number(spread->min, 'f', 3),
             QString::number(spread->max, 'f', 3));
}

QString ComparisonTableModel::methodText(const QString &method)
{
    if (method == QLatin1String("Greedy"))
        return tr("Greedy");
    // "Randomised planner (95 %)", the method of EvaluationDock::randomisedMethod.
    static const QRegularExpression randomised(QStringLiteral("^Randomised planner \\((\\d+) %\\)$"));
    const QRegularExpressionMatch match = randomised.match(method);
    if (match.hasMatch())
        return tr("Randomised planner (%1 %)").arg(match.captured(1));
    return method;
}

QString ComparisonTableModel::displayText(const ComparisonRow &row, int column) const
{
    switch (column) {
    case MethodColumn: return methodText(row.method);
    case LosColumn:
        if (row.losLabel == QLatin1String("Greedy"))
            return tr("Greedy");
        return row.losLabel == QLatin1String("Mix") ? tr("Mix") : row.losLabel;
    case StartColumn: return startText(row.init);
    case AgentsColumn: return QString::number(row.agents);
    default: break;
    }
    const int c = tableColumn(column);
    const auto value = ComparisonTable::printedValue(row, c);
    if (!value)
        return tr("n/a");
    return QString::number(*value, 'f', c == 4 ? 2 : 3);
}

QVariant ComparisonTableModel::data(const QModelIndex &index, int role) const
{
    if (!checkIndex(index, CheckIndexOption::IndexIsValid | CheckIndexOption::ParentIsInvalid))
        return {};
    const int r = index.row();
    const ComparisonRow &row = m_table.rows()[static_cast<size_t>(r)];
    const int c = tableColumn(index.column());
    switch (role) {
    case Qt::DisplayRole:
        return displayText(row, index.column());
    case ValueRole:
        if (index.column() == AgentsColumn)
            return row.agents;
        if (c >= 0) {
            const auto value = ComparisonTable::printedValue(row, c);
            return value ? QVariant(*value) : QVariant();
        }
        return displayText(row, index.column());
    case Qt::FontRole:
        if (c >= 0 && m_table.isBest(r, c)) {
            QFont font;
            font.setBold(true);
            return font;
        }
        return {};
    case Qt::ToolTipRole:
        if (c >= 0 && c < 4)
            return spreadToolTip(r, c);
        if (c == 4)
            return tr("Entropy of the visits over the zone cells (higher: less predictable routes)");
        return {};
    case Qt::TextAlignmentRole:
        if (index.column() >= AgentsColumn)
            return QVariant::fromValue(Qt::Alignment(Qt::AlignRight | Qt::AlignVCenter));
        return {};
    default:
        return {};
    }
}

QVariant ComparisonTableModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation == Qt::Vertical) {
        if (role == Qt::DisplayRole && section >= 0 && section < rowCount())
            return section + 1;
        return {};
    }
    if (section < 0 || section >= ColumnCount)
        return {};
    if (role == Qt::DisplayRole) {
        switch (section) {
        case MethodColumn: return tr("Method");
        case LosColumn: return tr("LoS");
        case StartColumn: return tr("Start");
        case AgentsColumn: return tr("N");
        case EntropyColumn: return tr("Entropy");
        default: return ComparisonTable::columnName(tableColumn(section)); // W3 .. W20: symbols
        }
    }
    if (role == Qt::ToolTipRole) {
        switch (section) {
        case MethodColumn: return tr("Greedy baseline or trained policy");
        case LosColumn: return tr("Line of sight L of the policy (the greedy always sees L = 6)");
        case StartColumn: return tr("Start positions of the patrols");
        case AgentsColumn: return tr("Number of patrols");
        case EntropyColumn: return tr("Entropy of the routes, to 2 decimals");
        default:
            return tr("Coverage index: share of the top %1 % crime cells visited, to 3 decimals")
                .arg(CoverageMetrics::kPsi[static_cast<size_t>(tableColumn(section))]);
        }
    }
    return {};
}

} // namespace patrol::studio
