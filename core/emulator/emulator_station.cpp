#include "core/emulator/emulator_station.h"

#include "core/common/error.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace ardrone::emulator {

namespace {
constexpr double kTimeEpsilon = 1e-9; ///< a period is due when its time <= now + this [s]
/// Offset of the checksum option's u32 value from the end of a packet [bytes].
constexpr std::size_t kChecksumValueFromEnd = 4;
constexpr std::uint8_t kCorruptionMask = 0x5A;

void requirePercent(double value, const char* field)
{
    if (!(value >= 0.0 && value <= 100.0))
        throw InputError(std::string("station: ") + field + " " + std::to_string(value) +
                         " is outside 0..100 %");
}

void requireFinite(double value, const char* field)
{
    if (!std::isfinite(value))
        throw InputError(std::string("station: ") + field + " is not a finite number");
}
} // namespace

void validate(const StationFaults& faults)
{
    requirePercent(faults.lossPercent, "lossPercent");
    requirePercent(faults.corruptPercent, "corruptPercent");
    requireFinite(faults.latency, "latency");
    if (faults.latency < 0.0)
        throw InputError("station: latency " + std::to_string(faults.latency) + " s is negative");
    requireFinite(faults.silentAfter, "silentAfter");
    requireFinite(faults.rebootAfter, "rebootAfter");
    requireFinite(faults.deafAfter, "deafAfter");
    if (!(faults.navdataPeriod > 0.0) || !std::isfinite(faults.navdataPeriod))
        throw InputError("station: navdataPeriod " + std::to_string(faults.navdataPeriod) +
                         " s must be > 0");
}

EmulatorStation::EmulatorStation(const StationFaults& faults, const EmulatorConfig& drone)
    : m_faults(faults), m_drone(drone), m_random(faults.seed)
{
    validate(faults);
}

void EmulatorStation::navdataPing(double now)
{
    produceUpTo(now);
    m_drone.navdataRequested();
    if (m_nextNavdata < 0.0) {
        // The drone's control loop produces the navdata: the first packet at its next plant step
        // after the ping, then every period, t0 + n * period (on the steps when the period is a
        // whole number of them: 65 ms = 13 steps of 5 ms). So a packet shows the height of its
        // own instant, and a command that follows it within a step acts from that step, at
        // whatever instant the client pinged.
        m_scheduleStart = m_drone.nextStepAtOrAfter(now);
        m_periodIndex = 0;
        m_nextNavdata = m_scheduleStart;
    }
}

void EmulatorStation::atDatagram(std::string_view datagram, double now, const std::string& sender)
{
    produceUpTo(now); // the packets of earlier periods show the drone before this command
    if (deafAt(now)) {
        ++m_ignored;
        return;
    }
    m_drone.receiveAtDatagram(datagram, now, sender);
}

std::vector<OutgoingPacket> EmulatorStation::runDue(double now)
{
    produceUpTo(now);
    std::vector<OutgoingPacket> due;
    while (!m_inFlight.empty() && m_inFlight.front().sendTime <= now + kTimeEpsilon) {
        due.push_back(std::move(m_inFlight.front()));
        m_inFlight.pop_front();
    }
    return due;
}

double EmulatorStation::nextDeadline() const
{
    double deadline = std::numeric_limits<double>::infinity();
    if (m_nextNavdata >= 0.0)
        deadline = m_nextNavdata;
    if (!m_inFlight.empty())
        deadline = std::min(deadline, m_inFlight.front().sendTime);
    if (rebootPending())
        deadline = std::min(deadline, m_faults.rebootAfter);
    return deadline;
}

bool EmulatorStation::silentAt(double time) const
{
    return m_silent || (m_faults.silentAfter >= 0.0 && time >= m_faults.silentAfter);
}

void EmulatorStation::advanceDroneTo(double time)
{
    if (rebootPending() && m_faults.rebootAfter <= time + kTimeEpsilon) {
        m_drone.advanceTo(m_faults.rebootAfter);
        m_drone.reboot();
        m_rebooted = true;
    }
    m_drone.advanceTo(time);
}

void EmulatorStation::produceUpTo(double now)
{
    while (m_nextNavdata >= 0.0 && m_nextNavdata <= now + kTimeEpsilon) {
        const double productionTime = m_nextNavdata;
        advanceDroneTo(productionTime);
        if (!silentAt(productionTime))
            produce(productionTime);
        ++m_periodIndex;
        // Absolute times, not a running sum: no drift however long the run.
        m_nextNavdata = m_scheduleStart + double(m_periodIndex) * m_faults.navdataPeriod;
    }
    advanceDroneTo(now);
}

void EmulatorStation::produce(double productionTime)
{
    OutgoingPacket packet;
    packet.bytes = m_drone.nextNavdataPacket();
    if (m_faults.lossPercent > 0.0 && m_uniform(m_random) < m_faults.lossPercent) {
        ++m_dropped;
        return;
    }
    if (m_faults.corruptPercent > 0.0 && m_uniform(m_random) < m_faults.corruptPercent &&
        packet.bytes.size() >= kChecksumValueFromEnd) {
        packet.bytes[packet.bytes.size() - kChecksumValueFromEnd] ^= kCorruptionMask;
        ++m_corrupted;
    }
    packet.productionTime = productionTime;
    packet.sendTime = productionTime + m_faults.latency;
    m_inFlight.push_back(std::move(packet));
}

} // namespace ardrone::emulator
