#pragma once
/// \file AR.Drone 2.0 AT commands (UDP 5556, client -> drone): encoder, datagram packing, parser.
///
/// Text form of one command: `AT*NAME=seq[,arg]...\r`
///  - seq: decimal u32, +1 per command; a command with seq 1 resets the drone's counter.
///  - integer arguments in decimal; strings in double quotes (no quote, CR or control character
///    inside); a float argument is the decimal of the signed int32 with the same bits as the
///    IEEE-754 float32 (-0.8 -> -1085485875, 0.5 -> 1056964608).
///  - several commands may share one datagram of at most 1024 bytes; none is ever split.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace ardrone::protocol {

/// Largest AT datagram the drone reads [bytes].
constexpr std::size_t kMaxAtDatagramSize = 1024;

/// AT*REF bits 18, 20, 22, 24 and 28, set in every REF (0x11540000 = 290717696 = land).
constexpr std::uint32_t kRefBase = 0x11540000u;
/// AT*REF bit 9: take off (290718208 with kRefBase).
constexpr std::uint32_t kRefTakeOffBit = 1u << 9;
/// AT*REF bit 8: emergency toggle (cut the motors, or leave the emergency state).
constexpr std::uint32_t kRefEmergencyBit = 1u << 8;

/// AT*PCMD flag bit 0: progressive command (use roll, pitch, gaz, yaw); 0 = hover.
constexpr std::int32_t kPcmdProgressive = 1;

/// AT*CTRL modes (SDK ARDRONE_CONTROL_MODE).
enum class CtrlMode : std::int32_t {
    NoControl = 0,
    GetConfig = 4, ///< CFG_GET_CONTROL_MODE: send the configuration on TCP 5559
    AckClear = 5,  ///< ACK_CONTROL_MODE: clear the command-ACK state bit after a CONFIG
};

/// Configuration keys the workbench sets.
namespace configkey {
constexpr const char* kNavdataDemo = "general:navdata_demo";      ///< "TRUE" = demo navdata only
constexpr const char* kComWatchdog = "general:com_watchdog";      ///< [s]
constexpr const char* kAltitudeMax = "control:altitude_max";      ///< [mm]
constexpr const char* kControlVzMax = "control:control_vz_max";   ///< gaz = 1 [mm/s]
constexpr const char* kEulerAngleMax = "control:euler_angle_max"; ///< roll/pitch = 1 [rad]
constexpr const char* kControlYaw = "control:control_yaw";        ///< yaw = 1 [rad/s]
} // namespace configkey

/// REF actions.
enum class RefAction {
    Land,            ///< kRefBase
    TakeOff,         ///< kRefBase | bit 9
    EmergencyToggle, ///< kRefBase | bit 8
};

/// The REF argument for \p action.
std::uint32_t refArgument(RefAction action);

/// The int32 with the same bits as \p value (memcpy of the float32, never of a float64).
std::int32_t floatBits(float value);
/// The float32 with the same bits as \p bits.
float floatFromInt32Bits(std::int32_t bits);

/// Builds AT commands with consecutive sequence numbers (first 1). Throws InputError for bad
/// arguments and then does not consume a sequence number. Not thread-safe.
class AtCommandEncoder {
public:
    static constexpr std::uint32_t kFirstSequence = 1;

    /// The sequence number the next command gets.
    std::uint32_t nextSequence() const { return m_next; }
    /// Start again at kFirstSequence (the drone resets its counter on seq 1).
    void reset() { m_next = kFirstSequence; }

    /// `AT*REF=seq,bits\r`.
    std::string ref(RefAction action);
    /// `AT*PCMD=seq,flag,roll,pitch,gaz,yaw\r`, floats as int32 bits. Each value is a fraction
    /// of its maximum (euler_angle_max, control_vz_max, control_yaw): finite values are clamped
    /// to [-1, 1], NaN or infinity throws InputError naming the argument.
    std::string pcmd(bool progressive, float roll, float pitch, float gaz, float yaw);
    /// `AT*PCMD_MAG=seq,flag,roll,pitch,gaz,yaw,psi,psiAccuracy\r`; psi (heading as a fraction
    /// of 180 deg) and psiAccuracy clamped to [-1, 1] like the others.
    std::string pcmdMag(bool progressive, float roll, float pitch, float gaz, float yaw, float psi,
                        float psiAccuracy);
    /// Hover: `AT*PCMD=seq,0,0,0,0,0\r`.
    std::string hover() { return pcmd(false, 0.0f, 0.0f, 0.0f, 0.0f); }
    /// `AT*FTRIM=seq\r` (flat trim; only on the ground).
    std::string ftrim();
    /// `AT*CONFIG=seq,"key","value"\r`. Throws InputError for an empty key, a quote or a
    /// control character (CR, LF, ...) in key or value, or a command over 1024 bytes.
    std::string config(std::string_view key, std::string_view value);
    /// `AT*CTRL=seq,mode,argument\r`; `ctrl(CtrlMode::AckClear)` = `AT*CTRL=seq,5,0\r`.
    std::string ctrl(CtrlMode mode, std::int32_t argument = 0);
    /// `AT*COMWDG=seq\r` (reset the com watchdog).
    std::string comwdg();
    /// `AT*CALIB=seq,device\r` (0 = magnetometer); device < 0 throws InputError.
    std::string calib(std::int32_t device);

private:
    std::string finish(std::string& text);
    std::uint32_t m_next = kFirstSequence;
};

/// Packs complete commands, in order, into datagrams of at most \p maxSize bytes, never
/// splitting one. Throws InputError if a command is empty, longer than maxSize, or does not
/// end with CR.
std::vector<std::string> packDatagrams(const std::vector<std::string>& commands,
                                       std::size_t maxSize = kMaxAtDatagramSize);

/// One parsed command. args hold each argument's text as sent (strings keep their quotes).
struct AtCommand {
    std::string name; ///< e.g. "PCMD" (without "AT*")
    std::uint32_t sequence = 0;
    std::vector<std::string> args;

    /// Argument \p i as int32; InputError if missing or not an integer.
    std::int32_t intArg(std::size_t i) const;
    /// Argument \p i decoded as a float32 bit pattern; InputError if missing or not an integer.
    float floatArg(std::size_t i) const;
    /// Argument \p i without its quotes; InputError if missing or not a string.
    std::string stringArg(std::size_t i) const;
};

struct AtParseResult {
    std::vector<AtCommand> commands; ///< well-formed commands in datagram order
    std::size_t malformed = 0;       ///< malformed commands skipped
    bool oversized = false;          ///< datagram longer than kMaxAtDatagramSize
};

/// Parses a datagram of CR-terminated commands. A command is malformed (skipped up to the
/// next CR, counted) if it lacks "AT*", the name ([A-Z0-9_]+), "=", a decimal u32 sequence, the
/// final CR, or has an argument that is neither a decimal int32 nor a quoted string. Known
/// commands (REF, PCMD, PCMD_MAG, FTRIM, CONFIG, CONFIG_IDS, CTRL, COMWDG, CALIB) must also have
/// their argument count and kinds, with finite floats (PCMD values are not range-checked: the
/// receiver clamps); other names (LED, ANIM, ...) are returned after the syntax check only.
/// An empty command (two CRs in a row) is malformed. Datagrams over 1024 bytes are parsed
/// whole and flagged oversized.
AtParseResult parseAtDatagram(std::string_view datagram);
AtParseResult parseAtDatagram(const std::uint8_t* data, std::size_t size);

} // namespace ardrone::protocol
