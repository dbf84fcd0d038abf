// sailtank: the desktop application. `sailtank [SESSION.json]`.
#include <QApplication>
#include <QCommandLineParser>

#include "app/Version.hpp"
#include "ui/MainWindow.hpp"

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    QApplication::setOrganizationName("sailtank");
    QApplication::setApplicationName("sailtank");
    QApplication::setApplicationVersion(QString::fromStdString(sailtank::versionString()));
    QCommandLineParser parser;
    parser.setApplicationDescription("Virtual towing tank for sailing yachts");
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addPositionalArgument("session", "Session file (.json) to open");
    parser.process(app);

    sailtank::MainWindow window;
    window.show();
    if (!parser.positionalArguments().isEmpty())
        window.openSession(parser.positionalArguments().first(), true);
    return app.exec();
}
