#include "StudioMain.h"

#include "DataPaths.h"
#include "MainWindow.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QFileInfo>
#include <QLibraryInfo>
#include <QLocale>
#include <QSettings>
#include <QTranslator>

namespace patrol::studio {

QString defaultProjectPath()
{
    return DataPaths::sampleProjectPath();
}

bool installStudioTranslation(QTranslator &translator, const QString &languageCode)
{
    const QLocale locale = languageCode.isEmpty() ? QLocale::system() : QLocale(languageCode);
    // Dates and numbers follow the interface's language too: a Spanish interface with an English
    // date in the Replay dock read as a mistake. Widgets made from now on take this locale.
    QLocale::setDefault(locale);
    return translator.load(locale, QStringLiteral("patrolstudio"), QStringLiteral("_"), QStringLiteral(":/i18n"))
        && QCoreApplication::installTranslator(&translator);
}

int runStudio(int argc, char **argv)
{
    QApplication app(argc, argv);
    QApplication::setApplicationName(QStringLiteral("PatrolStudio"));
    QApplication::setOrganizationName(QStringLiteral("PatrolStudio"));
    QApplication::setApplicationVersion(QStringLiteral(PATROL_VERSION));

    QCommandLineParser parser;
    parser.setApplicationDescription(QApplication::translate("main", "PatrolStudio: plan police patrol routes with cooperative multi-agent RL."));
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addPositionalArgument(QStringLiteral("project"),
                                 QApplication::translate("main", "Project file (.patrolproj) to open; default: the bundled Mesa sample."));
    const QCommandLineOption screenshot(QStringLiteral("screenshot"),
                                        QApplication::translate("main", "Save the window to FILE once the grid is shown, then quit."),
                                        QStringLiteral("FILE"));
    parser.addOption(screenshot);
    const QCommandLineOption language(QStringLiteral("language"),
                                      QApplication::translate("main", "User interface language (en, es); default: the system's, or the one saved in the settings."),
                                      QStringLiteral("CODE"));
    parser.addOption(language);
    const QCommandLineOption empty(QStringLiteral("new"), QApplication::translate("main", "Start with a new, empty project instead of the sample."));
    parser.addOption(empty);
    const QCommandLineOption teach(QStringLiteral("teach"),
                                   QApplication::translate("main", "Start in teaching mode: the guided class walkthrough (data, zone, grid, greedy, training, replay, comparison, upper bound)."));
    parser.addOption(teach);
    parser.process(app);

    // The language follows the system locale unless overridden (command line, then settings).
    QString code = parser.value(language);
    if (code.isEmpty())
        code = QSettings().value(QStringLiteral("language")).toString();
    QTranslator translator;
    installStudioTranslation(translator, code);

    StudioOptions options;
    options.projectPath = parser.isSet(empty) ? QString() : parser.positionalArguments().value(0, defaultProjectPath());
    options.screenshotPath = parser.value(screenshot);
    options.teaching = parser.isSet(teach);
    if (options.teaching && !parser.isSet(empty) && parser.positionalArguments().isEmpty())
        options.projectPath.clear(); // the lesson opens its data itself
    if (!options.screenshotPath.isEmpty()) {
        options.showDialogs = false;
        options.restoreWindowState = false;
    }
    MainWindow window(options);
    if (!options.screenshotPath.isEmpty())
        window.resize(1500, 900);
    window.show();
    return app.exec();
}

} // namespace patrol::studio
