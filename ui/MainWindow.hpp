#pragma once
#include <QMainWindow>

namespace sailtank {

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);
};

}  // namespace sailtank
