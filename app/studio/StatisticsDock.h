#pragma once

#include "grid/GridStatistics.h"

#include <QDockWidget>
#include <QStringList>

class QLabel;
class QTableWidget;

namespace patrol::studio {

// The Statistics dock: the paper's zone-table figures (zone area in km², crime density, nodes,
// edges) plus zone and auxiliary nodes, crimes kept and dropped with reasons, and snap distances.
class StatisticsDock : public QDockWidget
{
    Q_OBJECT
public:
    explicit StatisticsDock(QWidget *parent = nullptr);

    void setStatistics(const GridStatistics &statistics, const QStringList &warnings);
    void clear();

    // (quantity, value) rows as shown, for tests and the CSV export.
    QList<QPair<QString, QString>> rows() const;

private:
    QTableWidget *m_table = nullptr;
    QLabel *m_warnings = nullptr;
};

} // namespace patrol::studio
