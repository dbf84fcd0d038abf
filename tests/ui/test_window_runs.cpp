// Runs in the main window under Xvfb (QTest): the run is built on the worker thread while the
// window goes on (Stop, Pause and closing during the build; a failed build as the usual error
// dialog); a run saved by closing the window continues in a new window as the run through; and
// a window run with untouched live controls is the CLI's run of the session, step for step.
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QLabel>
#include <QMessageBox>
#include <QProcess>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "app/SessionFile.hpp"
#include "solver/core/Scales.hpp"
#include "ui/MainWindow.hpp"
#include "ui/run/YachtSimulation.hpp"
#include "WindowDriving.hpp"

using namespace sailtank;
using namespace sailtank::windowdriving;

namespace {

const std::string kSessions = std::string(SAILTANK_SOURCE_DIR) + "/resources/sessions/";

double value(const RunSample& s, const std::string& name) {
    for (const auto& [n, v] : s.values)
        if (n == name) return v;
    return std::nan("");
}

// The largest difference between two histories over their common steps (values, time and the
// controls in effect); NaN where a step or a value is missing.
double largestDifference(const std::vector<RunSample>& a, const std::vector<RunSample>& b) {
    if (a.size() != b.size()) return std::nan("");
    double worst = 0.0;
    for (std::size_t n = 0; n < a.size(); ++n) {
        if (a[n].step != b[n].step || a[n].values.size() != b[n].values.size()) return std::nan("");
        worst = std::max(worst, std::abs(a[n].time_s - b[n].time_s));
        for (std::size_t k = 0; k < a[n].values.size(); ++k) {
            if (a[n].values[k].first != b[n].values[k].first) return std::nan("");
            worst = std::max(worst, std::abs(a[n].values[k].second - b[n].values[k].second));
        }
        if (a[n].controls.has_value() != b[n].controls.has_value()) return std::nan("");
        if (a[n].controls) {
            const LiveControls &x = *a[n].controls, &y = *b[n].controls;
            for (const double d : {x.gp - y.gp, x.gd - y.gd, x.target_heading_deg - y.target_heading_deg,
                                   x.true_wind_speed_mps - y.true_wind_speed_mps,
                                   x.true_wind_angle_deg - y.true_wind_angle_deg})
                worst = std::max(worst, std::abs(d));
        }
    }
    return worst;
}

// `steps` steps of a run stepped on this thread, as the reference the window's runs are held to.
std::vector<RunSample> steppedDirectly(SimulationRun run, long steps) {
    run.prepare();
    std::vector<RunSample> out;
    bool more = true;
    while (more && long(out.size()) < steps) {
        RunSample sample;
        more = run.step(sample);
        sample.scene.reset();
        out.push_back(std::move(sample));
    }
    return out;
}

// The samples of `history` up to and including step `last`.
std::vector<RunSample> upTo(const std::vector<RunSample>& history, long last) {
    std::vector<RunSample> out;
    for (const RunSample& s : history)
        if (s.step <= last) out.push_back(s);
    return out;
}

}  // namespace

class WindowRunsTest : public QObject {
    Q_OBJECT

private:
    QTemporaryDir dir_;
    QString path(const QString& name) const { return dir_.filePath(name); }
    // The coarse Wigley towing session in the test's folder (its restart state goes beside it).
    QString coarseTow(const QString& name) const {
        saveSession(loadSession(kSessions + "wigley-fn0316-coarse.json").session, path(name).toStdString());
        return path(name);
    }
    // The IACC course change of paper Fig. 15 beside a copy of its hull, ending at `duration_s`.
    QString courseChange(const QString& name, double duration_s) const {
        if (!QFile::exists(path("iacc.hull")))
            QFile::copy(QString(SAILTANK_SOURCE_DIR) + "/hulls/iacc.hull", path("iacc.hull"));
        LoadedSession loaded = loadSession(kSessions + "iacc-course-change-case2.json");
        loaded.session.procedure.duration_s = duration_s;
        saveSession(loaded.session, path(name).toStdString());
        return path(name);
    }
    static bool busy(const MainWindow& w) {
        const auto* progress = w.findChild<QProgressBar*>();
        return progress->minimum() == 0 && progress->maximum() == 0;
    }
    static QString status(const MainWindow& w) { return w.findChild<QLabel*>("runStatus")->text(); }

private slots:
    void initTestCase() {
        QStandardPaths::setTestModeEnabled(true);
        QCoreApplication::setOrganizationName("sailtank-test");
        QCoreApplication::setApplicationName("sailtank-test-runs");
        QSettings().clear();
        QVERIFY(dir_.isValid());
    }

    // The CFD towing tank's grid, flow solver and water at rest are built by the run's
    // preparation on the worker thread; the window's thread handles its events meanwhile (the
    // preparation does not end before the window has shown it, busy, and a timer of this thread
    // has fired during it); then the steps come.
    void theRunIsBuiltOnTheWorkerThreadWhileTheWindowGoesOn() {
        const std::thread::id gui = std::this_thread::get_id();
        auto preparedOn = std::make_shared<std::thread::id>();
        auto inPreparation = std::make_shared<std::atomic<bool>>(false);
        auto seenByWindow = std::make_shared<std::atomic<bool>>(false);
        auto waitedFor = std::make_shared<std::atomic<bool>>(false);
        MainWindow w;
        w.setSimulationFactory([=](const Session& s, const std::filesystem::path& f, HullForceSource source,
                                   const std::optional<std::filesystem::path>& restart) {
            SimulationRun run = sessionSimulation(s, f, source, restart);
            run.prepare = [=, build = run.prepare] {
                *preparedOn = std::this_thread::get_id();
                *inPreparation = true;
                build();
                // Held until the window has shown the preparation (10 s at most: a failure, not a hang).
                for (int wait = 0; wait < 10000 && !*seenByWindow; ++wait)
                    std::this_thread::sleep_for(std::chrono::milliseconds(1));
                *waitedFor = seenByWindow->load();
                *inPreparation = false;
            };
            return run;
        });
        w.show();
        QVERIFY(w.openSession(coarseTow("built-on-worker.json")));
        w.setHullForceSource(HullForceSource::Cfd);
        int ticks = 0;
        QTimer timer;
        connect(&timer, &QTimer::timeout, [&] {
            if (!*inPreparation) return;
            ++ticks;
            if (busy(w) && status(w).contains("building the grid")) *seenByWindow = true;
        });
        timer.start(5);
        w.findChild<QPushButton*>("run")->click();  // returns before anything is built
        QCOMPARE(w.runState(), RunController::State::Running);
        QTRY_VERIFY_WITH_TIMEOUT(w.history().size() >= 2, 30000);
        timer.stop();
        std::printf("preparation on the worker thread: %s; the window's thread ran %d timer events during it and "
                    "showed \"%s\" (busy bar) before it ended; status now \"%s\"\n",
                    *preparedOn != gui ? "yes" : "no", ticks, "running, building the grid, ...",
                    qPrintable(status(w)));
        QVERIFY(*preparedOn != std::thread::id());
        QVERIFY(*preparedOn != gui);
        QVERIFY(*waitedFor);
        QVERIFY(ticks > 0);
        QVERIFY(!busy(w));  // the steps count again
        w.findChild<QPushButton*>("stop")->click();
        QTRY_COMPARE(w.runState(), RunController::State::Stopped);
    }

    // Pause, Stop and closing the window while the run is being built: the window answers at
    // once; the run takes effect when the build has ended (paused: no step until Step; stopped:
    // no step at all), with no error; a closed window lets the build go and is destroyed cleanly.
    void pauseStopAndCloseDuringThePreparation() {
        auto gate = std::make_shared<std::atomic<bool>>(false);
        auto built = std::make_shared<std::atomic<int>>(0);
        const std::unique_ptr<void, std::function<void(void*)>> openGate(gate.get(), [gate](void*) { *gate = true; });
        const auto factory = [=](const Session& s, const std::filesystem::path& f, HullForceSource source,
                                 const std::optional<std::filesystem::path>& restart) {
            SimulationRun run = sessionSimulation(s, f, source, restart);
            run.prepare = [=, build = run.prepare] {
                while (!*gate) std::this_thread::sleep_for(std::chrono::milliseconds(1));
                build();
                ++*built;
            };
            return run;
        };
        const QString file = coarseTow("stop-in-preparation.json");
        auto* w = new MainWindow;
        w->setSimulationFactory(factory);
        w->show();
        QVERIFY(w->openSession(file));
        w->setHullForceSource(HullForceSource::Cfd);
        QSignalSpy errors(w, &MainWindow::errorShown);

        // Paused during the build: then one step per Step.
        w->findChild<QPushButton*>("run")->click();
        QTRY_VERIFY(busy(*w));
        w->findChild<QPushButton*>("pause")->click();
        QCOMPARE(w->runState(), RunController::State::Paused);
        QTRY_VERIFY2(status(*w).startsWith("paused, building"), qPrintable(status(*w)));
        *gate = true;
        QTRY_VERIFY_WITH_TIMEOUT(!busy(*w), 20000);
        QTest::qWait(200);
        QCOMPARE(w->history().size(), std::size_t(0));
        QVERIFY(w->findChild<QPushButton*>("step")->isEnabled());
        w->findChild<QPushButton*>("step")->click();
        QTRY_COMPARE_WITH_TIMEOUT(w->history().size(), std::size_t(1), 20000);
        w->findChild<QPushButton*>("stop")->click();
        QTRY_COMPARE(w->runState(), RunController::State::Stopped);

        // Stopped during the build: the window goes on; the run ends with no step.
        *gate = false;
        QTRY_VERIFY(w->findChild<QPushButton*>("run")->isEnabled());  // once the window has the stop
        w->findChild<QPushButton*>("run")->click();
        QTRY_VERIFY(busy(*w));
        w->findChild<QPushButton*>("stop")->click();  // returns while the build waits at the gate
        QTest::qWait(100);
        QCOMPARE(w->runState(), RunController::State::Running);
        *gate = true;
        QTRY_COMPARE_WITH_TIMEOUT(w->runState(), RunController::State::Stopped, 20000);
        QTest::qWait(200);
        QCOMPARE(w->history().size(), std::size_t(0));
        QVERIFY(!busy(*w));
        QVERIFY(w->findChild<QPushButton*>("run")->isEnabled());
        QCOMPARE(errors.count(), 0);

        // Closed during the build: at once, with no question (nothing to save), and destroyed
        // once the build has ended.
        *gate = false;
        QTRY_VERIFY(w->findChild<QPushButton*>("run")->isEnabled());  // once the window has the stop
        w->findChild<QPushButton*>("run")->click();
        QTRY_VERIFY(busy(*w));
        QVERIFY(w->close());
        QVERIFY(!w->isVisible());
        *gate = true;
        QTRY_COMPARE_WITH_TIMEOUT(w->runState(), RunController::State::Stopped, 20000);
        delete w;
        std::printf("builds completed: %d (paused, stopped and closed during the build); errors shown: %d\n",
                    built->load(), int(errors.count()));
        QCOMPARE(built->load(), 3);
    }

    // A hull file that cannot be read fails the run's build on the worker: the usual error
    // dialog naming file and field, the run failed, the window usable (the run again, another
    // session opened).
    void aFailedBuildIsShownAsTheUsualErrorDialog() {
        QFile bad(path("bad.hull"));
        QVERIFY(bad.open(QIODevice::WriteOnly));
        bad.write("this is not a hull file\n");
        bad.close();
        // The fast model's hull (the course change) and the CFD towing tank's grid (the coarse tow).
        const std::pair<QString, HullForceSource> runs[] = {{courseChange("bad-hull-fast.json", 60.0), HullForceSource::Fast},
                                                            {coarseTow("bad-hull-tank.json"), HullForceSource::Cfd}};
        MainWindow w;
        w.setSimulationFactory(sessionSimulation);
        w.show();
        for (const auto& [file, source] : runs) {
            LoadedSession loaded = loadSession(file.toStdString());
            loaded.session.hull.shape = HullFileRef{"bad.hull", {}};
            saveSession(loaded.session, file.toStdString());
            QVERIFY(w.openSession(file, true));
            w.setHullForceSource(source);
            QSignalSpy errors(&w, &MainWindow::errorShown);
            w.findChild<QPushButton*>("run")->click();
            QTRY_COMPARE_WITH_TIMEOUT(w.runState(), RunController::State::Failed, 20000);
            QTRY_COMPARE(errors.count(), 1);
            const QString message = errors.first().first().toString();
            std::printf("%s: the build failed: %s\n", hullForceSourceName(source), qPrintable(message));
            QVERIFY(message.contains("bad.hull"));
            QVERIFY(message.contains("/hull/file"));
            auto* box = w.findChild<QMessageBox*>("errorDialog");
            QVERIFY(box && box->isVisible());
            QVERIFY(!busy(w));
            QVERIFY(w.findChild<QPushButton*>("run")->isEnabled());
            box->button(QMessageBox::Ok)->click();
            QTRY_VERIFY(w.findChild<QMessageBox*>("errorDialog") == nullptr);
        }
        QVERIFY(w.openSession(coarseTow("after-bad-hull.json")));
        w.setHullForceSource(HullForceSource::Cfd);
        w.findChild<QPushButton*>("run")->click();
        QTRY_VERIFY_WITH_TIMEOUT(!w.history().empty(), 20000);
        w.findChild<QPushButton*>("stop")->click();
        QTRY_COMPARE(w.runState(), RunController::State::Stopped);
    }

    // A window run of the course change with no live control touched is the CLI's run of the
    // same session: every step of the window's history against history.csv (ten significant
    // digits) in the quantities both have.
    void untouchedControlsGiveTheCliRun() {
        constexpr long kSteps = 61;
        const QString file = courseChange("as-the-cli.json", 3600.0);
        std::vector<RunSample> window;
        {
            MainWindow w;
            w.setSimulationFactory(sessionSimulation);
            w.show();
            QVERIFY(w.openSession(file));
            w.findChild<QPushButton*>("run")->click();
            QTRY_VERIFY_WITH_TIMEOUT(w.history().size() >= std::size_t(kSteps), 30000);
            w.findChild<QPushButton*>("stop")->click();
            QTRY_COMPARE(w.runState(), RunController::State::Stopped);
            window = upTo(w.history(), kSteps);
        }
        QProcess cli;
        cli.start(SAILTANK_CLI, {"run", file, "--out", path("as-the-cli"), "--steps", QString::number(kSteps)});
        QVERIFY(cli.waitForFinished(60000));
        QVERIFY2(cli.exitCode() == 0, cli.readAllStandardError().constData());
        QFile csv(path("as-the-cli") + "/history.csv");
        QVERIFY(csv.open(QIODevice::ReadOnly));
        QStringList header;
        std::vector<std::map<QString, double>> rows;
        for (const QByteArray& line : csv.readAll().split('\n')) {
            if (line.startsWith("phase")) header = QString(line).split(',');
            if (!line.startsWith('"')) continue;
            const QList<QByteArray> cells = line.split(',');
            std::map<QString, double> row;
            for (int c = 1; c < cells.size() && c < header.size(); ++c) row[header[c]] = cells[c].toDouble();
            rows.push_back(row);
        }
        QCOMPARE(long(rows.size()), kSteps + 1);  // the initial state, then one row a step
        QCOMPARE(long(window.size()), kSteps);

        // The window's quantity from the CLI's columns of the same step.
        const std::vector<std::pair<std::string, std::function<double(const std::map<QString, double>&)>>> same = {
            {"speed [kn]", [](const auto& r) { return mpsToKnots(r.at("speed_mps")); }},
            {"heel [deg]", [](const auto& r) { return r.at("heel_deg"); }},
            {"leeway [deg]", [](const auto& r) { return r.at("leeway_deg"); }},
            {"heading [deg]", [](const auto& r) { return r.at("heading_deg"); }},
            {"rudder [deg]", [](const auto& r) { return r.at("rudder_deg"); }},
            {"hull resistance [N]",
             [](const auto& r) {
                 const double psi = degToRad(r.at("heading_deg"));
                 return -(r.at("hull_hydrodynamic_Fx_n") * std::cos(psi) + r.at("hull_hydrodynamic_Fy_n") * std::sin(psi));
             }},
            {"hull side force [N]", [](const auto& r) {
                 const double psi = degToRad(r.at("heading_deg"));
                 return -r.at("hull_hydrodynamic_Fx_n") * std::sin(psi) + r.at("hull_hydrodynamic_Fy_n") * std::cos(psi);
             }}};
        double worst = 0.0;
        std::string worstAt;
        auto compare = [&](const std::string& name, long step, double got, double cli, double scale) {
            const double d = std::abs(got - cli) / scale;
            if (d > worst) worst = d, worstAt = name + " at step " + std::to_string(step);
        };
        for (const RunSample& s : window) {
            const auto& row = rows[std::size_t(s.step)];
            QVERIFY(std::abs(s.time_s - row.at("time_s")) < 1e-9 * row.at("time_s"));
            for (const auto& [name, fromCli] : same) {
                // The resistance and side force are sums of two products: held to their size.
                const double cli = fromCli(row);
                const double scale = name.find("[N]") != std::string::npos
                                         ? std::hypot(row.at("hull_hydrodynamic_Fx_n"), row.at("hull_hydrodynamic_Fy_n"))
                                         : std::max(std::abs(cli), 1e-6);
                compare(name, s.step, value(s, name), cli, scale);
            }
            QVERIFY(s.controls.has_value());
            compare("tws_mps", s.step, s.controls->true_wind_speed_mps, row.at("tws_mps"), row.at("tws_mps"));
            compare("twa_deg", s.step, s.controls->true_wind_angle_deg, row.at("twa_deg"), std::abs(row.at("twa_deg")));
        }
        const RunSample& last = window.back();
        std::printf("window run with untouched controls against `sailtank-cli run --steps %ld` of the same session: "
                    "largest relative difference %.3e (%s) over %zu steps x 9 quantities; at step %ld heading %.9f deg "
                    "(CLI %.9f), rudder %.9f deg (CLI %.9f)\n",
                    kSteps, worst, worstAt.c_str(), window.size(), last.step, value(last, "heading [deg]"),
                    rows.back().at("heading_deg"), value(last, "rudder [deg]"), rows.back().at("rudder_deg"));
        QVERIFY(worst < 1e-8);  // history.csv's ten digits
    }

    // A changed Gp reaches the run at the next step: the history records the session's Gp' up
    // to the step the change was made after, the new one from the next step on; and the boat is
    // the one stepped directly with the change applied after that step, bit for bit.
    void aChangedGainShowsInTheHistoryFromTheNextStep() {
        const QString file = courseChange("gain-change.json", 3600.0);
        const Session session = loadSession(file.toStdString()).session;
        constexpr double kNewGp = 3.5;
        std::vector<RunSample> window;
        long changedAfter = 0;
        {
            MainWindow w;
            w.setSimulationFactory(sessionSimulation);
            w.show();
            QVERIFY(w.openSession(file));
            w.findChild<QPushButton*>("run")->click();
            QTRY_VERIFY_WITH_TIMEOUT(w.history().size() >= 10, 30000);
            w.findChild<QPushButton*>("pause")->click();
            QTRY_COMPARE(w.runState(), RunController::State::Paused);
            std::size_t paused = 0;
            for (int wait = 0; wait < 50 && (paused == 0 || w.history().size() != paused); ++wait) {
                paused = w.history().size();
                QTest::qWait(100);
            }
            changedAfter = w.history().back().step;
            w.findChild<QDoubleSpinBox*>("liveGp")->setValue(kNewGp);
            for (int n = 0; n < 3; ++n) {
                w.findChild<QPushButton*>("step")->click();
                QTRY_COMPARE(w.history().size(), paused + std::size_t(n + 1));
            }
            w.findChild<QPushButton*>("stop")->click();
            QTRY_COMPARE(w.runState(), RunController::State::Stopped);
            window = w.history();
        }
        // The reference: stepped directly, the change applied after the same step; and the run
        // without the change. Both go on for 60 steps more than the window took, for the change's
        // effect (the steering gear may be at its rate limit in the steps just after it).
        constexpr long kLater = 60;
        SimulationRun direct = yachtSimulation(session, file.toStdString());
        direct.prepare();
        std::vector<RunSample> expected;
        for (long n = 1; n <= long(window.size()) + kLater; ++n) {
            if (n == changedAfter + 1) {
                LiveControlChange change;
                change.gp = kNewGp;
                direct.applyControls(change);
            }
            RunSample sample;
            direct.step(sample);
            expected.push_back(std::move(sample));
        }
        const std::vector<RunSample> unchanged =
            steppedDirectly(yachtSimulation(session, file.toStdString()), long(expected.size()));
        const long last = window.back().step;
        const double fromDirect = largestDifference(window, upTo(expected, last));
        double effect = 0.0;
        for (std::size_t n = 0; n < expected.size(); ++n)
            effect = std::max(effect, std::abs(value(expected[n], "heading [deg]") - value(unchanged[n], "heading [deg]")));
        std::printf("Gp' changed to %.2f after step %ld: the history's Gp' %.12f at step %ld, %.12f at step %ld; "
                    "largest difference of the window's history (to step %ld) from the run stepped directly with the "
                    "change %.3e; that run's heading differs from the unchanged run's by up to %.3e deg by step %zu\n",
                    kNewGp, changedAfter, window[std::size_t(changedAfter - 1)].controls->gp, changedAfter,
                    window[std::size_t(changedAfter)].controls->gp, changedAfter + 1, last, fromDirect, effect,
                    expected.size());
        for (const RunSample& s : window) {
            QVERIFY(s.controls.has_value());
            const double gp = s.step <= changedAfter ? session.autopilot->gp : kNewGp;
            QVERIFY2(std::abs(s.controls->gp - gp) < 1e-12 * gp, qPrintable(QString::number(s.step)));
            QCOMPARE(s.controls->gd, session.autopilot->gd);  // not touched
        }
        QCOMPARE(fromDirect, 0.0);
        QCOMPARE(largestDifference(upTo(window, changedAfter), upTo(unchanged, changedAfter)), 0.0);
        QVERIFY(effect > 1e-6);
    }

    // Closing during a run and saving, then in a new window Continue: the history goes on from
    // the step saved, and the two windows' histories together are the run through (stepped
    // directly from rest), bit for bit. The fast-model course change, and the CFD towing tank of
    // the coarse Wigley session (its flow saved beside the session; continued with the restart
    // state's hull forces whatever the run panel says).
    void aSavedRunContinuesAsTheRunThrough_data() {
        QTest::addColumn<bool>("cfd");
        QTest::addColumn<int>("before");  // steps before the window is closed, at least
        QTest::addColumn<int>("more");    // steps after the one saved
        QTest::newRow("fast-model course change") << false << 15 << 20;
        QTest::newRow("CFD towing tank") << true << 3 << 3;
    }
    void aSavedRunContinuesAsTheRunThrough() {
        QFETCH(bool, cfd);
        QFETCH(int, before);
        QFETCH(int, more);
        const HullForceSource source = cfd ? HullForceSource::Cfd : HullForceSource::Fast;
        const QString file = cfd ? coarseTow("tow-continued.json") : courseChange("continued.json", 3600.0);
        const Session fresh = loadSession(file.toStdString()).session;
        std::vector<RunSample> first, second;
        long saved = 0;
        {
            MainWindow w;
            w.setSimulationFactory(sessionSimulation);
            w.show();
            QVERIFY(w.openSession(file));
            QVERIFY(!w.findChild<QPushButton*>("continueRun")->isVisible());  // nothing to continue
            w.setHullForceSource(source);
            w.findChild<QPushButton*>("run")->click();
            closeSavingDuringTheRun(w, std::size_t(before));
            if (QTest::currentTestFailed()) return;
            first = w.history();
            saved = first.back().step;
        }
        QCOMPARE(QFile::exists(path("tow-continued_tank.bin")), cfd);
        {
            MainWindow w;
            w.setSimulationFactory(sessionSimulation);
            w.show();
            QVERIFY(w.openSession(file));
            QCOMPARE(w.hullForceSource(), source);  // the restart state's
            QCOMPARE(w.restartStep(), std::optional<long>(saved));
            auto* resume = w.findChild<QPushButton*>("continueRun");
            QVERIFY(resume->isVisible() && resume->isEnabled());
            QCOMPARE(resume->text(), QString("Continue from step %1").arg(saved));
            w.setHullForceSource(cfd ? HullForceSource::Fast : HullForceSource::Cfd);
            resume->click();
            QCOMPARE(w.hullForceSource(), source);
            QTRY_VERIFY_WITH_TIMEOUT(!w.history().empty() && w.history().back().step >= saved + more, 30000);
            w.findChild<QPushButton*>("stop")->click();
            QTRY_COMPARE(w.runState(), RunController::State::Stopped);
            QTRY_VERIFY(resume->isVisible() && resume->isEnabled());  // offered again once stopped
            second = upTo(w.history(), saved + more);
        }
        const std::vector<RunSample> through =
            steppedDirectly(sessionSimulation(fresh, file.toStdString(), source), saved + more);
        std::vector<RunSample> joined = first;
        joined.insert(joined.end(), second.begin(), second.end());
        const double difference = largestDifference(joined, through);
        const std::string quantity = cfd ? "1000 Ct [-]" : "heading [deg]";
        std::printf("%s: closed and saved at step %ld, continued in a new window from step %ld (t = %.4f s) to "
                    "step %ld; largest difference of the two windows' histories from the run through: %.3e; %s at "
                    "step %ld %.12f (run through %.12f)\n",
                    hullForceSourceName(source), saved, second.front().step, second.front().time_s, second.back().step,
                    difference, quantity.c_str(), second.back().step, value(second.back(), quantity),
                    value(through.back(), quantity));
        QCOMPARE(second.front().step, saved + 1);
        QCOMPARE(difference, 0.0);
    }

    // Continue is refused, with a dialog, while the session has unsaved changes: its restart
    // state belongs to the session as saved.
    void continueIsRefusedWithUnsavedChanges() {
        const QString file = courseChange("refused.json", 3600.0);
        {
            MainWindow w;
            w.setSimulationFactory(sessionSimulation);
            QVERIFY(w.openSession(file));
            w.findChild<QPushButton*>("run")->click();
            closeSavingDuringTheRun(w, 2);
            if (QTest::currentTestFailed()) return;
        }
        MainWindow w;
        w.setSimulationFactory(sessionSimulation);
        QVERIFY(w.openSession(file));
        w.findChild<QDoubleSpinBox*>("liveGd")->setValue(2.0);
        QSignalSpy errors(&w, &MainWindow::errorShown);
        QVERIFY(!w.continueRun());
        QCOMPARE(errors.count(), 1);
        std::printf("continue with unsaved changes: %s\n", qPrintable(errors.first().first().toString()));
        QVERIFY(errors.first().first().toString().contains("unsaved"));
        QCOMPARE(w.runState(), RunController::State::Idle);
    }
};

QTEST_MAIN(WindowRunsTest)
#include "test_window_runs.moc"
