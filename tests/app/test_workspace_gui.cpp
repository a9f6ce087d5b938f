// The main window's workspace, driven offscreen: every panel set away from its defaults, saved,
// reopened in a fresh window and compared; missing flights reported; undo/redo of a gain edit
// (a burst of edits is one step); the modified flag and title; autosave and restore after a
// session that did not exit cleanly. QStandardPaths test mode: the user's settings stay untouched.
// core/io before any Qt header: keep Qt's keyword macros away from the flight record.
#include "core/flightdata/flight_file.h"

#include "app/gui/main_window.h"
#include "app/gui/workspace_controller.h"
#include "core/workspace/workspace.h"
#include "main_window_testing.h"
#include "testutils.h"
#include "widgets/common/number_field.h"
#include "widgets/common/parameter_form.h"
#include "widgets/panels/experiments/experiments_panel.h"
#include "widgets/panels/height_control/height_control_panel.h"
#include "widgets/panels/identification/identification_panel.h"
#include "widgets/panels/model/model_panel.h"
#include "widgets/panels/root_locus/root_locus_panel.h"
#include "widgets/panels/shared/flight_files.h"
#include "widgets/plot/plot_widget.h"

#include <QAbstractButton>
#include <QAbstractSpinBox>
#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFile>
#include <QLineEdit>
#include <QMenu>
#include <QScreen>
#include <QSignalSpy>
#include <QSlider>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTabWidget>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QToolButton>
#include <QUndoStack>

#include <cmath>
#include <fstream>
#include <memory>
#include <random>

using namespace ardrone;
using app::MainWindow;
using app::WorkspaceController;

namespace {

const QString kFlightName = QStringLiteral("height_step_1_0_0_5.mat");

QString realFlightPath()
{
    const QString path = QDir(QString::fromStdString(testutils::realFlightDirectory()))
                             .absoluteFilePath(kFlightName);
    return QFileInfo::exists(path) ? path : QString();
}

using testwindow::kLoadTimeoutMs;
using testwindow::newWindow;
using testwindow::openAndWait;
using testwindow::waitForLoad;

/// restoreAutosave() and its background read.
bool restoreAndWait(WorkspaceController* controller, QString* message)
{
    QSignalSpy finished(controller, &WorkspaceController::loadFinished);
    controller->restoreAutosave();
    return waitForLoad(finished, message);
}

/// The fields whose JSON differs (for a readable failure).
QString difference(const io::Workspace& a, const io::Workspace& b)
{
    const nlohmann::json ja = io::workspaceToJson(a);
    const nlohmann::json jb = io::workspaceToJson(b);
    QStringList out;
    for (const auto& item : nlohmann::json::diff(ja, jb))
        out << QString::fromStdString(item.dump());
    return out.join('\n');
}

constexpr double kSampleTime = 0.065; ///< s, the kit's navdata period

/// A flight like the lab's (ground, 1 m from 5 s, 1.5 m from 15 s, landing descent from 26 s),
/// with seeded sonar noise, written as `name` in `folder`.
QString writeSyntheticFlight(const QString& folder, const QString& name)
{
    constexpr double kDuration = 31.0;     ///< s
    constexpr double kLandingStart = 26.0; ///< s
    constexpr double kDescentSpeed = 0.8;  ///< m/s
    constexpr double kNoise = 0.003;       ///< m
    std::mt19937 random(7);
    std::normal_distribution<double> noise(0.0, kNoise);
    io::FlightRecord record;
    const int n = int(std::floor(kDuration / kSampleTime)) + 1;
    record.channels = Eigen::MatrixXd::Zero(n, Eigen::Index(io::labSignalNames().size()));
    for (int i = 0; i < n; ++i) {
        const double t = i * kSampleTime;
        double h = 0.0;
        if (t >= 5.0 && t < kLandingStart)
            h = (t < 15.0 ? 1.0 - 0.7 * std::exp(-(t - 5.0)) : 1.5 - 0.5 * std::exp(-(t - 15.0))) +
                noise(random);
        else if (t >= kLandingStart)
            h = std::max(0.0, 1.5 - kDescentSpeed * (t - kLandingStart));
        record.time.push_back(t);
        record.height.push_back(h);
        record.channels(i, io::kLabHeightColumn) = h;
    }
    record.signalNames = io::labSignalNames();
    record.signalUnits = io::labSignalUnits();
    record.heightColumn = io::kLabHeightColumn;
    const QString path = QDir(folder).absoluteFilePath(name);
    io::writeFlightFile(path.toStdString(), record);
    return path;
}

io::Workspace withoutWindow(io::Workspace w)
{
    w.window = {};
    return w;
}

/// Types into a line edit as the user would.
void typeInto(QLineEdit* edit, const QString& text)
{
    edit->setFocus();
    edit->selectAll();
    QTest::keyClick(edit, Qt::Key_Backspace);
    QTest::keyClicks(edit, text);
    QTest::keyClick(edit, Qt::Key_Return); // a typed value counts once committed
}

} // namespace

class TestWorkspaceGui : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void init();
    void cleanup();
    void saveAndReopenRestoresEverySetting();
    void missingFlightReportedAndTheRestRestored();
    void undoRedoOfAGainEdit();
    void undoOfAModelEdit();
    void modifiedFlagAndTitle();
    void unsavedChangesCancelKeepsTheSession();
    void autosaveWrittenAndRestorable();
    void undoOfFlightLoadAndWindowPick();
    void recentWorkspacesMenu();
    void menuActionsHaveShortcutsAndTips();
    void modelMassReachesEveryPanel();
    void everyControlSaysWhatItDoes();
};

void TestWorkspaceGui::initTestCase()
{
    QStandardPaths::setTestModeEnabled(true);
    WorkspaceController::setDialogsEnabled(false);
    QVERIFY(QStandardPaths::writableLocation(QStandardPaths::AppLocalDataLocation)
                .contains(QStringLiteral(".qttest")));
}

void TestWorkspaceGui::init()
{
    QFile::remove(WorkspaceController::autosavePath());
    WorkspaceController::clearRecentFiles();
    widgets::FlightLibrary::instance().clear();
}

void TestWorkspaceGui::cleanup()
{
    widgets::FlightLibrary::instance().clear();
}

void TestWorkspaceGui::saveAndReopenRestoresEverySetting()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString file = dir.filePath(QStringLiteral("lab") + io::kWorkspaceSuffix);
    io::Workspace saved;
    const double goodMass = 0.512;
    const QString flight = realFlightPath();
    double windowStart = 0.0, windowEnd = 0.0;
    QString hidden; // the curve hidden by a legend click
    {
        auto window = newWindow();
        const io::Workspace defaults = window->workspace()->collect();

        // Model: a bad mass is refused inline and keeps the previous model; a good one is taken.
        widgets::ModelPanel* model = window->modelPanel();
        const double before = model->parameters().mass;
        typeInto(model->form()->editor(QStringLiteral("mass")), QStringLiteral("-0.3"));
        QVERIFY(!model->form()->error(QStringLiteral("mass")).isEmpty());
        ARDRONE_COMPARE_NEAR(model->parameters().mass, before, 0.0);
        typeInto(model->form()->editor(QStringLiteral("mass")), QStringLiteral("0.512"));
        QVERIFY(model->form()->error(QStringLiteral("mass")).isEmpty());
        ARDRONE_COMPARE_NEAR(model->parameters().mass, goodMass, 0.0);
        model->configurationSelector()->setCurrentIndex(
            model->configurationSelector()->currentIndex() == 0 ? 1 : 0);
        model->setYaw(0.25);
        model->setStateVector(QStringLiteral("x1"));

        // Height control: scheme 2, gains.
        widgets::HeightControlPanel* height = window->heightControlPanel();
        height->setScheme(QStringLiteral("scheme2"));
        height->kpSpinBox()->setValue(2.5);
        height->kdSpinBox()->setValue(1.25);
        height->setCompareSchemes(true);

        // Root locus: loop, gain, Pade order, a pole-zero overlay.
        widgets::RootLocusPanel* locus = window->rootLocusPanel();
        locus->setLoop(QStringLiteral("kit"));
        locus->setPadeOrder(5);
        locus->setKp(1.75);
        QVERIFY(locus->addPoleZeroEntry(QStringLiteral("kit:2.5:4")));

        // Experiments: plant, Table 1 ticks, custom rows.
        widgets::ExperimentsPanel* experiments = window->experimentsPanel();
        experiments->setPlant(QStringLiteral("scheme1"));
        experiments->setTable1Checked(1, false);
        experiments->setTable1Checked(3, false);
        experiments->addCustomExperiment(1.5, QStringLiteral("5:1,15:0.25"));
        experiments->addCustomExperiment(0.75, QStringLiteral("3:0.5"));
        // Curves hidden by a legend click are part of the figure: saved with it.
        experiments->runAll();
        const QStringList rowOne = experiments->plot()->legendEntries().filter(
            QRegularExpression(QStringLiteral("^Row 1, k_p 0.5 ")));
        QCOMPARE(rowOne.size(), 1);
        hidden = rowOne.front();
        experiments->plot()->setLegendEntryShown(hidden, false);

        // Identification: structure, cross-validation.
        widgets::IdentificationPanel* identification = window->identificationPanel();
        identification->setStructure(QStringLiteral("inner-loop:zero"));
        identification->setCrossValidation(true);

        // A real flight with a picked window (when the course's data are here).
        if (!flight.isEmpty()) {
            QVERIFY(experiments->loadFlights({flight}));
            const auto loaded = widgets::FlightLibrary::instance().find(flight);
            QVERIFY(loaded);
            windowStart = loaded->windowStart + 0.5;
            windowEnd = loaded->windowEnd - 0.5;
            identification->setWindowFlight(flight);
            QVERIFY(identification->pickWindow(windowStart, windowEnd));
        }
        window->tabs()->setCurrentIndex(2);

        saved = window->workspace()->collect();
        // Every panel's section moved away from its default.
        QVERIFY(saved.model != defaults.model);
        QVERIFY(saved.heightControl != defaults.heightControl);
        QVERIFY(saved.rootLocus != defaults.rootLocus);
        QVERIFY(saved.experiments != defaults.experiments);
        QVERIFY(saved.identification != defaults.identification);
        QVERIFY(saved.window != defaults.window);
        QCOMPARE(saved.rootLocus.padeOrder, 5);
        QCOMPARE(saved.experiments.customExperiments.size(), std::size_t(2));
        QCOMPARE(saved.plots.hiddenCurves.at("experimentsPlot"),
                 std::vector<std::string>{hidden.toStdString()});

        QVERIFY(window->workspace()->isModified());
        QString error;
        QVERIFY2(window->workspace()->saveToFile(file, &error), qPrintable(error));
        QVERIFY(!window->workspace()->isModified());
        QCOMPARE(WorkspaceController::recentFiles().value(0), QFileInfo(file).absoluteFilePath());
    }
    QVERIFY(io::loadWorkspace(file.toStdString()) == saved);

    widgets::FlightLibrary::instance().clear();
    auto fresh = newWindow();
    QVERIFY(withoutWindow(fresh->workspace()->collect()) != withoutWindow(saved));
    QString error;
    QVERIFY2(openAndWait(fresh->workspace(), file, &error), qPrintable(error));
    QVERIFY2(error.isEmpty(), qPrintable(error));
    const io::Workspace reopened = fresh->workspace()->collect();
    QVERIFY2(reopened == saved, qPrintable(difference(saved, reopened)));
    QVERIFY(!fresh->workspace()->isModified());
    QCOMPARE(fresh->workspace()->currentFile(), QFileInfo(file).absoluteFilePath());

    // Spot checks on the widgets themselves.
    ARDRONE_COMPARE_NEAR(fresh->modelPanel()->parameters().mass, goodMass, 0.0);
    QCOMPARE(fresh->modelPanel()->stateVector(), QStringLiteral("x1"));
    ARDRONE_COMPARE_NEAR(fresh->modelPanel()->yaw(), 0.25, 0.0);
    QCOMPARE(fresh->heightControlPanel()->scheme(), QStringLiteral("scheme2"));
    ARDRONE_COMPARE_NEAR(fresh->heightControlPanel()->kp(), 2.5, 1e-12);
    ARDRONE_COMPARE_NEAR(fresh->heightControlPanel()->mass(), goodMass, 0.0);
    ARDRONE_COMPARE_NEAR(fresh->rootLocusPanel()->kp(), 1.75, 1e-12);
    QCOMPARE(fresh->rootLocusPanel()->poleZeroEntries(), QStringList{QStringLiteral("kit:2.5:4")});
    QCOMPARE(fresh->experimentsPanel()->customTable()->rowCount(), 2);
    QCOMPARE(fresh->experimentsPanel()->customTable()->item(1, 1)->text(), QStringLiteral("3:0.5"));
    QCOMPARE(fresh->tabs()->currentIndex(), 2);
    QVERIFY(fresh->windowTitle().contains(QStringLiteral("lab.ardrone-lab.json")));
    QCOMPARE(fresh->experimentsPanel()->plot()->hiddenEntries(), QStringList{hidden});

    ARDRONE_REQUIRE_REAL_FLIGHTS(); // the flight part below
    const auto restored = widgets::FlightLibrary::instance().find(flight);
    QVERIFY(restored);
    QVERIFY(restored->windowPicked);
    ARDRONE_COMPARE_NEAR(restored->windowStart, windowStart, 0.0);
    ARDRONE_COMPARE_NEAR(restored->windowEnd, windowEnd, 0.0);
    // The flight sits in the Experiments plot again (named by its gain, k_p 1).
    bool plotted = false;
    fresh->experimentsPanel()->runAll();
    for (int i = 0; i < fresh->experimentsPanel()->plot()->seriesCount(); ++i)
        plotted = plotted || fresh->experimentsPanel()->plot()->series(i).name ==
                                 QStringLiteral("Flight k_p 1");
    QVERIFY(plotted);
}

void TestWorkspaceGui::missingFlightReportedAndTheRestRestored()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    io::Workspace w;
    w.rootLocus.padeOrder = 7;
    w.heightControl.kp = 3.5;
    w.flights = {{dir.filePath(QStringLiteral("gone_flight.mat")).toStdString(), true, 15.0, 20.0}};
    const QString file = dir.filePath(QStringLiteral("missing.ardrone-lab.json"));
    io::saveWorkspace(file.toStdString(), w);

    auto window = newWindow();
    QString messages;
    QVERIFY(openAndWait(window->workspace(), file, &messages));
    QVERIFY2(messages.contains(QStringLiteral("gone_flight.mat")), qPrintable(messages));
    QVERIFY(window->statusBar()->currentMessage().contains(QStringLiteral("gone_flight.mat")));
    const io::Workspace now = window->workspace()->collect();
    QCOMPARE(now.rootLocus.padeOrder, 7);
    ARDRONE_COMPARE_NEAR(now.heightControl.kp, 3.5, 1e-12);
    QVERIFY(now.flights.empty());

    // A file that is not a workspace: refused, the session untouched.
    const QString bad = dir.filePath(QStringLiteral("bad.json"));
    std::ofstream(bad.toStdString()) << "[1, 2, 3]";
    QString error;
    QVERIFY(!openAndWait(window->workspace(), bad, &error));
    QVERIFY2(error.startsWith(QStringLiteral("bad.json: not a workspace file")), qPrintable(error));
    QCOMPARE(window->workspace()->collect().rootLocus.padeOrder, 7);

    // A flight opened as a workspace: refused, with where to load it instead.
    const QString flight =
        writeSyntheticFlight(dir.path(), QStringLiteral("height_step_1_0_0_5.mat"));
    QVERIFY(!openAndWait(window->workspace(), flight, &error));
    QVERIFY2(error.startsWith(QStringLiteral("height_step_1_0_0_5.mat is a flight recording")),
             qPrintable(error));
    QVERIFY(window->statusBar()->currentMessage().contains(QStringLiteral("Experiments")));
    QCOMPARE(window->workspace()->collect().rootLocus.padeOrder, 7);
}

void TestWorkspaceGui::undoRedoOfAGainEdit()
{
    auto window = newWindow();
    WorkspaceController* controller = window->workspace();
    widgets::HeightControlPanel* height = window->heightControlPanel();
    const double original = height->kp();
    QVERIFY(!controller->undoStack()->canUndo());

    // A burst of edits (a slider drag) within the debounce: one undo step.
    height->kpSpinBox()->setValue(1.5);
    height->kpSpinBox()->setValue(1.75);
    height->kpSpinBox()->setValue(2.0);
    QTRY_COMPARE_WITH_TIMEOUT(controller->undoStack()->count(), 1,
                              10 * WorkspaceController::kEditDebounceMs);
    QTest::qWait(2 * WorkspaceController::kEditDebounceMs);
    QCOMPARE(controller->undoStack()->count(), 1);
    QCOMPARE(controller->undoStack()->undoText(), QStringLiteral("change of height-control k_p"));
    QCOMPARE(controller->undoAction()->text().remove('&'),
             QStringLiteral("Undo change of height-control k_p"));
    ARDRONE_COMPARE_NEAR(height->kp(), 2.0, 1e-12);

    // A second edit, in another panel, undone at once (before its debounce ran out).
    window->experimentsPanel()->setTable1Checked(0, false);
    QCOMPARE(controller->collect().experiments.table1Rows.at(0), false);
    const double kd = height->kd();
    controller->undoAction()->trigger();
    QCOMPARE(controller->collect().experiments.table1Rows.at(0), true);
    ARDRONE_COMPARE_NEAR(height->kp(), 2.0, 1e-12);
    QCOMPARE(controller->undoStack()->undoText(), QStringLiteral("change of height-control k_p"));

    controller->undoAction()->trigger();
    ARDRONE_COMPARE_NEAR(height->kp(), original, 1e-12);
    ARDRONE_COMPARE_NEAR(height->kd(), kd, 1e-12);
    ARDRONE_COMPARE_NEAR(height->kpSpinBox()->value(), original, 1e-9);
    QVERIFY(!controller->undoStack()->canUndo());
    // Applying the snapshot recorded nothing.
    QTest::qWait(2 * WorkspaceController::kEditDebounceMs);
    QCOMPARE(controller->undoStack()->index(), 0);

    controller->redoAction()->trigger();
    ARDRONE_COMPARE_NEAR(height->kp(), 2.0, 1e-12);
    controller->redoAction()->trigger();
    QCOMPARE(controller->collect().experiments.table1Rows.at(0), false);
    QVERIFY(!controller->undoStack()->canRedo());
}

void TestWorkspaceGui::undoOfAModelEdit()
{
    // Issue 14: "undo covers Model edits too": a mass typed into the Model panel is one step.
    auto window = newWindow();
    WorkspaceController* controller = window->workspace();
    const double original = window->modelPanel()->parameters().mass;
    auto* form = window->modelPanel()->findChild<widgets::ParameterForm*>();
    QVERIFY(form && form->editor(QStringLiteral("mass")));
    QLineEdit* mass = form->editor(QStringLiteral("mass"));
    mass->selectAll();
    QTest::keyClicks(mass, QStringLiteral("0.55"));
    QTest::keyClick(mass, Qt::Key_Return);
    ARDRONE_COMPARE_NEAR(window->modelPanel()->parameters().mass, 0.55, 1e-12);
    controller->flushPendingEdit();
    QCOMPARE(controller->undoStack()->undoText(), QStringLiteral("change of mass m"));
    controller->undoAction()->trigger();
    ARDRONE_COMPARE_NEAR(window->modelPanel()->parameters().mass, original, 1e-12);
    ARDRONE_COMPARE_NEAR(window->heightControlPanel()->mass(), original, 1e-12);
    controller->redoAction()->trigger();
    ARDRONE_COMPARE_NEAR(window->modelPanel()->parameters().mass, 0.55, 1e-12);
}

void TestWorkspaceGui::modifiedFlagAndTitle()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    auto window = newWindow();
    WorkspaceController* controller = window->workspace();
    QVERIFY(!controller->isModified());
    QVERIFY(!window->isWindowModified());
    QVERIFY(window->windowTitle().startsWith(QStringLiteral("Untitled")));

    window->heightControlPanel()->kpSpinBox()->setValue(1.9);
    QVERIFY(controller->isModified());
    QVERIFY(window->isWindowModified());

    const QString file = dir.filePath(QStringLiteral("mod.ardrone-lab.json"));
    QVERIFY(controller->saveToFile(file));
    QVERIFY(!window->isWindowModified());
    QVERIFY(window->windowTitle().startsWith(QStringLiteral("mod.ardrone-lab.json")));

    // Undo past the saved state: modified; redo back to it: clean.
    controller->undoAction()->trigger();
    QVERIFY(window->isWindowModified());
    controller->redoAction()->trigger();
    QVERIFY(!window->isWindowModified());

    // Only the window layout changed: not a modification.
    window->tabs()->setCurrentIndex(3);
    QVERIFY(!controller->isModified());

    // New: defaults, untitled, clean.
    window->heightControlPanel()->kpSpinBox()->setValue(2.2);
    QVERIFY(controller->newWorkspace()); // answer: Discard
    QVERIFY(!controller->isModified());
    QVERIFY(controller->currentFile().isEmpty());
    ARDRONE_COMPARE_NEAR(window->heightControlPanel()->kp(), io::HeightControlWorkspace{}.kp,
                         1e-12);
}

void TestWorkspaceGui::unsavedChangesCancelKeepsTheSession()
{
    auto window = newWindow();
    WorkspaceController* controller = window->workspace();
    window->show();
    window->heightControlPanel()->kpSpinBox()->setValue(2.4);
    controller->setUnsavedChangesAnswer(QMessageBox::Cancel);
    QVERIFY(!controller->newWorkspace());
    ARDRONE_COMPARE_NEAR(window->heightControlPanel()->kp(), 2.4, 1e-12);
    QVERIFY(!window->close()); // the close is refused
    QVERIFY(window->isVisible());
    controller->setUnsavedChangesAnswer(QMessageBox::Discard);
    QVERIFY(window->close());
}

void TestWorkspaceGui::autosaveWrittenAndRestorable()
{
    const QString autosave = WorkspaceController::autosavePath();
    io::Workspace edited;
    {
        auto window = newWindow();
        WorkspaceController* controller = window->workspace();
        QVERIFY(!controller->autosaveAvailable());
        // Not modified: nothing written.
        QVERIFY(controller->autosaveNow());
        QVERIFY(!QFileInfo::exists(autosave));
        window->heightControlPanel()->kpSpinBox()->setValue(2.6);
        window->rootLocusPanel()->setPadeOrder(4);
        QVERIFY(controller->autosaveNow());
        QVERIFY(QFileInfo::exists(autosave));
        edited = withoutWindow(controller->collect());
        QVERIFY(withoutWindow(io::loadWorkspace(autosave.toStdString())) == edited);
        // The window goes away without a clean exit (as in a crash): the autosave stays.
    }
    QVERIFY(QFileInfo::exists(autosave));
    {
        auto window = newWindow();
        WorkspaceController* controller = window->workspace();
        QVERIFY(controller->autosaveAvailable());
        QVERIFY(withoutWindow(controller->collect()) != edited);
        QString error;
        QVERIFY2(restoreAndWait(controller, &error), qPrintable(error));
        QVERIFY2(withoutWindow(controller->collect()) == edited,
                 qPrintable(difference(edited, withoutWindow(controller->collect()))));
        QVERIFY(controller->isModified()); // restored, never saved
        QVERIFY(!controller->autosaveAvailable());
        // A clean exit (Discard) removes it.
        window->show();
        QVERIFY(window->close());
        QVERIFY(!QFileInfo::exists(autosave));
    }
    auto window = newWindow();
    QVERIFY(!window->workspace()->autosaveAvailable());
}

void TestWorkspaceGui::undoOfFlightLoadAndWindowPick()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString flight =
        writeSyntheticFlight(dir.path(), QStringLiteral("height_step_1_0_0_5.mat"));
    auto window = newWindow();
    WorkspaceController* controller = window->workspace();
    widgets::FlightLibrary& library = widgets::FlightLibrary::instance();

    QVERIFY(window->experimentsPanel()->loadFlights({flight}));
    controller->flushPendingEdit();
    QCOMPARE(controller->undoStack()->undoText(), QStringLiteral("change of flights"));
    const auto loaded = library.find(flight);
    QVERIFY(loaded);
    QVERIFY(!loaded->windowPicked);
    const double detectedStart = loaded->windowStart;
    const double detectedEnd = loaded->windowEnd;

    window->identificationPanel()->setWindowFlight(flight);
    QVERIFY(window->identificationPanel()->pickWindow(detectedStart + 1.0, detectedEnd - 1.0));
    controller->flushPendingEdit();
    QCOMPARE(controller->undoStack()->undoText(),
             QStringLiteral("change of identification window"));

    // Undo the pick: the detected window again; undo the load: no flight.
    controller->undoAction()->trigger();
    QVERIFY(library.find(flight));
    QVERIFY(!library.find(flight)->windowPicked);
    ARDRONE_COMPARE_NEAR(library.find(flight)->windowStart, detectedStart, 0.0);
    controller->undoAction()->trigger();
    QVERIFY(library.flights().empty());
    // Redo both.
    controller->redoAction()->trigger();
    controller->redoAction()->trigger();
    QVERIFY(library.find(flight));
    QVERIFY(library.find(flight)->windowPicked);
    ARDRONE_COMPARE_NEAR(library.find(flight)->windowStart, detectedStart + 1.0, 0.0);
    ARDRONE_COMPARE_NEAR(library.find(flight)->windowEnd, detectedEnd - 1.0, 0.0);

    // Saved beside the flight: the path is stored relative and found again from a copy of the
    // folder elsewhere.
    const QString file = dir.filePath(QStringLiteral("w.ardrone-lab.json"));
    QVERIFY(controller->saveToFile(file));
    QTemporaryDir moved;
    QVERIFY(moved.isValid());
    QVERIFY(QFile::copy(file, moved.filePath(QStringLiteral("w.ardrone-lab.json"))));
    QVERIFY(QFile::copy(flight, moved.filePath(QStringLiteral("height_step_1_0_0_5.mat"))));
    QVERIFY(controller->newWorkspace());
    QVERIFY(library.flights().empty());
    QString messages;
    QVERIFY(
        openAndWait(controller, moved.filePath(QStringLiteral("w.ardrone-lab.json")), &messages));
    QVERIFY2(messages.isEmpty(), qPrintable(messages));
    const auto reopened = library.find(
        QDir(moved.path()).absoluteFilePath(QStringLiteral("height_step_1_0_0_5.mat")));
    QVERIFY(reopened);
    QVERIFY(reopened->windowPicked);
    ARDRONE_COMPARE_NEAR(reopened->windowStart, detectedStart + 1.0, 0.0);
}

void TestWorkspaceGui::recentWorkspacesMenu()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    auto window = newWindow();
    WorkspaceController* controller = window->workspace();
    QStringList files;
    for (int i = 0; i < WorkspaceController::kMaxRecentWorkspaces + 2; ++i) {
        files.prepend(dir.filePath(QStringLiteral("w%1.ardrone-lab.json").arg(i)));
        window->rootLocusPanel()->setPadeOrder(1 + i % 9);
        QVERIFY(controller->saveToFile(files.front()));
    }
    QCOMPARE(WorkspaceController::recentFiles(),
             files.mid(0, WorkspaceController::kMaxRecentWorkspaces));

    QMenu menu;
    controller->populateRecentMenu(&menu);
    QList<QAction*> actions = menu.actions();
    // 8 files, a separator, "Clear list".
    QCOMPARE(actions.size(), WorkspaceController::kMaxRecentWorkspaces + 2);
    QCOMPARE(actions[2]->statusTip(), files[2]);
    QSignalSpy finished(controller, &WorkspaceController::loadFinished);
    actions[2]->trigger(); // opens w7 (Pade order 8), read in the background
    QVERIFY(finished.wait(kLoadTimeoutMs));
    QCOMPARE(controller->currentFile(), files[2]);
    QCOMPARE(controller->collect().rootLocus.padeOrder, 8);
    QCOMPARE(WorkspaceController::recentFiles().front(), files[2]);

    controller->populateRecentMenu(&menu);
    menu.actions().back()->trigger(); // Clear list
    QVERIFY(WorkspaceController::recentFiles().isEmpty());
}

void TestWorkspaceGui::modelMassReachesEveryPanel()
{
    auto window = newWindow();
    io::ModelWorkspace model = window->modelPanel()->workspaceState();
    model.parameters.mass = 0.55;
    window->modelPanel()->restoreWorkspaceState(model);
    ARDRONE_COMPARE_NEAR(window->heightControlPanel()->mass(), 0.55, 1e-12);
    ARDRONE_COMPARE_NEAR(window->experimentsPanel()->mass(), 0.55, 1e-12);
    // The Experiments box can still try another m; it is saved with the workspace.
    io::ExperimentsWorkspace experiments = window->experimentsPanel()->workspaceState();
    ARDRONE_COMPARE_NEAR(experiments.mass, 0.55, 1e-12);
}

void TestWorkspaceGui::menuActionsHaveShortcutsAndTips()
{
    auto window = newWindow();
    WorkspaceController* c = window->workspace();
    QCOMPARE(c->openAction()->shortcut(), QKeySequence(Qt::CTRL | Qt::Key_O));
    QCOMPARE(c->saveAction()->shortcut(), QKeySequence(Qt::CTRL | Qt::Key_S));
    QCOMPARE(c->saveAsAction()->shortcut(), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S));
    QCOMPARE(c->undoAction()->shortcut(), QKeySequence(Qt::CTRL | Qt::Key_Z));
    QCOMPARE(c->redoAction()->shortcut(), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z));
    for (QAction* a : {c->newAction(), c->openAction(), c->saveAction(), c->saveAsAction(),
                       c->undoAction(), c->redoAction()}) {
        QVERIFY2(!a->statusTip().isEmpty(), qPrintable(a->text()));
        QVERIFY2(!a->shortcut().isEmpty(), qPrintable(a->text()));
    }
    // The Height control tab is the real panel now.
    QCOMPARE(window->tabs()->widget(1), static_cast<QWidget*>(window->heightControlPanel()));

    // Export figure proposes the panel's main figure first: the root locus, not a side plot.
    window->tabs()->setCurrentWidget(window->rootLocusPanel());
    window->show();
    QVERIFY(QTest::qWaitForWindowExposed(window.get()));
    const QList<widgets::PlotWidget*> plots = window->currentPlots();
    QCOMPARE(plots.size(), 3);
    QCOMPARE(plots.front()->title(), QStringLiteral("Root locus in k_p"));
}

void TestWorkspaceGui::everyControlSaysWhatItDoes()
{
    // Every input of every panel has a tooltip (buttons and boxes: what they do; numbers: and
    // their unit). Line edits inside spin and combo boxes belong to their box; tool buttons show
    // their action's tip.
    auto window = newWindow();
    QStringList silent;
    int checked = 0;
    for (QWidget* w : window->findChildren<QWidget*>()) {
        const bool input =
            qobject_cast<QAbstractSpinBox*>(w) || qobject_cast<QComboBox*>(w) ||
            qobject_cast<QSlider*>(w) ||
            (qobject_cast<QAbstractButton*>(w) && !qobject_cast<QToolButton*>(w)) ||
            (qobject_cast<QLineEdit*>(w) && !qobject_cast<QAbstractSpinBox*>(w->parentWidget()) &&
             !qobject_cast<QComboBox*>(w->parentWidget()));
        // Qt's own parts: the tab bar's scroll buttons, a table's select-all corner.
        if (!input || w->inherits("QTabBar") || w->parentWidget()->inherits("QTabBar") ||
            w->inherits("QTableCornerButton"))
            continue;
        ++checked;
        if (w->toolTip().trimmed().isEmpty())
            silent << QStringLiteral("%1 '%2' (%3)")
                          .arg(QString::fromLatin1(w->metaObject()->className()),
                               qobject_cast<QAbstractButton*>(w)
                                   ? qobject_cast<QAbstractButton*>(w)->text()
                                   : w->objectName(),
                               w->parentWidget() ? QString::fromLatin1(
                                                       w->parentWidget()->metaObject()->className())
                                                 : QString());
    }
    QVERIFY2(silent.isEmpty(), qPrintable(silent.join(QStringLiteral("; "))));
    qInfo("%d controls, each with a tooltip", checked);
    QVERIFY2(checked >= 60, "the walk must reach the panels' controls (80 in 2026-12)");
}

QTEST_MAIN(TestWorkspaceGui)
#include "test_workspace_gui.moc"
