#include "ui/MainWindow.hpp"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QSlider>
#include <QSplitter>
#include <QStatusBar>
#include <QVBoxLayout>

#include <chrono>
#include <cstdio>
#include <future>
#include <iterator>
#include <string>
#include <vector>

#include "app/SessionError.hpp"
#include "app/SessionFile.hpp"
#include "app/SessionJson.hpp"
#include "app/Version.hpp"
#include "solver/core/Scales.hpp"
#include "app/results/ResultDirectory.hpp"
#include "ui/scene/SessionScene.hpp"
#include "ui/widgets/SessionForm.hpp"
#include "ui/widgets/TankView.hpp"
#include "ui/widgets/TimeHistoryPlot.hpp"

namespace sailtank {

namespace {

constexpr int kMaxRecentFiles = 8;

// A run under way: going, or paused between two steps.
bool isActive(RunController::State state) {
    return state == RunController::State::Running || state == RunController::State::Paused;
}
constexpr std::size_t kMaxFlowScenes = 200;
constexpr const char* kRecentFilesKey = "recentFiles";

// The session fields behind the live controls.
constexpr const char* kGpPointer = "/autopilot/gp";
constexpr const char* kGdPointer = "/autopilot/gd";
constexpr const char* kTargetHeadingPointer = "/autopilot/target_heading_deg";
constexpr const char* kWindAnglePointer = "/wind/true_wind_angle_deg";
constexpr const char* kWindSpeedKnotsPointer = "/wind/true_wind_speed_kn";
constexpr const char* kWindSpeedMpsPointer = "/wind/true_wind_speed_mps";

QDoubleSpinBox* liveSpinBox(const QString& name, double lo, double hi, double step, int decimals,
                            const QString& suffix) {
    auto* box = new QDoubleSpinBox;
    box->setObjectName(name);
    box->setRange(lo, hi);
    box->setSingleStep(step);
    box->setDecimals(decimals);
    box->setSuffix(suffix);
    box->setKeyboardTracking(false);  // one change per finished entry, not per keystroke
    return box;
}

// The sections a session may have or not (docs/session-format.md), in the form's Sections menu.
const std::vector<std::string> kOptionalSections = {
    "/appendages/keel", "/appendages/bulb", "/appendages/rudder", "/appendages/trim_tab",
    "/sails",           "/sails/jib",       "/wind",              "/autopilot"};

// A session with every optional section at the defaults of app/Session.hpp, written by the one
// session writer so that an added section has the canonical fields and order. Where the format
// has no default (a span, a sail area) the value is zero and the reader names it to be filled.
nlohmann::ordered_json optionalSectionDefaults() {
    Session s;
    s.appendages.keel = FoilSpec{};
    s.appendages.bulb = BulbSpec{};
    s.appendages.rudder = FoilSpec{};
    s.appendages.trim_tab = FoilSpec{};
    s.sails = SailPlanSpec{};
    s.sails->jib = SailSpec{};
    s.wind = WindSpec{};
    s.autopilot = AutopilotSpec{};
    return sessionToJson(s);
}

}  // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
    // The worker's reports reach this thread through a queue that ThreadSanitizer can follow,
    // one queued call per batch of steps (ui/run/RunReportQueue.hpp).
    reports_ = std::make_unique<RunReportQueue>(
        [this] { QMetaObject::invokeMethod(this, "takeRunReports", Qt::QueuedConnection); });
    controller_ = std::make_unique<RunController>(reports_->callbacks());

    form_ = new SessionForm;
    form_->setMinimumWidth(340);
    form_->setOptionalSections(optionalSectionDefaults(), kOptionalSections);
    view_ = new TankView;
    plot_ = new TimeHistoryPlot;

    auto* viewPane = new QWidget;
    auto* viewLayout = new QVBoxLayout(viewPane);
    viewLayout->setContentsMargins(0, 0, 0, 0);
    viewLayout->addWidget(view_, 1);
    viewLayout->addWidget(buildHistoryBar());
    auto* right = new QSplitter(Qt::Vertical);
    right->addWidget(viewPane);
    right->addWidget(plot_);
    right->setStretchFactor(0, 3);
    right->setStretchFactor(1, 1);

    auto* left = new QWidget;
    auto* leftLayout = new QVBoxLayout(left);
    leftLayout->setContentsMargins(0, 0, 0, 0);
    leftLayout->addWidget(buildRunPanel());
    leftLayout->addWidget(buildLivePanel());
    leftLayout->addWidget(form_, 1);

    auto* split = new QSplitter(Qt::Horizontal);
    split->addWidget(left);
    split->addWidget(right);
    split->setStretchFactor(1, 1);
    setCentralWidget(split);

    buildMenus();
    connect(form_, &SessionForm::edited, this, [this](const QString&) {
        revalidate();
        setModified(true);
        updateLiveControls();
    });
    newSession();
    updateRunButtons(RunController::State::Idle);
    resize(1400, 900);
}

MainWindow::~MainWindow() { controller_->stop(); }

void MainWindow::setSimulationFactory(SimulationFactory factory) { factory_ = std::move(factory); }

QString MainWindow::sessionFile() const { return QString::fromStdString(file_.string()); }

// ---- menus and panels ------------------------------------------------------------------------

void MainWindow::buildMenus() {
    QMenu* file = menuBar()->addMenu(tr("&File"));
    file->addAction(tr("&New"), QKeySequence::New, this, [this] {
        if (maybeDiscard()) newSession();
    });
    file->addAction(tr("&Open..."), QKeySequence::Open, this, &MainWindow::openDialog);
    recentMenu_ = file->addMenu(tr("Open &Recent"));
    file->addAction(tr("Open Res&ults..."), this, [this] {
        const QString dir = QFileDialog::getExistingDirectory(this, tr("Open result directory"));
        if (!dir.isEmpty()) openResults(dir);
    });
    QAction* resume = file->addAction(tr("Res&ume Run..."), this, &MainWindow::resumeDialog);
    resume->setObjectName("resumeRun");
    resume->setToolTip(tr("Open a session saved with the restart state of an interrupted run and continue it"));
    saveAction_ = file->addAction(tr("&Save"), QKeySequence::Save, this, [this] { save(); });
    file->addAction(tr("Save &As..."), QKeySequence::SaveAs, this, &MainWindow::saveAsDialog);
    file->addSeparator();
    file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);
    updateRecentMenu();

    QMenu* viewMenu = menuBar()->addMenu(tr("&View"));
    const std::pair<CameraView, const char*> views[] = {
        {CameraView::Bow, "Bow"}, {CameraView::Stern, "Stern"}, {CameraView::Side, "Side"},
        {CameraView::Plan, "Plan"}, {CameraView::Underwater, "Underwater"}};
    int key = Qt::Key_1;
    for (const auto& [v, name] : views) {
        QAction* a = viewMenu->addAction(tr(name), this, [this, v = v] { view_->setView(v); });
        a->setShortcut(QKeySequence(Qt::CTRL | static_cast<Qt::Key>(key++)));
    }
    viewMenu->addSeparator();
    const std::pair<SceneField, const char*> fields[] = {
        {SceneField::PressureCoefficient, "Colour by Cp"},
        {SceneField::WaveHeight, "Colour by wave height"},
        {SceneField::Speed, "Colour by flow speed"}};
    for (const auto& [f, name] : fields)
        viewMenu->addAction(tr(name), this, [this, f = f] {
            view_->scene().setColouredField(f);
            view_->refresh();
        });
    viewMenu->addSeparator();
    QAction* rig = viewMenu->addAction(tr("&Appendages and sails"));
    rig->setObjectName("showAppendagesAndSails");
    rig->setCheckable(true);
    rig->setChecked(view_->scene().appendagesAndSailsShown());
    connect(rig, &QAction::toggled, this, [this](bool shown) {
        view_->scene().setAppendagesAndSailsShown(shown);
        view_->refresh();
    });

    QMenu* plotMenu = menuBar()->addMenu(tr("&Plot"));
    plotMenu->addAction(tr("Export &PNG..."), this, [this] {
        const QString f = QFileDialog::getSaveFileName(this, tr("Export plot"), {}, "PNG (*.png)");
        if (f.isEmpty()) return;
        try {
            plot_->exportPng(f);
        } catch (const std::exception& e) {
            showError(tr("Export failed"), e.what());
        }
    });
    plotMenu->addAction(tr("Export &CSV..."), this, [this] {
        const QString f = QFileDialog::getSaveFileName(this, tr("Export time histories"), {},
                                                       "CSV (*.csv)");
        if (f.isEmpty()) return;
        try {
            plot_->exportCsv(f);
        } catch (const std::exception& e) {
            showError(tr("Export failed"), e.what());
        }
    });
}

QWidget* MainWindow::buildRunPanel() {
    auto* box = new QGroupBox(tr("Run"));
    auto* layout = new QVBoxLayout(box);
    auto* buttons = new QHBoxLayout;
    runButton_ = new QPushButton(tr("Run"));
    pauseButton_ = new QPushButton(tr("Pause"));
    resumeButton_ = new QPushButton(tr("Resume"));
    stopButton_ = new QPushButton(tr("Stop"));
    stepButton_ = new QPushButton(tr("Step"));
    for (QPushButton* b : {runButton_, pauseButton_, resumeButton_, stopButton_, stepButton_})
        buttons->addWidget(b);
    runButton_->setObjectName("run");
    pauseButton_->setObjectName("pause");
    resumeButton_->setObjectName("resume");
    stopButton_->setObjectName("stop");
    stepButton_->setObjectName("step");
    connect(runButton_, &QPushButton::clicked, this, &MainWindow::run);
    connect(pauseButton_, &QPushButton::clicked, this, [this] { controller_->pause(); });
    connect(resumeButton_, &QPushButton::clicked, this, [this] { controller_->resume(); });
    // Not stop(): the GUI thread must not wait for a long step to end.
    connect(stopButton_, &QPushButton::clicked, this, [this] { controller_->requestStop(); });
    connect(stepButton_, &QPushButton::clicked, this, [this] { controller_->step(); });
    layout->addLayout(buttons);
    // Offered while the session holds the restart state of an interrupted run.
    continueButton_ = new QPushButton;
    continueButton_->setObjectName("continueRun");
    continueButton_->setToolTip(tr("Continue the interrupted run from the step its restart state was saved at, "
                                   "as sailtank-cli run --resume does"));
    connect(continueButton_, &QPushButton::clicked, this, [this] { continueRun(); });
    layout->addWidget(continueButton_);
    auto* source = new QHBoxLayout;
    source->addWidget(new QLabel(tr("hull forces")));
    hullForces_ = new QComboBox;
    hullForces_->setObjectName("hullForces");
    hullForces_->addItem(tr("fast model (DSYHS + ITTC-1957)"), static_cast<int>(HullForceSource::Fast));
    hullForces_->addItem(tr("CFD (towing-tank flow)"), static_cast<int>(HullForceSource::Cfd));
    hullForces_->setToolTip(tr("Where the hull's loads come from in the next run; a towing procedure "
                               "with CFD runs the CFD towing tank"));
    source->addWidget(hullForces_, 1);
    layout->addLayout(source);
    progress_ = new QProgressBar;
    progress_->setRange(0, 1);
    progress_->setValue(0);
    layout->addWidget(progress_);
    runStatus_ = new QLabel(tr("idle"));
    runStatus_->setObjectName("runStatus");
    layout->addWidget(runStatus_);
    return box;
}

QWidget* MainWindow::buildLivePanel() {
    auto* box = new QGroupBox(tr("Live controls"));
    auto* form = new QFormLayout(box);
    gp_ = liveSpinBox("liveGp", 0.0, 100.0, 0.1, 3, {});
    gd_ = liveSpinBox("liveGd", 0.0, 100.0, 0.1, 3, {});
    targetHeading_ = liveSpinBox("liveTargetHeading", -180.0, 180.0, 1.0, 1, " deg");
    windSpeed_ = liveSpinBox("liveTrueWindSpeed", 0.0, 100.0, 0.5, 2, " kn");
    windAngle_ = liveSpinBox("liveTrueWindAngle", 0.0, 180.0, 1.0, 1, " deg");
    form->addRow(tr("rudder gain Gp [-]"), gp_);
    form->addRow(tr("rudder gain Gd [-]"), gd_);
    form->addRow(tr("target heading"), targetHeading_);
    form->addRow(tr("true wind speed"), windSpeed_);
    form->addRow(tr("true wind angle"), windAngle_);
    for (QDoubleSpinBox* b : {gp_, gd_, targetHeading_, windSpeed_, windAngle_})
        connect(b, &QDoubleSpinBox::valueChanged, this, [this, b] { liveControlChanged(b); });
    return box;
}

// ---- files -----------------------------------------------------------------------------------

void MainWindow::newSession() {
    file_.clear();
    session_ = Session{};
    form_->setDocument(sessionToJson(session_));
    revalidate();
    loadDocumentIntoUi();
    setModified(false);
}

bool MainWindow::openSession(const QString& file, bool force) {
    if (!force && !maybeDiscard()) return false;
    try {
        LoadedSession loaded = loadSession(file.toStdString());
        session_ = std::move(loaded.session);
        file_ = std::filesystem::absolute(file.toStdString());
        form_->setDocument(sessionToJson(session_));
        invalidReason_.reset();
        form_->showError({}, {});
        loadDocumentIntoUi();
        setModified(false);
        addRecentFile(sessionFile());
        QString message = loaded.warnings.empty() ? tr("opened %1").arg(file)
                                                  : QString::fromStdString(loaded.warnings.front());
        if (const auto step = restartStep())
            message = tr("%1 holds the restart state of a run interrupted at step %2: Continue resumes it, "
                         "Run starts again from rest")
                          .arg(file)
                          .arg(*step);
        statusBar()->showMessage(message, 15000);
        return true;
    } catch (const std::exception& e) {
        showError(tr("Cannot open session"), e.what());
        return false;
    }
}

bool MainWindow::openResults(const QString& dir, std::optional<int> step) {
    try {
        const std::filesystem::path path = dir.toStdString();
        TankScene& scene = view_->scene();
        scene.setData(readResultDirectory(path, step));
        scene.setRig({});  // the results' hull stands at its own attitude
        shownFlow_.reset();
        const std::vector<int> steps = resultSteps(path);
        scene.setCaption(steps.empty() ? path.filename().string()
                                       : path.filename().string() + ", step " +
                                             std::to_string(step.value_or(steps.back())));
        sceneBoat_.reset();  // the next valid session edit draws the session again
        view_->setView(view_->view());
        statusBar()->showMessage(tr("showing results %1").arg(dir), 8000);
        return true;
    } catch (const std::exception& e) {
        showError(tr("Cannot open results"), e.what());
        return false;
    }
}

bool MainWindow::save() {
    if (file_.empty()) {
        saveAsDialog();
        return !modified_;
    }
    return saveAs(sessionFile());
}

bool MainWindow::saveAs(const QString& file) {
    if (invalidReason_) {
        showError(tr("Cannot save"), tr("The session is not valid: %1").arg(*invalidReason_));
        return false;
    }
    try {
        saveSession(session_, file.toStdString());
    } catch (const std::exception& e) {
        showError(tr("Cannot save session"), e.what());
        return false;
    }
    file_ = std::filesystem::absolute(file.toStdString());
    setModified(false);
    addRecentFile(sessionFile());
    statusBar()->showMessage(tr("saved %1").arg(file), 5000);
    return true;
}

void MainWindow::openDialog() {
    const QString f = QFileDialog::getOpenFileName(this, tr("Open session"), {},
                                                   tr("Sessions (*.json);;All files (*)"));
    if (!f.isEmpty()) openSession(f);
}

void MainWindow::resumeDialog() {
    const QString f = QFileDialog::getOpenFileName(this, tr("Resume run"), {},
                                                   tr("Sessions with a restart state (*.json);;All files (*)"));
    if (!f.isEmpty() && openSession(f)) continueRun();
}

void MainWindow::saveAsDialog() {
    const QString f = QFileDialog::getSaveFileName(this, tr("Save session"), sessionFile(),
                                                   tr("Sessions (*.json)"));
    if (!f.isEmpty()) saveAs(f);
}

void MainWindow::addRecentFile(const QString& file) {
    QSettings settings;
    QStringList files = settings.value(kRecentFilesKey).toStringList();
    files.removeAll(file);
    files.prepend(file);
    while (files.size() > kMaxRecentFiles) files.removeLast();
    settings.setValue(kRecentFilesKey, files);
    updateRecentMenu();
}

void MainWindow::updateRecentMenu() {
    recentMenu_->clear();
    const QStringList files = QSettings().value(kRecentFilesKey).toStringList();
    for (const QString& f : files)
        recentMenu_->addAction(QFileInfo(f).fileName(), this, [this, f] { openSession(f); })
            ->setToolTip(f);
    recentMenu_->setEnabled(!files.isEmpty());
}

bool MainWindow::maybeDiscard() {
    if (!modified_) return true;
    const auto answer = QMessageBox::warning(
        this, tr("Unsaved changes"), tr("The session has unsaved changes."),
        QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    if (answer == QMessageBox::Save) return save();
    return answer == QMessageBox::Discard;
}

void MainWindow::closeEvent(QCloseEvent* event) {
    const bool active = isActive(controller_->state());
    // A run still being built has taken no step, so there is no state to save; it is let go
    // rather than waited for (it ends once the construction under way returns, and the
    // destructor joins it), so that the window closes at once.
    const bool preparing = active && controller_->preparing();
    if (active && restart_ && !preparing ? !closeDuringRun() : !maybeDiscard()) {
        event->ignore();
        return;
    }
    if (preparing)
        controller_->requestStop();
    else
        controller_->stop();
    event->accept();
}

bool MainWindow::closeDuringRun() {
    // Paused first: the step under way ends while the question is asked, and none follows.
    const bool wasRunning = controller_->state() == RunController::State::Running;
    controller_->pause();
    const auto goBack = [this, wasRunning] {
        if (wasRunning) controller_->resume();
        return false;
    };
    QMessageBox box(QMessageBox::Question, tr("Run in progress"),
                    tr("The run is paused. Save the session with the run's restart state, so that "
                       "it can be continued (Continue in the window, or sailtank-cli run --resume)?"),
                    QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, this);
    box.setObjectName("closeDuringRunDialog");
    box.button(QMessageBox::Save)->setText(tr("Save with restart state"));
    box.button(QMessageBox::Discard)->setText(tr("Close without saving"));
    box.setDefaultButton(QMessageBox::Save);
    const int answer = box.exec();
    if (answer == QMessageBox::Discard) return true;
    if (answer != QMessageBox::Save) return goBack();
    if (invalidReason_) {
        showError(tr("Cannot save"), tr("The session is not valid: %1").arg(*invalidReason_));
        return goBack();
    }
    QString file = sessionFile();
    if (file.isEmpty())
        file = QFileDialog::getSaveFileName(this, tr("Save session"), {}, tr("Sessions (*.json)"));
    if (file.isEmpty()) return goBack();
    std::optional<nlohmann::ordered_json> section;
    try {
        section = restartFromWorker(std::filesystem::absolute(file.toStdString()));
    } catch (const std::exception& e) {
        showError(tr("Cannot save the run's state"), e.what());
        return goBack();
    }
    if (!section) return maybeDiscard();  // the run ended with its last step: nothing to resume
    const std::optional<nlohmann::ordered_json> previous = session_.restart;
    session_.restart = std::move(section);
    if (saveAs(file)) return true;
    session_.restart = previous;
    return goBack();
}

std::optional<nlohmann::ordered_json> MainWindow::restartFromWorker(const std::filesystem::path& file) {
    // Taken by the paused worker, as a change between two steps: the state is never read while
    // a step writes it.
    auto taken = std::make_shared<std::promise<nlohmann::ordered_json>>();
    std::future<nlohmann::ordered_json> section = taken->get_future();
    controller_->post([restart = restart_, taken, file] {
        try {
            taken->set_value(restart(file));
        } catch (...) {
            taken->set_exception(std::current_exception());
        }
    });
    // A run that ends with the step under way takes no more changes.
    while (section.wait_for(std::chrono::milliseconds(20)) != std::future_status::ready)
        if (controller_->state() != RunController::State::Paused) return std::nullopt;
    return section.get();
}

void MainWindow::showError(const QString& title, const QString& message) {
    // Window-modal but not blocking: the event loop (and a test) goes on while it is shown.
    auto* box = new QMessageBox(QMessageBox::Critical, title, message, QMessageBox::Ok, this);
    box->setObjectName("errorDialog");
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->open();
    statusBar()->showMessage(message, 10000);
    emit errorShown(message);
}

void MainWindow::setModified(bool modified) {
    modified_ = modified;
    const QString name = file_.empty() ? tr("untitled") : QString::fromStdString(file_.filename().string());
    setWindowTitle(QString("%1%2 - %3").arg(name, modified ? "*" : "",
                                           QString::fromStdString(versionString())));
}

// ---- session edits ---------------------------------------------------------------------------

void MainWindow::revalidate() {
    std::vector<std::string> warnings;
    try {
        session_ = sessionFromJson(form_->document(), file_.empty() ? "untitled" : file_, warnings);
        invalidReason_.reset();
        form_->showError({}, {});
        const BoatSpec boat{session_.hull, session_.appendages, session_.sails};
        if (!sceneBoat_ || !(*sceneBoat_ == boat)) updateScene();
        if (!sceneView_ || !(*sceneView_ == session_.view)) applyViewSpec();
    } catch (const SessionError& e) {
        invalidReason_ = QString::fromStdString(e.what());
        form_->showError(e.location(), QString::fromStdString(e.expected()));
    } catch (const std::exception& e) {
        invalidReason_ = QString::fromStdString(e.what());
        form_->showError({}, *invalidReason_);
    }
    saveAction_->setEnabled(!invalidReason_.has_value());
    updateContinueButton(isActive(controller_->state()));
}

HullForceSource MainWindow::hullForceSource() const {
    return static_cast<HullForceSource>(hullForces_->currentData().toInt());
}

void MainWindow::setHullForceSource(HullForceSource source) {
    hullForces_->setCurrentIndex(hullForces_->findData(static_cast<int>(source)));
}

void MainWindow::loadDocumentIntoUi() {
    clearHistory();  // a run of another session
    setHullForceSource(sessionHullForceSource(session_));
    updateLiveControls();
    updateScene();
    applyViewSpec();
    updateContinueButton(isActive(controller_->state()));
}

void MainWindow::applyViewSpec() {
    // The session's view section: camera, coloured field and a fixed colour range.
    sceneView_ = session_.view;
    TankScene& scene = view_->scene();
    if (const auto field = sceneField(session_.view.field)) {
        scene.setColouredField(*field);
        scene.setColourRange(*field, sceneColourRange(session_.view));
    }
    view_->setView(sceneView(session_.view.camera));
}

void MainWindow::updateScene() {
    shownFlow_.reset();
    sceneBoat_ = BoatSpec{session_.hull, session_.appendages, session_.sails};
    try {
        boat_ = std::make_unique<SessionBoat>(session_, file_);
        showBoat(boat_->sessionPose());
        view_->scene().setCaption(session_.description);
    } catch (const std::exception& e) {
        boat_.reset();
        view_->scene().setData({});
        view_->scene().setRig({});
        view_->scene().setCaption(std::string("no hull: ") + e.what());
    }
    view_->refresh();
}

void MainWindow::showBoat(const BoatPose& pose) {
    if (!boat_) return;
    // The tank is drawn moving with the boat.
    shownFlow_.reset();
    drawBoat(view_->scene(), *boat_, tankPose(pose));
    view_->refresh();
}

void MainWindow::showFlow(const TankSceneData& scene, const std::optional<BoatPose>& pose) {
    // The tank is drawn moving with the boat, as the fast model's: the flow moved with the hull.
    view_->scene().setData(pose ? sceneInTank(scene, *pose) : scene);
    view_->scene().setRig(boat_ && pose ? boat_->rig(tankPose(*pose)) : RigMeshes{});
    char caption[64];
    std::snprintf(caption, sizeof caption, "CFD flow at t = %.2f s: ", scene.time_s);
    view_->scene().setCaption(caption + session_.description);
    view_->refresh();
}

void MainWindow::updateLiveControls() {
    const auto& doc = form_->document();
    auto number = [&](const char* pointer) -> std::optional<double> {
        const nlohmann::ordered_json::json_pointer p(pointer);
        if (!doc.contains(p) || !doc[p].is_number()) return std::nullopt;
        return doc[p].get<double>();
    };
    updatingLive_ = true;
    auto show = [&](QDoubleSpinBox* box, std::optional<double> v) {
        box->setEnabled(v.has_value());
        if (v) box->setValue(*v);
    };
    show(gp_, number(kGpPointer));
    show(gd_, number(kGdPointer));
    show(targetHeading_, number(kTargetHeadingPointer));
    show(windAngle_, number(kWindAnglePointer));
    if (auto kn = number(kWindSpeedKnotsPointer)) {
        windSpeed_->setSuffix(" kn");
        show(windSpeed_, kn);
    } else {
        windSpeed_->setSuffix(" m/s");
        show(windSpeed_, number(kWindSpeedMpsPointer));
    }
    updatingLive_ = false;
}

void MainWindow::liveControlChanged(QDoubleSpinBox* box) {
    if (updatingLive_ || !box->isEnabled()) return;  // a disabled control stands for an absent section
    // Only the field of the control changed: the others stay as the session has them (a spin
    // box shows a rounded value).
    const nlohmann::ordered_json::json_pointer knots(kWindSpeedKnotsPointer);
    const char* pointer = box == gp_              ? kGpPointer
                          : box == gd_            ? kGdPointer
                          : box == targetHeading_ ? kTargetHeadingPointer
                          : box == windAngle_     ? kWindAnglePointer
                          : form_->document().contains(knots) ? kWindSpeedKnotsPointer
                                                             : kWindSpeedMpsPointer;
    form_->setValue(pointer, box->value());
    revalidate();
    setModified(true);
    if (!applyControls_ || invalidReason_) return;
    // The run takes the change from its next step, in the session's units.
    LiveControlChange change;
    if (box == gp_ && session_.autopilot) change.gp = session_.autopilot->gp;
    if (box == gd_ && session_.autopilot) change.gd = session_.autopilot->gd;
    if (box == targetHeading_ && session_.autopilot) change.target_heading_deg = session_.autopilot->target_heading_deg;
    if (box == windSpeed_ && session_.wind)
        change.true_wind_speed_mps = session_.wind->true_wind_speed.metresPerSecond(session_.hull.reference_length_m,
                                                                                     PhysicalConstants{}.gravity);
    if (box == windAngle_ && session_.wind) change.true_wind_angle_deg = session_.wind->true_wind_angle_deg;
    controller_->post([apply = applyControls_, change] { apply(change); });
}

// ---- running ---------------------------------------------------------------------------------

void MainWindow::run() { startRun(std::nullopt); }

std::optional<long> MainWindow::restartStep() const {
    return session_.restart ? sailtank::restartStep(*session_.restart) : std::nullopt;
}

bool MainWindow::continueRun() {
    if (!session_.restart || file_.empty()) {
        showError(tr("Cannot continue"), tr("The session holds no restart state of an interrupted run."));
        return false;
    }
    if (modified_) {
        // The restart state belongs to the session as saved: resumed with other fields it
        // would no longer be the run that was interrupted.
        showError(tr("Cannot continue"),
                  tr("The session has unsaved changes; the restart state belongs to %1 as it was saved. "
                     "Save the changes or open the file again.")
                      .arg(sessionFile()));
        return false;
    }
    setHullForceSource(sessionHullForceSource(session_));  // the hull forces of the run it continues
    startRun(file_);
    return isActive(controller_->state());
}

void MainWindow::startRun(const std::optional<std::filesystem::path>& restartFile) {
    if (invalidReason_) {
        showError(tr("Cannot run"), tr("The session is not valid: %1").arg(*invalidReason_));
        return;
    }
    if (!factory_) {
        showError(tr("Cannot run"), tr("No solver is connected to this window."));
        return;
    }
    SimulationRun simulation;
    try {
        simulation = factory_(session_, file_, hullForceSource(), restartFile);
    } catch (const std::exception& e) {
        showError(tr("Cannot run"), e.what());
        return;
    }
    // The previous run's last reports first (its worker joined), so that none is taken for this run's.
    controller_->stop();
    takeRunReports();
    applyControls_ = simulation.applyControls;
    restart_ = simulation.restart;
    preparation_ = QString::fromStdString(simulation.preparation);
    preparing_ = false;
    clearHistory();
    totalSteps_ = std::max(1L, simulation.totalSteps);
    progress_->setRange(0, static_cast<int>(totalSteps_));
    progress_->setValue(0);
    // The live controls are not applied here: untouched, they leave the run as the session has
    // it (as `sailtank-cli run` runs it); a change reaches it from the next step.
    controller_->start(std::move(simulation.step), simulation.totalSteps, false, std::move(simulation.prepare));
}

void MainWindow::takeRunReports() {
    // The slider follows the run while it is at its end; moved back, it stays on its step.
    const bool following = historySlider_->value() == historySlider_->maximum();
    const std::size_t before = history_.size();
    for (RunReport& report : reports_->take()) {
        if (report.sample) onSample(std::move(*report.sample));
        if (report.state) onRunState(*report.state, QString::fromStdString(report.message));
        if (report.preparing) onPreparing(*report.preparing);
    }
    if (history_.size() == before) return;
    const QSignalBlocker block(historySlider_);
    historySlider_->setEnabled(true);
    historySlider_->setRange(0, static_cast<int>(history_.size()) - 1);
    // One redraw per batch of steps, not per step.
    if (following) {
        historySlider_->setValue(historySlider_->maximum());
        showHistoryStep(historySlider_->maximum());
    } else {
        showHistoryLabel(historySlider_->value());
    }
}

QWidget* MainWindow::buildHistoryBar() {
    auto* bar = new QWidget;
    auto* layout = new QHBoxLayout(bar);
    layout->setContentsMargins(4, 0, 4, 0);
    layout->addWidget(new QLabel(tr("history")));
    historySlider_ = new QSlider(Qt::Horizontal);
    historySlider_->setObjectName("historyStep");
    historySlider_->setRange(0, 0);
    historySlider_->setEnabled(false);
    historySlider_->setToolTip(tr("Scrub through the recorded steps of the run"));
    layout->addWidget(historySlider_, 1);
    historyLabel_ = new QLabel(tr("no run yet"));
    historyLabel_->setObjectName("historyLabel");
    historyLabel_->setMinimumWidth(200);
    layout->addWidget(historyLabel_);
    connect(historySlider_, &QSlider::valueChanged, this, &MainWindow::showHistoryStep);
    return bar;
}

void MainWindow::clearHistory() {
    plot_->clear();
    history_.clear();
    flowScenes_.clear();
    shownFlow_.reset();
    const QSignalBlocker block(historySlider_);
    historySlider_->setRange(0, 0);
    historySlider_->setEnabled(false);
    historyLabel_->setText(tr("no run yet"));
}

std::optional<long> MainWindow::shownStep() const {
    if (history_.empty()) return std::nullopt;
    return history_[static_cast<std::size_t>(historySlider_->value())].step;
}

void MainWindow::showHistoryLabel(int index) {
    const RunSample& sample = history_[static_cast<std::size_t>(index)];
    historyLabel_->setText(tr("step %1 of %2, t = %3 s")
                               .arg(sample.step)
                               .arg(history_.back().step)
                               .arg(sample.time_s, 0, 'f', 2));
}

void MainWindow::showHistoryStep(int index) {
    if (index < 0 || static_cast<std::size_t>(index) >= history_.size()) return;
    const RunSample& sample = history_[static_cast<std::size_t>(index)];
    const bool latest = index == historySlider_->maximum();
    showHistoryLabel(index);
    // The cursor marks a step in the past; at the end of the history the curves speak for
    // themselves.
    plot_->setCursorTime(latest ? std::nullopt : std::optional<double>(sample.time_s));
    // A CFD run: the latest flow at or before the step; the fast model: the boat at its pose.
    auto flow = flowScenes_.upper_bound(sample.step);
    if (flow != flowScenes_.begin()) {
        if (shownFlow_ != std::prev(flow)->first) {
            showFlow(std::prev(flow)->second.data, std::prev(flow)->second.pose);
            shownFlow_ = std::prev(flow)->first;
        }
    } else if (sample.pose) {
        showBoat(*sample.pose);
    }
}

void MainWindow::onSample(RunSample sample) {
    progress_->setValue(static_cast<int>(std::min<long>(sample.step, progress_->maximum())));
    runStatus_->setText(tr("%1: step %2, t = %3 s")
                            .arg(runStateName(controller_->state()))
                            .arg(sample.step)
                            .arg(sample.time_s, 0, 'f', 2));
    std::vector<std::pair<QString, double>> values;
    values.reserve(sample.values.size());
    for (const auto& [name, v] : sample.values) values.emplace_back(QString::fromStdString(name), v);
    plot_->addSample(sample.time_s, values);
    if (sample.scene) {
        flowScenes_[sample.step] = FlowScene{std::move(*sample.scene), sample.pose};
        sample.scene.reset();
        if (flowScenes_.size() > kMaxFlowScenes) {
            // Every other one goes (the latest stays): the history keeps its whole span, coarser.
            bool drop = true;
            for (auto it = flowScenes_.begin(); it != std::prev(flowScenes_.end());) {
                it = drop ? flowScenes_.erase(it) : std::next(it);
                drop = !drop;
            }
        }
    }
    history_.push_back(std::move(sample));
}

void MainWindow::onRunState(RunController::State state, const QString& message) {
    updateRunButtons(state);
    if (!isActive(state)) {
        // The run has ended: what it built is not kept for it.
        applyControls_ = nullptr;
        restart_ = nullptr;
    }
    showRunStatus(message.isEmpty() ? QString(runStateName(state))
                                    : QString("%1: %2").arg(runStateName(state), message));
    if (state == RunController::State::Failed) showError(tr("Run failed"), message);
    emit runStateChanged(static_cast<int>(state));
}

void MainWindow::onPreparing(bool preparing) {
    preparing_ = preparing;
    // Busy while the run is built, no step count yet; then the steps.
    progress_->setRange(0, preparing ? 0 : static_cast<int>(totalSteps_));
    showRunStatus(QString(runStateName(controller_->state())));
}

void MainWindow::showRunStatus(const QString& status) {
    runStatus_->setText(preparing_ ? tr("%1, %2…").arg(status, preparation_) : status);
}

void MainWindow::updateRunButtons(RunController::State state) {
    using S = RunController::State;
    const bool active = isActive(state);
    runButton_->setEnabled(!active);
    pauseButton_->setEnabled(state == S::Running);
    resumeButton_->setEnabled(state == S::Paused);
    stepButton_->setEnabled(state == S::Paused);
    stopButton_->setEnabled(active);
    hullForces_->setEnabled(!active);
    updateContinueButton(active);
}

void MainWindow::updateContinueButton(bool active) {
    const std::optional<long> step = restartStep();
    continueButton_->setVisible(step.has_value());
    continueButton_->setEnabled(step.has_value() && !active);
    if (step) continueButton_->setText(tr("Continue from step %1").arg(*step));
}

}  // namespace sailtank
