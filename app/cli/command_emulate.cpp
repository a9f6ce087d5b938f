// `ardrone-lab emulate`: a fake AR.Drone 2.0 on loopback (or any address) for the live panel.
#include "app/cli/commands.h"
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

double percentOption(const CliArgs& args, const std::string& name, double fallback = 0.0)
{
    const double value = args.number(name, fallback);
    if (value < 0.0 || value > 100.0)
        throw InputError("--" + name + ": " + std::to_string(value) +
                         " is not a percentage 0..100");
    return value;
}

/// A time in seconds, >= 0 when given; `fallback` (< 0: never) when absent.
double timeOption(const CliArgs& args, const std::string& name, double fallback)
{
    if (!args.has(name))
        return fallback;
    const double value = args.number(name, fallback);
    if (!(value >= 0.0) || !std::isfinite(value))
        throw InputError("--" + name + ": " + std::to_string(value) + " s must be >= 0");
    return value;
}

void readBatteryOptions(const CliArgs& args, emulator::EmulatorConfig& drone)
{
    drone.initialBattery = percentOption(args, "battery", drone.initialBattery);
    const double drain = args.number("battery-drain", drone.batteryDrainFlying);
    if (!(drain >= 0.0 && drain <= 100.0))
        throw InputError("--battery-drain: " + std::to_string(drain) + " %/s is outside 0..100");
    // The idle drain keeps its default ratio to the flying drain.
    const emulator::EmulatorConfig defaults;
    drone.batteryDrainIdle = drain * defaults.batteryDrainIdle / defaults.batteryDrainFlying;
    drone.batteryDrainFlying = drain;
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
    config.lossPercent = percentOption(args, "loss");
    config.corruptPercent = percentOption(args, "corrupt");
    const double latency = args.number("latency", 0.0);
    if (latency < 0.0 || latency > 10000.0)
        throw InputError("--latency: " + std::to_string(latency) + " ms is outside 0..10000");
    config.latencyMs = int(latency);
    config.silentAfter = timeOption(args, "silent-after", -1.0);
    config.rebootAfter = timeOption(args, "reboot-after", -1.0);
    readBatteryOptions(args, config.drone);
    config.seed = unsigned(args.integer("seed", 1));
    const double duration = args.number("duration", 0.0);
    if (duration < 0.0)
        throw InputError("--duration must be >= 0 s (0: run until interrupted)");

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
    "a fake AR.Drone 2.0 on UDP (navdata, AT) flying the kit's vertical model",
    "[--bind ADDR] [--navdata-port P] [--at-port P] [--loss PCT] [--latency MS] "
    "[--reboot-after S] [--battery PCT] [--battery-drain PCT_PER_S]",
    {valueOption("bind", "ADDR", "address to listen on (default 127.0.0.1)"),
     valueOption("navdata-port", "P", "navdata UDP port (default 5554)"),
     valueOption("at-port", "P", "AT command UDP port (default 5556)"),
     valueOption("loss", "PCT", "drop this percentage of navdata packets"),
     valueOption("latency", "MS", "delay every navdata packet by MS milliseconds"),
     valueOption("corrupt", "PCT", "send this percentage of packets with a wrong checksum"),
     valueOption("silent-after", "S", "stop sending navdata after S seconds"),
     valueOption("reboot-after", "S", "power-cycle the drone after S seconds (lands, bootstrap)"),
     valueOption("battery", "PCT", "initial battery level (default 100)"),
     valueOption("battery-drain", "PCT_PER_S",
                 "battery drain in flight (default 0.1 %/s); below 20 % no take-off, at 10 % "
                 "the drone lands"),
     valueOption("seed", "N", "seed of the loss and corruption draws (default 1)"),
     valueOption("duration", "S", "stop after S seconds (default: until Ctrl-C)")},
    &run};

} // namespace ardrone::cli
