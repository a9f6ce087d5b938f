#include "core/flight/flight_engine.h"

#include "core/common/error.h"
#include "core/common/format.h"
#include "core/flight/drone_status.h"
#include "core/flight/flight_summary.h"
#include "core/flight/recording_outputs.h"
#include "core/flightdata/recording_writer.h"

#include <algorithm>
#include <cmath>

namespace ardrone::flight {

namespace {
const std::vector<std::string> kNavdataLogColumns = {"sequence", "state",   "h",
                                                     "vz",       "battery", "ctrl_state"};
const std::vector<std::string> kNavdataLogUnits = {"", "", "m", "m/s", "%", ""};

double heightOf(const NavdataSample& sample)
{
    return sample.demo ? sample.demo->altitudeM() : std::nan("");
}

bool airborne(const NavdataSample& sample)
{
    return sample.state.flying() && sample.demo &&
           (sample.demo->controlState() == protocol::ControlState::Hovering ||
            sample.demo->controlState() == protocol::ControlState::Flying);
}

std::string millisecondsText(double seconds)
{
    return std::to_string(long(std::lround(seconds * 1000.0))) + " ms";
}
} // namespace

const char* experimentPhaseName(ExperimentPhase phase)
{
    switch (phase) {
    case ExperimentPhase::Idle:
        return "idle";
    case ExperimentPhase::TakingOff:
        return "taking off";
    case ExperimentPhase::Running:
        return "running";
    case ExperimentPhase::Done:
        return "done";
    }
    return "unknown";
}

FlightEngine::FlightEngine(LinkConfig link, DatagramSink& sink, FollowUpConfig followUp)
    : m_link(link, sink), m_followUp(followUp)
{
}

FlightEngine::~FlightEngine() = default;

void FlightEngine::post(FlightEvent event)
{
    m_events.push_back(std::move(event));
}

std::vector<FlightEvent> FlightEngine::takeEvents()
{
    std::vector<FlightEvent> events;
    events.swap(m_events);
    return events;
}

void FlightEngine::noteLinkState()
{
    if (m_link.takeStateChange())
        post(m_link.state());
}

void FlightEngine::open(double now)
{
    m_followUp.reset(); // the link repeats Land from the start
    m_secondProgramReported = false;
    m_link.open(now);
    noteLinkState();
}

void FlightEngine::close(double now)
{
    if (active())
        abortExperiment("the link was closed", now);
    m_link.land(now);
    m_link.close();
    m_followUp.reset();
    m_secondProgramReported = false;
    noteLinkState();
}

void FlightEngine::receiveNavdata(const std::uint8_t* data, std::size_t size, double now)
{
    const std::optional<NavdataSample> sample = m_link.receive(data, size, now);
    noteLinkState();
    if (!sample)
        return;
    logNavdata(*sample);
    post(*sample);
    watchDrone(now);
    if (m_phase == ExperimentPhase::TakingOff)
        checkTakeoff(now);
}

void FlightEngine::watchDrone(double now)
{
    if (active() && m_link.state() == LinkState::Unheard)
        abortExperiment(kCommandsUnheardReason, now);
    // No judgement without navdata, nor while our commands do not arrive: that is said already,
    // and no command (EMERGENCY neither) would help.
    const bool linkUp = m_link.state() != LinkState::Lost && m_link.state() != LinkState::Closed &&
                        m_link.state() != LinkState::Unheard;
    if (const auto note = m_followUp.check(m_link.lastSample(), now, linkUp))
        post(FlightMessage{note->text, note->alert, note->offerEmergency});
    if (m_followUp.takeRetryDue(now))
        m_link.restartSequence();
    const bool second = secondProgramCommanding(m_link.lastSample());
    if (second && !m_secondProgramReported)
        post(FlightMessage{protocol::commandSendersText(*m_link.lastSample()->senders), true});
    m_secondProgramReported = second;
}

double FlightEngine::runDue(double now)
{
    double next = m_link.runDue(now);
    noteLinkState();
    if (active() && m_link.state() == LinkState::Lost) {
        abortExperiment(
            "link lost: no navdata for " + millisecondsText(m_link.config().lossTimeout), now);
        return m_link.commandSchedule().nextDeadline();
    }
    watchDrone(now);
    if (m_phase == ExperimentPhase::TakingOff)
        checkTakeoff(now);
    long sample = 0;
    if (m_phase == ExperimentPhase::Running && m_controlTicks.takeDue(now, sample))
        controlTick(sample, now);
    if (m_phase == ExperimentPhase::Running)
        next = std::min(next, m_controlTicks.nextDeadline());
    return next;
}

void FlightEngine::takeOff(double now)
{
    m_link.takeOff();
    m_followUp.commanded(DroneCommand::TakeOff, m_link.lastSample(), now);
}

void FlightEngine::commandLand(double now)
{
    m_link.land(now);
    m_followUp.commanded(DroneCommand::Land, m_link.lastSample(), now);
}

void FlightEngine::land(double now)
{
    if (active())
        abortExperiment("landing requested", now);
    else
        commandLand(now);
}

void FlightEngine::emergency(double now)
{
    if (active())
        abortExperiment("emergency stop", now);
    m_link.emergency(now);
    m_followUp.reset();
    post(FlightMessage{"EMERGENCY: motor cut-off sent"});
}

void FlightEngine::startExperiment(const ExperimentPlan& plan, double now)
{
    live::validate(plan.controller);
    if (!(plan.takeoffTimeout > 0.0))
        throw InputError("live experiment: take-off timeout must be > 0 s");
    if (active())
        throw InputError("live experiment: an experiment is already running");
    if (m_link.state() == LinkState::Unheard)
        throw InputError(std::string("live experiment: ") + kCommandsUnheardReason);
    if (m_link.state() != LinkState::Streaming)
        throw InputError(std::string("live experiment: the link is not streaming navdata "
                                     "(state: ") +
                         linkStateName(m_link.state()) + ")");
    if (m_link.lastSample() && m_link.lastSample()->state.comWatchdog())
        throw InputError("live experiment: the drone reports its com watchdog (no command has "
                         "reached it for 2 s); wait until the link shows it hears us");
    if (!plan.recordingBase.empty())
        requireWritableOutputs(plan.recordingBase); // before anything is created
    m_plan = plan;
    m_controller.reset();
    m_failure.clear();
    m_recordingFailure.clear();
    m_samples = 0;
    m_lastNavdataLogged = -1.0;
    m_recording.reset();
    m_navdataLog.reset();
    if (!plan.recordingBase.empty()) {
        m_recording = std::make_unique<io::RecordingWriter>(plan.recordingBase + ".csv");
        m_navdataLog = std::make_unique<io::RecordingWriter>(
            plan.recordingBase + "-navdata.csv", kNavdataLogColumns, kNavdataLogUnits, 2);
    }
    const auto& last = m_link.lastSample();
    if (last && airborne(*last)) {
        beginExperiment(now);
        return;
    }
    m_phase = ExperimentPhase::TakingOff;
    m_takeoffStart = now;
    takeOff(now);
    post(FlightMessage{"take-off commanded"});
}

void FlightEngine::checkTakeoff(double now)
{
    const auto& last = m_link.lastSample();
    if (last && airborne(*last))
        beginExperiment(now);
    else if (now - m_takeoffStart > m_plan.takeoffTimeout)
        abortExperiment(
            "the drone did not take off within " + formatNumber(m_plan.takeoffTimeout) + " s", now);
}

void FlightEngine::beginExperiment(double now)
{
    const auto& last = m_link.lastSample();
    m_controller = std::make_unique<live::HeightExperimentController>(m_plan.controller,
                                                                      last ? heightOf(*last) : 0.0);
    m_phase = ExperimentPhase::Running;
    m_samples = 0;
    m_controlTicks.start(now, m_plan.controller.controllerPeriod);
    post(FlightMessage{"experiment running: k_p = " + formatNumber(m_plan.controller.kp)});
    long sample = 0;
    if (m_controlTicks.takeDue(now, sample))
        controlTick(sample, now);
}

void FlightEngine::controlTick(long sample, double now)
{
    const auto& last = m_link.lastSample();
    const double limit = m_plan.controller.limits.linkLossTimeout;
    if (!last || now - last->receiveTime > limit) {
        abortExperiment("link lost: no navdata for " + millisecondsText(limit), now);
        return;
    }
    // A tick this late means the drone flew uncommanded for that long: the data is not the
    // experiment any more.
    const double late = now - m_controlTicks.planned().back();
    if (late > limit) {
        abortExperiment("the control loop was held up for " + millisecondsText(late) + " (limit " +
                            millisecondsText(limit) + ")",
                        now);
        return;
    }
    if (!last->state.flying()) {
        abortExperiment("the drone reports it is not flying (it landed by itself or rebooted)",
                        now);
        return;
    }
    const double height = heightOf(*last);
    const live::ControlOutput output = m_controller->update(sample, height);
    if (m_controller->state() != live::ExperimentState::Running) {
        finishExperiment(now);
        return;
    }
    m_link.setVerticalSpeed(output.command, now);
    ControlRecord record;
    record.engineTime = now;
    record.time = double(sample) * m_plan.controller.controllerPeriod;
    record.reference = output.reference;
    record.height = height;
    record.command = output.command;
    record.saturated = output.saturated;
    try {
        recordControl(record);
    } catch (const InputError& error) {
        m_recordingFailure = error.what();
        abortExperiment(kRecordingFailedPrefix + std::string(error.what()), now);
        return;
    }
    ++m_samples;
    post(record);
}

void FlightEngine::recordControl(const ControlRecord& record)
{
    const auto& last = m_link.lastSample();
    if (m_recording && last) {
        std::vector<double> row(io::labSignalNames().size(), 0.0);
        if (last->demo) {
            row[0] = last->demo->phiRad();
            row[1] = last->demo->thetaRad();
            row[2] = last->demo->psiRad();
            row[3] = last->demo->vxMps();
            row[4] = last->demo->vyMps();
        }
        row[io::kLabHeightColumn] = record.height;
        m_recording->append(record.time, row);
    }
}

void FlightEngine::logNavdata(const NavdataSample& sample)
{
    // Two samples at the same clock reading: the log keeps the first.
    if (!m_navdataLog || !active() || !(sample.receiveTime > m_lastNavdataLogged))
        return;
    m_lastNavdataLogged = sample.receiveTime;
    const protocol::NavdataDemo demo = sample.demo.value_or(protocol::NavdataDemo{});
    try {
        m_navdataLog->append(sample.receiveTime,
                             {double(sample.sequence), double(sample.state.bits()),
                              demo.altitudeM(), demo.vzMps(), double(demo.batteryPercent),
                              double(demo.ctrlStateWord())});
    } catch (const InputError& error) {
        m_recordingFailure = error.what();
        abortExperiment(kRecordingFailedPrefix + std::string(error.what()), sample.receiveTime);
    }
}

void FlightEngine::abortExperiment(const std::string& reason, double now)
{
    if (!active()) {
        commandLand(now);
        return;
    }
    if (m_controller)
        m_controller->abort(reason);
    else
        m_failure = reason;
    post(FlightMessage{"aborted: " + reason + "; land commanded"});
    finishExperiment(now);
}

void FlightEngine::finishExperiment(double now)
{
    m_controlTicks.stop();
    commandLand(now);
    m_phase = ExperimentPhase::Done;
    FlightOutcome outcome;
    outcome.aborted = !m_failure.empty() ||
                      (m_controller && m_controller->state() == live::ExperimentState::Aborted);
    outcome.reason =
        !m_failure.empty() ? m_failure : (m_controller ? m_controller->abortReason() : "");
    outcome.controllerSamples = m_samples;
    outcome.timing = timing();
    if (m_recording)
        writeRecording(outcome);
    for (const std::string& error : outcome.recordingErrors)
        post(FlightMessage{"recording: " + error, true});
    post(outcome);
}

void FlightEngine::writeRecording(FlightOutcome& outcome)
{
    const std::string& base = m_plan.recordingBase;
    std::vector<std::string>& errors = outcome.recordingErrors;
    const auto note = [&errors](const std::string& error) {
        if (std::find(errors.begin(), errors.end(), error) == errors.end())
            errors.push_back(error); // a failed stream fails its flush again: said once
    };
    const auto attempt = [&note](const auto& write) {
        try {
            write();
        } catch (const InputError& error) {
            note(error.what());
        }
    };
    if (!m_recordingFailure.empty())
        note(m_recordingFailure);
    attempt([&] {
        if (m_recordingFailure.empty()) {
            if (m_recording->sampleCount() >= 2) {
                m_recording->finalize(base + ".mat");
                outcome.recordedFile = base + ".mat";
            } else {
                m_recording->flush();
            }
            return;
        }
        // The CSV stopped at the failed write: its complete rows become BASE.mat if they can.
        m_recording.reset();
        io::FlightRecord record = io::recoverRecording(base + ".csv");
        if (record.time.size() >= 2) {
            io::writeFlightFile(base + ".mat", record);
            outcome.recordedFile = base + ".mat";
        }
    });
    attempt([&] {
        if (m_navdataLog)
            m_navdataLog->flush();
    });
    attempt([&] { writeTickFile(base + "-ticks.csv", m_controlTicks); });
    attempt([&] { writeTimingFile(base + "-timing.json", outcome); });
}

FlightTiming FlightEngine::timing() const
{
    FlightTiming timing;
    timing.controller = m_controlTicks.summary();
    const auto& planned = m_controlTicks.planned();
    timing.commands = m_link.commandSchedule().summary(planned.empty() ? 1e300 : planned.front());
    return timing;
}

FlightSnapshot FlightEngine::snapshot(double now) const
{
    FlightSnapshot snapshot;
    snapshot.linkState = m_link.state();
    snapshot.statistics = m_link.statistics(now);
    snapshot.lastSample = m_link.lastSample();
    snapshot.phase = m_phase;
    snapshot.controllerSamples = m_samples;
    snapshot.engineTime = now;
    return snapshot;
}

} // namespace ardrone::flight
