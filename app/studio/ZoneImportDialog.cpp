#include "ZoneImportDialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHash>
#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QTreeWidget>
#include <QVBoxLayout>

namespace patrol::studio {

ZoneImportDialog::ZoneImportDialog(ZoneCatalog catalog, QWidget *parent, Purpose purpose)
    : QDialog(parent), m_catalog(std::move(catalog)), m_purpose(purpose)
{
    const bool areas = purpose == Purpose::Areas;
    setObjectName(areas ? QStringLiteral("AreaImportDialog") : QStringLiteral("ZoneImportDialog"));
    setWindowTitle(areas ? tr("Audit Areas — %1").arg(QFileInfo(m_catalog.path).fileName()) : tr("Import Zones — %1").arg(QFileInfo(m_catalog.path).fileName()));
    auto *layout = new QVBoxLayout(this);
    auto *form = new QFormLayout;
    m_field = new QComboBox(this);
    m_field->addItems(m_catalog.fields);
    form->addRow(areas ? tr("&Name areas by:") : tr("&Name zones by:"), m_field);
    m_weight = new QComboBox(this);
    m_weight->addItems(numericFields(m_catalog));
    m_weight->setToolTip(tr("A numeric attribute, such as the population, that the patrol share of each area is compared with"));
    if (areas)
        form->addRow(tr("&Weigh areas by:"), m_weight);
    else
        m_weight->hide();
    layout->addLayout(form);
    m_list = new QTreeWidget(this);
    m_list->setRootIsDecorated(false);
    m_list->setHeaderLabels({tr("Zone"), tr("Area"), tr("Parts")});
    m_list->header()->setSectionResizeMode(0, QHeaderView::Stretch);
    layout->addWidget(m_list);
    auto *buttons = new QHBoxLayout;
    auto *all = new QPushButton(tr("All"), this);
    auto *none = new QPushButton(tr("None"), this);
    buttons->addWidget(all);
    buttons->addWidget(none);
    buttons->addStretch();
    layout->addLayout(buttons);
    all->setVisible(!areas);
    none->setVisible(!areas);
    m_note = new QLabel(this);
    m_note->setWordWrap(true);
    layout->addWidget(m_note);
    m_buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    layout->addWidget(m_buttons);
    resize(480, 420);

    const int suggested = m_catalog.suggestedNameField();
    m_field->setCurrentIndex(suggested >= 0 ? suggested : 0);
    fillRows();
    connect(m_field, &QComboBox::currentIndexChanged, this, &ZoneImportDialog::fillRows);
    connect(m_list, &QTreeWidget::itemChanged, this, &ZoneImportDialog::updateButtons);
    connect(all, &QPushButton::clicked, this, [this] { setAllChecked(true); });
    connect(none, &QPushButton::clicked, this, [this] { setAllChecked(false); });
    connect(m_buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(m_buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
}

QString ZoneImportDialog::nameField() const
{
    return m_field->currentText();
}

QString ZoneImportDialog::weightField() const
{
    return m_weight->currentText();
}

QStringList ZoneImportDialog::numericFields(const ZoneCatalog &catalog)
{
    QStringList fields;
    for (int k = 0; k < catalog.fields.size(); ++k) {
        bool numeric = !catalog.features.empty();
        for (const ZoneCatalog::Feature &f : catalog.features) {
            bool ok = false;
            const double v = f.values.value(k).toDouble(&ok);
            numeric = numeric && ok && v >= 0.0;
        }
        if (numeric)
            fields << catalog.fields[k];
    }
    return fields;
}

QStringList ZoneImportDialog::selectedValues() const
{
    QStringList values;
    for (int row = 0; row < m_list->topLevelItemCount(); ++row) {
        const QTreeWidgetItem *item = m_list->topLevelItem(row);
        if ((item->flags() & Qt::ItemIsEnabled) && item->checkState(0) == Qt::Checked)
            values << item->data(0, Qt::UserRole).toString();
    }
    return values;
}

void ZoneImportDialog::setAllChecked(bool checked)
{
    for (int row = 0; row < m_list->topLevelItemCount(); ++row) {
        QTreeWidgetItem *item = m_list->topLevelItem(row);
        if (item->flags() & Qt::ItemIsEnabled)
            item->setCheckState(0, checked ? Qt::Checked : Qt::Unchecked);
    }
}

void ZoneImportDialog::fillRows()
{
    const QSignalBlocker blocker(m_list);
    m_list->clear();
    const int field = m_field->currentIndex();
    QHash<QString, int> counts;
    for (const ZoneCatalog::Feature &f : m_catalog.features)
        ++counts[field >= 0 ? f.values.value(field) : QString()];
    const QLocale locale;
    int duplicates = 0, multipart = 0;
    for (const ZoneCatalog::Feature &f : m_catalog.features) {
        const QString value = field >= 0 ? f.values.value(field) : QString();
        auto *item = new QTreeWidgetItem(m_list);
        item->setText(0, value.isEmpty() ? tr("(no value)") : value);
        item->setData(0, Qt::UserRole, value);
        item->setText(1, f.areaKm2 > 0.0 ? tr("%1 km²").arg(locale.toString(f.areaKm2, 'f', 2)) : tr("unknown"));
        item->setTextAlignment(1, Qt::AlignRight | Qt::AlignVCenter);
        item->setText(2, locale.toString(f.parts));
        item->setTextAlignment(2, Qt::AlignRight | Qt::AlignVCenter);
        QString why;
        if (m_purpose == Purpose::Areas) {
            // Every polygon is an area (several parts included); nothing to tick.
            item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
            continue;
        }
        if (value.trimmed().isEmpty() || counts.value(value) > 1) {
            why = tr("Another polygon has the same name under “%1”; choose an attribute whose values are unique").arg(m_field->currentText());
            ++duplicates;
        } else if (f.parts != 1) {
            why = tr("This zone has %1 separate parts; a patrol zone must be one polygon").arg(f.parts);
            ++multipart;
        }
        item->setFlags(why.isEmpty() ? (Qt::ItemIsEnabled | Qt::ItemIsUserCheckable | Qt::ItemIsSelectable) : Qt::ItemFlags());
        item->setCheckState(0, why.isEmpty() ? Qt::Checked : Qt::Unchecked);
        item->setToolTip(0, why);
    }
    QStringList notes;
    if (duplicates > 0)
        notes << tr("%1 polygons have a missing or repeated “%2” and cannot be told apart.").arg(duplicates).arg(m_field->currentText());
    if (multipart > 0)
        notes << tr("%1 polygons have several parts and are skipped.").arg(multipart);
    if (m_catalog.otherFeatures > 0)
        notes << tr("%1 features without a polygon are not listed.").arg(m_catalog.otherFeatures);
    m_note->setText(notes.join(QLatin1Char(' ')));
    m_note->setVisible(!notes.isEmpty());
    updateButtons();
}

void ZoneImportDialog::updateButtons()
{
    QPushButton *ok = m_buttons->button(QDialogButtonBox::Ok);
    if (m_purpose == Purpose::Areas) {
        ok->setText(tr("&Use %n area(s)", nullptr, m_list->topLevelItemCount()));
        ok->setEnabled(m_list->topLevelItemCount() > 0 && !m_weight->currentText().isEmpty());
        return;
    }
    const int n = static_cast<int>(selectedValues().size());
    ok->setText(tr("&Import %n zone(s)", nullptr, n));
    ok->setEnabled(n > 0);
}

} // namespace patrol::studio
