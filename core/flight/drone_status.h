#pragma once
/// \file What the drone reports, in words, for the Live panel's Flight box and Link row and for
/// `fly`'s messages: from navdata only, never from what the workbench asked for.
#include "core/flight/link_types.h"

#include <optional>
#include <string>

namespace ardrone::flight {

/// "landed", "taking off", "flying", "hovering", "landing", "EMERGENCY (motors cut)",
/// "bootstrap (no telemetry yet)" or "state N"; then ", com watchdog: no commands arrive" when
/// bit 30 is set and ", battery too low to fly" when the low-battery bit is.
std::string droneStateText(const NavdataSample& sample);

/// The Link row: the link state's name; with the emulator's command-senders option reporting
/// two or more programs, "; " and protocol::commandSendersText.
std::string linkStatusText(LinkState state, const std::optional<NavdataSample>& last);

/// The link state or the drone's report calls for attention (shown in the error colour): link
/// lost, commands not arriving, a second program commanding, an emergency.
bool linkNeedsAttention(LinkState state, const std::optional<NavdataSample>& last);

/// Two or more programs command the drone (the emulator's command-senders option).
bool secondProgramCommanding(const std::optional<NavdataSample>& last);

} // namespace ardrone::flight
