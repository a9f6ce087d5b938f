#pragma once
/// \file Flights shared by the Experiments and Identification panels: loading (file dialog, drag
/// and drop of .mat / .csv files, recent files in QSettings, the course's four flights) and one
/// library both panels list, with the identification window of each flight.
#include "core/sim/hover_simulation.h"

#include <QObject>
#include <QString>
#include <QStringList>

#include <functional>
#include <memory>
#include <vector>

class QMenu;
class QMimeData;
class QWidget;

namespace ardrone::io {
struct FlightRecord;
}

class QDragEnterEvent;
class QDropEvent;

namespace ardrone::widgets {

/// One flight as the panels use it.
struct LoadedFlight {
    QString path;
    QString name; ///< file name without the folder
    std::shared_ptr<const io::FlightRecord> record;
    std::vector<double> time;   ///< s, the record's samples
    std::vector<double> height; ///< m
    /// Gain and steps from the file name (height_step_<kp>_<step2>.mat); false: unknown.
    bool experimentKnown = false;
    double kp = 0.0;                   ///< (m/s)/m
    std::vector<sim::HoverStep> steps; ///< cumulative reference steps
    double windowStart = 0.0;          ///< s, identification window (detected or picked)
    double windowEnd = 0.0;            ///< s
    bool windowPicked = false;         ///< true once the user picked it
    QStringList notes;                 ///< loader warnings and window notes
};

/// The one spelling of a flight file's path the library keys it by (canonical: a link or "../"
/// names the same flight, loaded once), its absolute path where it does not exist.
QString flightKey(const QString& path);
/// Reads `path` (MAT or CSV) and detects its identification window. On failure: nullptr and
/// `error` (the core's message naming the file).
std::shared_ptr<const LoadedFlight> loadFlightFile(const QString& path, QString* error);

/// The outcome of reading one flight file.
struct FlightLoad {
    QString path;
    std::shared_ptr<const LoadedFlight> flight; ///< nullptr on failure
    QString error;                              ///< the core's message naming the file
};

/// Reads every path with loadFlightFile(), in order; touches no shared state, so it runs on any
/// thread.
std::vector<FlightLoad> readFlightFiles(const QStringList& paths);

/// "loading Height_1.mat ..." (the status shown while files are read).
QString loadingText(const QStringList& paths);

class MessageLabel;
/// The outcome of a flight load in `label`, the one beside the buttons that started it: the
/// errors (scrolled into view and repeated in the window's status bar), or nothing when every
/// file loaded.
void showFlightLoadErrors(MessageLabel* label, const QStringList& errors);

/// The flights loaded in this session (one shared instance for all panels).
class FlightLibrary : public QObject {
    Q_OBJECT
public:
    explicit FlightLibrary(QObject* parent = nullptr);
    static FlightLibrary& instance();

    /// Loads each file (replacing one of the same path), adds it to the recent files; returns one
    /// error message per file that failed.
    QStringList load(const QStringList& paths);
    /// The same, with the files read on a worker thread (the window stays responsive): the
    /// flights are added on this object's thread, then `done` gets the errors (not called if
    /// `context` is gone by then) and loadFinished() is emitted.
    void loadInBackground(const QStringList& paths, QObject* context,
                          std::function<void(const QStringList& errors)> done);
    /// Adds what readFlightFiles() read; returns the errors (as load()).
    QStringList addLoaded(const std::vector<FlightLoad>& loads);
    /// Background loads not finished yet.
    int pendingLoads() const { return m_pendingLoads; }
    void add(std::shared_ptr<const LoadedFlight> flight);
    void remove(const QString& path);
    void clear();
    const std::vector<std::shared_ptr<const LoadedFlight>>& flights() const { return m_flights; }
    std::shared_ptr<const LoadedFlight> find(const QString& path) const;
    /// Replaces the identification window of a flight (the caller checked it with the core).
    void setWindow(const QString& path, double start, double end);

signals:
    void flightsChanged();
    void windowChanged(const QString& path);
    /// A loadInBackground() finished (after its flights were added).
    void loadFinished(const QStringList& errors);

private:
    /// The flight `path` names (in any spelling, see flightKey), or m_flights.size().
    std::size_t indexOf(const QString& path) const;

    std::vector<std::shared_ptr<const LoadedFlight>> m_flights;
    int m_pendingLoads = 0;
};

namespace flightfiles {

constexpr int kMaxRecentFiles = 8;

/// "Flight files (*.mat *.csv)" and friends.
QString fileDialogFilter();
/// The open dialog (several files), starting in the last folder used.
QStringList askForFlightFiles(QWidget* parent);
/// Most recent first (QSettings "flights/recent").
QStringList recentFiles();
void addRecentFiles(const QStringList& paths);
void clearRecentFiles();
/// Fills `menu` with the recent files (and "Clear"); `open` is called with the chosen path.
void populateRecentMenu(QMenu* menu, const std::function<void(const QString&)>& open);
/// Local .mat / .csv files of a drag-and-drop (empty if none).
QStringList droppedFlightFiles(const QMimeData* mime);
/// Accepts a drag that carries flight files (a panel's dragEnterEvent).
void acceptFlightDrag(QDragEnterEvent* event);
/// The flight files of a drop, accepting the drop when there are any (a panel's dropEvent).
QStringList takeFlightDrop(QDropEvent* event);
/// True when `folder` holds the four Table 1 flights (height_step_0_5_1_0.mat, ...).
bool holdsCourseFlights(const QString& folder);
/// The course's flight folder of the Preferences (QSettings "flights/courseFolder"), empty
/// when unset. Filled the first time flights are loaded from a folder that holds the four.
QString courseFolderSetting();
void setCourseFolderSetting(const QString& folder);
/// ../shared/flight-data seen from the working directory, from the executable's folder or one
/// of its parents, when it holds the four flights; empty otherwise (an installed program).
QString detectedCourseFolder();
/// The course's flight folder: the Preferences' when it holds the four flights, else the
/// detected one (which then becomes the setting); empty when neither.
QString courseFlightDirectory();
/// The four Table 1 flights in courseFlightDirectory() (empty if absent).
QStringList courseFlightFiles();
/// The course's four flights to load: courseFlightFiles(), or when there are none the open
/// dialog (in the last folder used) for the user to find them; empty when cancelled.
QStringList askForCourseFlights(QWidget* parent);

} // namespace flightfiles

} // namespace ardrone::widgets
