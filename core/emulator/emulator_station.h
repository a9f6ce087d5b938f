#pragma once
/// \file The emulated drone as a network station, without sockets or a clock of its own: it
/// takes the client's datagrams at given times, adds the injected faults (navdata loss, wrong
/// checksums, latency, silence, a reboot mid-flight) and hands out the navdata packets due at a
/// given time. The UDP emulator (app/emulator) drives it from the wall clock; the simulated-time
/// tests drive it from a simulated clock through an in-process network.
#include "core/emulator/drone_emulator.h"

#include <cstdint>
#include <deque>
#include <random>
#include <string_view>
#include <vector>

namespace ardrone::emulator {

struct StationFaults {
    double lossPercent = 0.0;    ///< navdata packets dropped [%]
    double corruptPercent = 0.0; ///< navdata packets sent with a wrong checksum [%]
    double latency = 0.0;        ///< every navdata packet arrives this much later [s]
    double silentAfter = -1.0;   ///< no navdata from this time on [s] (< 0: never)
    double rebootAfter = -1.0;   ///< the drone power-cycles at this time [s] (< 0: never)
    /// From this time on every AT datagram is ignored, as when another program holds the drone
    /// (its com watchdog fires 2 s later) [s] (< 0: never).
    double deafAfter = -1.0;
    double navdataPeriod = 0.065; ///< demo navdata period, about 15 Hz [s]
    unsigned seed = 1;            ///< loss/corruption draws (fixed: reproducible runs)
};

/// Validates the faults (InputError naming the field).
void validate(const StationFaults& faults);

/// A navdata packet leaving the station.
struct OutgoingPacket {
    double productionTime = 0.0; ///< its navdata period: t0 + n * navdataPeriod [s]
    double sendTime = 0.0;       ///< when it reaches the client (after the latency) [s]
    std::vector<std::uint8_t> bytes;
};

/// Navdata is produced at t0 + n * navdataPeriod from t0, the drone's first plant step at or
/// after the first ping (absolute times: no drift). A period that falls in a silence (silentAfter,
/// setSilent) produces nothing (the sequence number does not advance); a lost packet is produced
/// and dropped; a corrupted one has a byte of its checksum value flipped. rebootAfter power-cycles
/// the drone once; from deafAfter on the AT datagrams are dropped unread (counted in
/// ignoredDatagrams()).
class EmulatorStation {
public:
    EmulatorStation(const StationFaults& faults, const EmulatorConfig& drone);

    /// A client pinged the navdata port at `now` [s].
    void navdataPing(double now);
    /// One AT datagram arrived at `now` [s] from `sender` ("address:port").
    void atDatagram(std::string_view datagram, double now,
                    const std::string& sender = DroneEmulator::kDefaultSender);
    /// Advances the drone to `now`, produces the navdata packets of every period up to `now`
    /// (with loss, corruption, silence, reboot applied) and returns those whose send time
    /// (production time + latency) is <= now, oldest first.
    std::vector<OutgoingPacket> runDue(double now);
    /// The next time runDue has something to do (a navdata period or a delayed packet) [s].
    double nextDeadline() const;

    const DroneEmulator& drone() const { return m_drone; }
    DroneEmulator& drone() { return m_drone; }
    std::uint64_t droppedPackets() const { return m_dropped; }
    std::uint64_t corruptedPackets() const { return m_corrupted; }
    /// AT datagrams dropped because of deafAfter.
    std::uint64_t ignoredDatagrams() const { return m_ignored; }
    bool deafAt(double time) const
    {
        return m_faults.deafAfter >= 0.0 && time >= m_faults.deafAfter;
    }
    bool rebooted() const { return m_rebooted; }
    /// Goes silent now (or speaks again), independent of silentAfter.
    void setSilent(bool silent) { m_silent = silent; }
    bool silent() const { return m_silent; }
    const StationFaults& faults() const { return m_faults; }

private:
    bool rebootPending() const { return m_faults.rebootAfter >= 0.0 && !m_rebooted; }
    bool silentAt(double time) const;
    /// Advances the drone to `time`, power-cycling it on the way if rebootAfter is passed.
    void advanceDroneTo(double time);
    /// Produces the packets of every period up to `now` into m_inFlight.
    void produceUpTo(double now);
    void produce(double productionTime);

    StationFaults m_faults;
    DroneEmulator m_drone;
    std::mt19937 m_random;
    std::uniform_real_distribution<double> m_uniform{0.0, 100.0};
    std::deque<OutgoingPacket> m_inFlight; ///< produced, waiting for their latency
    double m_nextNavdata = -1.0;           ///< < 0: no client yet
    double m_scheduleStart = 0.0;          ///< t0, the first plant step at or after the ping [s]
    std::uint64_t m_periodIndex = 0;       ///< n of m_nextNavdata
    bool m_silent = false;
    bool m_rebooted = false;
    std::uint64_t m_dropped = 0;
    std::uint64_t m_corrupted = 0;
    std::uint64_t m_ignored = 0;
};

} // namespace ardrone::emulator
