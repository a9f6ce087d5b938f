#include "core/protocol/at_commands.h"

#include "core/common/error.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>

namespace ardrone::protocol {

namespace {

constexpr std::string_view kPrefix = "AT*";
constexpr char kTerminator = '\r';

void appendInt(std::string& out, std::int64_t value)
{
    char buffer[24];
    const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
    (void)ec; // 24 characters hold any int64
    out.append(buffer, end);
}

/// "AT*NAME=seq"
std::string begin(std::string_view name, std::uint32_t sequence)
{
    std::string text;
    text.reserve(64);
    text.append(kPrefix);
    text.append(name);
    text.push_back('=');
    appendInt(text, sequence);
    return text;
}

/// A finite value clamped to [-1, 1]; NaN or infinity throws naming the argument.
float checkedFraction(const char* command, const char* argument, float value)
{
    if (!std::isfinite(value))
        throw InputError(std::string("AT*") + command + " " + argument +
                         " must be a finite number in [-1, 1], got " + std::to_string(value));
    return std::clamp(value, -1.0f, 1.0f);
}

/// A quoted AT string may hold no quote and no control character.
void checkString(const char* what, std::string_view text)
{
    for (char c : text) {
        const auto byte = static_cast<unsigned char>(c);
        if (c == '"' || byte < 0x20 || byte == 0x7F)
            throw InputError(std::string("AT*CONFIG ") + what +
                             " may not contain a quote or a control character (CR, LF, ...): \"" +
                             std::string(text) + "\"");
    }
}

bool isNameChar(char c)
{
    return (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
}

bool isStringToken(std::string_view token)
{
    if (token.size() < 2 || token.front() != '"' || token.back() != '"')
        return false;
    for (std::size_t i = 1; i + 1 < token.size(); ++i) {
        const auto byte = static_cast<unsigned char>(token[i]);
        if (token[i] == '"' || byte < 0x20 || byte == 0x7F)
            return false;
    }
    return true;
}

/// Strict decimal: optional '-', digits only, within the range of T.
template <typename T> bool parseInteger(std::string_view token, T& value)
{
    if (token.empty() || token.front() == '+')
        return false;
    std::int64_t wide = 0;
    const char* first = token.data();
    const char* last = token.data() + token.size();
    const auto [end, ec] = std::from_chars(first, last, wide);
    if (ec != std::errc() || end != last)
        return false;
    if (wide < std::int64_t(std::numeric_limits<T>::min()) ||
        wide > std::int64_t(std::numeric_limits<T>::max()))
        return false;
    value = T(wide);
    return true;
}

/// Argument kinds of the commands the encoder writes: I = int32, F = float32 bits, S = string.
struct CommandSpec {
    std::string_view name;
    std::string_view kinds;
};
constexpr CommandSpec kKnownCommands[] = {
    {"REF", "I"},   {"PCMD", "IFFFF"}, {"PCMD_MAG", "IFFFFFF"},
    {"FTRIM", ""},  {"CONFIG", "SS"},  {"CONFIG_IDS", "SSS"},
    {"CTRL", "II"}, {"COMWDG", ""},    {"CALIB", "I"},
};

bool matchesSpec(const AtCommand& command)
{
    for (const CommandSpec& spec : kKnownCommands) {
        if (spec.name != command.name)
            continue;
        if (spec.kinds.size() != command.args.size())
            return false;
        for (std::size_t i = 0; i < spec.kinds.size(); ++i) {
            const std::string& arg = command.args[i];
            std::int32_t value = 0;
            switch (spec.kinds[i]) {
            case 'S':
                if (!isStringToken(arg))
                    return false;
                break;
            case 'I':
                if (!parseInteger(arg, value))
                    return false;
                break;
            default: // 'F'
                if (!parseInteger(arg, value) || !std::isfinite(floatFromInt32Bits(value)))
                    return false;
                break;
            }
        }
        return true;
    }
    return true; // not a command the encoder writes: syntax only
}

/// One command without its CR; false if malformed.
bool parseCommand(std::string_view text, AtCommand& command)
{
    if (text.substr(0, kPrefix.size()) != kPrefix)
        return false;
    text.remove_prefix(kPrefix.size());
    const std::size_t equals = text.find('=');
    if (equals == 0 || equals == std::string_view::npos)
        return false;
    const std::string_view name = text.substr(0, equals);
    if (!std::all_of(name.begin(), name.end(), isNameChar))
        return false;
    command.name.assign(name);
    text.remove_prefix(equals + 1);

    // Tokens separated by commas; a token starting with a quote runs to the next quote.
    bool first = true;
    for (;;) {
        std::size_t tokenEnd;
        if (!text.empty() && text.front() == '"') {
            const std::size_t close = text.find('"', 1);
            if (close == std::string_view::npos)
                return false;
            tokenEnd = close + 1;
            if (tokenEnd < text.size() && text[tokenEnd] != ',')
                return false;
        } else {
            tokenEnd = std::min(text.find(','), text.size());
        }
        const std::string_view token = text.substr(0, tokenEnd);
        if (first) {
            if (token.empty() || token.front() == '-' || !parseInteger(token, command.sequence))
                return false;
            first = false;
        } else {
            std::int32_t value = 0;
            if (!isStringToken(token) && !parseInteger(token, value))
                return false;
            command.args.emplace_back(token);
        }
        if (tokenEnd == text.size())
            break;
        text.remove_prefix(tokenEnd + 1); // the comma
        if (text.empty())
            return false; // trailing comma
    }
    return matchesSpec(command);
}

} // namespace

std::uint32_t refArgument(RefAction action)
{
    switch (action) {
    case RefAction::TakeOff:
        return kRefBase | kRefTakeOffBit;
    case RefAction::EmergencyToggle:
        return kRefBase | kRefEmergencyBit;
    case RefAction::Land:
        break;
    }
    return kRefBase;
}

std::int32_t floatBits(float value)
{
    static_assert(sizeof(float) == sizeof(std::int32_t), "float32 expected");
    std::int32_t bits;
    std::memcpy(&bits, &value, sizeof bits);
    return bits;
}

float floatFromInt32Bits(std::int32_t bits)
{
    float value;
    std::memcpy(&value, &bits, sizeof value);
    return value;
}

std::string AtCommandEncoder::finish(std::string& text)
{
    text.push_back(kTerminator);
    ++m_next;
    return std::move(text);
}

std::string AtCommandEncoder::ref(RefAction action)
{
    std::string text = begin("REF", m_next);
    text.push_back(',');
    appendInt(text, refArgument(action));
    return finish(text);
}

std::string AtCommandEncoder::pcmd(bool progressive, float roll, float pitch, float gaz, float yaw)
{
    const float values[] = {
        checkedFraction("PCMD", "roll", roll), checkedFraction("PCMD", "pitch", pitch),
        checkedFraction("PCMD", "gaz", gaz), checkedFraction("PCMD", "yaw", yaw)};
    std::string text = begin("PCMD", m_next);
    text.push_back(',');
    appendInt(text, progressive ? kPcmdProgressive : 0);
    for (float value : values) {
        text.push_back(',');
        appendInt(text, floatBits(value));
    }
    return finish(text);
}

std::string AtCommandEncoder::pcmdMag(bool progressive, float roll, float pitch, float gaz,
                                      float yaw, float psi, float psiAccuracy)
{
    const float values[] = {checkedFraction("PCMD_MAG", "roll", roll),
                            checkedFraction("PCMD_MAG", "pitch", pitch),
                            checkedFraction("PCMD_MAG", "gaz", gaz),
                            checkedFraction("PCMD_MAG", "yaw", yaw),
                            checkedFraction("PCMD_MAG", "psi", psi),
                            checkedFraction("PCMD_MAG", "psi accuracy", psiAccuracy)};
    std::string text = begin("PCMD_MAG", m_next);
    text.push_back(',');
    appendInt(text, progressive ? kPcmdProgressive : 0);
    for (float value : values) {
        text.push_back(',');
        appendInt(text, floatBits(value));
    }
    return finish(text);
}

std::string AtCommandEncoder::ftrim()
{
    std::string text = begin("FTRIM", m_next);
    return finish(text);
}

std::string AtCommandEncoder::config(std::string_view key, std::string_view value)
{
    if (key.empty())
        throw InputError("AT*CONFIG key must not be empty");
    checkString("key", key);
    checkString("value", value);
    std::string text = begin("CONFIG", m_next);
    text.append(",\"").append(key).append("\",\"").append(value).append("\"");
    if (text.size() + 1 > kMaxAtDatagramSize)
        throw InputError("AT*CONFIG for key \"" + std::string(key) + "\" is " +
                         std::to_string(text.size() + 1) + " bytes, more than the " +
                         std::to_string(kMaxAtDatagramSize) + " of a datagram");
    return finish(text);
}

std::string AtCommandEncoder::ctrl(CtrlMode mode, std::int32_t argument)
{
    std::string text = begin("CTRL", m_next);
    text.push_back(',');
    appendInt(text, std::int32_t(mode));
    text.push_back(',');
    appendInt(text, argument);
    return finish(text);
}

std::string AtCommandEncoder::comwdg()
{
    std::string text = begin("COMWDG", m_next);
    return finish(text);
}

std::string AtCommandEncoder::calib(std::int32_t device)
{
    if (device < 0)
        throw InputError("AT*CALIB device must be >= 0, got " + std::to_string(device));
    std::string text = begin("CALIB", m_next);
    text.push_back(',');
    appendInt(text, device);
    return finish(text);
}

std::vector<std::string> packDatagrams(const std::vector<std::string>& commands,
                                       std::size_t maxSize)
{
    std::vector<std::string> datagrams;
    for (std::size_t i = 0; i < commands.size(); ++i) {
        const std::string& command = commands[i];
        if (command.empty() || command.back() != kTerminator)
            throw InputError("AT command " + std::to_string(i) + " is empty or not ended by CR");
        if (command.size() > maxSize)
            throw InputError("AT command " + std::to_string(i) + " is " +
                             std::to_string(command.size()) + " bytes, more than the datagram's " +
                             std::to_string(maxSize));
        if (datagrams.empty() || datagrams.back().size() + command.size() > maxSize) {
            datagrams.emplace_back();
            datagrams.back().reserve(maxSize);
        }
        datagrams.back().append(command);
    }
    return datagrams;
}

std::int32_t AtCommand::intArg(std::size_t i) const
{
    std::int32_t value = 0;
    if (i >= args.size())
        throw InputError("AT*" + name + " has no argument " + std::to_string(i + 1));
    if (!parseInteger(args[i], value))
        throw InputError("AT*" + name + " argument " + std::to_string(i + 1) +
                         " is not an integer: " + args[i]);
    return value;
}

float AtCommand::floatArg(std::size_t i) const
{
    return floatFromInt32Bits(intArg(i));
}

std::string AtCommand::stringArg(std::size_t i) const
{
    if (i >= args.size())
        throw InputError("AT*" + name + " has no argument " + std::to_string(i + 1));
    if (!isStringToken(args[i]))
        throw InputError("AT*" + name + " argument " + std::to_string(i + 1) +
                         " is not a quoted string: " + args[i]);
    return args[i].substr(1, args[i].size() - 2);
}

AtParseResult parseAtDatagram(std::string_view datagram)
{
    AtParseResult result;
    result.oversized = datagram.size() > kMaxAtDatagramSize;
    while (!datagram.empty()) {
        const std::size_t cr = datagram.find(kTerminator);
        if (cr == std::string_view::npos) {
            ++result.malformed; // unterminated tail
            break;
        }
        AtCommand command;
        if (parseCommand(datagram.substr(0, cr), command))
            result.commands.push_back(std::move(command));
        else
            ++result.malformed;
        datagram.remove_prefix(cr + 1);
    }
    return result;
}

AtParseResult parseAtDatagram(const std::uint8_t* data, std::size_t size)
{
    if (data == nullptr || size == 0)
        return {};
    return parseAtDatagram(std::string_view(reinterpret_cast<const char*>(data), size));
}

} // namespace ardrone::protocol
