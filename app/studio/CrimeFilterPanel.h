#pragma once

#include "grid/CrimeFilter.h"
#include "grid/GeoData.h"

#include <QDate>
#include <QWidget>

#include <vector>

class QCheckBox;
class QDateEdit;
class QLabel;
class QListView;
class QStandardItemModel;

namespace patrol::studio {

// The crime filter of the Scenario dock: a checkable list of the crime types found in the data
// (with their counts) and an optional date range. Every type checked means "all types", which
// is stored as an empty list, so a project keeps counting new types that appear in its data.
class CrimeFilterPanel : public QWidget
{
    Q_OBJECT
public:
    explicit CrimeFilterPanel(QWidget *parent = nullptr);

    CrimeFilter filter() const;
    void setFilter(const CrimeFilter &filter);

    // The types and date span of the loaded crimes (all of them, filtered or not).
    void setCrimes(const std::vector<CrimeRecord> &crimes);

    QStandardItemModel *typeModel() const { return m_types; }
    QCheckBox *fromCheck() const { return m_useFrom; }
    QCheckBox *toCheck() const { return m_useTo; }
    QDateEdit *fromEdit() const { return m_from; }
    QDateEdit *toEdit() const { return m_to; }
    QString summaryText() const;

Q_SIGNALS:
    void filterChanged();

private:
    void setTypeRows(const std::vector<std::pair<QString, int>> &typeCounts, const QStringList &checked);
    void setAllChecked(bool checked);
    void updateSummary();
    void emitChanged();

    QStandardItemModel *m_types = nullptr;
    QWidget *m_typesBox = nullptr;
    QListView *m_typeView = nullptr;
    QCheckBox *m_useFrom = nullptr;
    QCheckBox *m_useTo = nullptr;
    QDateEdit *m_from = nullptr;
    QDateEdit *m_to = nullptr;
    QLabel *m_summary = nullptr;
    std::vector<std::pair<QString, int>> m_typeCounts;
    size_t m_crimeCount = 0; // of the last setCrimes(); none before a crimes file is read
    bool m_syncing = false;
};

} // namespace patrol::studio
