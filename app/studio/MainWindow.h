#pragma once

#include <QMainWindow>

namespace patrol::studio {

class MainWindow : public QMainWindow
{
    Q_OBJECT
public:
    explicit MainWindow(QWidget *parent = nullptr);
};

} // namespace patrol::studio
