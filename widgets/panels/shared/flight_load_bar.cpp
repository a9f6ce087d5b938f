#include "widgets/panels/shared/flight_load_bar.h"

#include "widgets/common/inline_message.h"
#include "widgets/panels/shared/flight_files.h"

#include <QHBoxLayout>
#include <QMenu>
#include <QPushButton>
#include <QToolButton>
#include <QVBoxLayout>

namespace ardrone::widgets {

FlightLoadBar::FlightLoadBar(bool withRecent, QWidget* parent) : QWidget(parent)
{
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    auto* buttons = new QHBoxLayout;
    auto* open = new QPushButton(tr("Open…"), this);
    open->setObjectName(QStringLiteral("openFlights"));
    open->setToolTip(tr("Load recorded flights (.mat or .csv)"));
    connect(open, &QPushButton::clicked, this,
            [this] { loadInBackground(flightfiles::askForFlightFiles(this)); });
    buttons->addWidget(open);
    if (withRecent) {
        m_recent = new QToolButton(this);
        m_recent->setText(tr("Recent"));
        m_recent->setPopupMode(QToolButton::InstantPopup);
        m_recent->setToolTip(tr("Flights opened before"));
        auto* menu = new QMenu(m_recent);
        m_recent->setMenu(menu);
        connect(menu, &QMenu::aboutToShow, this, [this, menu] {
            flightfiles::populateRecentMenu(
                menu, [this](const QString& path) { loadInBackground({path}); });
        });
        buttons->addWidget(m_recent);
    }
    m_course = new QPushButton(tr("Course's four flights"), this);
    m_course->setObjectName(QStringLiteral("courseFlights"));
    m_course->setToolTip(tr("The Table 1 flights, from their folder in Edit > Preferences (found "
                            "the first time you load them; until then you are asked for them)"));
    connect(m_course, &QPushButton::clicked, this, &FlightLoadBar::loadCourseFlights);
    buttons->addWidget(m_course, 1);
    layout->addLayout(buttons);
    // Next to the buttons that load: a failed load is read where it was started.
    m_status = new MessageLabel(this);
    m_status->setObjectName(QStringLiteral("flightStatus"));
    layout->addWidget(m_status);
}

void FlightLoadBar::loadInBackground(const QStringList& paths)
{
    if (paths.isEmpty())
        return;
    m_status->setMessages(MessageKind::Plain, {loadingText(paths)});
    FlightLibrary::instance().loadInBackground(
        paths, this, [this](const QStringList& errors) { showErrors(errors); });
}

void FlightLoadBar::loadCourseFlights()
{
    loadInBackground(flightfiles::askForCourseFlights(this));
}

bool FlightLoadBar::loadCourseFlightsNow()
{
    const QStringList files = flightfiles::askForCourseFlights(this);
    if (files.isEmpty()) {
        showErrors({tr("The course's four flights were not found: choose their folder in Edit > "
                       "Preferences, or load them with Open…")});
        return false;
    }
    return loadNow(files);
}

bool FlightLoadBar::loadNow(const QStringList& paths)
{
    const QStringList errors = FlightLibrary::instance().load(paths);
    showErrors(errors);
    return errors.isEmpty();
}

QString FlightLoadBar::statusText() const
{
    return m_status->plainText();
}

void FlightLoadBar::showErrors(const QStringList& errors)
{
    showFlightLoadErrors(m_status, errors);
}

} // namespace ardrone::widgets
