#include "core/experiment/step_experiments.h"
#include "core/flightdata/flight_file.h"
#include "core/flightdata/flight_window.h"

#include "widgets/panels/shared/flight_files.h"

#include "widgets/common/inline_message.h"

#include <QCoreApplication>
#include <QDir>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QFutureWatcher>
#include <QMainWindow>
#include <QMenu>
#include <QMimeData>
#include <QPointer>
#include <QSettings>
#include <QStatusBar>
#include <QUrl>
#include <QtConcurrent/QtConcurrent>

#include <algorithm>
#include <exception>

namespace ardrone::widgets {

namespace {
const QString kRecentKey = QStringLiteral("flights/recent");
const QString kLastFolderKey = QStringLiteral("flights/lastFolder");
const QString kCourseFolderKey = QStringLiteral("flights/courseFolder");
/// How many parent folders of the executable are searched for ../shared/flight-data.
constexpr int kExecutableParentLevels = 5;

bool isFlightFile(const QString& path)
{
    const QString suffix = QFileInfo(path).suffix().toLower();
    return suffix == QLatin1String("mat") || suffix == QLatin1String("csv");
}
} // namespace

QString flightKey(const QString& path)
{
    const QString canonical = QFileInfo(path).canonicalFilePath();
    return canonical.isEmpty() ? QFileInfo(path).absoluteFilePath() : canonical;
}

std::shared_ptr<const LoadedFlight> loadFlightFile(const QString& path, QString* error)
{
    try {
        const std::string file = path.toStdString();
        auto record = std::make_shared<io::FlightRecord>(
            QFileInfo(path).suffix().toLower() == QLatin1String("csv") ? io::readFlightCsv(file)
                                                                       : io::readFlightFile(file));
        auto flight = std::make_shared<LoadedFlight>();
        flight->path = flightKey(path);
        flight->name = QFileInfo(path).fileName();
        flight->time = record->time;
        flight->height = record->height;
        for (const std::string& warning : record->warnings)
            flight->notes << QString::fromStdString(warning);
        double lastStep = experiment::kSecondStepTime;
        if (const auto inferred = experiment::inferFromFileName(file)) {
            flight->experimentKnown = true;
            flight->kp = inferred->kp;
            flight->steps = inferred->steps;
            if (!inferred->steps.empty())
                lastStep = inferred->steps.back().time;
        }
        const io::FlightWindow window = io::detectFlightWindow(*record, lastStep);
        flight->windowStart = window.identificationStart;
        flight->windowEnd = window.identificationEnd;
        for (const std::string& note : window.notes)
            flight->notes << QString::fromStdString(note);
        flight->record = std::move(record);
        return flight;
    } catch (const std::exception& e) {
        if (error)
            *error = QString::fromStdString(e.what());
        return nullptr;
    }
}

FlightLibrary::FlightLibrary(QObject* parent) : QObject(parent) {}

FlightLibrary& FlightLibrary::instance()
{
    static FlightLibrary library;
    return library;
}

std::vector<FlightLoad> readFlightFiles(const QStringList& paths)
{
    std::vector<FlightLoad> loads;
    for (const QString& path : paths) {
        FlightLoad load;
        load.path = path;
        load.flight = loadFlightFile(path, &load.error);
        loads.push_back(std::move(load));
    }
    return loads;
}

QString loadingText(const QStringList& paths)
{
    QStringList names;
    for (const QString& path : paths)
        names << QFileInfo(path).fileName();
    return QCoreApplication::translate("FlightFiles", "loading %1 ...")
        .arg(names.join(QStringLiteral(", ")));
}

void showFlightLoadErrors(MessageLabel* label, const QStringList& errors)
{
    label->setMessages(MessageKind::Error, errors);
    const QString notLoaded = QCoreApplication::translate("FlightFiles", "Not loaded: %1");
    if (errors.isEmpty()) {
        // A load that worked takes back the error of the one before.
        if (auto* window = qobject_cast<QMainWindow*>(label->window()))
            if (window->statusBar()->currentMessage().startsWith(notLoaded.section('%', 0, 0)))
                window->statusBar()->clearMessage();
        return;
    }
    label->reveal(notLoaded.arg(errors.join(QStringLiteral("; "))));
}

QStringList FlightLibrary::load(const QStringList& paths)
{
    return addLoaded(readFlightFiles(paths));
}

void FlightLibrary::loadInBackground(const QStringList& paths, QObject* context,
                                     std::function<void(const QStringList& errors)> done)
{
    ++m_pendingLoads;
    auto* watcher = new QFutureWatcher<std::vector<FlightLoad>>(this);
    const QPointer<QObject> guard(context);
    connect(watcher, &QFutureWatcherBase::finished, this,
            [this, watcher, guard, done = std::move(done)] {
                const QStringList errors = addLoaded(watcher->result());
                watcher->deleteLater();
                --m_pendingLoads;
                if (guard && done)
                    done(errors);
                emit loadFinished(errors);
            });
    watcher->setFuture(QtConcurrent::run([paths] { return readFlightFiles(paths); }));
}

QStringList FlightLibrary::addLoaded(const std::vector<FlightLoad>& loads)
{
    QStringList errors;
    QStringList loaded;
    for (const FlightLoad& load : loads) {
        const auto& flight = load.flight;
        if (!flight) {
            errors << load.error;
            continue;
        }
        loaded << flight->path;
        const std::size_t same = indexOf(flight->path);
        if (same < m_flights.size())
            m_flights[same] = flight;
        else
            m_flights.push_back(flight);
    }
    if (!loaded.isEmpty()) {
        flightfiles::addRecentFiles(loaded);
        // The first folder the course's four flights come from becomes their home.
        if (flightfiles::courseFolderSetting().isEmpty())
            for (const QString& path : loaded)
                if (flightfiles::holdsCourseFlights(QFileInfo(path).absolutePath())) {
                    flightfiles::setCourseFolderSetting(QFileInfo(path).absolutePath());
                    break;
                }
        emit flightsChanged();
    }
    return errors;
}

void FlightLibrary::add(std::shared_ptr<const LoadedFlight> flight)
{
    if (!flight)
        return;
    m_flights.push_back(std::move(flight));
    emit flightsChanged();
}

std::size_t FlightLibrary::indexOf(const QString& path) const
{
    // The library's own spelling first: no file-system call (a window drag asks on every move).
    const auto named = [this](const QString& key) {
        return std::size_t(std::find_if(m_flights.begin(), m_flights.end(),
                                        [&](const auto& f) { return f->path == key; }) -
                           m_flights.begin());
    };
    const std::size_t exact = named(path);
    return exact < m_flights.size() ? exact : named(flightKey(path));
}

void FlightLibrary::remove(const QString& path)
{
    const std::size_t i = indexOf(path);
    if (i == m_flights.size())
        return;
    m_flights.erase(m_flights.begin() + std::ptrdiff_t(i));
    emit flightsChanged();
}

void FlightLibrary::clear()
{
    if (m_flights.empty())
        return;
    m_flights.clear();
    emit flightsChanged();
}

std::shared_ptr<const LoadedFlight> FlightLibrary::find(const QString& path) const
{
    const std::size_t i = indexOf(path);
    return i < m_flights.size() ? m_flights[i] : nullptr;
}

void FlightLibrary::setWindow(const QString& path, double start, double end)
{
    const std::size_t i = indexOf(path);
    if (i == m_flights.size())
        return;
    auto copy = std::make_shared<LoadedFlight>(*m_flights[i]);
    copy->windowStart = start;
    copy->windowEnd = end;
    copy->windowPicked = true;
    m_flights[i] = copy;
    emit windowChanged(copy->path);
}

namespace flightfiles {

QString fileDialogFilter()
{
    return QCoreApplication::translate("FlightFiles",
                                       "Flight files (*.mat *.csv);;MAT files (*.mat);;"
                                       "CSV files (*.csv);;All files (*)");
}

QStringList askForFlightFiles(QWidget* parent)
{
    QSettings settings;
    QString folder = settings.value(kLastFolderKey).toString();
    if (folder.isEmpty())
        folder = courseFlightDirectory();
    const QStringList files = QFileDialog::getOpenFileNames(
        parent, QCoreApplication::translate("FlightFiles", "Open flights"), folder,
        fileDialogFilter());
    if (!files.isEmpty())
        settings.setValue(kLastFolderKey, QFileInfo(files.front()).absolutePath());
    return files;
}

QStringList recentFiles()
{
    return QSettings().value(kRecentKey).toStringList();
}

void addRecentFiles(const QStringList& paths)
{
    QStringList recent = recentFiles();
    for (const QString& path : paths) {
        const QString absolute = QFileInfo(path).absoluteFilePath();
        recent.removeAll(absolute);
        recent.prepend(absolute);
    }
    while (recent.size() > kMaxRecentFiles)
        recent.removeLast();
    QSettings().setValue(kRecentKey, recent);
}

void clearRecentFiles()
{
    QSettings().remove(kRecentKey);
}

void populateRecentMenu(QMenu* menu, const std::function<void(const QString&)>& open)
{
    menu->clear();
    const QStringList recent = recentFiles();
    if (recent.isEmpty()) {
        menu->addAction(QCoreApplication::translate("FlightFiles", "No recent flights"))
            ->setEnabled(false);
        return;
    }
    for (const QString& path : recent) {
        QAction* action = menu->addAction(QFileInfo(path).fileName());
        action->setToolTip(path);
        action->setEnabled(QFileInfo::exists(path));
        QObject::connect(action, &QAction::triggered, menu, [open, path] { open(path); });
    }
    menu->addSeparator();
    QObject::connect(menu->addAction(QCoreApplication::translate("FlightFiles", "Clear list")),
                     &QAction::triggered, menu, [] { clearRecentFiles(); });
}

QStringList droppedFlightFiles(const QMimeData* mime)
{
    QStringList files;
    if (!mime || !mime->hasUrls())
        return files;
    for (const QUrl& url : mime->urls())
        if (url.isLocalFile() && isFlightFile(url.toLocalFile()))
            files << url.toLocalFile();
    return files;
}

void acceptFlightDrag(QDragEnterEvent* event)
{
    if (!droppedFlightFiles(event->mimeData()).isEmpty())
        event->acceptProposedAction();
}

QStringList takeFlightDrop(QDropEvent* event)
{
    const QStringList files = droppedFlightFiles(event->mimeData());
    if (!files.isEmpty())
        event->acceptProposedAction();
    return files;
}

bool holdsCourseFlights(const QString& folder)
{
    if (folder.isEmpty())
        return false;
    const QDir dir(folder);
    bool all = dir.exists();
    for (const experiment::Table1Row& row : experiment::table1())
        all = all && dir.exists(QString::fromStdString(row.flightFile));
    return all;
}

QString courseFolderSetting()
{
    return QSettings().value(kCourseFolderKey).toString();
}

void setCourseFolderSetting(const QString& folder)
{
    if (folder.isEmpty())
        QSettings().remove(kCourseFolderKey);
    else
        QSettings().setValue(kCourseFolderKey, QDir(folder).absolutePath());
}

QString detectedCourseFolder()
{
    QStringList bases{QDir::currentPath()};
    QDir exe(QCoreApplication::applicationDirPath());
    for (int level = 0; level <= kExecutableParentLevels; ++level) {
        bases << exe.absolutePath();
        if (!exe.cdUp())
            break;
    }
    for (const QString& base : bases) {
        const QDir dir(QDir(base).absoluteFilePath(QStringLiteral("../shared/flight-data")));
        if (holdsCourseFlights(dir.path()))
            return dir.canonicalPath();
    }
    return {};
}

QString courseFlightDirectory()
{
    const QString setting = courseFolderSetting();
    if (holdsCourseFlights(setting))
        return QDir(setting).canonicalPath();
    const QString detected = detectedCourseFolder();
    if (!detected.isEmpty() && setting.isEmpty())
        setCourseFolderSetting(detected);
    return detected;
}

QStringList askForCourseFlights(QWidget* parent)
{
    const QStringList files = courseFlightFiles();
    if (!files.isEmpty())
        return files;
    return askForFlightFiles(parent);
}

QStringList courseFlightFiles()
{
    const QString folder = courseFlightDirectory();
    QStringList files;
    if (folder.isEmpty())
        return files;
    for (const experiment::Table1Row& row : experiment::table1())
        files << QDir(folder).absoluteFilePath(QString::fromStdString(row.flightFile));
    return files;
}

} // namespace flightfiles

} // namespace ardrone::widgets
