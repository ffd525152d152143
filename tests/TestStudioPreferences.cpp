// Edit > Preferences: the language override and the autosave interval, kept in QSettings.

#include "TestStudioFixtures.h"
#include "studio/PreferencesDialog.h"

#include <QComboBox>
#include <QSettings>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTest>

using namespace patrol::studio;

class TestStudioPreferences : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }
    void init() { QSettings().clear(); }
    void defaultsWithoutSettings();
    void savedValuesComeBack_data();
    void savedValuesComeBack();
    void badSavedIntervalFallsBack_data();
    void badSavedIntervalFallsBack();
    void windowUsesTheSavedInterval();
};

void TestStudioPreferences::defaultsWithoutSettings()
{
    PreferencesDialog dialog;
    QCOMPARE(dialog.languageBox()->currentData().toString(), QString()); // system default
    QCOMPARE(dialog.autosaveBox()->value(), 3);
}

void TestStudioPreferences::savedValuesComeBack_data()
{
    QTest::addColumn<QString>("language");
    QTest::addColumn<int>("minutes");
    QTest::newRow("Spanish, 7 min") << "es" << 7;
    QTest::newRow("English, 1 min") << "en" << 1;
    QTest::newRow("system, 60 min") << "" << 60;
}

void TestStudioPreferences::savedValuesComeBack()
{
    QFETCH(QString, language);
    QFETCH(int, minutes);
    {
        PreferencesDialog dialog;
        dialog.languageBox()->setCurrentIndex(dialog.languageBox()->findData(language));
        dialog.autosaveBox()->setValue(minutes);
        dialog.save();
    }
    QCOMPARE(QSettings().value(QStringLiteral("language")).toString(), language); // what StudioMain reads at start
    QCOMPARE(PreferencesDialog::savedLanguage(), language);
    QCOMPARE(PreferencesDialog::savedAutosaveMinutes(), minutes);
    PreferencesDialog again;
    QCOMPARE(again.languageBox()->currentData().toString(), language);
    QCOMPARE(again.autosaveBox()->value(), minutes);
}

void TestStudioPreferences::badSavedIntervalFallsBack_data()
{
    QTest::addColumn<QVariant>("saved");
    QTest::newRow("zero") << QVariant(0);
    QTest::newRow("too long") << QVariant(61);
    QTest::newRow("text") << QVariant(QStringLiteral("often"));
}

void TestStudioPreferences::badSavedIntervalFallsBack()
{
    QFETCH(QVariant, saved);
    QSettings().setValue(QStringLiteral("autosaveMinutes"), saved);
    QCOMPARE(PreferencesDialog::savedAutosaveMinutes(), PreferencesDialog::defaultAutosaveMinutes);
}

void TestStudioPreferences::windowUsesTheSavedInterval()
{
    QSettings().setValue(QStringLiteral("autosaveMinutes"), 7);
    StudioOptions options;
    options.showDialogs = false;
    options.restoreWindowState = false;
    MainWindow window(options);
    QCOMPARE(window.autosaveInterval(), 7 * 60 * 1000);
    options.autosaveIntervalMs = 250; // a test's own interval wins
    MainWindow quick(options);
    QCOMPARE(quick.autosaveInterval(), 250);
}

QTEST_MAIN(TestStudioPreferences)
#include "TestStudioPreferences.moc"
