// `ardrone-lab fly`: the handout's height experiment flown headless, with the same flight engine
// (on its own thread) as the Live drone panel: take off, the steps under k_p, land, record.
#include "app/cli/cli_values.h"
#include "app/cli/commands.h"
#include "app/link/flight_session.h"
#include "core/common/error.h"
#include "core/common/format.h"
#include "core/flight/flight_summary.h"
#include "core/flight/recording_outputs.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QEventLoop>

#include <nlohmann/json.hpp>

#include <atomic>
#include <csignal>
#include <functional>
#include <memory>
#include <optional>
#include <ostream>
#include <sstream>

namespace ardrone::cli {

namespace {

constexpr double kMaxFlightSeconds = 600.0; ///< [s], longer than a battery
constexpr double kMaxFlightHeight = 10.0;   ///< [m], an indoor lab
constexpr double kMaxConnectSeconds = 300.0;

std::atomic<bool> g_interrupted{false};

void onInterrupt(int)
{
    g_interrupted = true;
}

constexpr double kLandingWait = 15.0; ///< s to see the drone on the ground after the flight
/// s of land commands sent after the flight while no navdata shows the drone.
constexpr double kBlindLandingCommands = 2.0;

struct FlyOptions {
    link::UdpLinkConfig link;
    flight::ExperimentPlan plan;
    double connectTimeout = 5.0; ///< [s]
    bool json = false;
};

FlyOptions parseOptions(const CliArgs& args)
{
    FlyOptions options;
    const std::string address = args.text("address", protocol::kDefaultDroneAddress);
    options.link.droneAddress = QHostAddress(QString::fromStdString(address));
    if (options.link.droneAddress.isNull())
        throw InputError("--address: '" + address + "' is not an IP address");
    if (options.link.droneAddress.isLoopback())
        options.link.localAddress = QHostAddress::LocalHost;
    options.link.navdataPort = args.port("navdata-port", protocol::kNavdataPort);
    options.link.atPort = args.port("at-port", protocol::kAtPort);
    if (!args.has("kp"))
        throw InputError("--kp is required (the proportional gain, e.g. --kp 2.4)");
    if (!args.has("steps"))
        throw InputError("--steps is required (e.g. --steps 5:1.0,15:0.25)");
    if (!args.has("record"))
        throw InputError("--record BASE is required (writes BASE.mat, BASE.csv, "
                         "BASE-navdata.csv)");
    auto& controller = options.plan.controller;
    controller.kp = args.number("kp", 0.0);
    controller.steps = parseStepsOption(args.text("steps"), "--steps");
    controller.duration = args.number("duration", 30.0);
    controller.limits.maxHeight = args.number("max-height", controller.limits.maxHeight);
    controller.limits.maxCommand = args.number("max-command", controller.limits.maxCommand);
    options.plan.recordingBase = args.text("record");
    options.connectTimeout = args.number("connect-timeout", options.connectTimeout);
    options.json = args.has("json");
    live::validate(controller);
    return options;
}

/// Runs the event loop until `done()` or `seconds` pass; Ctrl-C calls `interrupted` once.
bool runUntil(const std::function<bool()>& done, double seconds,
              const std::function<void()>& interrupted)
{
    QElapsedTimer clock;
    clock.start();
    bool reported = false;
    while (!done() && double(clock.elapsed()) < seconds * 1000.0) {
        QCoreApplication::processEvents(QEventLoop::WaitForMoreEvents, 20);
        if (g_interrupted && !reported && interrupted) {
            reported = true;
            interrupted();
        }
    }
    return done();
}

bool droneFlying(const link::FlightSession& session)
{
    const auto sample = session.snapshot().lastSample;
    return sample && sample->state.flying();
}

/// No navdata, or the drone does not hear us: a landing cannot be seen or commanded.
bool blind(flight::LinkState state)
{
    return state == flight::LinkState::Lost || state == flight::LinkState::Unheard;
}

void printSummary(const flight::FlightOutcome& outcome, const flight::LinkStatistics& statistics,
                  bool json, std::ostream& out)
{
    if (json) {
        nlohmann::json summary = flight::outcomeJson(outcome);
        summary["link"] = flight::linkJson(statistics);
        out << summary.dump(2) << "\n";
        return;
    }
    out << (outcome.aborted ? "aborted: " + outcome.reason : std::string("flown")) << "; "
        << outcome.controllerSamples << " controller samples\n";
    for (const std::string& line : flight::timingLines(outcome.timing))
        out << line << "\n";
    for (const std::string& line : flight::linkLines(statistics))
        out << line << "\n";
    if (!outcome.recordedFile.empty())
        out << "recording: " << outcome.recordedFile << "\n";
}

/// Waits for demo navdata from a drone that hears us; the exit code and stderr line when none.
std::optional<int> connect(const link::FlightSession& session, const FlyOptions& options,
                           std::ostream& err)
{
    const auto ready = [&] {
        const flight::FlightSnapshot snapshot = session.snapshot();
        return g_interrupted || snapshot.linkState == flight::LinkState::Unheard ||
               (snapshot.linkState == flight::LinkState::Streaming && snapshot.lastSample &&
                !snapshot.lastSample->state.comWatchdog());
    };
    const bool done = runUntil(ready, options.connectTimeout, {});
    const flight::LinkState state = session.snapshot().linkState;
    if (g_interrupted) {
        err << "ardrone-lab fly: flight aborted: interrupted (Ctrl-C) before take-off\n";
        return kExitFlightAborted;
    }
    if (done && state != flight::LinkState::Unheard)
        return std::nullopt;
    if (state == flight::LinkState::Unheard || state == flight::LinkState::Streaming)
        err << "ardrone-lab fly: flight aborted: " << flight::kCommandsUnheardReason
            << " (our AT commands go " << session.commandPath().toStdString() << ")\n";
    else
        err << "ardrone-lab fly: flight aborted: no demo navdata from "
            << options.link.droneAddress.toString().toStdString() << ":" << options.link.navdataPort
            << " within " << formatNumber(options.connectTimeout)
            << " s (is the drone on and this computer on its Wi-Fi?)\n";
    return kExitFlightAborted;
}

/// After the flight: waits until the drone reports it is down; without navdata, or with a drone
/// that does not hear us, the engine keeps commanding the landing for a while. Warnings on
/// stderr when the landing could not be confirmed.
void waitForLanding(link::FlightSession& session, std::ostream& err)
{
    QElapsedTimer sinceBlind;
    const auto settled = [&] {
        if (!blind(session.snapshot().linkState)) {
            sinceBlind.invalidate();
            return !droneFlying(session);
        }
        if (!sinceBlind.isValid())
            sinceBlind.start();
        return double(sinceBlind.elapsed()) > kBlindLandingCommands * 1000.0;
    };
    runUntil(settled, kLandingWait, {});
    const flight::LinkState state = session.snapshot().linkState;
    if (state == flight::LinkState::Lost)
        err << "ardrone-lab fly: warning: no navdata, the landing could not be confirmed (land "
               "commands were sent for "
            << kBlindLandingCommands << " s); check the drone\n";
    else if (state == flight::LinkState::Unheard)
        err << "ardrone-lab fly: warning: the drone does not receive our land commands; it hovers "
               "on its com watchdog: land it with the program that holds it, or by hand\n";
    else if (droneFlying(session))
        err << "ardrone-lab fly: warning: the drone still reported flying " << kLandingWait
            << " s after the flight; land it by hand\n";
}

/// The exit code of a flown (or aborted) flight, with its one stderr line.
int finish(const flight::FlightOutcome& outcome, const link::FlightSession& session,
           std::ostream& err)
{
    std::string errors;
    for (const std::string& error : outcome.recordingErrors)
        if (outcome.reason.find(error) == std::string::npos)
            errors += (errors.empty() ? "" : "; ") + error;
    const bool recordingAbort =
        outcome.aborted && outcome.reason.rfind(flight::kRecordingFailedPrefix, 0) == 0;
    if (outcome.aborted) {
        err << "ardrone-lab fly: flight aborted: " << outcome.reason;
        if (outcome.reason == flight::kCommandsUnheardReason)
            err << " (our AT commands go " << session.commandPath().toStdString() << ")";
        if (!errors.empty())
            err << "; recording: " << errors;
        if (!outcome.recordedFile.empty())
            err << "; kept: " << outcome.recordedFile;
        err << "\n";
        return recordingAbort ? kExitBadInput : kExitFlightAborted;
    }
    if (!errors.empty()) {
        err << "ardrone-lab fly: recording: " << errors << "\n";
        return kExitBadInput;
    }
    return kExitSuccess;
}

int run(const CliArgs& args, std::ostream& out, std::ostream& err)
{
    const FlyOptions options = parseOptions(args);
    // Every output proven writable before the drone is even asked for navdata.
    flight::requireWritableOutputs(options.plan.recordingBase);
    std::ostream& progress = options.json ? err : out;
    std::unique_ptr<QCoreApplication> application;
    int argc = 1;
    char name[] = "ardrone-lab";
    char* argv[] = {name, nullptr};
    if (!QCoreApplication::instance())
        application = std::make_unique<QCoreApplication>(argc, argv);

    link::FlightSession session(options.link);
    std::optional<flight::FlightOutcome> outcome;
    std::optional<QString> rejected;
    QObject::connect(&session, &link::FlightSession::message,
                     [&](const QString& text) { progress << text.toStdString() << std::endl; });
    QObject::connect(&session, &link::FlightSession::alert, [&](const QString& text, bool) {
        progress << "warning: " << text.toStdString() << std::endl;
    });
    QObject::connect(&session, &link::FlightSession::experimentFinished,
                     [&](const flight::FlightOutcome& result) { outcome = result; });
    QObject::connect(&session, &link::FlightSession::experimentRejected,
                     [&](const QString& reason) { rejected = reason; });
    if (!session.open())
        throw InputError(session.openError().toStdString());
    g_interrupted = false;
    std::signal(SIGINT, onInterrupt);
    std::signal(SIGTERM, onInterrupt);
    if (const std::optional<int> failed = connect(session, options, err))
        return *failed;
    progress << "streaming navdata from " << options.link.droneAddress.toString().toStdString()
             << ":" << options.link.navdataPort << std::endl;
    session.startExperiment(options.plan);
    const double flightLimit =
        options.plan.takeoffTimeout + options.plan.controller.duration + kLandingWait;
    runUntil([&] { return outcome || rejected; }, flightLimit,
             [&] { session.abortExperiment(QStringLiteral("interrupted (Ctrl-C)")); });
    if (rejected)
        throw InputError(rejected->toStdString());
    if (!outcome) {
        session.abortExperiment(QStringLiteral("the flight did not end in time"));
        runUntil([&] { return bool(outcome); }, 1.0, {});
    }
    std::ostringstream warnings;
    waitForLanding(session, warnings);
    const flight::LinkStatistics statistics = session.snapshot().statistics;
    session.close();
    if (!outcome) {
        err << "ardrone-lab fly: flight aborted: the engine did not report the end of the flight\n";
        return kExitFlightAborted;
    }
    printSummary(*outcome, statistics, options.json, out);
    err << warnings.str();
    return finish(*outcome, session, err);
}

} // namespace

const Command flyCommand = {
    "fly",
    "fly a height experiment on a drone (or the emulator) headless and record it",
    "--kp K --steps T:H,... --record BASE [--address ADDR] [--duration S] [--json]",
    {valueOption("address", "ADDR", "the drone's address (default 192.168.1.1)"),
     numberOption("navdata-port", "P", "the drone's navdata UDP port (default 5554)",
                  domains::port()),
     numberOption("at-port", "P", "the drone's AT command UDP port (default 5556)",
                  domains::port()),
     numberOption("kp", "K", "proportional gain k_p (required)", domains::gain()),
     valueOption("steps", "T:H,...", "first step absolute, then cumulative, e.g. 5:1.0,15:0.25"),
     numberOption("duration", "S", "experiment length after take-off (default 30 s)",
                  positiveUpTo(kMaxFlightSeconds, "s")),
     numberOption("max-height", "M", "abort and land above this height (default 2.5 m)",
                  positiveUpTo(kMaxFlightHeight, "m")),
     numberOption("max-command", "C", "limit of |gaz| (default 1)", positiveUpTo(1.0)),
     valueOption("record", "BASE",
                 "writes BASE.mat, BASE.csv, BASE-navdata.csv, "
                 "BASE-ticks.csv, BASE-timing.json (required)"),
     numberOption("connect-timeout", "S", "give up without navdata after S s (default 5)",
                  positiveUpTo(kMaxConnectSeconds, "s")),
     flagOption("json", "print the summary as JSON (progress goes to stderr)")},
    &run};

} // namespace ardrone::cli
