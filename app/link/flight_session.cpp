#include "app/link/flight_session.h"
#include "app/link/real_time.h"

#include "app/link/flight_worker.h"

#include <QThread>

namespace ardrone::link {

namespace {
template <class... Ts> struct Overloaded : Ts... {
    using Ts::operator()...;
};
template <class... Ts> Overloaded(Ts...) -> Overloaded<Ts...>;
} // namespace

QString linkStateText(flight::LinkState state)
{
    return QString::fromLatin1(flight::linkStateName(state));
}

FlightSession::FlightSession(UdpLinkConfig config, QObject* parent)
    : QObject(parent), m_config(std::move(config))
{
    qRegisterMetaType<ardrone::flight::NavdataSample>();
    qRegisterMetaType<ardrone::flight::ControlRecord>();
    qRegisterMetaType<ardrone::flight::LinkState>();
    qRegisterMetaType<ardrone::flight::FlightOutcome>();
    qRegisterMetaType<std::vector<ardrone::flight::FlightEvent>>();
}

FlightSession::~FlightSession()
{
    close();
}

bool FlightSession::open()
{
    close();
    flight::validate(m_config.link);
    m_thread = new QThread;
    m_thread->setObjectName(QStringLiteral("flight engine"));
    m_worker = new FlightWorker(m_config);
    m_worker->moveToThread(m_thread);
    connect(m_worker, &FlightWorker::eventsReady, this, &FlightSession::dispatch);
    m_thread->start();
    QString failure;
    QString scheduling;
    QMetaObject::invokeMethod(
        m_worker,
        [this, &failure, &scheduling] {
            scheduling = requestRealTimeScheduling(kEngineRealTimePriority);
            failure = m_worker->open();
        },
        Qt::BlockingQueuedConnection);
    m_openError = failure;
    if (!failure.isEmpty()) { // the caller shows openError()
        close();
        return false;
    }
    m_boundNavdataPort = m_worker->boundNavdataPort();
    m_boundAtPort = m_worker->boundAtPort();
    if (!scheduling.isEmpty())
        emit message(tr("The flight engine runs at normal priority (real-time scheduling refused: "
                        "%1); a busy computer may delay its commands by a few milliseconds.")
                         .arg(scheduling));
    return true;
}

void FlightSession::close()
{
    if (!m_thread)
        return;
    // Land and close on the engine thread, then let the thread end and delete the worker there.
    QMetaObject::invokeMethod(
        m_worker, [worker = m_worker] { worker->close(); }, Qt::BlockingQueuedConnection);
    QMetaObject::invokeMethod(
        m_worker, [worker = m_worker] { delete worker; }, Qt::BlockingQueuedConnection);
    m_thread->quit();
    m_thread->wait();
    delete m_thread;
    m_thread = nullptr;
    m_worker = nullptr;
    emit stateChanged(flight::LinkState::Closed);
}

void FlightSession::takeOff()
{
    if (m_worker)
        QMetaObject::invokeMethod(m_worker, [worker = m_worker] {
            worker->apply([](flight::FlightEngine& engine, double t) { engine.takeOff(t); });
        });
}

void FlightSession::land()
{
    if (m_worker)
        QMetaObject::invokeMethod(m_worker, [worker = m_worker] {
            worker->apply([](flight::FlightEngine& engine, double t) { engine.land(t); });
        });
}

void FlightSession::emergency()
{
    if (m_worker)
        QMetaObject::invokeMethod(m_worker, [worker = m_worker] {
            worker->apply([](flight::FlightEngine& engine, double t) { engine.emergency(t); });
        });
}

void FlightSession::startExperiment(const flight::ExperimentPlan& plan)
{
    if (!m_worker) {
        emit experimentRejected(tr("not connected"));
        return;
    }
    QMetaObject::invokeMethod(m_worker, [this, worker = m_worker, plan] {
        worker->apply([this, &plan](flight::FlightEngine& engine, double t) {
            try {
                engine.startExperiment(plan, t);
            } catch (const std::exception& error) {
                // Back on the GUI thread (queued): the panel re-enables its Run button.
                QMetaObject::invokeMethod(this,
                                          [this, reason = QString::fromStdString(error.what())] {
                                              emit experimentRejected(reason);
                                          });
            }
        });
    });
}

void FlightSession::abortExperiment(const QString& reason)
{
    if (m_worker)
        QMetaObject::invokeMethod(m_worker, [worker = m_worker, text = reason.toStdString()] {
            worker->apply([&text](flight::FlightEngine& engine, double t) {
                engine.abortExperiment(text, t);
            });
        });
}

QString FlightSession::commandPath() const
{
    return tr("from local UDP port %1 to %2:%3")
        .arg(m_boundAtPort)
        .arg(m_config.droneAddress.toString())
        .arg(m_config.atPort);
}

flight::FlightSnapshot FlightSession::snapshot() const
{
    return m_worker ? m_worker->snapshot() : flight::FlightSnapshot{};
}

void FlightSession::dispatch(const std::vector<flight::FlightEvent>& events)
{
    for (const flight::FlightEvent& event : events)
        std::visit(
            Overloaded{
                [this](const flight::NavdataSample& sample) { emit sampleReceived(sample); },
                [this](const flight::ControlRecord& record) { emit controlStep(record); },
                [this](flight::LinkState state) { emit stateChanged(state); },
                [this](const flight::FlightMessage& text) {
                    if (text.alert)
                        emit alert(QString::fromStdString(text.text), text.offerEmergency);
                    else
                        emit message(QString::fromStdString(text.text));
                },
                [this](const flight::FlightOutcome& outcome) { emit experimentFinished(outcome); }},
            event);
}

} // namespace ardrone::link
