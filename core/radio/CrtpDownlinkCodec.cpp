// Downlink half of the CRTP codec (CrtpMessages.h): what the simulated Crazyflie answers in ack
// payloads and the ground station receives. Layouts and ids come from the firmware
// (bitcraze/crazyflie-firmware param_logic.c, log.c, platformservice.c, console.c).

#include "radio/CrtpMessages.h"
#include "radio/CrtpPayload.h"
#include "radio/CrtpWireIds.h"

#include <QString>

#include <algorithm>
#include <cassert>

namespace swarm::crtp {

using namespace detail;

namespace {

// ---------------------------------------------------------------- downlink encoders

Packet encodeDownlink(const NullPacket &)
{
    return Packet();
}

Packet encodeDownlink(const EchoReply &m)
{
    return encodeEcho(m);
}

Packet encodeDownlink(const TocInfoReply &m)
{
    assert(isTocPort(m.port));
    PayloadWriter w;
    w.u8(toc::kGetInfoV2);
    w.u16(m.count);
    w.u32(m.crc);
    if (m.port == Port::Log) {
        w.u8(m.maxBlocks);
        w.u8(m.maxOps);
    }
    return w.packet(m.port, toc::kChannel);
}

Packet encodeDownlink(const TocItemReply &m)
{
    assert(isTocPort(m.port));
    PayloadWriter w;
    w.u8(toc::kGetItemV2);
    w.u16(m.id);
    w.u8(m.type);
    w.cString(m.group);
    w.cString(m.name);
    return w.packet(m.port, toc::kChannel);
}

Packet encodeDownlink(const ParamReadReply &m)
{
    PayloadWriter w;
    w.u16(m.id);
    w.u8(m.status);
    w.paramValue(m.value);
    return w.packet(Port::Param, param::kReadChannel);
}

Packet encodeDownlink(const ParamWriteReply &m)
{
    return encodeParamWrite(m);
}

Packet encodeDownlink(const ParamSetByNameReply &m)
{
    PayloadWriter w;
    w.u8(param::kSetByName);
    w.cString(m.group);
    w.cString(m.name);
    w.u8(m.errorCode);
    return w.packet(Port::Param, param::kMiscChannel);
}

Packet encodeDownlink(const LogControlReply &m)
{
    PayloadWriter w;
    w.u8(m.command);
    w.u8(m.blockId);
    w.u8(m.errorCode);
    return w.packet(Port::Log, logging::kControlChannel);
}

Packet encodeDownlink(const LogData &m)
{
    assert(m.timestampMs <= 0xFFFFFFu);
    PayloadWriter w;
    w.u8(m.blockId);
    w.u24(m.timestampMs);
    w.bytes({m.values.data(), m.size});
    return w.packet(Port::Log, logging::kDataChannel);
}

Packet encodeDownlink(const ProtocolVersionReply &m)
{
    PayloadWriter w;
    w.u8(platform::kGetProtocolVersion);
    w.u8(m.version);
    return w.packet(Port::Platform, platform::kVersionChannel);
}

Packet encodeDownlink(const ArmingReply &m)
{
    PayloadWriter w;
    if (m.legacy) {
        // platformservice.c echoes the command packet with data[1..] overwritten.
        w.u8(platform::kRequestArming);
        w.flag(m.success);
        if (m.armedKnown)
            w.flag(m.armed);
        return w.packet(Port::Platform, platform::kCommandChannel);
    }
    assert(m.armedKnown && "the supervisor port always answers with the armed byte");
    w.u8(supervisor::kResponse | supervisor::kArmSystem);
    w.flag(m.success);
    w.flag(m.armed);
    return w.packet(Port::Supervisor, supervisor::kCommandChannel);
}

Packet encodeDownlink(const ConsoleText &m)
{
    PayloadWriter w;
    w.bytes({reinterpret_cast<const std::uint8_t *>(m.text.data()), m.text.size()});
    return w.packet(Port::Console, kConsoleChannel);
}

// ---------------------------------------------------------------- downlink decoders

using DownlinkResult = Result<DownlinkMessage>;

DownlinkResult decodeTocReply(PayloadReader &r, Port port)
{
    const std::uint8_t command = r.u8("command");
    if (r.failed())
        return r.error();
    switch (command) {
    case toc::kGetInfoV2: {
        r.setMessage("TOC GET_INFO_V2 reply");
        const bool log = port == Port::Log;
        if (!r.expectSize(log ? 9 : 7))
            return r.error();
        TocInfoReply m;
        m.port = port;
        m.count = r.u16("count");
        m.crc = r.u32("crc");
        if (log) {
            m.maxBlocks = r.u8("maxBlocks");
            m.maxOps = r.u8("maxOps");
        }
        return r.finish<DownlinkMessage>(m);
    }
    case toc::kGetItemV2: {
        r.setMessage("TOC GET_ITEM_V2 reply");
        if (r.size() == 1) {
            r.fail(QStringLiteral("payload is 1 byte: the Crazyflie's answer to an id past the end of the TOC"));
            return r.error();
        }
        TocItemReply m;
        m.port = port;
        m.id = r.u16("id");
        m.type = r.u8("type");
        m.group = r.cString("group");
        m.name = r.cString("name");
        return r.finish<DownlinkMessage>(std::move(m));
    }
    default:
        r.failUnknown("command", 0, command, "2 GET_ITEM_V2, 3 GET_INFO_V2");
        return r.error();
    }
}

DownlinkResult decodeParamReadReply(PayloadReader &r)
{
    r.setMessage("param read reply");
    ParamReadReply m;
    m.id = r.u16("id");
    m.status = r.u8("status");
    // A failed read (ENOENT) carries no value (param_logic.c paramReadProcess).
    if (!r.failed() && m.status == 0)
        m.value = r.paramValue("value", 1);
    return r.finish<DownlinkMessage>(m);
}

DownlinkResult decodeParamMiscReply(PayloadReader &r)
{
    if (!r.expectU8("command", param::kSetByName, "0 SET_BY_NAME reply"))
        return r.error();
    r.setMessage("param SET_BY_NAME reply");
    ParamSetByNameReply m;
    m.group = r.cString("group");
    m.name = r.cString("name");
    m.errorCode = r.u8("errorCode");
    return r.finish<DownlinkMessage>(std::move(m));
}

DownlinkResult decodeLogControlReply(PayloadReader &r)
{
    r.setMessage("log control reply");
    if (!r.expectSize(3))
        return r.error();
    LogControlReply m;
    m.command = r.u8("command");
    if (m.command < logging::kDeleteBlock || m.command > logging::kStartBlockV2)
        r.failUnknown("command", 0, m.command, "2..8");
    m.blockId = r.u8("blockId");
    m.errorCode = r.u8("errorCode");
    return r.finish<DownlinkMessage>(m);
}

DownlinkResult decodeLogData(PayloadReader &r)
{
    r.setMessage("log data");
    LogData m;
    m.blockId = r.u8("blockId");
    m.timestampMs = r.u24("timestampMs");
    const auto values = r.rest();
    // A 30-byte payload leaves at most 26 value bytes after the 4-byte header.
    assert(values.size() <= m.values.size());
    std::copy(values.begin(), values.end(), m.values.begin());
    m.size = static_cast<std::uint8_t>(values.size());
    return r.finish<DownlinkMessage>(m);
}

DownlinkResult decodeProtocolVersionReply(PayloadReader &r)
{
    if (!r.expectU8("command", platform::kGetProtocolVersion, "0 protocol version reply"))
        return r.error();
    r.setMessage("protocol version reply");
    if (!r.expectSize(2))
        return r.error();
    return r.finish<DownlinkMessage>(ProtocolVersionReply{.version = r.u8("version")});
}

DownlinkResult decodeArmingReply(PayloadReader &r, bool legacy)
{
    const std::uint8_t expected = legacy ? platform::kRequestArming : (supervisor::kResponse | supervisor::kArmSystem);
    if (!r.expectU8("command", expected, legacy ? "1 request arming" : "0x81 arming response"))
        return r.error();
    r.setMessage("arming reply");
    ArmingReply m{.legacy = legacy};
    m.success = r.flag("success");
    if (legacy && r.remaining() == 0)
        m.armedKnown = false; // before 2026.04: p->size = 2
    else
        m.armed = r.flag("armed");
    return r.finish<DownlinkMessage>(m);
}

DownlinkResult decodeConsole(PayloadReader &r)
{
    r.setMessage("console text");
    const auto text = r.rest();
    return r.finish<DownlinkMessage>(ConsoleText{.text = std::string(text.begin(), text.end())});
}

} // namespace

// ---------------------------------------------------------------- public entry points

Packet encode(const DownlinkMessage &message)
{
    return std::visit([](const auto &m) { return encodeDownlink(m); }, message);
}

Result<DownlinkMessage> decodeDownlink(const Packet &packet)
{
    if (packet.isNull())
        return DownlinkMessage{NullPacket{}};
    PayloadReader r(packet);
    const std::uint8_t channel = packet.channel();
    switch (packet.port()) {
    case Port::LinkControl:
        if (channel == kEchoChannel)
            return decodeEcho<EchoReply, DownlinkMessage>(r);
        break;
    case Port::Console:
        if (channel == kConsoleChannel)
            return decodeConsole(r);
        break;
    case Port::Param:
        if (channel == toc::kChannel)
            return decodeTocReply(r, Port::Param);
        if (channel == param::kReadChannel)
            return decodeParamReadReply(r);
        if (channel == param::kWriteChannel)
            return decodeParamWrite<ParamWriteReply, DownlinkMessage>(r, "param write reply");
        if (channel == param::kMiscChannel)
            return decodeParamMiscReply(r);
        break;
    case Port::Log:
        if (channel == toc::kChannel)
            return decodeTocReply(r, Port::Log);
        if (channel == logging::kControlChannel)
            return decodeLogControlReply(r);
        if (channel == logging::kDataChannel)
            return decodeLogData(r);
        break;
    case Port::Platform:
        if (channel == platform::kCommandChannel)
            return decodeArmingReply(r, true);
        if (channel == platform::kVersionChannel)
            return decodeProtocolVersionReply(r);
        break;
    case Port::Supervisor:
        if (channel == supervisor::kCommandChannel)
            return decodeArmingReply(r, false);
        break;
    default:
        break;
    }
    r.failNoMessage("downlink");
    return r.error();
}

} // namespace swarm::crtp
