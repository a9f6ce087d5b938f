#include "core/flight/flight_engine.h"

#include "core/common/error.h"
#include "core/common/format.h"
#include "core/flight/flight_summary.h"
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

FlightEngine::FlightEngine(LinkConfig link, DatagramSink& sink) : m_link(link, sink) {}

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
    m_link.open(now);
    noteLinkState();
}

void FlightEngine::close(double now)
{
    if (m_phase == ExperimentPhase::TakingOff || m_phase == ExperimentPhase::Running)
        abortExperiment("the link was closed", now);
    m_link.land(now);
    m_link.close();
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
    if (m_phase == ExperimentPhase::TakingOff)
        checkTakeoff(now);
}

double FlightEngine::runDue(double now)
{
    double next = m_link.runDue(now);
    noteLinkState();
    const bool active =
        m_phase == ExperimentPhase::TakingOff || m_phase == ExperimentPhase::Running;
    if (active && m_link.state() == LinkState::Lost) {
        abortExperiment(
            "link lost: no navdata for " + millisecondsText(m_link.config().lossTimeout), now);
        return m_link.commandSchedule().nextDeadline();
    }
    if (m_phase == ExperimentPhase::TakingOff)
        checkTakeoff(now);
    long sample = 0;
    if (m_phase == ExperimentPhase::Running && m_controlTicks.takeDue(now, sample))
        controlTick(sample, now);
    if (m_phase == ExperimentPhase::Running)
        next = std::min(next, m_controlTicks.nextDeadline());
    return next;
}

void FlightEngine::takeOff()
{
    m_link.takeOff();
}

void FlightEngine::land(double now)
{
    if (m_phase == ExperimentPhase::TakingOff || m_phase == ExperimentPhase::Running)
        abortExperiment("landing requested", now);
    else
        m_link.land(now);
}

void FlightEngine::emergency(double now)
{
    if (m_phase == ExperimentPhase::TakingOff || m_phase == ExperimentPhase::Running)
        abortExperiment("emergency stop", now);
    m_link.emergency(now);
    post(FlightMessage{"EMERGENCY: motors cut"});
}

void FlightEngine::startExperiment(const ExperimentPlan& plan, double now)
{
    live::validate(plan.controller);
    if (!(plan.takeoffTimeout > 0.0))
        throw InputError("live experiment: take-off timeout must be > 0 s");
    if (m_phase == ExperimentPhase::TakingOff || m_phase == ExperimentPhase::Running)
        throw InputError("live experiment: an experiment is already running");
    if (m_link.state() != LinkState::Streaming)
        throw InputError(std::string("live experiment: the link is not streaming navdata "
                                     "(state: ") +
                         linkStateName(m_link.state()) + ")");
    m_plan = plan;
    m_controller.reset();
    m_failure.clear();
    m_samples = 0;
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
    m_link.takeOff();
    post(FlightMessage{"taking off"});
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
    recordControl(record);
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
    if (!m_navdataLog || m_phase == ExperimentPhase::Idle || m_phase == ExperimentPhase::Done)
        return;
    const protocol::NavdataDemo demo = sample.demo.value_or(protocol::NavdataDemo{});
    try {
        m_navdataLog->append(sample.receiveTime,
                             {double(sample.sequence), double(sample.state.bits()),
                              demo.altitudeM(), demo.vzMps(), double(demo.batteryPercent),
                              double(demo.ctrlStateWord())});
    } catch (const InputError&) {
        // Two samples at the same clock reading: the log keeps the first.
    }
}

void FlightEngine::abortExperiment(const std::string& reason, double now)
{
    if (m_phase != ExperimentPhase::TakingOff && m_phase != ExperimentPhase::Running) {
        m_link.land(now);
        return;
    }
    if (m_controller)
        m_controller->abort(reason);
    else
        m_failure = reason;
    post(FlightMessage{"aborted: " + reason + "; landing"});
    finishExperiment(now);
}

void FlightEngine::finishExperiment(double now)
{
    m_controlTicks.stop();
    m_link.land(now);
    m_phase = ExperimentPhase::Done;
    FlightOutcome outcome;
    outcome.aborted = !m_failure.empty() ||
                      (m_controller && m_controller->state() == live::ExperimentState::Aborted);
    outcome.reason =
        !m_failure.empty() ? m_failure : (m_controller ? m_controller->abortReason() : "");
    outcome.controllerSamples = m_samples;
    outcome.timing = timing();
    if (m_recording) {
        try {
            if (m_recording->sampleCount() >= 2) {
                m_recording->finalize(m_plan.recordingBase + ".mat");
                outcome.recordedFile = m_plan.recordingBase + ".mat";
            } else {
                m_recording->flush();
            }
            m_navdataLog->flush();
            writeTickFile(m_plan.recordingBase + "-ticks.csv", m_controlTicks);
            writeTimingFile(m_plan.recordingBase + "-timing.json", outcome);
        } catch (const InputError& error) {
            post(FlightMessage{std::string("recording: ") + error.what()});
        }
    }
    post(outcome);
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
