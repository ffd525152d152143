#include "MainWindow.h"

namespace patrol::studio {

MainWindow::MainWindow(QWidget *parent)
    : QMainWindow(parent)
{
    setWindowTitle(tr("PatrolStudio"));
}

} // namespace patrol::studio
