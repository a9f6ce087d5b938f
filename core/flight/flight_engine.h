#pragma once
/// \file One flight engine for the Live drone panel and the `fly` command: the link (navdata,
/// commands every 30 ms, loss detection) and the height experiment (k_p at Ts = 0.065 s on
/// absolute deadlines, saturation, height and command limits, abort and land), with a crash-safe
/// recording and the timing of every controller tick. Qt-free and clock-free: every call takes
/// the time, so the program runs it on its own thread from a steady clock and the tests run it
/// in simulated time.
#include "core/flight/command_follow_up.h"
#include "core/flight/link_session.h"
#include "core/live/height_experiment.h"

#include <memory>
#include <string>
#include <variant>
#include <vector>

namespace ardrone::io {
class RecordingWriter;
}

namespace ardrone::flight {

struct ExperimentPlan {
    live::LiveExperimentConfig controller;
    /// Recording paths without extension: BASE.csv (written as it flies, flushed every second),
    /// BASE.mat (the lab's layout, at the end), BASE-navdata.csv (every navdata sample with the
    /// drone's sequence and the local receive time), BASE-ticks.csv (planned and actual time
    /// of every controller tick), BASE-timing.json. Every one is proven writable before take-off
    /// (recording_outputs.h). Empty: no recording.
    std::string recordingBase;
    double takeoffTimeout = 10.0; ///< s to reach flight after the take-off command
};

enum class ExperimentPhase { Idle, TakingOff, Running, Done };

/// "idle", "taking off", "running", "done".
const char* experimentPhaseName(ExperimentPhase phase);

/// The timing of a flight: the controller's ticks and the command stream.
struct FlightTiming {
    TickTimingSummary controller; ///< planned vs actual of every k_p tick
    TickTimingSummary commands;   ///< the 30 ms cycle; longestGapMs covers every AT datagram
};

/// One controller tick as flown.
struct ControlRecord {
    double engineTime = 0.0; ///< when it ran, on the engine clock [s]
    double time = 0.0;       ///< k Ts since the experiment start [s]
    double reference = 0.0;  ///< h_ref [m]
    double height = 0.0;     ///< measured h [m]
    double command = 0.0;    ///< gaz sent [normalized]
    bool saturated = false;
};

/// How an experiment ended.
struct FlightOutcome {
    bool aborted = false;
    std::string reason;       ///< why it aborted (empty when flown)
    std::string recordedFile; ///< BASE.mat, empty without recording or with < 2 samples
    /// Outputs that could not be written, each "cannot write ... (reason)"; a write that fails
    /// while flying also aborts the flight. What was written stays readable (the CSV up to the
    /// failure; BASE.mat from it when it can be written).
    std::vector<std::string> recordingErrors;
    long controllerSamples = 0;
    FlightTiming timing;
};

/// The abort reason of a flight whose recording could not be written starts with this.
constexpr const char* kRecordingFailedPrefix = "the recording failed: ";

struct FlightMessage {
    std::string text;
    /// The drone does not do what we asked, another program commands it or the recording
    /// failed: shown in the error colour.
    bool alert = false;
    /// The drone does not follow Land or Take off: the panel offers EMERGENCY STOP with it.
    bool offerEmergency = false;
};

/// What happened since the last takeEvents(), oldest first.
using FlightEvent =
    std::variant<NavdataSample, ControlRecord, LinkState, FlightMessage, FlightOutcome>;

/// What the GUI shows at a glance.
struct FlightSnapshot {
    LinkState linkState = LinkState::Closed;
    LinkStatistics statistics;
    std::optional<NavdataSample> lastSample;
    ExperimentPhase phase = ExperimentPhase::Idle;
    long controllerSamples = 0;
    double engineTime = 0.0; ///< [s]
};

class FlightEngine {
public:
    FlightEngine(LinkConfig link, DatagramSink& sink, FollowUpConfig followUp = {});
    ~FlightEngine();
    FlightEngine(const FlightEngine&) = delete;
    FlightEngine& operator=(const FlightEngine&) = delete;

    void open(double now);
    /// Lands first if an experiment runs (the command goes out now), then closes the link.
    void close(double now);
    void receiveNavdata(const std::uint8_t* data, std::size_t size, double now);
    /// A datagram from another sender than the drone reached the navdata port (counted only).
    void noteForeignDatagram() { m_link.noteForeignDatagram(); }
    /// Runs what is due at `now` (command cycle, controller tick, loss, take-off and follow-up
    /// checks); returns the next deadline [s].
    double runDue(double now);

    /// Take off and hover; the drone must report taking off or flying within the follow-up's
    /// time, else an alert says so (the command keeps going out).
    void takeOff(double now);
    void land(double now);
    void emergency(double now);
    /// Starts the experiment (takes off first when the drone is on the ground). InputError on a
    /// bad plan, an output that cannot be written (nothing is created then), a link that does
    /// not stream, a drone that reports its com watchdog, or an experiment already running.
    /// While it runs, the com-watchdog bit (LinkState::Unheard) aborts it with
    /// kCommandsUnheardReason.
    void startExperiment(const ExperimentPlan& plan, double now);
    /// Aborts the experiment (if any) and lands; the land command goes out now.
    void abortExperiment(const std::string& reason, double now);

    ExperimentPhase phase() const { return m_phase; }
    const LinkSession& link() const { return m_link; }
    const CommandFollowUp& followUp() const { return m_followUp; }
    FlightSnapshot snapshot(double now) const;
    /// The timing of the current (or last) experiment, from its first controller tick on.
    FlightTiming timing() const;
    std::vector<FlightEvent> takeEvents();

private:
    void checkTakeoff(double now);
    void beginExperiment(double now);
    void controlTick(long sample, double now);
    void recordControl(const ControlRecord& record);
    void logNavdata(const NavdataSample& sample);
    void finishExperiment(double now);
    /// Writes BASE.mat, BASE-ticks.csv and BASE-timing.json, each on its own: one failure
    /// does not cost the others.
    void writeRecording(FlightOutcome& outcome);
    void post(FlightEvent event);
    void noteLinkState();
    /// The checks every navdata sample and every run makes: commands not arriving, follow-up
    /// of Land and Take off, a second program.
    void watchDrone(double now);
    bool active() const
    {
        return m_phase == ExperimentPhase::TakingOff || m_phase == ExperimentPhase::Running;
    }
    /// Land goes out now and is watched.
    void commandLand(double now);

    LinkSession m_link;
    CommandFollowUp m_followUp;
    bool m_secondProgramReported = false;
    ExperimentPlan m_plan;
    std::unique_ptr<live::HeightExperimentController> m_controller;
    std::unique_ptr<io::RecordingWriter> m_recording;
    std::unique_ptr<io::RecordingWriter> m_navdataLog;
    TickSchedule m_controlTicks;
    ExperimentPhase m_phase = ExperimentPhase::Idle;
    double m_takeoffStart = 0.0;
    long m_samples = 0;
    double m_lastNavdataLogged = -1.0; ///< receive time of the last navdata log row [s]
    std::string m_failure;
    std::string m_recordingFailure; ///< the write that failed while flying (empty: none)
    std::vector<FlightEvent> m_events;
};

} // namespace ardrone::flight
