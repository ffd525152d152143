#include "CliCommand.h"
#include "CliCommands.h"
#include "PatrolError.h"

#include <QGuiApplication>
#include <QCoreApplication>
#include <QFileInfo>
#include <QTextStream>

#include <cstdio>
#include <cstring>
#include <memory>
#include <new>

namespace patrol::cli {

QString errorLine(const std::exception &error)
{
    if (dynamic_cast<const std::bad_alloc *>(&error))
        return QStringLiteral("out of memory (std::bad_alloc): the input asks for more memory than this machine has");
    if (const auto *patrolError = dynamic_cast<const PatrolError *>(&error))
        return patrolError->message();
    const QString text = QString::fromUtf8(error.what()).trimmed();
    const QString first = text.section(QLatin1Char('\n'), 0, 0).trimmed();
    return first.isEmpty() ? QStringLiteral("an unexpected error") : first;
}

std::vector<std::unique_ptr<CliCommand>> allCommands()
{
    std::vector<std::unique_ptr<CliCommand>> commands;
    for (const auto &factory : commandFactories())
        commands.push_back(factory());
    return commands;
}

int runPatrolCli(int argc, char **argv)
{
    // `patrol report` paints (fonts, PDF, SVG): it needs a QGuiApplication, offscreen
    // when there is no display. Every other command stays a QCoreApplication.
    const bool paints = argc > 1 && std::strcmp(argv[1], "report") == 0;
    if (paints && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM") && qEnvironmentVariableIsEmpty("DISPLAY")
        && qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    const std::unique_ptr<QCoreApplication> app = paints ? std::make_unique<QGuiApplication>(argc, argv) : std::make_unique<QCoreApplication>(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("patrol"));
    QCoreApplication::setApplicationVersion(QStringLiteral(PATROL_VERSION));
    QStringList args = QCoreApplication::arguments();
    args.removeFirst();

    QTextStream out(stdout);
    QTextStream err(stderr);
    auto commands = allCommands();
    const auto usage = [&](QTextStream &stream) {
        stream << "Usage: patrol <command> [options]\n\n"
               << "PatrolStudio's headless tool: every step of the studio from the command line.\n\n"
               << "Commands:\n";
        for (const auto &c : commands)
            stream << "  " << c->name().leftJustified(12) << c->summary() << "\n";
        stream << "\nRun `patrol <command> --help` for the options of one command.\n";
    };
    if (args.isEmpty()) {
        usage(err);
        return 2;
    }
    const QString name = args.takeFirst();
    if (name == QLatin1String("--help") || name == QLatin1String("-h") || name == QLatin1String("help")) {
        usage(out);
        return 0;
    }
    if (name == QLatin1String("--version")) {
        out << "patrol " << PATROL_VERSION << "\n";
        return 0;
    }
    for (const auto &c : commands) {
        if (c->name() != name)
            continue;
        try {
            return c->run(args);
        } catch (const std::exception &e) {
            // The inputs named on the command line (the existing files among its arguments): what
            // the user would look at first.
            QStringList inputs;
            for (const QString &a : args) {
                if (!a.startsWith(QLatin1Char('-')) && QFileInfo(a).isFile())
                    inputs << a;
            }
            err << "patrol " << name << ": " << errorLine(e)
                << (inputs.isEmpty() ? QString() : QStringLiteral(" (inputs: %1)").arg(inputs.join(QStringLiteral(", ")))) << "\n";
            return 1;
        } catch (...) {
            err << "patrol " << name << ": an unexpected error (not a std::exception)\n";
            return 1;
        }
    }
    err << "patrol: unknown command \"" << name << "\"\n\n";
    usage(err);
    return 2;
}

} // namespace patrol::cli
