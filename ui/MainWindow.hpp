#pragma once
// The main window: the session's sections as panels, the 3-D tank view, run controls with
// progress, live controls (rudder gains, target heading, true wind) and live time-history plots.
// It reacts to the session model (app/) and a RunController; it computes nothing itself.
#include <QMainWindow>

#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>

#include "app/Session.hpp"
#include "app/SessionRun.hpp"
#include "ui/run/RunController.hpp"
#include "ui/run/RunReportQueue.hpp"

class QAction;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QMenu;
class QProgressBar;
class QPushButton;
class QSlider;

namespace sailtank {

class SessionBoat;
class SessionForm;
class TankView;
class TimeHistoryPlot;

// Makes a run from a session and its file (hull files are found relative to it) with the hull
// forces chosen in the window, from rest or (a restart file) continuing the interrupted run the
// file holds; throws (the message is shown) when it cannot. Cheap: the run is built by its
// `prepare`, on the worker thread.
using SimulationFactory = std::function<SimulationRun(
    const Session&, const std::filesystem::path& sessionFile, HullForceSource hullForces,
    const std::optional<std::filesystem::path>& restartFile)>;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    // Without a factory Run reports that no solver is available in this build.
    void setSimulationFactory(SimulationFactory factory);

    // Loads a session; on failure shows the error (non-modal dialog, errorShown) and keeps the
    // session that was open. Asks before discarding unsaved changes unless `force`.
    bool openSession(const QString& file, bool force = false);
    // Shows a result directory (app/results/ResultDirectory.hpp) in the 3-D view: the given step,
    // or the last; errors as for openSession. The session stays as it is.
    bool openResults(const QString& dir, std::optional<int> step = std::nullopt);
    bool save();
    bool saveAs(const QString& file);
    // Continues the interrupted run whose restart state the open session holds (saved by closing
    // the window during a run, or the restart.json of `sailtank-cli run`), as `sailtank-cli run
    // --resume` does: the history and plots go on from the step it had reached. Refused (with a
    // dialog) for a session with no restart state or with unsaved changes.
    bool continueRun();
    // The step the open session's restart state continues from; nullopt when it has none.
    std::optional<long> restartStep() const;

    bool isModified() const { return modified_; }
    bool isValid() const { return !invalidReason_.has_value(); }
    const Session& session() const { return session_; }
    QString sessionFile() const;
    SessionForm* sessionForm() const { return form_; }
    TankView* tankView() const { return view_; }
    TimeHistoryPlot* plot() const { return plot_; }
    RunController::State runState() const { return controller_->state(); }
    // The hull forces of the next run: the session's (sessionHullForceSource) when it is opened,
    // then the run panel's choice.
    HullForceSource hullForceSource() const;
    void setHullForceSource(HullForceSource source);
    // The recorded run: one sample per step since Run, and the one the view and plot show
    // (the history slider; the latest while it is at its end).
    const std::vector<RunSample>& history() const { return history_; }
    std::optional<long> shownStep() const;
    // The step of the CFD flow the view shows; nullopt while it shows no flow.
    std::optional<long> shownFlowStep() const { return shownFlow_; }

signals:
    void errorShown(const QString& message);
    void runStateChanged(int state);  // a RunController::State

protected:
    void closeEvent(QCloseEvent* event) override;

private slots:
    void takeRunReports();  // on this thread, after the report queue woke it

private:
    void buildMenus();
    QWidget* buildRunPanel();
    QWidget* buildLivePanel();
    QWidget* buildHistoryBar();
    void newSession();
    void openDialog();
    void resumeDialog();
    void saveAsDialog();
    void addRecentFile(const QString& file);
    void updateRecentMenu();
    bool maybeDiscard();
    // Closing while a run goes on or is paused: false to keep the window open.
    bool closeDuringRun();
    // The run's restart section for the session saved as `file`, taken by the worker between two
    // steps; nullopt when the run ended first.
    std::optional<nlohmann::ordered_json> restartFromWorker(const std::filesystem::path& file);
    void showError(const QString& title, const QString& message);
    void setModified(bool modified);
    void revalidate();  // the form's document through the session reader
    void loadDocumentIntoUi();
    void updateScene();
    void showBoat(const BoatPose& pose);
    // A flow scene of a CFD run (ground frame) with the appendages and sails of the boat at
    // `pose`, moved with the boat as showBoat draws it.
    void showFlow(const TankSceneData& scene, const std::optional<BoatPose>& pose);
    void showHistoryStep(int index);   // the view, plot cursor and label at a recorded step
    void showHistoryLabel(int index);
    void clearHistory();
    void applyViewSpec();
    void updateLiveControls();
    // A live control the user changed: its session field, and the run from the next step on.
    void liveControlChanged(QDoubleSpinBox* box);
    void updateRunButtons(RunController::State state);
    void updateContinueButton(bool active);

    void run();
    void startRun(const std::optional<std::filesystem::path>& restartFile);
    void onSample(RunSample sample);
    void onRunState(RunController::State state, const QString& message);
    void onPreparing(bool preparing);
    void showRunStatus(const QString& status);

    Session session_;
    std::filesystem::path file_;
    bool modified_ = false;
    std::optional<QString> invalidReason_;
    // What the 3-D view's boat is made of: rebuilt when it changes.
    struct BoatSpec {
        HullSpec hull;
        AppendageSpec appendages;
        std::optional<SailPlanSpec> sails;
        bool operator==(const BoatSpec&) const = default;
    };
    std::optional<BoatSpec> sceneBoat_;
    std::unique_ptr<SessionBoat> boat_;  // null when the hull cannot be made
    std::vector<RunSample> history_;  // without their scenes, which are kept in flowScenes_
    // The flow scenes a CFD run reported, by step, thinned to at most kMaxFlowScenes so that a
    // long run's history stays bounded; the slider shows the latest at or before its step.
    struct FlowScene {
        TankSceneData data;
        std::optional<BoatPose> pose;
    };
    std::map<long, FlowScene> flowScenes_;
    std::optional<long> shownFlow_;  // the step of the flow scene in the view, if one is
    std::optional<ViewSpec> sceneView_;  // the view section last applied to the 3-D view
    SimulationFactory factory_;
    std::function<void(const LiveControlChange&)> applyControls_;
    std::function<nlohmann::ordered_json(const std::filesystem::path&)> restart_;
    bool updatingLive_ = false;
    QString preparation_;      // what the run builds before its first step
    bool preparing_ = false;   // the run's worker is building it
    long totalSteps_ = 1;      // of the run, for the progress bar

    SessionForm* form_ = nullptr;
    TankView* view_ = nullptr;
    TimeHistoryPlot* plot_ = nullptr;
    QMenu* recentMenu_ = nullptr;
    QAction* saveAction_ = nullptr;
    QComboBox* hullForces_ = nullptr;
    QPushButton* runButton_ = nullptr;
    QPushButton* pauseButton_ = nullptr;
    QPushButton* resumeButton_ = nullptr;
    QPushButton* stopButton_ = nullptr;
    QPushButton* stepButton_ = nullptr;
    QPushButton* continueButton_ = nullptr;
    QProgressBar* progress_ = nullptr;
    QLabel* runStatus_ = nullptr;
    QDoubleSpinBox* gp_ = nullptr;
    QDoubleSpinBox* gd_ = nullptr;
    QDoubleSpinBox* targetHeading_ = nullptr;
    QDoubleSpinBox* windSpeed_ = nullptr;
    QDoubleSpinBox* windAngle_ = nullptr;
    QSlider* historySlider_ = nullptr;
    QLabel* historyLabel_ = nullptr;
    std::unique_ptr<RunReportQueue> reports_;
    // Last: destroyed first (its worker joined), so no report reaches a half-destroyed window.
    std::unique_ptr<RunController> controller_;
};

}  // namespace sailtank
