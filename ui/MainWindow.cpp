#include "ui/MainWindow.hpp"

#include <QLabel>

#include "app/Version.hpp"

namespace sailtank {

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
    setWindowTitle(QString::fromStdString(versionString()));
    setCentralWidget(new QLabel(tr("sailtank virtual towing tank"), this));
    resize(1280, 800);
}

}  // namespace sailtank
