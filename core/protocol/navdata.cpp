#include "core/protocol/navdata.h"

#include "core/common/error.h"
#include "core/protocol/byte_order.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace ardrone::protocol {

namespace {

constexpr double kPi = 3.14159265358979323846;
/// milli-degrees -> radians.
constexpr double kRadPerMilliDeg = kPi / 180.0 / 1000.0;

/// Bytes of the demo payload the decoder reads (ctrl_state .. frame count).
constexpr std::size_t kDemoReadBytes = 40;
static_assert(kDemoMinimumSize == kOptionHeaderSize + kDemoReadBytes);

NavdataPacket rejectAt(NavdataPacket packet, NavdataReject reason, std::size_t offset)
{
    packet.reject = reason;
    packet.rejectOffset = offset;
    return packet;
}

/// Demo payload at p (at least kDemoReadBytes bytes, checked by the caller).
NavdataDemo readDemo(const std::uint8_t* p)
{
    NavdataDemo demo;
    const std::uint32_t ctrl = readLe32(p + 0);
    demo.ctrlState = std::uint16_t(ctrl >> 16);
    demo.flyState = std::uint16_t(ctrl & 0xFFFFu);
    demo.batteryPercent = readLe32(p + 4);
    demo.thetaMilliDeg = readLeF32(p + 8);
    demo.phiMilliDeg = readLeF32(p + 12);
    demo.psiMilliDeg = readLeF32(p + 16);
    demo.altitudeMm = readLeI32(p + 20);
    demo.vxMmPerS = readLeF32(p + 24);
    demo.vyMmPerS = readLeF32(p + 28);
    demo.vzMmPerS = readLeF32(p + 32);
    demo.frameCount = readLe32(p + 36);
    return demo;
}

bool allFinite(const NavdataDemo& d)
{
    return std::isfinite(d.thetaMilliDeg) && std::isfinite(d.phiMilliDeg) &&
           std::isfinite(d.psiMilliDeg) && std::isfinite(d.vxMmPerS) && std::isfinite(d.vyMmPerS) &&
           std::isfinite(d.vzMmPerS);
}

void appendOption(std::vector<std::uint8_t>& out, std::uint16_t tag, const std::uint8_t* payload,
                  std::size_t payloadSize)
{
    appendLe16(out, tag);
    appendLe16(out, std::uint16_t(payloadSize + kOptionHeaderSize));
    out.insert(out.end(), payload, payload + payloadSize);
}

/// Bytes of the senders payload before its text: u16 count, u16 text length.
constexpr std::size_t kSendersFixedBytes = 4;

bool printable(char c)
{
    return c >= 0x20 && c <= 0x7E;
}

/// The senders option whose payload is [p, p + payloadSize); nullopt when malformed.
std::optional<NavdataSenders> readSenders(const std::uint8_t* p, std::size_t payloadSize)
{
    if (payloadSize < kSendersFixedBytes)
        return std::nullopt;
    NavdataSenders senders;
    senders.commanding = readLe16(p);
    const std::size_t length = readLe16(p + 2);
    if (length > kMaxSendersText || length > payloadSize - kSendersFixedBytes)
        return std::nullopt;
    for (std::size_t i = 0; i < length; ++i) {
        const char c = char(p[kSendersFixedBytes + i]);
        if (!printable(c))
            return std::nullopt;
        senders.text[i] = c;
    }
    senders.textLength = std::uint16_t(length);
    return senders;
}

void appendSenders(std::vector<std::uint8_t>& out, const NavdataSenders& senders)
{
    std::vector<std::uint8_t> payload;
    appendLe16(payload, senders.commanding);
    appendLe16(payload, senders.textLength);
    payload.insert(payload.end(), senders.text.begin(), senders.text.begin() + senders.textLength);
    appendOption(out, kSendersTag, payload.data(), payload.size());
}

} // namespace

void NavdataSenders::setText(std::string_view value)
{
    textLength = std::uint16_t(std::min(value.size(), kMaxSendersText));
    for (std::size_t i = 0; i < textLength; ++i)
        text[i] = printable(value[i]) ? value[i] : '?';
}

std::string commandSendersText(const NavdataSenders& senders)
{
    if (senders.commanding < 2)
        return {};
    return (senders.commanding == 2 ? std::string("two") : std::to_string(senders.commanding)) +
           " programs are commanding this drone: " + std::string(senders.textView());
}

double NavdataDemo::thetaRad() const
{
    return thetaMilliDeg * kRadPerMilliDeg;
}
double NavdataDemo::phiRad() const
{
    return phiMilliDeg * kRadPerMilliDeg;
}
double NavdataDemo::psiRad() const
{
    return psiMilliDeg * kRadPerMilliDeg;
}

const char* rejectName(NavdataReject reason)
{
    switch (reason) {
    case NavdataReject::None:
        return "accepted";
    case NavdataReject::TooShort:
        return "too short";
    case NavdataReject::BadHeader:
        return "bad header";
    case NavdataReject::TruncatedOption:
        return "truncated option";
    case NavdataReject::OversizedOption:
        return "oversized option";
    case NavdataReject::BadChecksumSize:
        return "checksum option of wrong size";
    case NavdataReject::BadChecksum:
        return "bad checksum";
    case NavdataReject::DataAfterChecksum:
        return "data after checksum";
    case NavdataReject::MissingChecksum:
        return "missing checksum";
    case NavdataReject::BadDemoSize:
        return "demo option too short";
    case NavdataReject::DuplicateDemo:
        return "duplicate demo option";
    case NavdataReject::NonFiniteValue:
        return "non-finite value";
    case NavdataReject::BadSendersOption:
        return "bad command-senders option";
    case NavdataReject::OldSequence:
        return "old sequence";
    }
    return "unknown";
}

std::uint32_t navdataChecksum(const std::uint8_t* data, std::size_t size)
{
    std::uint32_t sum = 0;
    for (std::size_t i = 0; i < size; ++i)
        sum += data[i]; // unsigned: wraps at 2^32
    return sum;
}

NavdataPacket decodeNavdata(const std::uint8_t* data, std::size_t size,
                            const NavdataDecodeOptions& options)
{
    NavdataPacket packet;
    if (data == nullptr || size < 4)
        return rejectAt(packet, NavdataReject::TooShort, 0);
    if (readLe32(data) != kNavdataHeader)
        return rejectAt(packet, NavdataReject::BadHeader, 0);
    if (size < kNavdataHeaderSize)
        return rejectAt(packet, NavdataReject::TooShort, size);
    packet.state = DroneState(readLe32(data + 4));
    packet.sequence = readLe32(data + 8);
    packet.visionFlag = readLe32(data + 12);

    std::size_t offset = kNavdataHeaderSize;
    while (offset < size) {
        const std::size_t left = size - offset;
        if (left < kOptionHeaderSize)
            return rejectAt(packet, NavdataReject::TruncatedOption, offset);
        const std::uint16_t tag = readLe16(data + offset);
        const std::uint16_t optionSize = readLe16(data + offset + 2);
        if (optionSize < kOptionHeaderSize || optionSize > left)
            return rejectAt(packet, NavdataReject::OversizedOption, offset);

        if (tag == kChecksumTag) {
            if (optionSize != kChecksumOptionSize)
                return rejectAt(packet, NavdataReject::BadChecksumSize, offset);
            const std::uint32_t expected = readLe32(data + offset + kOptionHeaderSize);
            if (navdataChecksum(data, offset) != expected)
                return rejectAt(packet, NavdataReject::BadChecksum, offset);
            if (offset + optionSize != size)
                return rejectAt(packet, NavdataReject::DataAfterChecksum, offset + optionSize);
            packet.checksum = expected;
        } else if (tag == kDemoTag) {
            if (packet.demo)
                return rejectAt(packet, NavdataReject::DuplicateDemo, offset);
            if (optionSize < kDemoMinimumSize)
                return rejectAt(packet, NavdataReject::BadDemoSize, offset);
            const NavdataDemo demo = readDemo(data + offset + kOptionHeaderSize);
            if (!allFinite(demo))
                return rejectAt(packet, NavdataReject::NonFiniteValue, offset);
            packet.demo = demo;
        } else if (tag == kSendersTag) {
            packet.senders =
                readSenders(data + offset + kOptionHeaderSize, optionSize - kOptionHeaderSize);
            if (!packet.senders)
                return rejectAt(packet, NavdataReject::BadSendersOption, offset);
        } else {
            if (packet.unknownOptionsListed < kMaxListedOptions)
                packet.unknownOptions[packet.unknownOptionsListed++] = {tag, optionSize};
            ++packet.unknownOptionsTotal;
        }
        offset += optionSize;
    }
    if (options.requireChecksum && !packet.checksum)
        return rejectAt(packet, NavdataReject::MissingChecksum, size);
    return packet;
}

NavdataPacket NavdataReceiver::receive(const std::uint8_t* data, std::size_t size)
{
    NavdataPacket packet = decodeNavdata(data, size, m_options);
    if (!packet.ok()) {
        ++m_rejected[std::size_t(packet.reject)];
        return packet;
    }
    if (m_lastSequence && packet.sequence <= *m_lastSequence) {
        const bool farBehind = *m_lastSequence - packet.sequence >= kRestartGap;
        const bool stuck = m_oldInARow + 1 >= kResyncAfter;
        if (!farBehind && !stuck) {
            ++m_oldInARow;
            ++m_rejected[std::size_t(NavdataReject::OldSequence)];
            packet.reject = NavdataReject::OldSequence;
            packet.rejectOffset = 8;
            return packet;
        }
        ++m_restarts;
    } else if (m_lastSequence) {
        m_missed += packet.sequence - *m_lastSequence - 1;
    }
    m_oldInARow = 0;
    m_lastSequence = packet.sequence;
    ++m_accepted;
    return packet;
}

void NavdataReceiver::reset()
{
    m_lastSequence.reset();
    m_accepted = 0;
    m_missed = 0;
    m_restarts = 0;
    m_oldInARow = 0;
    m_rejected.fill(0);
}

std::uint64_t NavdataReceiver::rejected(NavdataReject reason) const
{
    const std::size_t index = std::size_t(reason);
    return index < m_rejected.size() ? m_rejected[index] : 0;
}

std::uint64_t NavdataReceiver::rejectedTotal() const
{
    std::uint64_t total = 0;
    for (std::uint64_t count : m_rejected)
        total += count;
    return total;
}

std::vector<std::uint8_t> encodeNavdata(const NavdataFrame& frame)
{
    std::size_t total =
        kNavdataHeaderSize + (frame.demo ? kDemoOptionSize : 0) +
        (frame.withChecksum ? kChecksumOptionSize : 0) +
        (frame.senders ? kOptionHeaderSize + kSendersFixedBytes + kMaxSendersText : 0);
    for (const auto& [tag, payload] : frame.extraOptions) {
        if (tag == kDemoTag || tag == kChecksumTag || tag == kSendersTag)
            throw InputError("navdata option tag " + std::to_string(tag) +
                             " is reserved (demo, checksum or command senders)");
        if (payload.size() > 0xFFFFu - kOptionHeaderSize)
            throw InputError("navdata option " + std::to_string(tag) + " payload of " +
                             std::to_string(payload.size()) + " bytes does not fit a u16 size");
        total += kOptionHeaderSize + payload.size();
    }

    std::vector<std::uint8_t> out;
    out.reserve(total);
    appendLe32(out, kNavdataHeader);
    appendLe32(out, frame.state.bits());
    appendLe32(out, frame.sequence);
    appendLe32(out, frame.visionFlag);
    if (frame.demo) {
        const NavdataDemo& d = *frame.demo;
        std::uint8_t payload[kDemoOptionSize - kOptionHeaderSize] = {}; // detection fields: 0
        writeLe32(payload + 0, d.ctrlStateWord());
        writeLe32(payload + 4, d.batteryPercent);
        writeLe32(payload + 8, bitsFromFloat(d.thetaMilliDeg));
        writeLe32(payload + 12, bitsFromFloat(d.phiMilliDeg));
        writeLe32(payload + 16, bitsFromFloat(d.psiMilliDeg));
        writeLe32(payload + 20, std::uint32_t(d.altitudeMm)); // two's complement (modular)
        writeLe32(payload + 24, bitsFromFloat(d.vxMmPerS));
        writeLe32(payload + 28, bitsFromFloat(d.vyMmPerS));
        writeLe32(payload + 32, bitsFromFloat(d.vzMmPerS));
        writeLe32(payload + 36, d.frameCount);
        appendOption(out, kDemoTag, payload, sizeof payload);
    }
    if (frame.senders)
        appendSenders(out, *frame.senders);
    for (const auto& [tag, payload] : frame.extraOptions)
        appendOption(out, tag, payload.data(), payload.size());
    if (frame.withChecksum) {
        const std::uint32_t sum = navdataChecksum(out.data(), out.size());
        std::uint8_t payload[4];
        writeLe32(payload, sum);
        appendOption(out, kChecksumTag, payload, sizeof payload);
    }
    return out;
}

std::vector<std::uint8_t> encodeNavdata(DroneState state, std::uint32_t sequence,
                                        const std::optional<NavdataDemo>& demo, bool withChecksum)
{
    NavdataFrame frame;
    frame.state = state;
    frame.sequence = sequence;
    frame.demo = demo;
    frame.withChecksum = withChecksum;
    return encodeNavdata(frame);
}

} // namespace ardrone::protocol
