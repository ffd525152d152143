#include "PreferencesDialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QSettings>
#include <QSpinBox>
#include <QVBoxLayout>

namespace patrol::studio {

PreferencesDialog::PreferencesDialog(QWidget *parent)
    : QDialog(parent)
{
    setObjectName(QStringLiteral("PreferencesDialog"));
    setWindowTitle(tr("Preferences"));
    auto *layout = new QVBoxLayout(this);
    auto *form = new QFormLayout;
    m_language = new QComboBox(this);
    m_language->addItem(tr("System default"), QString());
    m_language->addItem(QStringLiteral("English"), QStringLiteral("en"));
    m_language->addItem(QStringLiteral("Español"), QStringLiteral("es"));
    m_language->setCurrentIndex(std::max(0, m_language->findData(savedLanguage())));
    form->addRow(tr("&Language:"), m_language);
    m_autosave = new QSpinBox(this);
    m_autosave->setRange(1, 60);
    m_autosave->setSuffix(tr(" min"));
    m_autosave->setValue(savedAutosaveMinutes());
    m_autosave->setToolTip(tr("Unsaved changes are written to a side file this often, for recovery after a crash"));
    form->addRow(tr("&Autosave every:"), m_autosave);
    layout->addLayout(form);
    auto *note = new QLabel(tr("A new language applies the next time PatrolStudio starts."), this);
    note->setWordWrap(true);
    layout->addWidget(note);
    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    layout->addWidget(buttons);
    connect(buttons, &QDialogButtonBox::accepted, this, [this] {
        save();
        accept();
    });
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
}

QString PreferencesDialog::savedLanguage()
{
    return QSettings().value(QStringLiteral("language")).toString();
}

int PreferencesDialog::savedAutosaveMinutes()
{
    const int minutes = QSettings().value(QStringLiteral("autosaveMinutes"), defaultAutosaveMinutes).toInt();
    return minutes >= 1 && minutes <= 60 ? minutes : defaultAutosaveMinutes;
}

void PreferencesDialog::save() const
{
    QSettings settings;
    settings.setValue(QStringLiteral("language"), m_language->currentData().toString());
    settings.setValue(QStringLiteral("autosaveMinutes"), m_autosave->value());
}

} // namespace patrol::studio
