#pragma once
/// \file Who commands the emulated drone: AT commands counted by sender (the UDP source
/// "address:port"), and the moment a second program starts commanding it. A real AR.Drone obeys
/// any host on its Wi-Fi; two programs at once silently lose each other's commands, so the
/// emulator makes that visible: a log line and the navdata command-senders option
/// (core/protocol/navdata.h, emulator only).
#include "core/protocol/navdata.h"

#include <cstdint>
#include <string>
#include <vector>

namespace ardrone::emulator {

/// Two senders whose commands arrive within this window command the drone together [s].
constexpr double kSendersWindow = 1.0;
/// Senders remembered (the most recent); a flood from many ports cannot grow the table.
constexpr std::size_t kMaxTrackedSenders = 16;

struct SenderRecord {
    std::string sender;         ///< "address:port"
    std::uint64_t commands = 0; ///< well-formed AT commands received from it
    double lastCommand = 0.0;   ///< [s]
};

class CommandSenders {
public:
    /// `commands` well-formed AT commands from `sender` arrived at `now` [s] (0 commands: a
    /// datagram without one, which does not count as commanding).
    void note(const std::string& sender, std::size_t commands, double now);
    /// The senders whose last command is within kSendersWindow of `now`, most recent first.
    std::vector<SenderRecord> commanding(double now) const;
    /// Every sender remembered, most recent first.
    std::vector<SenderRecord> all() const;
    /// Once per episode: "two programs are commanding this drone: A:port and B:port" when a
    /// second sender starts commanding within the window; empty otherwise.
    std::string takeConflictReport();
    /// The navdata option for `now`.
    protocol::NavdataSenders navdataOption(double now) const;
    void clear();

private:
    std::vector<SenderRecord> m_senders; ///< most recent last
    bool m_conflict = false;             ///< two or more commanding, already reported
    std::string m_report;
};

/// "A:port and B:port" ("A, B and C", "A, B, C and 2 more"): the senders of the navdata
/// option's text, most recent first; empty for fewer than two.
std::string sendersListText(const std::vector<SenderRecord>& commanding);

} // namespace ardrone::emulator
