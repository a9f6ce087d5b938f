#pragma once
/// \file Network facts of the AR.Drone 2.0 (SDK 2.0 defaults), for the link and the emulator.
#include <cstdint>

namespace ardrone::protocol {

/// The drone's address on its own Wi-Fi network.
constexpr const char* kDefaultDroneAddress = "192.168.1.1";
/// UDP, drone -> client: navdata.
constexpr std::uint16_t kNavdataPort = 5554;
/// UDP, client -> drone: AT commands.
constexpr std::uint16_t kAtPort = 5556;
/// TCP: H.264 video (not used by the workbench).
constexpr std::uint16_t kVideoPort = 5555;
/// TCP: configuration dump (not used by the workbench).
constexpr std::uint16_t kControlPort = 5559;

/// Bytes a client sends to drone:5554 to start (or keep) the navdata stream.
constexpr std::uint8_t kNavdataWakeUp[4] = {0x01, 0x00, 0x00, 0x00};

/// Period at which a client sends commands [ms].
constexpr int kCommandPeriodMs = 30;
/// The drone's com watchdog: without commands for this long it sets state bit 30 and hovers
/// where it is until AT*COMWDG or new commands arrive; it does not land by itself [ms].
constexpr int kComWatchdogMs = 2000;
/// Navdata rate in demo mode [Hz] (about 15) and in full mode [Hz] (about 200).
constexpr double kDemoNavdataRateHz = 15.0;
constexpr double kFullNavdataRateHz = 200.0;
/// Vertical speed commanded by gaz = 1 with the indoor default control:control_vz_max [mm/s].
constexpr double kDefaultControlVzMaxMmPerS = 700.0;

} // namespace ardrone::protocol
