#pragma once

#include <QDialog>

class QComboBox;
class QSpinBox;

namespace patrol::studio {

// Edit > Preferences: the user-interface language (system default, English, Español; applied at
// the next start, as Qt translators are installed before any window exists) and the autosave
// interval. Both live in QSettings ("language", "autosaveMinutes").
class PreferencesDialog : public QDialog
{
    Q_OBJECT
public:
    explicit PreferencesDialog(QWidget *parent = nullptr);

    static constexpr int defaultAutosaveMinutes = 3;
    // The saved values (defaults when none are saved).
    static QString savedLanguage();
    static int savedAutosaveMinutes();

    QComboBox *languageBox() const { return m_language; }
    QSpinBox *autosaveBox() const { return m_autosave; }

    // Writes the dialog's values to QSettings (called on OK).
    void save() const;

private:
    QComboBox *m_language = nullptr;
    QSpinBox *m_autosave = nullptr;
};

} // namespace patrol::studio
