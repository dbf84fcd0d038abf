#include <QApplication>

#include "ui/MainWindow.hpp"

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    sailtank::MainWindow window;
    window.show();
    return app.exec();
}
