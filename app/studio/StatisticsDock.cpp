#include "StatisticsDock.h"

#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QTableWidget>
#include <QVBoxLayout>

namespace patrol::studio {

StatisticsDock::StatisticsDock(QWidget *parent)
    : QDockWidget(tr("Statistics"), parent)
{
    setObjectName(QStringLiteral("StatisticsDock"));
    auto *content = new QWidget(this);
    auto *layout = new QVBoxLayout(content);
    m_table = new QTableWidget(0, 2, content);
    m_table->setHorizontalHeaderLabels({tr("Quantity"), tr("Value")});
    m_table->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
    m_table->horizontalHeader()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
    m_table->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    // Narrower than its longest quantity: in a narrow dock the names wrap onto a second line
    // (the rows follow their contents) rather than the dock scrolling sideways. The values keep
    // their width.
    m_table->setMinimumWidth(2 * m_table->fontMetrics().horizontalAdvance(QStringLiteral("EPSG:32612  ")) + 40);
    m_table->setWordWrap(true);
    m_table->verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_table->verticalHeader()->hide();
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    layout->addWidget(m_table);
    m_warnings = new QLabel(content);
    m_warnings->setWordWrap(true);
    m_warnings->setStyleSheet(QStringLiteral("color: #a04000"));
    m_warnings->hide();
    layout->addWidget(m_warnings);
    setWidget(content);
}

void StatisticsDock::clear()
{
    m_table->setRowCount(0);
    m_warnings->hide();
}

void StatisticsDock::setStatistics(const GridStatistics &s, const QStringList &warnings)
{
    const QLocale locale;
    const auto integer = [&](int v) { return locale.toString(v); };
    const auto real = [&](double v, int decimals) { return locale.toString(v, 'f', decimals); };
    QList<QPair<QString, QString>> rows{
        {tr("Working CRS"), s.workingCrs},
        {tr("Zone area"), tr("%1 km²").arg(real(s.zoneAreaKm2, 3))},
        {tr("Crime density"), tr("%1 per km²").arg(real(s.crimeDensityPerKm2, 1))},
        {tr("Nodes (M)"), integer(s.keptNodes)},
        {tr("Edges"), integer(s.edges)},
        {tr("Zone nodes"), integer(s.zoneNodes)},
        {tr("Auxiliary nodes"), integer(s.auxiliaryNodes)},
        {tr("Walkable cells (map)"), integer(s.walkableCells)},
        {tr("Box (rows × cols)"), tr("%1 × %2").arg(s.boxRowMax - s.boxRowMin + 1).arg(s.boxColMax - s.boxColMin + 1)},
        {tr("Crime points"), integer(s.crimePoints)},
        {tr("Crimes kept"), integer(s.crimesKept)},
        {tr("Crimes in zone nodes"), integer(s.crimesInZoneNodes)},
        {tr("Dropped: too far from a street"), integer(s.crimesDroppedTooFar)},
        {tr("Dropped: outside the kept cells"), integer(s.crimesDroppedOutsideKept)},
        {tr("Left out by the crime filter"), integer(s.crimesFilteredOut)},
        {tr("Median snap distance"), tr("%1 m").arg(real(s.medianSnapDistance, 1))},
        {tr("Maximum snap distance"), tr("%1 m").arg(real(s.maxSnapDistance, 1))},
    };
    if (!s.excludedRoadTypes.isEmpty())
        rows.insert(8, {tr("Road types left out"), tr("%1 (%2 streets)").arg(s.excludedRoadTypes.join(QStringLiteral(", ")), integer(s.streetFeaturesExcludedByRoadType))});
    m_table->setRowCount(static_cast<int>(rows.size()));
    for (int i = 0; i < rows.size(); ++i) {
        m_table->setItem(i, 0, new QTableWidgetItem(rows[i].first));
        auto *value = new QTableWidgetItem(rows[i].second);
        value->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
        m_table->setItem(i, 1, value);
    }
    m_warnings->setText(warnings.join(QLatin1Char('\n')));
    m_warnings->setVisible(!warnings.isEmpty());
}

QList<QPair<QString, QString>> StatisticsDock::rows() const
{
    QList<QPair<QString, QString>> out;
    for (int i = 0; i < m_table->rowCount(); ++i)
        out.append({m_table->item(i, 0)->text(), m_table->item(i, 1)->text()});
    return out;
}

} // namespace patrol::studio
