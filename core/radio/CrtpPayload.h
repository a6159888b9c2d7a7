#pragma once

// Internal to core/radio: bounded little-endian access to a CRTP payload, used by the uplink and
// downlink codecs alike. Everything on the wire is little-endian and packed (the firmware's packed
// structs on a Cortex-M, firmware src/modules/interface/crtp.h).
//
// Decoding never trusts the packet: PayloadReader bounds every read and records the first problem
// (field, payload offset, what was expected) as an Error; the decoders check the exact payload
// length before reading fixed layouts so a wrong length is reported as such.

#include "radio/CrtpMessages.h"
#include "radio/CrtpPacket.h"
#include "radio/CrtpWireIds.h"
#include "util/Result.h"

#include <QString>

#include <algorithm>
#include <array>
#include <bit>
#include <cassert>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <utility>

namespace swarm::crtp::detail {

/// Writes the low out.size() bytes of v, least significant first.
inline void storeLittleEndian(std::uint32_t v, std::span<std::uint8_t> out)
{
    for (std::size_t i = 0; i < out.size(); ++i)
        out[i] = static_cast<std::uint8_t>(v >> (8 * i));
}

/// "1 byte" / "n bytes", for error texts.
QString byteCount(std::size_t n);

// ---------------------------------------------------------------- writing

class PayloadWriter
{
public:
    void u8(std::uint8_t v) { little(v, 1); }
    void u16(std::uint16_t v) { little(v, 2); }
    void u24(std::uint32_t v) { little(v, 3); }
    void u32(std::uint32_t v) { little(v, 4); }
    void i16(std::int16_t v) { little(static_cast<std::uint16_t>(v), 2); }
    void f32(float v) { little(std::bit_cast<std::uint32_t>(v), 4); }
    void flag(bool v) { u8(v ? 1 : 0); }

    void bytes(std::span<const std::uint8_t> data)
    {
        // The assert states the contract (encode() callers keep messages within 30 bytes); the
        // min keeps a release build memory-safe should one slip through.
        assert(m_size + data.size() <= m_data.size() && "message too large for a CRTP packet");
        const std::size_t n = std::min(data.size(), m_data.size() - m_size);
        std::copy_n(data.begin(), n, m_data.begin() + static_cast<std::ptrdiff_t>(m_size));
        m_size += n;
    }

    // Param and TOC names travel as NUL-terminated strings (param_logic.c).
    void cString(const std::string &text)
    {
        assert(text.find('\0') == std::string::npos);
        bytes({reinterpret_cast<const std::uint8_t *>(text.data()), text.size()});
        u8(0);
    }

    void paramValue(const ParamValue &value)
    {
        assert(value.size <= value.bytes.size());
        bytes({value.bytes.data(), value.size});
    }

    Packet packet(Port port, std::uint8_t channel) const
    {
        return Packet::make(port, channel, {m_data.data(), m_size});
    }

private:
    void little(std::uint32_t v, std::size_t count)
    {
        std::array<std::uint8_t, 4> le{};
        storeLittleEndian(v, {le.data(), count});
        bytes({le.data(), count});
    }

    std::array<std::uint8_t, kMaxPayload> m_data{};
    std::size_t m_size = 0;
};

// ---------------------------------------------------------------- reading

class PayloadReader
{
public:
    explicit PayloadReader(const Packet &packet)
        : m_payload(packet.payload()),
          m_port(static_cast<std::uint8_t>(packet.port())),
          m_channel(packet.channel())
    {
    }

    // Names the message once the dispatch knows it, for the Error's "where".
    void setMessage(const char *name) { m_message = name; }
    // Marks reads as belonging to item 'index' of a repeated group, for error texts.
    void setItem(int index) { m_item = index; }

    bool expectSize(std::size_t expected)
    {
        if (m_payload.size() != expected) {
            failSize(expected);
            return false;
        }
        return true;
    }

    // Reads the one command or type byte a port and channel accept; any other value is reported
    // as unknown, with 'known' listing what the codec understands.
    bool expectU8(const char *field, std::uint8_t expected, const char *known)
    {
        const std::size_t at = m_offset;
        const std::uint8_t v = u8(field);
        if (!m_failed && v != expected)
            failUnknown(field, at, v, known);
        return !m_failed;
    }

    std::uint8_t u8(const char *field) { return static_cast<std::uint8_t>(little(1, field)); }
    std::uint16_t u16(const char *field) { return static_cast<std::uint16_t>(little(2, field)); }
    std::uint32_t u24(const char *field) { return little(3, field); }
    std::uint32_t u32(const char *field) { return little(4, field); }
    std::int16_t i16(const char *field) { return static_cast<std::int16_t>(u16(field)); }
    float f32(const char *field);
    // C bools on the wire: anything but 0 or 1 means the sender's layout differs from ours.
    bool flag(const char *field);
    std::string cString(const char *field);

    std::span<const std::uint8_t> rest()
    {
        const auto tail = m_failed ? std::span<const std::uint8_t>{} : m_payload.subspan(m_offset);
        m_offset = m_payload.size();
        return tail;
    }

    // Value bytes of a param message: 'minSize'..8 bytes, all of the rest of the payload.
    ParamValue paramValue(const char *field, std::size_t minSize);

    std::size_t offset() const { return m_offset; }
    std::size_t remaining() const { return m_payload.size() - m_offset; }
    std::size_t size() const { return m_payload.size(); }
    bool failed() const { return m_failed; }

    void fail(QString what);
    void failSize(std::size_t expected);
    void failField(const char *field, std::size_t at, const QString &problem);
    void failUnknown(const char *field, std::size_t at, std::uint32_t value, const char *expected);
    void failNoMessage(const char *direction);

    const Error &error() const
    {
        assert(m_failed);
        return m_error;
    }

    // The decoded message, or the first error; bytes left unread are an error too.
    template <typename Variant, typename Message>
    Result<Variant> finish(Message message)
    {
        if (!m_failed && remaining() != 0)
            failSize(m_offset);
        if (m_failed)
            return m_error;
        return Variant{std::move(message)};
    }

private:
    std::uint32_t little(std::size_t count, const char *field)
    {
        if (m_failed)
            return 0;
        if (remaining() < count) {
            failPastEnd(field);
            return 0;
        }
        std::uint32_t v = 0;
        for (std::size_t i = 0; i < count; ++i)
            v |= static_cast<std::uint32_t>(m_payload[m_offset + i]) << (8 * i);
        m_offset += count;
        return v;
    }

    void failPastEnd(const char *field);
    QString where() const;

    std::span<const std::uint8_t> m_payload;
    std::uint8_t m_port;
    std::uint8_t m_channel;
    const char *m_message = nullptr;
    int m_item = -1;
    std::size_t m_offset = 0;
    bool m_failed = false;
    Error m_error;
};

// ---------------------------------------------------------------- layouts both directions share

// The Crazyflie returns a link echo unchanged, so request and reply have one layout (crtp_link.md).
template <typename Echo>
Packet encodeEcho(const Echo &m)
{
    PayloadWriter w;
    w.bytes({m.data.data(), m.size});
    return w.packet(Port::LinkControl, kEchoChannel);
}

template <typename Echo, typename Variant>
Result<Variant> decodeEcho(PayloadReader &r)
{
    r.setMessage("echo");
    Echo echo;
    const auto data = r.rest();
    std::copy(data.begin(), data.end(), echo.data.begin());
    echo.size = static_cast<std::uint8_t>(data.size());
    return r.finish<Variant>(echo);
}

// A param write reply echoes the request's [id u16, value] (param_logic.c).
template <typename ParamWrite>
Packet encodeParamWrite(const ParamWrite &m)
{
    PayloadWriter w;
    w.u16(m.id);
    w.paramValue(m.value);
    return w.packet(Port::Param, param::kWriteChannel);
}

template <typename ParamWrite, typename Variant>
Result<Variant> decodeParamWrite(PayloadReader &r, const char *messageName)
{
    r.setMessage(messageName);
    ParamWrite m;
    m.id = r.u16("id");
    m.value = r.paramValue("value", 1);
    return r.finish<Variant>(m);
}

} // namespace swarm::crtp::detail
