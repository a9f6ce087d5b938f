// `ardrone-lab emulate`: a fake AR.Drone 2.0 on loopback (or any address) for the live panel.
#include "app/cli/commands.h"
#include "app/emulator/emulator_dynamics.h"
#include "app/emulator/emulator_server.h"
#include "core/common/error.h"

#include <QCoreApplication>
#include <QTimer>

#include <cmath>
#include <csignal>
#include <ostream>

namespace ardrone::cli {

namespace {

void quitOnSignal(int)
{
    QCoreApplication::quit();
}

/// [s]: about 11.6 days, longer than any emulated flight.
constexpr double kMaxSeconds = 1e6;

/// A time in seconds (domain-checked) when given; `fallback` (< 0: never) when absent.
double timeOption(const CliArgs& args, const std::string& name, double fallback)
{
    return args.has(name) ? args.number(name, fallback) : fallback;
}

void readBatteryOptions(const CliArgs& args, emulator::EmulatorConfig& drone)
{
    drone.initialBattery = args.number("battery", drone.initialBattery);
    const double drain = args.number("battery-drain", drone.batteryDrainFlying);
    // The idle drain keeps its default ratio to the flying drain.
    const emulator::EmulatorConfig defaults;
    drone.batteryDrainIdle = drain * defaults.batteryDrainIdle / defaults.batteryDrainFlying;
    drone.batteryDrainFlying = drain;
}

/// --freeze-at S --freeze-for S: the navdata height held for that span (both or neither).
void readFreezeOptions(const CliArgs& args, emulator::AltimeterConfig& altimeter)
{
    if (args.has("freeze-at") != args.has("freeze-for"))
        throw InputError(args.has("freeze-at") ? "--freeze-at needs --freeze-for S (how long)"
                                               : "--freeze-for needs --freeze-at S (when)");
    altimeter.freezeAt = timeOption(args, "freeze-at", -1.0);
    altimeter.freezeFor = args.number("freeze-for", 0.0);
}

int run(const CliArgs& args, std::ostream& out, std::ostream&)
{
    app::EmulatorServerConfig config;
    const std::string bind = args.text("bind", "127.0.0.1");
    config.bindAddress = QHostAddress(QString::fromStdString(bind));
    if (config.bindAddress.isNull())
        throw InputError("--bind: '" + bind + "' is not an IP address");
    config.navdataPort = args.port("navdata-port", protocol::kNavdataPort);
    config.atPort = args.port("at-port", protocol::kAtPort);
    config.lossPercent = args.number("loss", 0.0);
    config.corruptPercent = args.number("corrupt", 0.0);
    config.latencyMs = int(args.number("latency", 0.0));
    config.silentAfter = timeOption(args, "silent-after", -1.0);
    config.rebootAfter = timeOption(args, "reboot-after", -1.0);
    config.deafAfter = timeOption(args, "deaf-after", -1.0);
    readBatteryOptions(args, config.drone);
    readFreezeOptions(args, config.drone.altimeter);
    config.dynamics = args.text("dynamics", "");
    if (args.has("dynamics") && config.dynamics.empty())
        throw InputError("--dynamics: give 'kit' or a model file (FILE.json)");
    // A model that cannot be read is exit 2 before any socket or event loop (the server reads
    // it again when it is made).
    emulator::EmulatorConfig probe = config.drone;
    app::applyDynamics(config.dynamics, probe);
    config.seed = unsigned(args.integer("seed", 1));
    const double duration = args.number("duration", 0.0);

    int argc = 1;
    char name[] = "ardrone-lab";
    char* argv[] = {name, nullptr};
    QCoreApplication application(argc, argv);
    app::EmulatorServer server(config);
    QObject::connect(&server, &app::EmulatorServer::log,
                     [&out](const QString& line) { out << line.toStdString() << std::endl; });
    if (!server.start())
        throw InputError(server.errorString().toStdString());
    std::signal(SIGINT, quitOnSignal);
    std::signal(SIGTERM, quitOnSignal);
    if (duration > 0.0)
        QTimer::singleShot(int(duration * 1000.0), &application, &QCoreApplication::quit);
    out << "press Ctrl-C to stop" << std::endl;
    const int code = QCoreApplication::exec();
    server.stop();
    return code;
}

} // namespace

const Command emulateCommand = {
    "emulate",
    "a fake AR.Drone 2.0 on UDP (navdata, AT) flying the drone's identified vertical model",
    "[--bind ADDR] [--navdata-port P] [--at-port P] [--dynamics kit|FILE.json] [--loss PCT] "
    "[--latency MS] [--freeze-at S --freeze-for S] [--reboot-after S] [--deaf-after S] "
    "[--battery PCT] [--battery-drain PCT_PER_S] [--seed N]",
    {valueOption("bind", "ADDR", "address to listen on (default 127.0.0.1)"),
     valueOption("dynamics", "kit|FILE.json",
                 "vertical model: 'kit' (the development kit's ssH) or an identified model "
                 "(identify --save-model; default data/inner-loop-osc-mode2.json, identified from "
                 "the course's flights, with its altimeter noise, stale navdata and dead bands; "
                 "data/inner-loop-osc.json: the one-resonance model)"),
     numberOption("navdata-port", "P", "navdata UDP port (default 5554)", domains::port()),
     numberOption("at-port", "P", "AT command UDP port (default 5556)", domains::port()),
     numberOption("loss", "PCT", "drop this percentage of navdata packets", domains::percent()),
     numberOption("latency", "MS", "delay every navdata packet by MS milliseconds",
                  numberIn(0.0, 10000.0, "ms")),
     numberOption("corrupt", "PCT", "send this percentage of packets with a wrong checksum",
                  domains::percent()),
     numberOption("silent-after", "S", "stop sending navdata after S seconds",
                  numberIn(0.0, kMaxSeconds, "s")),
     numberOption("reboot-after", "S", "power-cycle the drone after S seconds (lands, bootstrap)",
                  numberIn(0.0, kMaxSeconds, "s")),
     numberOption("deaf-after", "S",
                  "ignore every AT command from S seconds on (another program holding the "
                  "drone): its com watchdog fires 2 s later",
                  numberIn(0.0, kMaxSeconds, "s")),
     numberOption("battery", "PCT", "initial battery level (default 100)", domains::percent()),
     numberOption("battery-drain", "PCT_PER_S",
                  "battery drain in flight (default 0.1 %/s); below 20 % no take-off, at 10 % "
                  "the drone lands",
                  numberIn(0.0, 100.0, "%/s")),
     numberOption("freeze-at", "S",
                  "freeze the navdata height S seconds after the emulator started (with "
                  "--freeze-for), as the k_p 1.0 flight's 3.4 s freeze",
                  numberIn(0.0, kMaxSeconds, "s")),
     numberOption("freeze-for", "S", "length of the navdata freeze (with --freeze-at)",
                  numberIn(0.0, kMaxSeconds, "s")),
     numberOption("seed", "N", "seed of the loss, corruption and altimeter draws (default 1)",
                  wholeIn(0, 1000000000)),
     numberOption("duration", "S", "stop after S seconds (default 0: until Ctrl-C)",
                  numberIn(0.0, kMaxSeconds, "s"))},
    &run};

} // namespace ardrone::cli
