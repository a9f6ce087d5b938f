#pragma once
/// \file What the flight engine knows about its link to a drone: navdata samples, the link's
/// state and its quality figures. Qt-free: the GUI, the command line and the simulated-time
/// tests read the same values.
#include "core/protocol/navdata.h"

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace ardrone::flight {

/// One navdata sample as the workbench sees it.
struct NavdataSample {
    double receiveTime = 0.0;   ///< engine clock since open() [s]
    std::uint32_t sequence = 0; ///< the drone's navdata sequence number
    protocol::DroneState state;
    std::optional<protocol::NavdataDemo> demo; ///< absent in bootstrap mode
    /// Who commands the drone (the emulator's vendor option; a real drone does not send it).
    std::optional<protocol::NavdataSenders> senders;
};

enum class LinkState {
    Closed,     ///< not connected
    Connecting, ///< waiting for the first navdata packet
    Bootstrap,  ///< navdata flows without options; demo mode requested
    Streaming,  ///< demo navdata flows
    Lost,       ///< no navdata for longer than the loss timeout
    /// Navdata flows but the drone reports its com watchdog (bit 30) while we send steadily:
    /// our commands do not reach it (another program may hold it).
    Unheard
};

/// "closed", "connecting", "bootstrap", "streaming", "link lost", "commands not arriving".
const char* linkStateName(LinkState state);

/// Why a flight aborts when the drone reports its com watchdog while we send (LinkState::Unheard).
constexpr const char* kCommandsUnheardReason =
    "the drone is not receiving our commands (com watchdog); another program may be connected "
    "to it";

/// Link quality figures.
struct LinkStatistics {
    std::uint64_t accepted = 0;
    std::uint64_t rejected = 0; ///< all reasons
    std::array<std::uint64_t, protocol::kNavdataRejectCount> rejectedBy{};
    std::uint64_t missed = 0; ///< sequence gaps
    double packetRate = 0.0;  ///< accepted packets per second, from the last second of them [1/s]
    double lossPercent = 0.0; ///< (missed + rejected) / (accepted + missed + rejected) [%]
    double latencyMs = 0.0;   ///< CONFIG -> acknowledgement round trip [ms], 0 if unknown
    std::uint64_t commandsSent = 0;
    std::uint64_t commandDatagrams = 0;
    std::uint64_t demoRequests = 0; ///< navdata_demo CONFIGs sent (more than 1: the drone rebooted)
    /// Datagrams on the navdata port from another address:port than the drone's (ignored).
    std::uint64_t foreignDatagrams = 0;
};

/// Where the engine's datagrams go: UDP sockets in the program, an in-process network in the
/// simulated-time tests.
class DatagramSink {
public:
    virtual ~DatagramSink() = default;
    /// To the drone's navdata port (the wake-up bytes).
    virtual void sendNavdataRequest(const std::uint8_t* data, std::size_t size) = 0;
    /// One AT datagram to the drone's command port.
    virtual void sendAtDatagram(const std::string& datagram) = 0;
};

} // namespace ardrone::flight
