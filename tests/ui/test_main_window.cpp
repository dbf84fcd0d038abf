// The main window under Xvfb (QTest): open, edit, save, reopen; errors as dialogs that do not
// block; validation as you type; unsaved changes; a run driven through the controller.
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QLineEdit>
#include <QMessageBox>
#include <QDoubleSpinBox>
#include <QAction>
#include <QComboBox>
#include <QLabel>
#include <QPushButton>
#include <QSlider>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QVector3D>
#include <QWheelEvent>

#include <vtkActor.h>
#include <vtkDataArray.h>
#include <vtkDataSet.h>
#include <vtkMapper.h>
#include <vtkPointData.h>
#include <vtkCamera.h>
#include <vtkRenderer.h>

#include <atomic>
#include <cmath>
#include <functional>
#include <map>
#include <memory>
#include <thread>

#include "AnalyticScene.hpp"
#include "TestSessions.hpp"
#include "WindowDriving.hpp"
#include "app/results/ResultDirectory.hpp"
#include "ui/scene/SessionScene.hpp"
#include "app/SessionFile.hpp"
#include "ui/MainWindow.hpp"
#include "ui/run/YachtSimulation.hpp"
#include "ui/widgets/SessionForm.hpp"
#include "ui/widgets/TankView.hpp"
#include "ui/widgets/TimeHistoryPlot.hpp"

using namespace sailtank;
using namespace sailtank::windowdriving;

class MainWindowTest : public QObject {
    Q_OBJECT

private:
    QTemporaryDir dir_;
    QString path(const QString& name) const { return dir_.filePath(name); }
    QString writeSession(const QString& name) const {
        saveSession(testsession::heeledWigley(), path(name).toStdString());
        return path(name);
    }
    // Replaces a field's text key by key, as a user typing over a selection does.
    static void retype(QLineEdit* edit, const QString& text) {
        edit->selectAll();
        QTest::keyClicks(edit, text);
    }

private slots:
    void initTestCase() {
        QStandardPaths::setTestModeEnabled(true);  // QSettings away from the user's own
        QCoreApplication::setOrganizationName("sailtank-test");
        QCoreApplication::setApplicationName("sailtank-test");
        QSettings().clear();
        QVERIFY(dir_.isValid());
    }

    void fieldLabelsCarryTheUnitOfTheKey() {
        QCOMPARE(SessionForm::fieldLabel("length_m"), QString("length [m]"));
        QCOMPARE(SessionForm::fieldLabel("true_wind_angle_deg"), QString("true wind angle [deg]"));
        QCOMPARE(SessionForm::fieldLabel("rudder_rate_limit_deg_per_s"),
                 QString("rudder rate limit [deg/s]"));
        QCOMPARE(SessionForm::fieldLabel("area_m2"), QString("area [m²]"));
        QCOMPARE(SessionForm::fieldLabel("max_steps"), QString("max steps"));
        QCOMPARE(SessionForm::fieldLabel("gp"), QString("gp"));
    }

    void editSaveReopenKeepsTheValues() {
        const QString file = writeSession("edit.json");
        MainWindow w;
        w.show();
        QVERIFY(w.openSession(file));
        QVERIFY(!w.isModified());
        auto* gp = w.findChild<QDoubleSpinBox*>("liveGp");
        auto* twa = w.findChild<QDoubleSpinBox*>("liveTrueWindAngle");
        QVERIFY(gp && twa && gp->isEnabled() && twa->isEnabled());
        QCOMPARE(gp->value(), 3.75);
        gp->setValue(2.5);
        twa->setValue(52.0);
        QVERIFY(w.isModified());
        QVERIFY(w.windowTitle().contains('*'));
        QVERIFY(w.isValid());
        // The panel shows what the live control set.
        QCOMPARE(w.sessionForm()->editor("/autopilot/gp")->text(), QString("2.5"));
        QVERIFY(w.saveAs(path("edited.json")));
        QVERIFY(!w.isModified());

        MainWindow again;
        QVERIFY(again.openSession(path("edited.json")));
        QCOMPARE(again.session().autopilot->gp, 2.5);
        QCOMPARE(again.session().wind->true_wind_angle_deg, 52.0);
        QCOMPARE(again.findChild<QDoubleSpinBox*>("liveGp")->value(), 2.5);
        QCOMPARE(again.findChild<QDoubleSpinBox*>("liveTrueWindAngle")->value(), 52.0);
        // Everything else came back as it was.
        Session expected = testsession::heeledWigley();
        expected.autopilot->gp = 2.5;
        expected.wind->true_wind_angle_deg = 52.0;
        QVERIFY(again.session() == expected);
        // And it is in the recent files.
        QVERIFY(QSettings().value("recentFiles").toStringList().first().endsWith("edited.json"));
    }

    void liveControlsOfAnAbsentSectionAreOffAndLeaveItAbsent() {
        Session s = testsession::heeledWigley();
        s.autopilot.reset();
        saveSession(s, path("noautopilot.json").toStdString());
        MainWindow w;
        QVERIFY(w.openSession(path("noautopilot.json")));
        QVERIFY(!w.findChild<QDoubleSpinBox*>("liveGp")->isEnabled());
        w.findChild<QDoubleSpinBox*>("liveTrueWindAngle")->setValue(60.0);
        QVERIFY(w.isValid());
        QVERIFY(!w.session().autopilot.has_value());
        QCOMPARE(w.session().wind->true_wind_angle_deg, 60.0);
    }

    void editingTheViewSectionMovesTheCamera() {
        MainWindow w;
        w.show();
        QVERIFY(w.openSession(writeSession("viewsection.json")));
        QLineEdit* camera = w.sessionForm()->editor("/view/camera");
        QVERIFY(camera != nullptr);
        retype(camera, "top");
        QVERIFY(w.isValid());
        QCOMPARE(w.tankView()->view(), CameraView::Plan);
        retype(camera, "below");
        QCOMPARE(w.tankView()->view(), CameraView::Underwater);
    }

    void typingIntoAPanelIsValidatedAsYouType() {
        MainWindow w;
        w.show();
        QVERIFY(w.openSession(writeSession("typing.json")));
        QLineEdit* beam = w.sessionForm()->editor("/hull/wigley/beam_m");
        QVERIFY(beam != nullptr);
        retype(beam, "-0.3");
        QVERIFY(!w.isValid());
        QVERIFY(beam->styleSheet().contains("background"));
        QVERIFY(beam->toolTip().contains("> 0"));
        QVERIFY(!w.saveAs(path("typing-bad.json")));  // refused, with a dialog
        QVERIFY(!QFile::exists(path("typing-bad.json")));
        // The error dialog is window-modal: close it before typing on.
        auto* box = w.findChild<QMessageBox*>("errorDialog");
        QVERIFY(box != nullptr);
        box->button(QMessageBox::Ok)->click();
        QTRY_VERIFY(w.findChild<QMessageBox*>("errorDialog") == nullptr);
        retype(beam, "0.45");
        QVERIFY2(w.isValid(), qPrintable(beam->text() + " / " + beam->toolTip()));
        QVERIFY(beam->styleSheet().isEmpty());
        QCOMPARE(std::get<WigleyHull>(w.session().hull.shape).beam_m, 0.45);
        QVERIFY(w.isModified());
    }

    void malformedSessionShowsItsErrorAndTheWindowStaysUsable() {
        QFile bad(path("bad.json"));
        QVERIFY(bad.open(QIODevice::WriteOnly));
        bad.write("{ \"format_version\": 2, \"hull\": ");
        bad.close();
        MainWindow w;
        w.show();
        QVERIFY(w.openSession(writeSession("good.json")));
        QSignalSpy errors(&w, &MainWindow::errorShown);
        QVERIFY(!w.openSession(path("bad.json")));
        QCOMPARE(errors.count(), 1);
        const QString message = errors.first().first().toString();
        QVERIFY2(message.contains("bad.json") && message.contains("line"), qPrintable(message));
        auto* box = w.findChild<QMessageBox*>("errorDialog");
        QVERIFY(box != nullptr);
        QVERIFY(box->isVisible());
        QCOMPARE(box->text(), message);
        box->button(QMessageBox::Ok)->click();
        QTRY_VERIFY(w.findChild<QMessageBox*>("errorDialog") == nullptr);
        // The good session is still open and editable.
        QVERIFY(w.sessionFile().endsWith("good.json"));
        w.findChild<QDoubleSpinBox*>("liveGd")->setValue(1.25);
        QCOMPARE(w.session().autopilot->gd, 1.25);
        QVERIFY(w.save());
        QCOMPARE(loadSession(path("good.json").toStdString()).session.autopilot->gd, 1.25);
    }

    void unsavedChangesAreAskedAboutBeforeDiscarding() {
        MainWindow w;
        w.show();
        QVERIFY(w.openSession(writeSession("first.json")));
        w.findChild<QDoubleSpinBox*>("liveGp")->setValue(9.0);
        const QString second = writeSession("second.json");
        answerNextMessageBox(QMessageBox::Cancel);
        QVERIFY(!w.openSession(second));
        QVERIFY(w.sessionFile().endsWith("first.json"));
        QCOMPARE(w.session().autopilot->gp, 9.0);
        answerNextMessageBox(QMessageBox::Discard);
        QVERIFY(w.openSession(second));
        QVERIFY(w.sessionFile().endsWith("second.json"));
        QCOMPARE(w.session().autopilot->gp, 3.75);
        QCOMPARE(loadSession(path("first.json").toStdString()).session.autopilot->gp, 3.75);
    }

    void theViewDrawsTheHull() {
        MainWindow w;
        w.resize(1200, 800);
        w.show();
        QVERIFY(w.openSession(writeSession("view.json")));
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        w.tankView()->setView(CameraView::Side);
        const QImage image = w.tankView()->grabFramebuffer();
        QVERIFY(!image.isNull());
        // Not a black or empty frame: the background gradient and the hull differ in colour.
        int distinct = 0;
        QRgb first = image.pixel(0, 0);
        for (int y = 0; y < image.height(); y += 7)
            for (int x = 0; x < image.width(); x += 7)
                if (image.pixel(x, y) != first) ++distinct;
        qInfo("3-D view %dx%d: %d of %d sampled pixels differ from the corner", image.width(),
              image.height(), distinct, (image.width() / 7 + 1) * (image.height() / 7 + 1));
        QVERIFY(distinct > 500);
        QVERIFY(qGray(image.pixel(image.width() / 2, image.height() / 2)) > 60);
    }

    void mouseAndKeysMoveTheCamera() {
        MainWindow w;
        w.resize(1200, 800);
        w.show();
        QVERIFY(w.openSession(writeSession("camera.json")));
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        TankView* view = w.tankView();
        vtkCamera* camera = view->scene().renderer()->GetActiveCamera();
        auto position = [camera] {
            double p[3];
            camera->GetPosition(p);
            return QVector3D(float(p[0]), float(p[1]), float(p[2]));
        };
        // Left drag rotates: the camera moves round the focal point at the same distance.
        const QVector3D before = position();
        const double distance = camera->GetDistance();
        const QPoint centre = view->rect().center();
        QTest::mousePress(view, Qt::LeftButton, Qt::NoModifier, centre);
        for (int i = 1; i <= 10; ++i) {
            QMouseEvent move(QEvent::MouseMove, QPointF(centre + QPoint(12 * i, 0)),
                             view->mapToGlobal(QPointF(centre + QPoint(12 * i, 0))), Qt::NoButton,
                             Qt::LeftButton, Qt::NoModifier);
            QApplication::sendEvent(view, &move);
        }
        QTest::mouseRelease(view, Qt::LeftButton, Qt::NoModifier, centre + QPoint(120, 0));
        qInfo("drag: camera moved %.3f m, distance %.3f -> %.3f m", (position() - before).length(),
              distance, camera->GetDistance());
        QVERIFY((position() - before).length() > 0.1 * distance);
        QVERIFY(std::abs(camera->GetDistance() - distance) < 1e-6 * distance);
        // The wheel zooms in.
        QWheelEvent wheel(QPointF(centre), view->mapToGlobal(QPointF(centre)), QPoint(),
                          QPoint(0, 120), Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
        QApplication::sendEvent(view, &wheel);
        QVERIFY(camera->GetDistance() < distance);
        // Key 4 is the plan view: looking straight down.
        QTest::keyClick(view, Qt::Key_4);
        QCOMPARE(view->view(), CameraView::Plan);
        double direction[3];
        camera->GetDirectionOfProjection(direction);
        QVERIFY(direction[2] < -0.999);
    }

    void runPauseStepResumeStopDriveTheStepperAndThePlot() {
        MainWindow w;
        w.show();
        QVERIFY(w.openSession(writeSession("run.json")));
        auto gainSeen = std::make_shared<std::atomic<double>>(0.0);
        // Step 25 waits for the gate, so that Pause is pressed while the run is surely going.
        auto gate = std::make_shared<std::atomic<bool>>(false);
        const std::unique_ptr<void, std::function<void(void*)>> openGate(
            gate.get(), [gate](void*) { *gate = true; });
        auto othersChanged = std::make_shared<std::atomic<int>>(0);
        w.setSimulationFactory([gainSeen, gate, othersChanged](const Session& s, const std::filesystem::path&,
                                                               HullForceSource, const std::optional<std::filesystem::path>&) {
            SimulationRun run;
            auto k = std::make_shared<long>(0);
            const double heel0 = s.hull.attitude.heel_deg;
            // A damped roll decay, heel(t) = heel0 exp(-0.2 t) cos(2 t), sampled at 0.05 s.
            run.step = [k, heel0, gainSeen, gate](RunSample& sample) {
                ++*k;
                while (*k == 25 && !gate->load())
                    std::this_thread::sleep_for(std::chrono::milliseconds(1));
                sample.step = *k;
                sample.time_s = 0.05 * *k;
                sample.values = {{"heel [deg]", heel0 * std::exp(-0.2 * sample.time_s) *
                                                    std::cos(2.0 * sample.time_s)},
                                 {"Gp [-]", gainSeen->load()}};
                return *k < 400;
            };
            run.applyControls = [gainSeen, othersChanged](const LiveControlChange& c) {
                if (c.gp) *gainSeen = *c.gp;
                *othersChanged += c.gd.has_value() + c.target_heading_deg.has_value() +
                                  c.true_wind_speed_mps.has_value() + c.true_wind_angle_deg.has_value();
            };
            run.totalSteps = 400;
            return run;
        });
        QSignalSpy states(&w, &MainWindow::runStateChanged);
        w.findChild<QPushButton*>("run")->click();
        QTRY_COMPARE(w.plot()->sampleCount(), 24);
        // Untouched, the live controls leave the run as the session has it: nothing was applied.
        QCOMPARE(gainSeen->load(), 0.0);
        QCOMPARE(w.history().front().values[1].second, 0.0);
        w.findChild<QPushButton*>("pause")->click();
        *gate = true;
        QTRY_COMPARE(w.runState(), RunController::State::Paused);
        QTRY_VERIFY(w.findChild<QPushButton*>("step")->isEnabled());
        QTRY_COMPARE(w.plot()->sampleCount(), 25);  // the step under way when paused
        QTest::qWait(50);
        const int paused = w.plot()->sampleCount();
        QCOMPARE(paused, 25);
        w.findChild<QDoubleSpinBox*>("liveGp")->setValue(5.0);  // a live change while paused
        w.findChild<QPushButton*>("step")->click();
        QTRY_COMPARE(w.plot()->sampleCount(), paused + 1);
        QCOMPARE(gainSeen->load(), 5.0);
        QCOMPARE(othersChanged->load(), 0);  // only the control changed reached the run
        w.findChild<QPushButton*>("resume")->click();
        QTRY_COMPARE_WITH_TIMEOUT(w.runState(), RunController::State::Finished, 20000);
        QTRY_COMPARE(w.plot()->sampleCount(), 400);
        QVERIFY(w.findChild<QPushButton*>("run")->isEnabled());
        QVERIFY(!w.findChild<QPushButton*>("stop")->isEnabled());
        QCOMPARE(w.plot()->quantities(), QStringList({"heel [deg]", "Gp [-]"}));

        // Export: the CSV has the header and one row per step; the PNG is written.
        w.plot()->exportCsv(path("history.csv"));
        QFile csv(path("history.csv"));
        QVERIFY(csv.open(QIODevice::ReadOnly | QIODevice::Text));
        const QStringList lines = QString(csv.readAll()).split('\n', Qt::SkipEmptyParts);
        QCOMPARE(lines.size(), 401);
        QCOMPARE(lines.first(), QString("time_s,\"heel [deg]\",\"Gp [-]\""));
        const QStringList last = lines.last().split(',');
        QCOMPARE(last[0].toDouble(), 20.0);
        QVERIFY(std::abs(last[1].toDouble() - 15.0 * std::exp(-4.0) * std::cos(40.0)) < 1e-12);
        w.plot()->exportPng(path("history.png"));
        QVERIFY(QImage(path("history.png")).width() > 100);

        // Run again and stop half-way.
        *gate = false;
        w.findChild<QPushButton*>("run")->click();
        QTRY_COMPARE(w.plot()->sampleCount(), 24);
        w.findChild<QPushButton*>("stop")->click();  // does not wait for the step at the gate
        *gate = true;
        QTRY_COMPARE(w.runState(), RunController::State::Stopped);
        QVERIFY(w.plot()->sampleCount() < 400);
    }

    // The history slider: the view follows the run at the slider's end; moved back it shows the
    // boat at the recorded step's heel (and the plot a cursor at its time) and stays there while
    // the run goes on.
    void historySliderScrubsBackThroughTheRun() {
        MainWindow w;
        w.show();
        QVERIFY(w.openSession(writeSession("history.json")));
        auto gate = std::make_shared<std::atomic<bool>>(false);
        // Open on the way out too: a failed check must not leave the worker waiting at it.
        const std::unique_ptr<void, std::function<void(void*)>> openGate(
            gate.get(), [gate](void*) { *gate = true; });
        // Heel 15 + 10 sin(t) deg, 0.05 s a step; step 100 waits for the gate.
        auto heelAt = [](long step) { return 15.0 + 10.0 * std::sin(0.05 * step); };
        w.setSimulationFactory([gate, heelAt](const Session&, const std::filesystem::path&, HullForceSource,
                                              const std::optional<std::filesystem::path>&) {
            SimulationRun run;
            auto k = std::make_shared<long>(0);
            run.step = [k, gate, heelAt](RunSample& sample) {
                ++*k;
                while (*k == 100 && !gate->load())
                    std::this_thread::sleep_for(std::chrono::milliseconds(1));
                sample.step = *k;
                sample.time_s = 0.05 * *k;
                sample.values = {{"heel [deg]", heelAt(*k)}};
                BoatPose pose;
                pose.attitude = Attitude::fromHeelTrimSinkage(degToRad(heelAt(*k)), 0.0, 0.0);
                sample.pose = pose;
                return *k < 200;
            };
            run.totalSteps = 200;
            return run;
        });
        auto* slider = w.findChild<QSlider*>("historyStep");
        auto* label = w.findChild<QLabel*>("historyLabel");
        QVERIFY(slider && label);
        QVERIFY(!slider->isEnabled());
        vtkActor* hull = w.tankView()->scene().actor(SceneLayer::Hull);
        const SessionBoat boat(w.session(), w.sessionFile().toStdString());
        auto hullTopAt = [&](long step) {
            BoatPose pose;
            pose.attitude = Attitude::fromHeelTrimSinkage(degToRad(heelAt(step)), 0.0, 0.0);
            const TankSceneData data = boat.place(pose);
            double top = -1e300;
            for (const Vec3& p : data.hull->points) top = std::max(top, p.z());
            return top;
        };
        auto shownHullTop = [&] { return hull->GetBounds()[5]; };

        w.findChild<QPushButton*>("run")->click();
        QTRY_COMPARE(w.history().size(), std::size_t(99));
        QTRY_COMPARE(w.shownStep(), std::optional<long>(99));  // following the run
        QVERIFY(std::abs(shownHullTop() - hullTopAt(99)) < 1e-9);
        slider->setValue(9);  // back to step 10 while the run waits at step 100
        QCOMPARE(w.shownStep(), std::optional<long>(10));
        QVERIFY2(label->text().contains("step 10 of 99"), qPrintable(label->text()));
        QCOMPARE(w.plot()->cursorTime(), std::optional<double>(0.5));
        qInfo("step 10: hull top z = %.6f m (heel %.3f deg: %.6f m); step 99: %.6f m",
              shownHullTop(), heelAt(10), hullTopAt(10), hullTopAt(99));
        QVERIFY(std::abs(shownHullTop() - hullTopAt(10)) < 1e-9);
        QVERIFY(std::abs(hullTopAt(10) - hullTopAt(99)) > 0.01);  // the heel is seen to differ
        *gate = true;
        QTRY_COMPARE_WITH_TIMEOUT(w.runState(), RunController::State::Finished, 20000);
        QTRY_COMPARE(w.history().size(), std::size_t(200));
        QCOMPARE(slider->maximum(), 199);
        QCOMPARE(w.shownStep(), std::optional<long>(10));  // stayed where the user put it
        QVERIFY2(label->text().contains("step 10 of 200"), qPrintable(label->text()));
        QVERIFY(std::abs(shownHullTop() - hullTopAt(10)) < 1e-9);
        // From the keyboard: End goes back to the latest step, Home to the first.
        slider->setFocus();
        QTest::keyClick(slider, Qt::Key_End);
        QCOMPARE(w.shownStep(), std::optional<long>(200));
        QCOMPARE(w.plot()->cursorTime(), std::nullopt);
        QVERIFY(std::abs(shownHullTop() - hullTopAt(200)) < 1e-9);
        QTest::keyClick(slider, Qt::Key_Home);
        QCOMPARE(w.shownStep(), std::optional<long>(1));
    }

    // The View menu's toggle hides and shows the appendages (the test session has a rudder).
    void appendagesAndSailsCanBeHidden() {
        MainWindow w;
        w.show();
        QVERIFY(w.openSession(writeSession("rig.json")));
        vtkActor* appendages = w.tankView()->scene().actor(SceneLayer::Appendages);
        QVERIFY(appendages->GetVisibility());
        auto* toggle = w.findChild<QAction*>("showAppendagesAndSails");
        QVERIFY(toggle && toggle->isChecked());
        toggle->trigger();
        QVERIFY(!appendages->GetVisibility());
        // A new picture of the session (an edit of the hull) keeps them hidden.
        retype(w.sessionForm()->editor("/hull/wigley/beam_m"), "0.42");
        QVERIFY(w.isValid());
        QVERIFY(!appendages->GetVisibility());
        toggle->trigger();
        QVERIFY(appendages->GetVisibility());
    }

    // Optional sections: the form's Sections menu adds one at its defaults (validated as any
    // edit: a field with no default is marked until filled) and removes one; save and reload
    // find the change, with the sections in the canonical order.
    void optionalSectionsAreAddedAndRemoved() {
        Session s = testsession::heeledWigley();
        s.autopilot.reset();
        saveSession(s, path("sections.json").toStdString());
        MainWindow w;
        w.show();
        QVERIFY(w.openSession(path("sections.json")));
        SessionForm* form = w.sessionForm();
        auto* autopilot = form->findChild<QAction*>("section:/autopilot");
        auto* sails = form->findChild<QAction*>("section:/sails");
        auto* wind = form->findChild<QAction*>("section:/wind");
        QVERIFY(autopilot && sails && wind);
        QVERIFY(!autopilot->isChecked() && !sails->isChecked() && wind->isChecked());
        QVERIFY(!w.findChild<QDoubleSpinBox*>("liveGp")->isEnabled());

        autopilot->trigger();
        QVERIFY(autopilot->isChecked());
        QVERIFY(w.isValid());  // the defaults of an autopilot are a valid one (gains 0)
        QVERIFY(w.isModified());
        QVERIFY(w.session().autopilot.has_value());
        QCOMPARE(w.session().autopilot->rudder_limit_deg, AutopilotSpec{}.rudder_limit_deg);
        QVERIFY(w.findChild<QDoubleSpinBox*>("liveGp")->isEnabled());  // the live control is on
        retype(form->editor("/autopilot/gp"), "2.25");
        QCOMPARE(w.session().autopilot->gp, 2.25);

        sails->trigger();
        QVERIFY(!w.isValid());  // the main's area has no default
        QLineEdit* area = form->editor("/sails/main/area_m2");
        QVERIFY(area != nullptr);
        QVERIFY(area->styleSheet().contains("background"));
        qInfo("new sails section: %s", qPrintable(area->toolTip()));
        retype(area, "0.9");
        retype(form->editor("/sails/main/ce_height_m"), "1.2");
        QVERIFY(w.isValid());
        QCOMPARE(w.session().sails->main.area_m2, 0.9);

        wind->trigger();
        QVERIFY(!wind->isChecked());
        QVERIFY(w.isValid());
        QVERIFY(!w.session().wind.has_value());
        QVERIFY(!w.findChild<QDoubleSpinBox*>("liveTrueWindAngle")->isEnabled());
        // The tabs stand in the canonical order of the sections.
        auto tab = [form](const char* name) {
            for (int i = 0; i < form->count(); ++i)
                if (form->tabText(i) == name) return i;
            return -1;
        };
        QVERIFY(tab("appendages") < tab("sails") && tab("sails") < tab("autopilot") &&
                tab("autopilot") < tab("procedure"));

        QVERIFY(w.saveAs(path("sections-saved.json")));
        MainWindow again;
        QVERIFY(again.openSession(path("sections-saved.json")));
        QVERIFY(again.session().autopilot.has_value());
        QCOMPARE(again.session().autopilot->gp, 2.25);
        QVERIFY(again.session().sails.has_value());
        QCOMPARE(again.session().sails->main.area_m2, 0.9);
        QCOMPARE(again.session().sails->main.ce_height_m, 1.2);
        QVERIFY(!again.session().sails->jib.has_value());  // a sub-section is not added with it
        QVERIFY(!again.session().wind.has_value());
        QVERIFY(again.sessionForm()->findChild<QAction*>("section:/autopilot")->isChecked());
        QVERIFY(!again.sessionForm()->findChild<QAction*>("section:/wind")->isChecked());
        // What the form holds is what the writer writes: nothing out of order or left over.
        QCOMPARE(QString::fromStdString(again.sessionForm()->document().dump()),
                 QString::fromStdString(form->document().dump()));
    }

    void resultDirectoriesAreShownAndBadOnesReported() {
        const std::filesystem::path dir = path("results").toStdString();
        TankSceneData first = testscene::analyticScene();
        writeResultDirectory(dir / "step_000010", first);
        for (double& h : first.freeSurface->pointScalars.at(kFieldWaveHeight)) h *= 2.0;
        writeResultDirectory(dir / "step_000020", first);
        MainWindow w;
        w.show();
        QVERIFY(w.openResults(path("results")));
        TankScene& scene = w.tankView()->scene();
        const double last = scene.colourRange(SceneField::WaveHeight).max;
        QVERIFY(w.openResults(path("results"), 10));
        const double tenth = scene.colourRange(SceneField::WaveHeight).max;
        qInfo("automatic h range: step 10 +-%.5f m, last step +-%.5f m", tenth, last);
        QVERIFY(std::abs(last - 2.0 * tenth) < 1e-12);
        QSignalSpy errors(&w, &MainWindow::errorShown);
        QVERIFY(!w.openResults(path("results"), 15));
        QCOMPARE(errors.count(), 1);
        QVERIFY(errors.first().first().toString().contains("no step 15"));
    }

    // A CFD run of the coarse Wigley towing session in the window (its hull forces chosen in the
    // run panel): the tank's resistance reaches the plot, Pause and Step act within one step, and
    // the view fills in with the flow's hull Cp and free-surface heights of the step just taken.
    void cfdRunFillsInHullPressureAndWaves() {
        const QString file = QString(SAILTANK_SOURCE_DIR) + "/resources/sessions/wigley-fn0316-coarse.json";
        MainWindow w;
        w.setSimulationFactory(sessionSimulation);
        w.show();
        QVERIFY(w.openSession(file));
        auto* source = w.findChild<QComboBox*>("hullForces");
        QVERIFY(source && source->isEnabled());
        QCOMPARE(w.hullForceSource(), HullForceSource::Fast);  // the session continues no CFD run
        source->setCurrentIndex(source->findData(static_cast<int>(HullForceSource::Cfd)));
        QCOMPARE(w.hullForceSource(), HullForceSource::Cfd);
        w.findChild<QPushButton*>("run")->click();
        QTRY_VERIFY(!source->isEnabled());  // not while a run goes on
        QTRY_VERIFY_WITH_TIMEOUT(w.history().size() >= 20, 25000);
        QVERIFY(w.shownFlowStep().has_value());  // the flow of an early step is already in the view
        w.findChild<QPushButton*>("pause")->click();
        QTRY_COMPARE(w.runState(), RunController::State::Paused);
        // The step under way when Pause was pressed ends and reports; then no step is taken (and
        // by then the next step's flow is due).
        std::size_t paused = 0;
        for (int wait = 0; wait < 40 && (paused == 0 || w.history().size() != paused); ++wait) {
            paused = w.history().size();
            QTest::qWait(static_cast<int>(kFlowSceneInterval.count()) + 200);
        }
        QCOMPARE(w.history().size(), paused);
        w.findChild<QPushButton*>("step")->click();
        QTRY_COMPARE(w.history().size(), paused + 1);
        const long step = w.history().back().step;
        QTRY_VERIFY(w.shownFlowStep() == step);

        // The view's hull carries Cp, not all equal, and its free surface h.
        auto range = [&](SceneLayer layer, const char* field) -> std::optional<std::array<double, 3>> {
            vtkMapper* mapper = w.tankView()->scene().actor(layer)->GetMapper();
            mapper->Update();
            vtkDataArray* a = mapper->GetInput()->GetPointData()->GetArray(field);
            if (!a) return std::nullopt;
            double r[2];
            a->GetRange(r);
            return std::array<double, 3>{r[0], r[1], double(a->GetNumberOfTuples())};
        };
        const auto cp = range(SceneLayer::Hull, "Cp");
        const auto h = range(SceneLayer::FreeSurface, "h");
        QVERIFY(cp && h);
        const RunSample& last = w.history().back();
        auto value = [&](const char* name) {
            for (const auto& [n, v] : last.values)
                if (n == name) return v;
            return std::nan("");
        };
        std::printf("CFD run in the window, step %ld (t = %.3f s): hull Cp from %.4f to %.4f on %.0f points, "
                    "h from %.3e to %.3e m on %.0f points; resistance %.3f N, 1000 Ct %.3f\n",
                    step, last.time_s, (*cp)[0], (*cp)[1], (*cp)[2], (*h)[0], (*h)[1], (*h)[2],
                    value("resistance [N]"), value("1000 Ct [-]"));
        QVERIFY((*cp)[1] - (*cp)[0] > 0.01);  // a pressure distribution, not a uniform field
        QVERIFY(std::max(std::abs((*h)[0]), std::abs((*h)[1])) > 0.0);  // the waves have begun
        QVERIFY((*h)[2] > 100);
        QVERIFY(w.plot()->quantities().contains("resistance [N]"));
        QVERIFY(w.plot()->quantities().contains("1000 Ct [-]"));
        QVERIFY(std::isfinite(value("resistance [N]")));
        QVERIFY(value("resistance [N]") != 0.0);

        w.findChild<QPushButton*>("resume")->click();
        QTRY_VERIFY_WITH_TIMEOUT(w.history().size() >= paused + 6, 25000);
        QTRY_VERIFY(w.shownFlowStep() > step);  // the view follows the resumed run
        w.findChild<QPushButton*>("stop")->click();
        QTRY_COMPARE(w.runState(), RunController::State::Stopped);
        QTRY_VERIFY(source->isEnabled());  // once the window has the report
        const std::size_t stopped = w.history().size();
        QTest::qWait(200);
        QCOMPARE(w.history().size(), stopped);  // no step after the stop
        QVERIFY(w.shownFlowStep().has_value());  // the last flow stays in view
    }

    // A CFD run that blows up (the coarse Wigley at Courant number 8): the error dialog says
    // where, the run ends failed, the view keeps the last flow it was sent, of a good step (the
    // first step's, then at most one each kFlowSceneInterval), and the window can run again.
    void cfdBlowUpIsShownAndTheLastGoodFlowKept() {
        LoadedSession loaded =
            loadSession(std::string(SAILTANK_SOURCE_DIR) + "/resources/sessions/wigley-fn0316-coarse.json");
        loaded.session.numerics.time_step = TimeStepSpec{TimeStepSpec::Kind::Cfl, 8.0};
        // The pole layers explicit, so that the flow, not the grid under the grown waves, fails
        // first: the flow solver's blow-up is what this test shows.
        loaded.session.numerics.pole_layers = PoleLayers::Explicit;
        saveSession(loaded.session, path("blow-up.json").toStdString());
        MainWindow w;
        w.setSimulationFactory(sessionSimulation);
        w.show();
        QVERIFY(w.openSession(path("blow-up.json")));
        w.setHullForceSource(HullForceSource::Cfd);
        QSignalSpy errors(&w, &MainWindow::errorShown);
        w.findChild<QPushButton*>("run")->click();
        QTRY_COMPARE_WITH_TIMEOUT(w.runState(), RunController::State::Failed, 20000);
        QTRY_COMPARE(errors.count(), 1);
        const QString message = errors.first().first().toString();
        std::printf("blow-up after %zu good steps: %s; the view shows the flow of step %ld\n", w.history().size(),
                    qPrintable(message), w.shownFlowStep().value_or(-1));
        QVERIFY(message.contains("blew up"));
        QVERIFY(message.contains("cell"));
        QVERIFY(!w.history().empty());
        QVERIFY(w.shownFlowStep().has_value());
        QVERIFY(*w.shownFlowStep() >= 1 && *w.shownFlowStep() <= w.history().back().step);
        QVERIFY(w.findChild<QPushButton*>("run")->isEnabled());
        QVERIFY(w.findChild<QComboBox*>("hullForces")->isEnabled());
        if (auto* box = w.findChild<QMessageBox*>("errorDialog")) box->button(QMessageBox::Ok)->click();
        QTRY_VERIFY(w.findChild<QMessageBox*>("errorDialog") == nullptr);
    }

    // Closing the window during a fast-model run of the IACC course change: the run pauses at a
    // step boundary and the answer Save writes the session with its restart section; the CLI
    // resumes it from the step reached to the state a window run of the session has at a later step.
    void closingDuringARunSavesTheRestartState() {
        const QString resources = QString(SAILTANK_SOURCE_DIR) + "/resources/sessions/";
        QVERIFY(QFile::copy(QString(SAILTANK_SOURCE_DIR) + "/hulls/iacc.hull", path("iacc.hull")) || QFile::exists(path("iacc.hull")));
        LoadedSession loaded = loadSession((resources + "iacc-course-change-case2.json").toStdString());
        loaded.session.procedure.duration_s = 3600.0;  // far longer than the test: closed mid-run
        const QString file = path("close-during-run.json");
        saveSession(loaded.session, file.toStdString());

        long reached = 0;
        {
            MainWindow w;
            w.setSimulationFactory(sessionSimulation);
            w.show();
            QVERIFY(w.openSession(file));
            QCOMPARE(w.hullForceSource(), HullForceSource::Fast);
            w.findChild<QPushButton*>("run")->click();
            QTRY_VERIFY_WITH_TIMEOUT(w.history().size() >= 20, 10000);
            // Cancel first: the window stays open and the run goes on from where it paused.
            answerNextMessageBox(QMessageBox::Cancel);
            QVERIFY(!w.close());
            QVERIFY(w.isVisible());
            QCOMPARE(w.runState(), RunController::State::Running);
            const std::size_t cancelled = w.history().size();
            QTRY_VERIFY(w.history().size() > cancelled + 5);
            answerNextMessageBox(QMessageBox::Save);
            QVERIFY(w.close());
            QTRY_VERIFY(w.runState() == RunController::State::Stopped);
            // Every step the worker took has reached the window: the last is the step saved.
            QTest::qWait(100);
            reached = w.history().back().step;
        }
        const LoadedSession saved = loadSession(file.toStdString());
        QVERIFY(saved.session.restart.has_value());
        const auto& restart = *saved.session.restart;
        const long savedStep = restart["yacht_state"]["step_count"].get<long>();
        const double dt = restart["time_step_s"].get<double>();
        const double savedTime = restart["yacht_state"]["body"]["time_s"].get<double>();
        std::printf("closed during the run: window at step %ld, restart section at step %ld (t = %.4f s, dt %.5f s, "
                    "last_step %ld)\n",
                    reached, savedStep, savedTime, dt, restart["last_step"].get<long>());
        QCOMPARE(savedStep, reached);
        QVERIFY(std::abs(savedTime - double(savedStep) * dt) < 1e-9);
        QVERIFY(!restart.contains("tank_state"));  // the fast model: no flow to keep

        // The CLI resumes the saved session and goes on to a later step, where the same session
        // run on in a window has the same state: the restart section is the whole run state.
        const long until = savedStep + 25;
        QProcess cli;
        cli.start(SAILTANK_CLI, {"run", file, "--out", path("resumed"), "--resume", file, "--steps",
                                 QString::number(until)});
        QVERIFY(cli.waitForFinished(60000));
        QVERIFY2(cli.exitCode() == 0, cli.readAllStandardError().constData());
        QFile summaryFile(path("resumed") + "/summary.json");
        QVERIFY(summaryFile.open(QIODevice::ReadOnly));
        const QJsonObject resumed = QJsonDocument::fromJson(summaryFile.readAll()).object();
        // The resumed history holds only the steps after the one saved, the first at t = (n + 1) dt.
        QFile history(path("resumed") + "/history.csv");
        QVERIFY(history.open(QIODevice::ReadOnly));
        std::vector<QByteArray> rows;
        for (const QByteArray& line : history.readAll().split('\n'))
            if (line.startsWith('"')) rows.push_back(line);
        QVERIFY(!rows.empty());
        const double firstTime = rows.front().split(',')[1].toDouble();

        std::optional<RunSample> reference;
        {
            MainWindow w;
            w.setSimulationFactory(sessionSimulation);
            QVERIFY(w.openSession(file, true));
            w.findChild<QPushButton*>("run")->click();
            QTRY_VERIFY_WITH_TIMEOUT(!w.history().empty() && w.history().back().step >= until, 10000);
            w.findChild<QPushButton*>("stop")->click();
            QTRY_COMPARE(w.runState(), RunController::State::Stopped);
            for (const RunSample& sample : w.history())
                if (sample.step == until) reference = sample;
        }
        QVERIFY(reference.has_value());
        auto value = [&](const char* name) {
            for (const auto& [n, v] : reference->values)
                if (n == name) return v;
            return std::nan("");
        };
        std::printf("CLI resumed from step %ld to step %d (%zu history rows, the first at t = %.4f s), t = %.4f s: "
                    "speed %.9f kn, heading %.9f deg, rudder %.9f deg, leeway %.9f deg; the window's run at step %ld: "
                    "speed %.9f kn, heading %.9f deg, rudder %.9f deg, leeway %.9f deg\n",
                    savedStep, resumed["steps"].toInt(), rows.size(), firstTime, resumed["time_s"].toDouble(),
                    resumed["speed_kn"].toDouble(), resumed["heading_deg"].toDouble(), resumed["rudder_deg"].toDouble(),
                    resumed["leeway_deg"].toDouble(), reference->step, value("speed [kn]"), value("heading [deg]"),
                    value("rudder [deg]"), value("leeway [deg]"));
        QCOMPARE(long(resumed["steps"].toInt()), until);
        QCOMPARE(long(rows.size()), until - savedStep);
        QVERIFY(std::abs(firstTime - double(savedStep + 1) * dt) < 1e-8);
        QVERIFY(std::abs(resumed["time_s"].toDouble() - reference->time_s) < 1e-9);
        const std::pair<const char*, const char*> compared[] = {{"speed_kn", "speed [kn]"},
                                                                {"heading_deg", "heading [deg]"},
                                                                {"rudder_deg", "rudder [deg]"},
                                                                {"leeway_deg", "leeway [deg]"}};
        for (const auto& [key, name] : compared)
            QVERIFY2(std::abs(resumed[key].toDouble() - value(name)) < 1e-9, key);
    }

    // The same for the CFD towing tank of the coarse Wigley session: the flow goes to the tank
    // state file beside the saved session, and the CLI resumes the towing run from the step saved.
    void closingDuringACfdTowSavesTheTankState() {
        LoadedSession loaded =
            loadSession(std::string(SAILTANK_SOURCE_DIR) + "/resources/sessions/wigley-fn0316-coarse.json");
        const QString file = path("tow-closed.json");
        saveSession(loaded.session, file.toStdString());
        long reached = 0;
        double windowCt = 0.0;
        {
            MainWindow w;
            w.setSimulationFactory(sessionSimulation);
            w.show();
            QVERIFY(w.openSession(file));
            w.setHullForceSource(HullForceSource::Cfd);
            w.findChild<QPushButton*>("run")->click();
            closeSavingDuringTheRun(w, 3);
            if (QTest::currentTestFailed()) return;
            reached = w.history().back().step;
            for (const auto& [n, v] : w.history().back().values)
                if (n == "1000 Ct [-]") windowCt = v / 1000.0;
        }
        const LoadedSession saved = loadSession(file.toStdString());
        QVERIFY(saved.session.restart.has_value());
        const auto& restart = *saved.session.restart;
        QCOMPARE(restart["hull_forces"].get<std::string>(), std::string("cfd"));
        QCOMPARE(restart["tank_state"].get<std::string>(), std::string("tow-closed_tank.bin"));
        QVERIFY(QFile::exists(path("tow-closed_tank.bin")));
        QCOMPARE(restart["step"].get<long>(), reached);

        // Resumed, and (the session without its restart section) run through from rest: the
        // history rows (step, Ct) of the two from the step saved on.
        Session fresh = saved.session;
        fresh.restart.reset();
        saveSession(fresh, path("tow-fresh.json").toStdString());
        auto tow = [&](const QStringList& extra, const QString& out) {
            std::map<long, double> ct;
            QProcess cli;
            cli.start(SAILTANK_CLI, QStringList{"run"} + extra +
                                        QStringList{"--hull-forces", "cfd", "--out", path(out), "--steps",
                                                    QString::number(reached + 2)});
            if (!cli.waitForFinished(60000) || cli.exitCode() != 0) return ct;
            QFile history(path(out) + "/history.csv");
            if (!history.open(QIODevice::ReadOnly)) return ct;
            for (const QByteArray& line : history.readAll().split('\n'))
                if (!line.isEmpty() && std::isdigit(static_cast<unsigned char>(line[0])))
                    ct[line.split(',')[0].toLong()] = line.split(',')[8].toDouble();
            return ct;
        };
        const std::map<long, double> resumed = tow({file, "--resume", file}, "tow-resumed");
        const std::map<long, double> through = tow({path("tow-fresh.json")}, "tow-through");
        std::printf("CFD tow closed at step %ld (Ct %.9e in the window); CLI resumed:", reached, windowCt);
        for (const auto& [n, ct] : resumed) std::printf(" step %ld Ct %.9e", n, ct);
        std::printf("; run through:");
        for (const auto& [n, ct] : through)
            if (n >= reached) std::printf(" step %ld Ct %.9e", n, ct);
        std::printf("\n");
        QCOMPARE(resumed.size(), std::size_t(2));
        QCOMPARE(resumed.begin()->first, reached + 1);
        QVERIFY(through.count(reached) && through.count(reached + 2));
        // history.csv has eight significant digits.
        QVERIFY(std::abs(through.at(reached) - windowCt) < 1e-7 * std::abs(windowCt));
        for (const auto& [n, ct] : resumed) QVERIFY(std::abs(ct - through.at(n)) < 1e-7 * std::abs(ct));
    }

    void runWithoutASolverSaysSo() {
        MainWindow w;
        w.show();
        QVERIFY(w.openSession(writeSession("nosolver.json")));
        QSignalSpy errors(&w, &MainWindow::errorShown);
        w.findChild<QPushButton*>("run")->click();
        QCOMPARE(errors.count(), 1);
        QVERIFY(errors.first().first().toString().contains("solver"));
        QCOMPARE(w.runState(), RunController::State::Idle);
    }
};

QTEST_MAIN(MainWindowTest)
#include "test_main_window.moc"
