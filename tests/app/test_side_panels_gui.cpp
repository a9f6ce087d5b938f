// The main window's side panels, driven offscreen: the mouse wheel over any combo box, spin box
// or slider of a side panel without focus leaves its value and scrolls the panel instead; a
// failed flight load shows its message in the visible part of the panel and in the status bar
// and leaves the modified flag alone; k_p 0.5 has one colour in every panel whatever rows are
// ticked. Screenshots of the failed load go to $TMPDIR.
// core/io before any Qt header: keep Qt's keyword macros away from the flight record.
#include "core/flightdata/flight_file.h"

#include "app/gui/main_window.h"
#include "app/gui/workspace_controller.h"
#include "testutils.h"
#include "widgets/common/gain_colors.h"
#include "widgets/common/inline_message.h"
#include "widgets/common/wheel_guard.h"
#include "widgets/panels/experiments/experiments_panel.h"
#include "widgets/panels/identification/identification_panel.h"
#include "widgets/panels/root_locus/root_locus_panel.h"
#include "widgets/panels/shared/flight_files.h"
#include "widgets/plot/plot_widget.h"
#include "widgets/plot/root_locus_plot.h"

#include <QAbstractSlider>
#include <QAbstractSpinBox>
#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QFile>
#include <QListWidget>
#include <QProgressBar>
#include <QScrollArea>
#include <QScrollBar>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTabWidget>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QWheelEvent>
#include <QtTest>

#include <cmath>
#include <memory>

using namespace ardrone;
using app::MainWindow;
using app::WorkspaceController;
using widgets::FlightLibrary;

namespace {

constexpr int kLoadTimeoutMs = 30000; ///< longest wait for a background load (a signal)
constexpr int kRunTimeoutMs = 120000; ///< longest wait for an identification run (a signal)
/// A residual plot's axes at 1280x720: room for its band and a few tick labels [px].
constexpr int kResidualAxesMinimumPx = 80;
const QString kHalfGainFlight = QStringLiteral("height_step_0_5_1_0.mat");
/// Its entry in the Experiments legend (short: the only flight of its gain).
const QString kHalfGainFlightEntry = QStringLiteral("Flight k_p 0.5");

/// What the wheel could change in a control: its shown value.
QString valueOf(const QWidget* control)
{
    if (const auto* combo = qobject_cast<const QComboBox*>(control))
        return QString::number(combo->currentIndex()) + QLatin1Char('|') + combo->currentText();
    if (const auto* spin = qobject_cast<const QAbstractSpinBox*>(control))
        return spin->text();
    if (const auto* slider = qobject_cast<const QAbstractSlider*>(control))
        return QString::number(slider->value());
    return {};
}

/// One wheel notch (up or down) on `target` at its centre, as a mouse sends it.
void sendWheel(QWidget* target, int notches)
{
    const QPointF local = QRectF(target->rect()).center();
    QWheelEvent wheel(local, target->mapToGlobal(local), QPoint(), QPoint(0, 120 * notches),
                      Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(target, &wheel);
}

QScrollArea* enclosingScrollArea(QWidget* widget)
{
    for (QWidget* w = widget->parentWidget(); w; w = w->parentWidget())
        if (auto* area = qobject_cast<QScrollArea*>(w))
            return area;
    return nullptr;
}

/// True when `widget` lies inside its scroll area's viewport (what the user sees).
bool insideViewport(QWidget* widget)
{
    QScrollArea* area = enclosingScrollArea(widget);
    if (!area)
        return widget->isVisible();
    const QRect shown(widget->mapTo(area->viewport(), QPoint(0, 0)), widget->size());
    return widget->isVisible() && area->viewport()->rect().contains(shown);
}

/// A PNG picture renamed to `name` (.mat): what a student's Downloads folder may hold.
QString writePngAsMat(const QTemporaryDir& dir, const QString& name)
{
    QImage picture(32, 32, QImage::Format_RGB32);
    picture.fill(Qt::darkCyan);
    const QString path = dir.filePath(name);
    return picture.save(path, "PNG") ? path : QString();
}

QColor seriesColorNamed(const widgets::PlotWidget* plot, const QString& part)
{
    for (int i = 0; i < plot->seriesCount(); ++i)
        if (plot->series(i).name.contains(part))
            return plot->series(i).color;
    return {};
}

/// The course's four flights, as files.
QStringList courseFlightPaths()
{
    QStringList paths;
    for (const char* file : testutils::kRealFlightFiles)
        paths << QString::fromStdString(testutils::realFlightPath(file));
    return paths;
}

} // namespace

class TestSidePanelsGui : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void init();
    void cleanup();
    void wheelWithoutFocusChangesNoControl();
    void wheelWithFocusStillWorks();
    void failedLoadShowsItsMessageInView_data();
    void failedLoadShowsItsMessageInView();
    void halfGainHasOneColourEverywhere();
    void poleZeroListTakesTheGainColours();
    void courseFlightsHaveAHome();
    void identificationWindowPicksByDragOnly();
    void searchProgressInViewOnASmallScreen();
    void outOfDateResultsKeepEveryRowAndColumnInView();
    void sevenParametersAllInViewAtSmallSize();

private:
    /// A window of `size` on the Identification panel with the course's four flights loaded;
    /// null when they did not load.
    std::unique_ptr<MainWindow> identificationWithCourseFlights(QSize size)
    {
        auto window = newWindow(size);
        if (!window->experimentsPanel()->loadFlights(courseFlightPaths()))
            return nullptr;
        window->tabs()->setCurrentWidget(window->identificationPanel());
        if (!QTest::qWaitForWindowExposed(window.get()))
            return nullptr;
        return window;
    }
    std::unique_ptr<MainWindow> newWindow(QSize size)
    {
        auto window = std::make_unique<MainWindow>();
        window->workspace()->setUnsavedChangesAnswer(QMessageBox::Discard);
        window->resize(size);
        window->show();
        return window;
    }
};

void TestSidePanelsGui::initTestCase()
{
    QStandardPaths::setTestModeEnabled(true);
    WorkspaceController::setDialogsEnabled(false);
}

void TestSidePanelsGui::init()
{
    QFile::remove(WorkspaceController::autosavePath());
    FlightLibrary::instance().clear();
}

void TestSidePanelsGui::cleanup()
{
    FlightLibrary::instance().clear();
}

void TestSidePanelsGui::wheelWithoutFocusChangesNoControl()
{
    // 1024x640: every side panel is taller than the window, so it has something to scroll.
    const auto window = newWindow(QSize(1024, 640));
    QTabWidget* tabs = window->tabs();
    int checked = 0;
    int scrolled = 0;
    for (int tab = 0; tab < tabs->count(); ++tab) {
        tabs->setCurrentIndex(tab);
        QCoreApplication::processEvents();
        for (QWidget* control : tabs->widget(tab)->findChildren<QWidget*>()) {
            if (!widgets::isWheelGuarded(control) || !enclosingScrollArea(control))
                continue;
            const QString where = tabs->tabText(tab) + QStringLiteral(": ") +
                                  control->metaObject()->className() + QLatin1Char(' ') +
                                  control->objectName() + QLatin1Char(' ') + control->toolTip();
            control->clearFocus();
            QVERIFY2(!control->hasFocus(), qPrintable(where));
            QScrollBar* bar = enclosingScrollArea(control)->verticalScrollBar();
            const QString before = valueOf(control);
            const int position = bar->value();
            sendWheel(control, -1);
            const bool moved = bar->value() != position;
            sendWheel(control, +1);
            sendWheel(control, +1);
            QCOMPARE(valueOf(control) + QStringLiteral("  (") + where + QLatin1Char(')'),
                     before + QStringLiteral("  (") + where + QLatin1Char(')'));
            // A real wheel would also focus a Qt::WheelFocus control, and then change it.
            QVERIFY2(control->focusPolicy() != Qt::WheelFocus, qPrintable(where));
            scrolled += moved ? 1 : 0;
            ++checked;
        }
    }
    qInfo("wheel without focus: %d side-panel controls checked, %d scrolled their panel", checked,
          scrolled);
    // Model, Height control, Root locus, Experiments, Identification and Live drone have
    // several each; the wheel went to the panel (it scrolled) rather than nowhere.
    QVERIFY2(checked >= 20, qPrintable(QString::number(checked)));
    QVERIFY2(scrolled > 0, qPrintable(QString::number(scrolled)));
}

void TestSidePanelsGui::wheelWithFocusStillWorks()
{
    const auto window = newWindow(QSize(1400, 900));
    window->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(window.get()));
    window->tabs()->setCurrentWidget(window->experimentsPanel());
    auto* plant = window->experimentsPanel()->findChild<QComboBox*>();
    QVERIFY(plant);
    plant->setFocus(Qt::TabFocusReason);
    QVERIFY(plant->hasFocus());
    const int index = plant->currentIndex();
    sendWheel(plant, -1);
    QCOMPARE(plant->currentIndex(), index + 1);
}

void TestSidePanelsGui::failedLoadShowsItsMessageInView_data()
{
    QTest::addColumn<QString>("panel");
    QTest::addColumn<QSize>("size");
    for (const QString& panel : {QStringLiteral("Experiments"), QStringLiteral("Identification")}) {
        QTest::newRow(qPrintable(panel + QStringLiteral(" 1400x900"))) << panel << QSize(1400, 900);
        QTest::newRow(qPrintable(panel + QStringLiteral(" 1024x640"))) << panel << QSize(1024, 640);
    }
}

void TestSidePanelsGui::failedLoadShowsItsMessageInView()
{
    QFETCH(QString, panel);
    QFETCH(QSize, size);
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString name = QStringLiteral("height_step_0_5_1_0.mat");
    const QString path = writePngAsMat(dir, name);
    QVERIFY(!path.isEmpty());

    const auto window = newWindow(size);
    QWidget* shown = panel == QLatin1String("Experiments")
                         ? static_cast<QWidget*>(window->experimentsPanel())
                         : static_cast<QWidget*>(window->identificationPanel());
    window->tabs()->setCurrentWidget(shown);
    QCoreApplication::processEvents();
    QVERIFY(!window->isWindowModified());
    // The user had scrolled the side panel to its end before pressing Open... again.
    auto* status = shown->findChild<widgets::MessageLabel*>(QStringLiteral("flightStatus"));
    QVERIFY(status);
    QScrollBar* bar = enclosingScrollArea(status)->verticalScrollBar();
    bar->setValue(bar->maximum());

    QSignalSpy finished(&FlightLibrary::instance(), &FlightLibrary::loadFinished);
    if (auto* experiments = qobject_cast<widgets::ExperimentsPanel*>(shown))
        experiments->loadFlightsInBackground({path});
    else
        window->identificationPanel()->loadFlightsInBackground({path});
    QVERIFY(finished.wait(kLoadTimeoutMs));
    QCoreApplication::sendPostedEvents();
    QCoreApplication::processEvents();

    QVERIFY2(status->plainText().contains(name), qPrintable(status->plainText()));
    QVERIFY2(insideViewport(status), qPrintable(status->plainText()));
    const QString barMessage = window->statusBar()->currentMessage();
    QVERIFY2(barMessage.contains(name), qPrintable(barMessage));
    QVERIFY(!window->isWindowModified());
    QVERIFY(!window->workspace()->isModified());
    QVERIFY(FlightLibrary::instance().flights().empty());
    const QString shot = QDir::temp().filePath(
        QStringLiteral("failed-load-%1-%2x%3.png").arg(panel).arg(size.width()).arg(size.height()));
    QVERIFY(window->grab().save(shot));
    qInfo("screenshot %s", qPrintable(shot));
}

void TestSidePanelsGui::halfGainHasOneColourEverywhere()
{
    ARDRONE_REQUIRE_REAL_FLIGHTS();
    const auto window = newWindow(QSize(1400, 900));
    widgets::ExperimentsPanel* experiments = window->experimentsPanel();
    widgets::IdentificationPanel* identification = window->identificationPanel();
    QStringList paths;
    for (const char* file : testutils::kRealFlightFiles)
        paths << QString::fromStdString(testutils::realFlightPath(file));
    QVERIFY(experiments->loadFlights(paths));
    const QString halfPath = QFileInfo(paths.front()).absoluteFilePath();
    QVERIFY(halfPath.endsWith(kHalfGainFlight));

    experiments->runAll();
    const QColor half = widgets::gainColor(experiments->plot()->theme(), 0.5);
    const QColor halfFlight = half.darker(widgets::kFlightShadePercent);
    QCOMPARE(seriesColorNamed(experiments->plot(), QStringLiteral("k_p 0.5 (")), half);
    QCOMPARE(seriesColorNamed(experiments->plot(), kHalfGainFlightEntry), halfFlight);
    // Unticking the other rows, then k_p 0.5's own row, re-colours nothing.
    for (int row = 1; row < 4; ++row)
        experiments->setTable1Checked(row, false);
    experiments->runAll();
    QCOMPARE(seriesColorNamed(experiments->plot(), QStringLiteral("k_p 0.5 (")), half);
    QCOMPARE(seriesColorNamed(experiments->plot(), kHalfGainFlightEntry), halfFlight);
    experiments->setTable1Checked(0, false);
    experiments->setTable1Checked(2, true);
    experiments->runAll();
    QCOMPARE(seriesColorNamed(experiments->plot(), kHalfGainFlightEntry), halfFlight);
    QVERIFY(seriesColorNamed(experiments->plot(), QStringLiteral("k_p 2.4 (")) != half);

    // Identification: the window plot, the pole-zero map and the residuals of k_p 0.5.
    identification->setWindowFlight(halfPath);
    QCOMPARE(seriesColorNamed(identification->windowPlot(), kHalfGainFlight), halfFlight);
    for (const QString& path : paths.mid(2))
        identification->setFlightChecked(QFileInfo(path).absoluteFilePath(), false);
    identification->setStructure(QStringLiteral("tf:2,0"));
    QSignalSpy done(identification, &widgets::IdentificationPanel::runFinished);
    identification->run();
    QVERIFY(done.wait(kRunTimeoutMs));
    QVERIFY2(identification->parameterTable()->rowCount() > 0,
             qPrintable(identification->statusText()));
    QCOMPARE(seriesColorNamed(identification->poleZeroPlot(), QStringLiteral("k_p 0.5 identified")),
             half);
    QVERIFY(seriesColorNamed(identification->poleZeroPlot(), QStringLiteral("k_p 1 identified")) !=
            half);
    QCOMPARE(seriesColorNamed(identification->autocorrelationPlot(), QStringLiteral("auto")), half);
    QCOMPARE(seriesColorNamed(identification->windowPlot(), QStringLiteral("Model")), half);
}

void TestSidePanelsGui::poleZeroListTakesTheGainColours()
{
    const auto window = newWindow(QSize(1400, 900));
    widgets::RootLocusPanel* locus = window->rootLocusPanel();
    // Added out of order: each keeps its gain's colour (0.5 blue, 1 orange, 2.4 green, 3.2 purple).
    for (const char* entry : {"kit:2.4", "kit:0.5", "kit:3.2", "kit:1"})
        QVERIFY(locus->addPoleZeroEntry(QString::fromLatin1(entry)));
    auto* list = locus->findChild<QListWidget*>(QStringLiteral("poleZeroList"));
    QVERIFY(list);
    const widgets::PlotTheme theme = widgets::PlotTheme::fromPalette(list->palette());
    const double gains[] = {2.4, 0.5, 3.2, 1.0};
    for (int row = 0; row < list->count(); ++row) {
        const QImage swatch = list->item(row)->icon().pixmap(12, 12).toImage();
        const QColor expected = theme.adapt(widgets::gainColor(theme, gains[row]));
        QCOMPARE(swatch.pixelColor(6, 6).name(), expected.name());
    }
}

void TestSidePanelsGui::courseFlightsHaveAHome()
{
    ARDRONE_REQUIRE_REAL_FLIGHTS();
    namespace ff = widgets::flightfiles;
    const QString folder = QString::fromStdString(testutils::realFlightDirectory());
    // Unset: the first load from a folder that holds the four fills it in.
    ff::setCourseFolderSetting(QString());
    const auto window = newWindow(QSize(1400, 900));
    QStringList paths;
    for (const char* file : testutils::kRealFlightFiles)
        paths << QString::fromStdString(testutils::realFlightPath(file));
    QVERIFY(window->experimentsPanel()->loadFlights(paths.mid(0, 1)));
    QCOMPARE(QDir(ff::courseFolderSetting()).canonicalPath(), QDir(folder).canonicalPath());
    FlightLibrary::instance().clear();
    // Set: the link of Start here (and File > Load the course's four flights) loads from it.
    QSignalSpy finished(&FlightLibrary::instance(), &FlightLibrary::loadFinished);
    window->loadCourseFlights();
    QVERIFY(finished.wait(kLoadTimeoutMs));
    QCOMPARE(int(FlightLibrary::instance().flights().size()), 4);
    QCOMPARE(window->tabs()->tabText(window->tabs()->currentIndex()),
             QStringLiteral("Experiments"));
    // An error in the status bar goes when the user moves on to another panel.
    window->statusBar()->showMessage(QStringLiteral("Not loaded: x.mat"));
    window->tabs()->setCurrentIndex(0);
    QVERIFY(window->statusBar()->currentMessage().isEmpty());
    FlightLibrary::instance().clear();
}

// The Identification window's fields show its bounds to the millisecond, as its texts do (not
// a sample time's 37.434999999999995); a click on the flight keeps the window, a drag picks one.
void TestSidePanelsGui::identificationWindowPicksByDragOnly()
{
    ARDRONE_REQUIRE_REAL_FLIGHTS();
    const auto window = newWindow(QSize(1400, 900));
    widgets::IdentificationPanel* identification = window->identificationPanel();
    const QString path =
        QFileInfo(QString::fromStdString(testutils::realFlightPath(testutils::kRealFlightFiles[0])))
            .absoluteFilePath();
    QVERIFY(window->experimentsPanel()->loadFlights({path}));
    window->tabs()->setCurrentWidget(identification);
    identification->setWindowFlight(path);
    QApplication::processEvents();
    const auto before = FlightLibrary::instance().find(path);
    QVERIFY(before);
    const double start = before->windowStart, end = before->windowEnd;
    auto* endField = identification->findChild<QAbstractSpinBox*>(QStringLiteral("windowEnd"));
    QVERIFY(endField);
    // The detected end, 0.2 s before the landing at 37.635 s (compare --json: 37.435).
    QCOMPARE(endField->text(), QStringLiteral("37.435 s"));

    QCustomPlot* plot = identification->windowPlot()->customPlot();
    const QRect area = plot->axisRect()->rect();
    QTest::mouseClick(plot, Qt::LeftButton, {}, area.center());
    QApplication::processEvents();
    const auto clicked = FlightLibrary::instance().find(path);
    ARDRONE_COMPARE_NEAR(clicked->windowStart, start, 0.0); // exact: nothing was recomputed
    ARDRONE_COMPARE_NEAR(clicked->windowEnd, end, 0.0);
    QCOMPARE(endField->text(), QStringLiteral("37.435 s"));

    const QPoint from(area.left() + area.width() * 3 / 10, area.center().y());
    const QPoint to(area.left() + area.width() * 6 / 10, area.center().y());
    // The times under the press and the release, to the millisecond.
    const auto ms = [](double t) { return std::round(t * 1000.0) / 1000.0; };
    const widgets::PlotWidget* windowPlot = identification->windowPlot();
    const double pressed = ms(windowPlot->pixelToCoord(from).x());
    const double released = ms(windowPlot->pixelToCoord(to).x());
    QTest::mousePress(plot, Qt::LeftButton, {}, from);
    QTest::mouseMove(plot, to);
    QTest::mouseRelease(plot, Qt::LeftButton, {}, to);
    QApplication::processEvents();
    const auto dragged = FlightLibrary::instance().find(path);
    ARDRONE_COMPARE_NEAR(dragged->windowStart, pressed, 1e-9);
    ARDRONE_COMPARE_NEAR(dragged->windowEnd, released, 1e-9);
    QVERIFY(std::abs(dragged->windowStart - start) > 1.0);
    QCOMPARE(endField->text(), QString::number(dragged->windowEnd, 'f', 3) + " s");
}

// At 1024x640 the Identification column scrolls: a structure search started from its button
// brings its progress bar and status into view (it looked like a hang).
void TestSidePanelsGui::searchProgressInViewOnASmallScreen()
{
    ARDRONE_REQUIRE_REAL_FLIGHTS();
    const auto window = identificationWithCourseFlights(QSize(1024, 640));
    QVERIFY(window);
    widgets::IdentificationPanel* identification = window->identificationPanel();
    auto* progress = identification->findChild<QProgressBar*>();
    QVERIFY(progress);
    QScrollArea* column = nullptr;
    for (QWidget* w = progress->parentWidget(); w && !column; w = w->parentWidget())
        column = qobject_cast<QScrollArea*>(w);
    QVERIFY(column);
    column->verticalScrollBar()->setValue(0);
    QApplication::processEvents();
    const auto fullyInView = [&] {
        const int top = progress->mapTo(column->viewport(), QPoint(0, 0)).y();
        return top >= 0 && top + progress->height() <= column->viewport()->height();
    };
    QVERIFY2(!fullyInView(), "at the top of the column the progress bar is already in view");

    QSignalSpy finished(identification, &widgets::IdentificationPanel::runFinished);
    identification->run(true);
    QApplication::processEvents();
    const bool inView = fullyInView();
    identification->cancel(); // no proposal dialog
    QVERIFY(finished.wait(kLoadTimeoutMs));
    QVERIFY2(inView, "the running search's progress bar is out of view");
}

// At 1280x720 results marked out of date still show every flight's row (the banner above the
// tables pushed the k_p 3.2 row out of view) and every column (the residuals were behind a
// horizontal scroll bar).
void TestSidePanelsGui::outOfDateResultsKeepEveryRowAndColumnInView()
{
    ARDRONE_REQUIRE_REAL_FLIGHTS();
    const auto window = identificationWithCourseFlights(QSize(1280, 720));
    QVERIFY(window);
    widgets::IdentificationPanel* identification = window->identificationPanel();
    QSignalSpy finished(identification, &widgets::IdentificationPanel::runFinished);
    identification->run();
    QVERIFY(finished.wait(kLoadTimeoutMs));
    identification->setFlightChecked(QFileInfo(courseFlightPaths()[1]).absoluteFilePath(), false);
    QApplication::processEvents();
    QVERIFY(!identification->outOfDateText().isEmpty());
    const QTableWidget* flights = identification->flightTable();
    QCOMPARE(flights->rowCount(), 4);
    const QRect last = flights->visualRect(flights->model()->index(3, 0));
    QVERIFY2(last.bottom() <= flights->viewport()->height(),
             qPrintable(QStringLiteral("row 4 ends at %1 of %2 px")
                            .arg(last.bottom())
                            .arg(flights->viewport()->height())));
    const int lastColumn = flights->columnCount() - 1;
    const QRect corner = flights->visualRect(flights->model()->index(3, lastColumn));
    QVERIFY2(corner.right() <= flights->viewport()->width() &&
                 !flights->horizontalScrollBar()->isVisible(),
             qPrintable(QStringLiteral("column %1 ends at %2 of %3 px")
                            .arg(lastColumn)
                            .arg(corner.right())
                            .arg(flights->viewport()->width())));
    // The numbers are whole; the file name is what gives way, whole in its tooltip.
    const QString residuals = flights->item(3, lastColumn)->text();
    QVERIFY2(flights->columnWidth(lastColumn) >=
                 flights->fontMetrics().horizontalAdvance(residuals),
             qPrintable(residuals));
    QVERIFY(flights->item(3, 0)->toolTip().endsWith(QFileInfo(courseFlightPaths()[3]).fileName()));
    // The residual plots below keep room for their data: side by side where stacked they
    // would not (stacked at 720 px each axis rect was 51 px tall).
    for (const widgets::PlotWidget* plot :
         {identification->autocorrelationPlot(), identification->crossCorrelationPlot()}) {
        const int axesHeight = plot->customPlot()->axisRect()->rect().height();
        qInfo("%s: axes %d px tall", qPrintable(plot->objectName()), axesHeight);
        QVERIFY2(axesHeight >= kResidualAxesMinimumPx, qPrintable(plot->objectName()));
    }
}

// inner-loop:osc,mode2's joint fit has seven parameters; at 1280x720 the table showed four
// of them and scrolled (delay, the last, out of view).
void TestSidePanelsGui::sevenParametersAllInViewAtSmallSize()
{
    ARDRONE_REQUIRE_REAL_FLIGHTS();
    const auto window = identificationWithCourseFlights(QSize(1280, 720));
    QVERIFY(window);
    widgets::IdentificationPanel* identification = window->identificationPanel();
    identification->setStructure(QStringLiteral("inner-loop:osc,mode2"));
    identification->setCrossValidation(false);
    QSignalSpy finished(identification, &widgets::IdentificationPanel::runFinished);
    identification->run();
    QVERIFY(finished.wait(kLoadTimeoutMs));
    QApplication::processEvents();
    const QTableWidget* parameters = identification->parameterTable();
    QCOMPARE(parameters->rowCount(), 7);
    QCOMPARE(parameters->item(6, 1)->text(), QStringLiteral("delay"));
    const QRect last = parameters->visualRect(parameters->model()->index(6, 1));
    QVERIFY2(last.bottom() < parameters->viewport()->height() &&
                 !parameters->verticalScrollBar()->isVisible(),
             qPrintable(QStringLiteral("row 7 ends at %1 of %2 px")
                            .arg(last.bottom())
                            .arg(parameters->viewport()->height())));
}

QTEST_MAIN(TestSidePanelsGui)
#include "test_side_panels_gui.moc"
