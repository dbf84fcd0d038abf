// sailtank: the desktop application. `sailtank [SESSION.json]`.
#include <QApplication>
#include <QCommandLineParser>
#include <QPushButton>
#include <QTimer>

#include <cstdio>

#include "app/Version.hpp"
#include "ui/MainWindow.hpp"
#include "ui/run/YachtSimulation.hpp"
#include "ui/widgets/SessionForm.hpp"
#include "ui/widgets/TankView.hpp"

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
    // For the README pictures (ui/screenshots.sh): the real window, grabbed once it is drawn.
    const QCommandLineOption screenshot("screenshot", "Save a picture of the window and quit.",
                                        "FILE.png");
    const QCommandLineOption view("view", "Camera preset: bow, stern, side, plan, underwater.",
                                  "NAME");
    const QCommandLineOption tab("tab", "Session panel to show first (hull, mass, wind, ...).",
                                 "NAME");
    const QCommandLineOption runFor("run-for",
                                    "Press Run once the session is open, and take the screenshot "
                                    "after this many seconds of the run.",
                                    "SECONDS");
    const QCommandLineOption hullForces("hull-forces",
                                        "Hull forces of the run: fast or cfd (default: the session's).",
                                        "SOURCE");
    const QCommandLineOption field("field", "Coloured field: cp, h or speed (default: the session's).",
                                   "NAME");
    parser.addOption(screenshot);
    parser.addOption(hullForces);
    parser.addOption(field);
    parser.addOption(runFor);
    parser.addOption(view);
    parser.addOption(tab);
    parser.process(app);

    sailtank::MainWindow window;
    window.setSimulationFactory(sailtank::sessionSimulation);
    window.show();
    if (!parser.positionalArguments().isEmpty())
        window.openSession(parser.positionalArguments().first(), true);
    if (parser.isSet(view)) {
        const auto v = sailtank::cameraViewFromName(parser.value(view).toStdString());
        if (!v) {
            std::fprintf(stderr, "sailtank: --view: expected bow, stern, side, plan or underwater\n");
            return 2;
        }
        window.tankView()->setView(*v);
    }
    if (parser.isSet(hullForces)) {
        const auto source = sailtank::hullForceSourceFromName(parser.value(hullForces).toStdString());
        if (!source) {
            std::fprintf(stderr, "sailtank: --hull-forces: expected fast or cfd\n");
            return 2;
        }
        window.setHullForceSource(*source);
    }
    if (parser.isSet(field)) {
        const auto f = sailtank::sceneFieldFromName(parser.value(field).toStdString());
        if (!f) {
            std::fprintf(stderr, "sailtank: --field: expected cp, h or speed\n");
            return 2;
        }
        window.tankView()->scene().setColouredField(*f);
    }
    if (parser.isSet(tab)) window.sessionForm()->showTab(parser.value(tab));
    int screenshotDelay_ms = 1500;
    if (parser.isSet(runFor)) {
        bool ok = false;
        const double seconds = parser.value(runFor).toDouble(&ok);
        if (!ok || seconds <= 0.0) {
            std::fprintf(stderr, "sailtank: --run-for: expected a positive number of seconds\n");
            return 2;
        }
        screenshotDelay_ms += static_cast<int>(seconds * 1000.0);
        QTimer::singleShot(1500, &window, [&window] {
            if (auto* run = window.findChild<QPushButton*>("run")) run->click();
        });
    }
    if (parser.isSet(screenshot)) {
        const QString file = parser.value(screenshot);
        QTimer::singleShot(screenshotDelay_ms, &window, [&window, file] {
            const bool ok = window.grab().save(file, "PNG");
            QCoreApplication::exit(ok ? 0 : 1);
        });
    }
    return app.exec();
}
