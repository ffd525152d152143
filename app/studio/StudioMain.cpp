#include "StudioMain.h"

#include "MainWindow.h"

#include <QApplication>

namespace patrol::studio {

int runStudio(int argc, char **argv)
{
    QApplication app(argc, argv);
    QApplication::setApplicationName(QStringLiteral("PatrolStudio"));
    QApplication::setOrganizationName(QStringLiteral("PatrolStudio"));
    QApplication::setApplicationVersion(QStringLiteral(PATROL_VERSION));
    MainWindow window;
    window.show();
    return app.exec();
}

} // namespace patrol::studio
