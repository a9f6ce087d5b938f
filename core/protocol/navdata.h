#pragma once
/// \file AR.Drone 2.0 navdata (UDP 5554, drone -> client): decoder, stream receiver, encoder.
///
/// Packet layout, every field little-endian:
///
///     offset  size  field
///     0       4     u32 header, always 0x55667788
///     4       4     u32 drone state (bit field, see DroneState)
///     8       4     u32 sequence number (increases by one per packet the drone sends)
///     12      4     u32 vision flag
///     16      ...   options, back to back, each:
///                     u16 tag, u16 size (counts this 4-byte option header), size-4 payload bytes
///
/// Known options: demo (tag 0, size 148, see NavdataDemo) and checksum (tag 0xFFFF, size 8,
/// payload u32 = sum of every byte of the packet before the checksum option, wrapping at 2^32;
/// it is the last option). All other options are listed by tag and size only, except one:
///
/// Command senders (tag 0xE5E1, EMULATOR ONLY: a vendor tag outside the SDK's 0..27 that a real
/// AR.Drone never sends; `ardrone-lab emulate` and the built-in emulator add it to every demo
/// packet). It says how many programs sent the drone AT commands within the last second, so a
/// client can tell that a second program is commanding the drone (see NavdataSenders).
///
/// The decoder never reads outside [data, data + size) and never allocates.
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace ardrone::protocol {

/// First u32 of every navdata packet.
constexpr std::uint32_t kNavdataHeader = 0x55667788u;
/// Bytes before the first option: header, state, sequence, vision flag.
constexpr std::size_t kNavdataHeaderSize = 16;
/// Bytes of an option header: u16 tag + u16 size.
constexpr std::size_t kOptionHeaderSize = 4;
/// Tag of the demo option.
constexpr std::uint16_t kDemoTag = 0x0000;
/// Size of the demo option as the drone sends it [bytes, header included].
constexpr std::uint16_t kDemoOptionSize = 148;
/// Smallest demo option the decoder accepts: header + the 40 bytes it reads (ctrl state ..
/// frame count); the 104 trailing bytes are deprecated detection fields [bytes].
constexpr std::uint16_t kDemoMinimumSize = 44;
/// Tag of the checksum option.
constexpr std::uint16_t kChecksumTag = 0xFFFF;
/// Size of the checksum option [bytes, header included].
constexpr std::uint16_t kChecksumOptionSize = 8;
/// Tag of the emulator-only command-senders option (see NavdataSenders).
constexpr std::uint16_t kSendersTag = 0xE5E1;
/// Longest text of the command-senders option [bytes].
constexpr std::size_t kMaxSendersText = 160;

/// The drone state word (navdata bytes 4..7). Bit numbers from the SDK's ARDRONE_*_MASK.
class DroneState {
public:
    enum Bit : unsigned {
        Flying = 0,          ///< 1 = flying, 0 = landed
        AltitudeControl = 4, ///< 1 = altitude control active
        CommandAck = 6,      ///< 1 = a CONFIG was received (cleared with AT*CTRL=seq,5,0)
        NavdataDemo = 10,    ///< 1 = only the demo option is sent
        Bootstrap = 11,      ///< 1 = bootstrap mode: no options are sent
        MotorProblem = 12,   ///< 1 = motor problem
        ComLost = 13,        ///< 1 = communication problem
        LowBattery = 15,     ///< 1 = battery too low to fly
        AnglesOutOfRange = 19,
        UltrasoundDeaf = 21, ///< 1 = ultrasound altimeter deaf
        Cutout = 22,         ///< 1 = cutout system detected
        CtrlWatchdog = 28,   ///< 1 = control loop late (> 5 ms)
        ComWatchdog = 30,    ///< 1 = no command for the com watchdog period
        Emergency = 31,      ///< 1 = emergency (motors cut)
    };

    constexpr DroneState() = default;
    constexpr explicit DroneState(std::uint32_t bits) : m_bits(bits) {}

    constexpr std::uint32_t bits() const { return m_bits; }
    constexpr bool test(Bit bit) const { return (m_bits >> unsigned(bit)) & 1u; }
    /// A copy with \p bit set to \p on.
    constexpr DroneState with(Bit bit, bool on = true) const
    {
        const std::uint32_t mask = std::uint32_t(1u) << unsigned(bit);
        return DroneState(on ? (m_bits | mask) : (m_bits & ~mask));
    }

    constexpr bool flying() const { return test(Flying); }
    constexpr bool altitudeControl() const { return test(AltitudeControl); }
    constexpr bool commandAck() const { return test(CommandAck); }
    constexpr bool navdataDemo() const { return test(NavdataDemo); }
    constexpr bool bootstrap() const { return test(Bootstrap); }
    /// SDK "motors status": true = motor problem (false = motors OK).
    constexpr bool motorProblem() const { return test(MotorProblem); }
    constexpr bool comLost() const { return test(ComLost); }
    constexpr bool lowBattery() const { return test(LowBattery); }
    constexpr bool anglesOutOfRange() const { return test(AnglesOutOfRange); }
    constexpr bool ultrasoundDeaf() const { return test(UltrasoundDeaf); }
    constexpr bool cutout() const { return test(Cutout); }
    constexpr bool ctrlWatchdog() const { return test(CtrlWatchdog); }
    constexpr bool comWatchdog() const { return test(ComWatchdog); }
    constexpr bool emergency() const { return test(Emergency); }

    friend constexpr bool operator==(DroneState a, DroneState b) { return a.m_bits == b.m_bits; }
    friend constexpr bool operator!=(DroneState a, DroneState b) { return a.m_bits != b.m_bits; }

private:
    std::uint32_t m_bits = 0;
};

/// Major control state: high u16 of the demo option's ctrl_state (SDK CTRL_STATES).
enum class ControlState : std::uint16_t {
    Default = 0,
    Init = 1,
    Landed = 2,
    Flying = 3,
    Hovering = 4,
    Test = 5,
    TakingOff = 6,
    GoToFix = 7,
    Landing = 8,
    Looping = 9,
};

/// The demo option (tag 0, size 148). Payload layout after the 4-byte option header:
///
///     offset  size  field
///     0       4     u32 ctrl_state: high u16 = ControlState, low u16 = fly (minor) state
///     4       4     u32 battery [%]
///     8       4     f32 theta (pitch) [milli-degrees]
///     12      4     f32 phi (roll) [milli-degrees]
///     16      4     f32 psi (yaw) [milli-degrees]
///     20      4     i32 altitude [mm] (the SDK comment says cm; the drone and the kit use mm)
///     24      12    f32 vx, vy, vz [mm/s]
///     36      4     u32 frame count
///     40      104   deprecated detection fields (written as zeros, ignored when read)
struct NavdataDemo {
    std::uint16_t ctrlState = 0; ///< major state, see ControlState
    std::uint16_t flyState = 0;  ///< minor state (SDK FLYING_*, LANDING_*, ... per major state)
    std::uint32_t batteryPercent = 0; ///< [%]
    float thetaMilliDeg = 0.0f;       ///< pitch [milli-degrees]
    float phiMilliDeg = 0.0f;         ///< roll [milli-degrees]
    float psiMilliDeg = 0.0f;         ///< yaw [milli-degrees]
    std::int32_t altitudeMm = 0;      ///< [mm]
    float vxMmPerS = 0.0f;            ///< [mm/s]
    float vyMmPerS = 0.0f;            ///< [mm/s]
    float vzMmPerS = 0.0f;            ///< [mm/s]
    std::uint32_t frameCount = 0;

    /// The whole ctrl_state word: ctrlState << 16 | flyState.
    std::uint32_t ctrlStateWord() const { return (std::uint32_t(ctrlState) << 16) | flyState; }
    ControlState controlState() const { return ControlState(ctrlState); }
    double thetaRad() const;                                 ///< pitch [rad]
    double phiRad() const;                                   ///< roll [rad]
    double psiRad() const;                                   ///< yaw [rad]
    double altitudeM() const { return altitudeMm / 1000.0; } ///< [m]
    double vxMps() const { return vxMmPerS / 1000.0; }       ///< [m/s]
    double vyMps() const { return vyMmPerS / 1000.0; }       ///< [m/s]
    double vzMps() const { return vzMmPerS / 1000.0; }       ///< [m/s]
};

/// The emulator-only command-senders option (tag 0xE5E1). Payload after the option header:
///
///     offset  size  field
///     0       2     u16 programs (sender address:port) whose AT commands arrived within the
///                   last second
///     2       2     u16 n, length of the text, at most kMaxSendersText
///     4       n     printable ASCII: the senders, most recent first, "A:port and B:port"
///                   (empty when fewer than two)
///
/// The option is at least 8 bytes (header, the two u16) and n fits in it; anything else is a
/// BadSendersOption reject.
struct NavdataSenders {
    std::uint16_t commanding = 0; ///< programs that commanded within the last second
    std::uint16_t textLength = 0;
    std::array<char, kMaxSendersText> text{}; ///< not NUL-terminated: textLength characters

    std::string_view textView() const { return std::string_view(text.data(), textLength); }
    /// Sets the text, cut at kMaxSendersText and with non-printable bytes as '?'.
    void setText(std::string_view value);
};

/// "two programs are commanding this drone: A:port and B:port" ("3 programs ..." for more);
/// empty when fewer than two programs command it. The emulator's log and the workbench's
/// panel say it in these words.
std::string commandSendersText(const NavdataSenders& senders);

/// Why a packet was rejected. None = accepted.
enum class NavdataReject : std::uint8_t {
    None = 0,
    TooShort,          ///< fewer than 16 bytes (no complete header)
    BadHeader,         ///< first u32 is not 0x55667788
    TruncatedOption,   ///< 1..3 bytes left after an option: an option header cut off
    OversizedOption,   ///< option size larger than the bytes left, or smaller than its header
    BadChecksumSize,   ///< checksum option whose size is not 8
    BadChecksum,       ///< checksum option present but the sum does not match
    DataAfterChecksum, ///< bytes after the checksum option (they would not be covered by it)
    MissingChecksum,   ///< no checksum option although DecodeOptions::requireChecksum
    BadDemoSize,       ///< demo option shorter than 44 bytes
    DuplicateDemo,     ///< more than one demo option
    NonFiniteValue,    ///< NaN or infinite angle or velocity in the demo option
    BadSendersOption,  ///< command-senders option too short, text too long or not printable
    OldSequence,       ///< (NavdataReceiver only) sequence not newer than the last accepted
};
/// Number of NavdataReject values (for per-reason counters).
constexpr std::size_t kNavdataRejectCount = std::size_t(NavdataReject::OldSequence) + 1;

/// Short English name of a reject reason ("bad checksum").
const char* rejectName(NavdataReject reason);

/// An option the decoder does not interpret.
struct NavdataOptionInfo {
    std::uint16_t tag = 0;
    std::uint16_t size = 0; ///< [bytes, option header included]
};

/// How many unknown options a result lists (the full navdata mode sends about 28 options);
/// further ones are only counted.
constexpr std::size_t kMaxListedOptions = 32;

struct NavdataDecodeOptions {
    /// Reject packets without a checksum option (MissingChecksum).
    bool requireChecksum = false;
};

/// One decoded packet. If reject != None, only the fields decoded before the fault are set.
struct NavdataPacket {
    NavdataReject reject = NavdataReject::None;
    std::size_t rejectOffset = 0; ///< byte offset of the faulty field [bytes]

    DroneState state;
    std::uint32_t sequence = 0;
    std::uint32_t visionFlag = 0;
    std::optional<NavdataDemo> demo;
    std::optional<NavdataSenders> senders; ///< emulator only
    std::optional<std::uint32_t> checksum; ///< the (verified) checksum option's value

    std::array<NavdataOptionInfo, kMaxListedOptions> unknownOptions{};
    std::size_t unknownOptionsListed = 0; ///< entries used in unknownOptions
    std::size_t unknownOptionsTotal = 0;  ///< all unknown options, listed or not

    bool ok() const { return reject == NavdataReject::None; }
};

/// Decodes one navdata datagram. Never reads outside [data, data + size); data may be null
/// when size is 0. Sequence ordering is NavdataReceiver's job.
NavdataPacket decodeNavdata(const std::uint8_t* data, std::size_t size,
                            const NavdataDecodeOptions& options = {});

/// u32 sum of bytes [data, data + size), wrapping at 2^32 (the checksum option's value).
std::uint32_t navdataChecksum(const std::uint8_t* data, std::size_t size);

/// Decodes a stream of datagrams and keeps ordering and statistics.
///
/// Sequence rule. A packet is accepted when its sequence is greater than the last accepted one
/// (the gap, if any, is added to missedPackets()). Otherwise it is rejected as OldSequence,
/// except when the drone has evidently started counting again (rebooted, or reset its counter
/// after its com watchdog fired):
///  - the sequence is at least kRestartGap below the last one (no UDP packet arrives that late:
///    1000 packets are 5 s of full-mode navdata), or
///  - kResyncAfter packets in a row were rejected as OldSequence (a restart soon after the
///    previous one: the new counter is below ours but closer than kRestartGap).
/// The packet that triggers either case is accepted, becomes the new reference and is counted
/// in sequenceRestarts(). Sequence wrap-around at 2^32 (248 days at 200 Hz) is not handled.
/// Not thread-safe.
class NavdataReceiver {
public:
    /// A sequence this far below the last accepted one means the drone restarted.
    static constexpr std::uint32_t kRestartGap = 1000;
    /// This many consecutive OldSequence rejects mean the drone restarted.
    static constexpr std::uint32_t kResyncAfter = 10;

    explicit NavdataReceiver(NavdataDecodeOptions options = {}) : m_options(options) {}

    /// Decodes, checks the sequence, updates the counters. The result's reject is OldSequence
    /// for a packet that decoded but came out of order.
    NavdataPacket receive(const std::uint8_t* data, std::size_t size);

    /// Forget the last sequence and zero every counter.
    void reset();

    std::optional<std::uint32_t> lastSequence() const { return m_lastSequence; }
    std::uint64_t accepted() const { return m_accepted; }
    std::uint64_t rejected(NavdataReject reason) const;
    std::uint64_t rejectedTotal() const;
    /// Packets never seen, from sequence gaps between accepted packets.
    std::uint64_t missedPackets() const { return m_missed; }
    std::uint64_t sequenceRestarts() const { return m_restarts; }

private:
    NavdataDecodeOptions m_options;
    std::optional<std::uint32_t> m_lastSequence;
    std::uint64_t m_accepted = 0;
    std::uint64_t m_missed = 0;
    std::uint64_t m_restarts = 0;
    std::uint32_t m_oldInARow = 0;
    std::array<std::uint64_t, kNavdataRejectCount> m_rejected{};
};

/// What encodeNavdata writes.
struct NavdataFrame {
    DroneState state;
    std::uint32_t sequence = 0;
    std::uint32_t visionFlag = 0;
    std::optional<NavdataDemo> demo; ///< written as a 148-byte demo option
    /// Extra options written after the demo option: tag and payload (size = payload + 4).
    std::vector<std::pair<std::uint16_t, std::vector<std::uint8_t>>> extraOptions;
    bool withChecksum = true; ///< append the checksum option
    /// The emulator's command-senders option, written after the demo option.
    std::optional<NavdataSenders> senders;
};

/// The datagram for \p frame (layout above). Throws InputError if an extra option's payload
/// does not fit a u16 size or uses a reserved tag (0, 0xFFFF or the senders tag).
std::vector<std::uint8_t> encodeNavdata(const NavdataFrame& frame);

/// Shorthand: header, optional demo option, optional checksum.
std::vector<std::uint8_t> encodeNavdata(DroneState state, std::uint32_t sequence,
                                        const std::optional<NavdataDemo>& demo, bool withChecksum);

} // namespace ardrone::protocol
