#include "CrimeFilterPanel.h"

#include "DateDisplay.h"

#include <QCheckBox>
#include <QDateEdit>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHash>
#include <QLabel>
#include <QListView>
#include <QPushButton>
#include <QStandardItemModel>
#include <QVBoxLayout>

#include <algorithm>

namespace patrol::studio {

namespace {

constexpr int kTypeRole = Qt::UserRole + 1;
const QString kIsoDate = QStringLiteral("yyyy-MM-dd");

} // namespace

CrimeFilterPanel::CrimeFilterPanel(QWidget *parent)
    : QWidget(parent)
{
    setObjectName(QStringLiteral("CrimeFilterPanel"));
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    // The type list only shows when the crimes have types (Mesa's have none).
    m_typesBox = new QWidget(this);
    auto *typesLayout = new QVBoxLayout(m_typesBox);
    typesLayout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_typesBox);
    auto *typesLabel = new QLabel(tr("Crime &types:"), m_typesBox);
    typesLayout->addWidget(typesLabel);
    m_types = new QStandardItemModel(this);
    m_typeView = new QListView(m_typesBox);
    m_typeView->setObjectName(QStringLiteral("crimeTypeList"));
    m_typeView->setModel(m_types);
    m_typeView->setMaximumHeight(110);
    m_typeView->setToolTip(tr("σ counts only the checked types; uncheck a type to leave it out"));
    typesLabel->setBuddy(m_typeView);
    typesLayout->addWidget(m_typeView);
    auto *buttons = new QHBoxLayout;
    auto *all = new QPushButton(tr("All"), m_typesBox);
    auto *none = new QPushButton(tr("None"), m_typesBox);
    buttons->addWidget(all);
    buttons->addWidget(none);
    buttons->addStretch();
    typesLayout->addLayout(buttons);

    auto *dates = new QGridLayout;
    m_useFrom = new QCheckBox(tr("&From:"), this);
    m_useTo = new QCheckBox(tr("T&o:"), this);
    m_from = new QDateEdit(this);
    m_to = new QDateEdit(this);
    for (QDateEdit *edit : {m_from, m_to}) {
        edit->setDisplayFormat(dateDisplayFormat());
        edit->setCalendarPopup(true);
        edit->setEnabled(false);
        edit->setDate(QDate::currentDate());
    }
    m_from->setToolTip(tr("First day counted (inclusive). Crimes without a readable date are left out while a bound is set"));
    m_to->setToolTip(tr("Last day counted (inclusive)"));
    dates->addWidget(m_useFrom, 0, 0);
    dates->addWidget(m_from, 0, 1);
    dates->addWidget(m_useTo, 1, 0);
    dates->addWidget(m_to, 1, 1);
    layout->addLayout(dates);
    m_summary = new QLabel(this);
    m_summary->setWordWrap(true);
    layout->addWidget(m_summary);
    m_typesBox->setVisible(false); // until crimes with types are loaded
    updateSummary();

    connect(all, &QPushButton::clicked, this, [this] { setAllChecked(true); });
    connect(none, &QPushButton::clicked, this, [this] { setAllChecked(false); });
    connect(m_types, &QStandardItemModel::itemChanged, this, &CrimeFilterPanel::emitChanged);
    connect(m_useFrom, &QCheckBox::toggled, m_from, &QDateEdit::setEnabled);
    connect(m_useTo, &QCheckBox::toggled, m_to, &QDateEdit::setEnabled);
    for (QCheckBox *box : {m_useFrom, m_useTo})
        connect(box, &QCheckBox::toggled, this, &CrimeFilterPanel::emitChanged);
    for (QDateEdit *edit : {m_from, m_to})
        connect(edit, &QDateEdit::dateChanged, this, [this] {
            if (sender() == m_from ? m_useFrom->isChecked() : m_useTo->isChecked())
                emitChanged();
        });
}

CrimeFilter CrimeFilterPanel::filter() const
{
    CrimeFilter f;
    QStringList checked;
    for (int row = 0; row < m_types->rowCount(); ++row) {
        const QStandardItem *item = m_types->item(row);
        if (item->checkState() == Qt::Checked)
            checked << item->data(kTypeRole).toString();
    }
    // Everything checked is "all types"; nothing checked keeps an explicit empty selection out
    // of reach (it would count no crime), so it reads as "all" too and the summary says so.
    if (checked.size() < m_types->rowCount() && !checked.isEmpty())
        f.types = checked;
    if (m_useFrom->isChecked())
        f.from = m_from->date().toString(kIsoDate);
    if (m_useTo->isChecked())
        f.to = m_to->date().toString(kIsoDate);
    return f;
}

void CrimeFilterPanel::setFilter(const CrimeFilter &filter)
{
    m_syncing = true;
    setTypeRows(m_typeCounts, filter.types);
    m_useFrom->setChecked(!filter.from.isEmpty());
    m_useTo->setChecked(!filter.to.isEmpty());
    if (!filter.from.isEmpty())
        m_from->setDate(QDate::fromString(filter.from, Qt::ISODate));
    if (!filter.to.isEmpty())
        m_to->setDate(QDate::fromString(filter.to, Qt::ISODate));
    m_syncing = false;
    updateSummary();
}

void CrimeFilterPanel::setCrimes(const std::vector<CrimeRecord> &crimes)
{
    QHash<QString, int> counts;
    QDate first, last;
    for (const CrimeRecord &c : crimes) {
        if (!c.type.isEmpty())
            ++counts[c.type];
        if (const auto d = CrimeFilter::crimeDate(c.dateTime)) {
            if (!first.isValid() || *d < first)
                first = *d;
            if (!last.isValid() || *d > last)
                last = *d;
        }
    }
    std::vector<std::pair<QString, int>> typeCounts;
    for (auto it = counts.constBegin(); it != counts.constEnd(); ++it)
        typeCounts.emplace_back(it.key(), it.value());
    std::sort(typeCounts.begin(), typeCounts.end(), [](const auto &a, const auto &b) { return a.second != b.second ? a.second > b.second : a.first < b.first; });
    const CrimeFilter current = filter();
    m_syncing = true;
    m_crimeCount = crimes.size();
    m_typeCounts = std::move(typeCounts);
    setTypeRows(m_typeCounts, current.types);
    // Unused bounds follow the data, so ticking "From" starts at the first crime's day.
    if (first.isValid() && !m_useFrom->isChecked())
        m_from->setDate(first);
    if (last.isValid() && !m_useTo->isChecked())
        m_to->setDate(last);
    m_syncing = false;
    updateSummary();
}

void CrimeFilterPanel::setTypeRows(const std::vector<std::pair<QString, int>> &typeCounts, const QStringList &checked)
{
    const QSignalBlocker blocker(m_types);
    m_types->clear();
    const auto addRow = [&](const QString &type, const QString &text) {
        auto *item = new QStandardItem(text);
        item->setData(type, kTypeRole);
        item->setCheckable(true);
        item->setEditable(false);
        item->setCheckState(checked.isEmpty() || checked.contains(type) ? Qt::Checked : Qt::Unchecked);
        m_types->appendRow(item);
    };
    for (const auto &[type, count] : typeCounts)
        addRow(type, tr("%1 (%2)").arg(type).arg(count));
    // A saved type that the current data lacks stays listed, so the filter is not lost.
    for (const QString &type : checked) {
        const bool present = std::any_of(typeCounts.begin(), typeCounts.end(), [&](const auto &tc) { return tc.first == type; });
        if (!present)
            addRow(type, tr("%1 (not in the data)").arg(type));
    }
    m_typesBox->setVisible(m_types->rowCount() > 0);
    m_typeView->reset();
}

void CrimeFilterPanel::setAllChecked(bool checked)
{
    {
        const QSignalBlocker blocker(m_types);
        for (int row = 0; row < m_types->rowCount(); ++row)
            m_types->item(row)->setCheckState(checked ? Qt::Checked : Qt::Unchecked);
    }
    m_typeView->viewport()->update();
    emitChanged();
}

QString CrimeFilterPanel::summaryText() const
{
    return m_summary->text();
}

void CrimeFilterPanel::updateSummary()
{
    const CrimeFilter f = filter();
    // With no crimes read yet there is nothing to say about their fields.
    if (m_crimeCount == 0 && !f.hasDateRange()) {
        m_summary->setText(tr("No crimes loaded yet: open a crimes file to filter them by type or date."));
        return;
    }
    if (m_types->rowCount() == 0 && !f.hasDateRange()) {
        m_summary->setText(tr("The crimes have no type field; a date range still applies when they have dates."));
        return;
    }
    bool noneChecked = m_types->rowCount() > 0;
    for (int row = 0; row < m_types->rowCount(); ++row)
        noneChecked = noneChecked && m_types->item(row)->checkState() != Qt::Checked;
    QString types = f.types.isEmpty() ? tr("all types") : tr("%n type(s)", nullptr, static_cast<int>(f.types.size()));
    if (noneChecked)
        types = tr("all types (none checked: a filter must keep at least one type)");
    QString dates = tr("any date");
    if (!f.from.isEmpty() && !f.to.isEmpty())
        dates = tr("%1 to %2").arg(f.from, f.to);
    else if (!f.from.isEmpty())
        dates = tr("from %1").arg(f.from);
    else if (!f.to.isEmpty())
        dates = tr("up to %1").arg(f.to);
    m_summary->setText(tr("σ counts %1, %2.").arg(types, dates));
}

void CrimeFilterPanel::emitChanged()
{
    if (m_syncing)
        return;
    // From after To cannot be a filter; move the other bound along instead of refusing.
    if (m_useFrom->isChecked() && m_useTo->isChecked() && m_from->date() > m_to->date()) {
        const QSignalBlocker blocker(sender() == m_from ? static_cast<QObject *>(m_to) : m_from);
        if (sender() == m_from)
            m_to->setDate(m_from->date());
        else
            m_from->setDate(m_to->date());
    }
    updateSummary();
    Q_EMIT filterChanged();
}

} // namespace patrol::studio
