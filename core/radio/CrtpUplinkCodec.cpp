// Uplink half of the CRTP codec (CrtpMessages.h): what the ground station sends and the simulated
// Crazyflie receives. Layouts and ids come from the firmware (bitcraze/crazyflie-firmware
// crtp_commander_*.c, crtp_localization_service.c, param_logic.c, log.c, platformservice.c).

#include "radio/CrtpMessages.h"
#include "radio/CrtpPayload.h"
#include "radio/CrtpWireIds.h"
#include "radio/QuaternionCompression.h"

#include <QString>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <optional>

namespace swarm::crtp {

using namespace detail;

namespace {

// ---------------------------------------------------------------- quantities

constexpr float kMilli = 1000.0f;

// Full-state fields are int16 in milli-units (crtp_commander_generic.c fullStatePacket_t);
// rounding to nearest bounds the quantisation error at half a unit.
std::int16_t toMilli(float v)
{
    assert(std::isfinite(v));
    constexpr float lo = std::numeric_limits<std::int16_t>::min();
    constexpr float hi = std::numeric_limits<std::int16_t>::max();
    return static_cast<std::int16_t>(std::lround(std::clamp(v * kMilli, lo, hi)));
}

float fromMilli(std::int16_t v)
{
    return static_cast<float>(v) / kMilli;
}

// The compressed quaternion of a full-state setpoint or packed pose; a code no unit quaternion
// gives is an error rather than a NaN later.
std::uint32_t readCompressedQuaternion(PayloadReader &r, const char *field)
{
    const std::size_t at = r.offset();
    const std::uint32_t packed = r.u32(field);
    if (!r.failed() && !encodesUnitQuaternion(packed))
        r.failField(field, at, QStringLiteral("0x%1 does not encode a unit quaternion")
                                   .arg(packed, 8, 16, QLatin1Char('0')));
    return packed;
}

// ---------------------------------------------------------------- uplink encoders

Packet encodeUplink(const NullPacket &)
{
    return Packet();
}

Packet encodeUplink(const EchoRequest &m)
{
    return encodeEcho(m);
}

Packet encodeUplink(const RpytSetpoint &m)
{
    PayloadWriter w;
    w.f32(m.roll);
    w.f32(m.pitch);
    w.f32(m.yawRate);
    w.u16(m.thrust);
    return w.packet(Port::Commander, kRpytChannel);
}

Packet encodeUplink(const StopSetpoint &)
{
    PayloadWriter w;
    w.u8(generic::kStop);
    return w.packet(Port::GenericSetpoint, generic::kSetpointChannel);
}

Packet encodeUplink(const NotifySetpointStop &m)
{
    PayloadWriter w;
    w.u8(generic::kNotifySetpointStop);
    w.u32(m.remainValidMs);
    return w.packet(Port::GenericSetpoint, generic::kMetaChannel);
}

Packet encodeUplink(const HoverSetpoint &m)
{
    PayloadWriter w;
    w.u8(generic::kHover);
    w.f32(m.vx);
    w.f32(m.vy);
    w.f32(m.yawRate);
    w.f32(m.z);
    return w.packet(Port::GenericSetpoint, generic::kSetpointChannel);
}

Packet encodeUplink(const PositionSetpoint &m)
{
    PayloadWriter w;
    w.u8(generic::kPosition);
    w.f32(m.x);
    w.f32(m.y);
    w.f32(m.z);
    w.f32(m.yawDeg);
    return w.packet(Port::GenericSetpoint, generic::kSetpointChannel);
}

Packet encodeUplink(const FullStateSetpoint &m)
{
    PayloadWriter w;
    w.u8(generic::kFullState);
    for (const auto *vector : {&m.position, &m.velocity, &m.acceleration})
        for (float v : *vector)
            w.i16(toMilli(v));
    w.u32(compressQuaternion(m.quaternion));
    for (float v : m.bodyRate)
        w.i16(toMilli(v));
    return w.packet(Port::GenericSetpoint, generic::kSetpointChannel);
}

Packet encodeSupervisorOrLegacy(bool legacy, std::uint8_t supervisorCommand, std::uint8_t legacyType)
{
    PayloadWriter w;
    if (legacy) {
        w.u8(legacyType);
        return w.packet(Port::Localization, localization::kGenericChannel);
    }
    w.u8(supervisorCommand);
    return w.packet(Port::Supervisor, supervisor::kCommandChannel);
}

Packet encodeUplink(const EmergencyStop &m)
{
    return encodeSupervisorOrLegacy(m.legacy, supervisor::kEmergencyStop, localization::kEmergencyStop);
}

Packet encodeUplink(const EmergencyStopWatchdog &m)
{
    return encodeSupervisorOrLegacy(
        m.legacy, supervisor::kEmergencyStopWatchdog, localization::kEmergencyStopWatchdog);
}

Packet encodeUplink(const ExternalPosition &m)
{
    PayloadWriter w;
    w.f32(m.x);
    w.f32(m.y);
    w.f32(m.z);
    return w.packet(Port::Localization, localization::kExternalPositionChannel);
}

Packet encodeUplink(const ExternalPose &m)
{
    PayloadWriter w;
    w.u8(localization::kExternalPose);
    for (float v : m.position)
        w.f32(v);
    for (float v : m.quaternion)
        w.f32(v);
    return w.packet(Port::Localization, localization::kGenericChannel);
}

Packet encodeUplink(const PackedPositions &m)
{
    assert(m.count >= 1 && m.count <= m.items.size());
    PayloadWriter w;
    for (std::size_t i = 0; i < m.count; ++i) {
        w.u8(m.items[i].id);
        for (std::int16_t mm : m.items[i].positionMm)
            w.i16(mm);
    }
    return w.packet(Port::Localization, localization::kPackedPositionChannel);
}

Packet encodeUplink(const PackedPoses &m)
{
    assert(m.count >= 1 && m.count <= m.items.size());
    PayloadWriter w;
    w.u8(localization::kExternalPosePacked);
    for (std::size_t i = 0; i < m.count; ++i) {
        w.u8(m.items[i].id);
        for (std::int16_t mm : m.items[i].positionMm)
            w.i16(mm);
        w.u32(m.items[i].quaternion);
    }
    return w.packet(Port::Localization, localization::kGenericChannel);
}

Packet encodeUplink(const HighLevelTakeoffLand &m)
{
    PayloadWriter w;
    w.u8(m.land ? highlevel::kLand2 : highlevel::kTakeoff2);
    w.u8(m.groupMask);
    w.f32(m.height);
    w.f32(m.yaw);
    w.flag(m.useCurrentYaw);
    w.f32(m.duration);
    return w.packet(Port::HighLevelCommander, highlevel::kChannel);
}

Packet encodeUplink(const HighLevelStop &m)
{
    PayloadWriter w;
    w.u8(highlevel::kStop);
    w.u8(m.groupMask);
    return w.packet(Port::HighLevelCommander, highlevel::kChannel);
}

Packet encodeUplink(const HighLevelGoTo &m)
{
    PayloadWriter w;
    w.u8(highlevel::kGoTo2);
    w.u8(m.groupMask);
    w.flag(m.relative);
    w.flag(m.linear);
    w.f32(m.x);
    w.f32(m.y);
    w.f32(m.z);
    w.f32(m.yaw);
    w.f32(m.duration);
    return w.packet(Port::HighLevelCommander, highlevel::kChannel);
}

Packet encodeUplink(const HighLevelDefineTrajectory &m)
{
    PayloadWriter w;
    w.u8(highlevel::kDefineTrajectory);
    w.u8(m.trajectoryId);
    w.u8(m.location);
    w.u8(m.type);
    w.u32(m.offset);
    w.u8(m.pieceCount);
    return w.packet(Port::HighLevelCommander, highlevel::kChannel);
}

Packet encodeUplink(const HighLevelStartTrajectory &m)
{
    PayloadWriter w;
    w.u8(highlevel::kStartTrajectory2);
    w.u8(m.groupMask);
    w.flag(m.relativePosition);
    w.flag(m.relativeYaw);
    w.flag(m.reversed);
    w.u8(m.trajectoryId);
    w.f32(m.timescale);
    return w.packet(Port::HighLevelCommander, highlevel::kChannel);
}

Packet encodeUplink(const TocInfoRequest &m)
{
    assert(isTocPort(m.port));
    PayloadWriter w;
    w.u8(toc::kGetInfoV2);
    return w.packet(m.port, toc::kChannel);
}

Packet encodeUplink(const TocItemRequest &m)
{
    assert(isTocPort(m.port));
    PayloadWriter w;
    w.u8(toc::kGetItemV2);
    w.u16(m.id);
    return w.packet(m.port, toc::kChannel);
}

Packet encodeUplink(const ParamReadRequest &m)
{
    PayloadWriter w;
    w.u16(m.id);
    return w.packet(Port::Param, param::kReadChannel);
}

Packet encodeUplink(const ParamWriteRequest &m)
{
    return encodeParamWrite(m);
}

Packet encodeUplink(const ParamSetByNameRequest &m)
{
    PayloadWriter w;
    w.u8(param::kSetByName);
    w.cString(m.group);
    w.cString(m.name);
    w.u8(m.value.type);
    w.paramValue(m.value);
    return w.packet(Port::Param, param::kMiscChannel);
}

Packet encodeUplink(const LogCreateBlock &m)
{
    PayloadWriter w;
    w.u8(m.append ? logging::kAppendBlockV2 : logging::kCreateBlockV2);
    w.u8(m.blockId);
    for (const LogBlockItem &item : m.items) {
        w.u8(item.type);
        w.u16(item.variableId);
    }
    return w.packet(Port::Log, logging::kControlChannel);
}

Packet encodeUplink(const LogStartBlock &m)
{
    PayloadWriter w;
    if (m.legacyUnits) {
        // START takes a u8 period in 10 ms units; like cflib, whole units only (max 2550 ms).
        assert(m.periodMs <= 255 * logging::kLegacyPeriodUnitMs);
        w.u8(logging::kStartBlock);
        w.u8(m.blockId);
        w.u8(static_cast<std::uint8_t>(m.periodMs / logging::kLegacyPeriodUnitMs));
    } else {
        w.u8(logging::kStartBlockV2);
        w.u8(m.blockId);
        w.u16(m.periodMs);
    }
    return w.packet(Port::Log, logging::kControlChannel);
}

Packet encodeLogBlockCommand(std::uint8_t command, std::uint8_t blockId)
{
    PayloadWriter w;
    w.u8(command);
    w.u8(blockId);
    return w.packet(Port::Log, logging::kControlChannel);
}

Packet encodeUplink(const LogStopBlock &m)
{
    return encodeLogBlockCommand(logging::kStopBlock, m.blockId);
}

Packet encodeUplink(const LogDeleteBlock &m)
{
    return encodeLogBlockCommand(logging::kDeleteBlock, m.blockId);
}

Packet encodeUplink(const LogReset &)
{
    PayloadWriter w;
    w.u8(logging::kReset);
    return w.packet(Port::Log, logging::kControlChannel);
}

Packet encodeUplink(const GetProtocolVersion &)
{
    PayloadWriter w;
    w.u8(platform::kGetProtocolVersion);
    return w.packet(Port::Platform, platform::kVersionChannel);
}

Packet encodeUplink(const ArmingRequest &m)
{
    PayloadWriter w;
    if (m.legacy) {
        w.u8(platform::kRequestArming);
        w.flag(m.arm);
        return w.packet(Port::Platform, platform::kCommandChannel);
    }
    w.u8(supervisor::kArmSystem);
    w.flag(m.arm);
    return w.packet(Port::Supervisor, supervisor::kCommandChannel);
}

// cflib's PowerSwitch sends CRTPPacket(0xFF, [0xFE, cmd] + data) through the link driver: the
// header 0xFF is port 15 channel 3 with both link bits, what Packet::make builds.
Packet encodeUplink(const NrfBootloaderCommand &m)
{
    PayloadWriter w;
    w.u8(nrf::kBootloaderMarker);
    w.u8(static_cast<std::uint8_t>(m.command));
    if (m.command == NrfCommand::Reset)
        w.u8(m.toFirmware ? 1 : 0);
    return w.packet(Port::LinkControl, nrf::kChannel);
}

// ---------------------------------------------------------------- uplink decoders

using UplinkResult = Result<UplinkMessage>;

UplinkResult decodeRpyt(PayloadReader &r)
{
    r.setMessage("RPYT setpoint");
    if (!r.expectSize(14))
        return r.error();
    RpytSetpoint m;
    m.roll = r.f32("roll");
    m.pitch = r.f32("pitch");
    m.yawRate = r.f32("yawRate");
    m.thrust = r.u16("thrust");
    return r.finish<UplinkMessage>(m);
}

UplinkResult decodeGenericSetpoint(PayloadReader &r)
{
    const std::uint8_t type = r.u8("type");
    if (r.failed())
        return r.error();
    switch (type) {
    case generic::kStop: {
        r.setMessage("stop setpoint (type 0)");
        return r.finish<UplinkMessage>(StopSetpoint{});
    }
    case generic::kHover: {
        r.setMessage("hover setpoint (type 10)");
        if (!r.expectSize(17))
            return r.error();
        HoverSetpoint m;
        m.vx = r.f32("vx");
        m.vy = r.f32("vy");
        m.yawRate = r.f32("yawRate");
        m.z = r.f32("z");
        return r.finish<UplinkMessage>(m);
    }
    case generic::kPosition: {
        r.setMessage("position setpoint (type 7)");
        if (!r.expectSize(17))
            return r.error();
        PositionSetpoint m;
        m.x = r.f32("x");
        m.y = r.f32("y");
        m.z = r.f32("z");
        m.yawDeg = r.f32("yaw");
        return r.finish<UplinkMessage>(m);
    }
    case generic::kFullState: {
        r.setMessage("full-state setpoint (type 6)");
        if (!r.expectSize(29))
            return r.error();
        FullStateSetpoint m;
        for (float &v : m.position)
            v = fromMilli(r.i16("position"));
        for (float &v : m.velocity)
            v = fromMilli(r.i16("velocity"));
        for (float &v : m.acceleration)
            v = fromMilli(r.i16("acceleration"));
        m.quaternion = decompressQuaternion(readCompressedQuaternion(r, "quaternion"));
        for (float &v : m.bodyRate)
            v = fromMilli(r.i16("bodyRate"));
        return r.finish<UplinkMessage>(m);
    }
    default:
        r.failUnknown("type", 0, type, "0 stop, 6 full state, 7 position, 10 hover");
        return r.error();
    }
}

UplinkResult decodeMetaCommand(PayloadReader &r)
{
    if (!r.expectU8("type", generic::kNotifySetpointStop, "0 notify-setpoint-stop"))
        return r.error();
    // The firmware asserts that exactly the 4-byte "remain valid" field follows (crtp_commander.c).
    r.setMessage("notify-setpoint-stop");
    if (!r.expectSize(5))
        return r.error();
    NotifySetpointStop m;
    m.remainValidMs = r.u32("remainValidMs");
    return r.finish<UplinkMessage>(m);
}

UplinkResult decodeExternalPosition(PayloadReader &r)
{
    r.setMessage("external position");
    if (!r.expectSize(12))
        return r.error();
    ExternalPosition m;
    m.x = r.f32("x");
    m.y = r.f32("y");
    m.z = r.f32("z");
    return r.finish<UplinkMessage>(m);
}

// Packed items have no count field: the firmware loops size / item size times
// (crtp_localization_service.c), so the payload must be a whole, non-zero number of items within
// the item array.
bool expectItems(PayloadReader &r, std::size_t headerSize, std::size_t itemSize, std::size_t maxItems)
{
    const std::size_t body = r.size() - std::min(r.size(), headerSize);
    if (r.size() < headerSize + itemSize || body % itemSize != 0 || body / itemSize > maxItems) {
        r.fail(QStringLiteral("payload is %1, expected %2 + n x %3 bytes with n in 1..%4")
                   .arg(byteCount(r.size())).arg(headerSize).arg(itemSize).arg(maxItems));
        return false;
    }
    return true;
}

UplinkResult decodePackedPositions(PayloadReader &r)
{
    r.setMessage("packed external positions");
    PackedPositions m;
    if (!expectItems(r, 0, localization::kPackedPositionItemSize, m.items.size()))
        return r.error();
    m.count = static_cast<std::uint8_t>(r.size() / localization::kPackedPositionItemSize);
    for (std::size_t i = 0; i < m.count; ++i) {
        r.setItem(static_cast<int>(i));
        m.items[i].id = r.u8("id");
        for (std::int16_t &mm : m.items[i].positionMm)
            mm = r.i16("positionMm");
    }
    return r.finish<UplinkMessage>(m);
}

UplinkResult decodePackedPoses(PayloadReader &r)
{
    r.setMessage("packed external poses (type 9)");
    PackedPoses m;
    if (!expectItems(r, 1, localization::kPackedPoseItemSize, m.items.size()))
        return r.error();
    m.count = static_cast<std::uint8_t>((r.size() - 1) / localization::kPackedPoseItemSize);
    for (std::size_t i = 0; i < m.count; ++i) {
        r.setItem(static_cast<int>(i));
        m.items[i].id = r.u8("id");
        for (std::int16_t &mm : m.items[i].positionMm)
            mm = r.i16("positionMm");
        m.items[i].quaternion = readCompressedQuaternion(r, "quaternion");
    }
    return r.finish<UplinkMessage>(m);
}

UplinkResult decodeLocalizationGeneric(PayloadReader &r)
{
    const std::uint8_t type = r.u8("type");
    if (r.failed())
        return r.error();
    switch (type) {
    case localization::kEmergencyStop:
        r.setMessage("legacy emergency stop (type 3)");
        return r.finish<UplinkMessage>(EmergencyStop{.legacy = true});
    case localization::kEmergencyStopWatchdog:
        r.setMessage("legacy emergency-stop watchdog (type 4)");
        return r.finish<UplinkMessage>(EmergencyStopWatchdog{.legacy = true});
    case localization::kExternalPose: {
        r.setMessage("external pose (type 8)");
        if (!r.expectSize(29))
            return r.error();
        ExternalPose m;
        for (float &v : m.position)
            v = r.f32("position");
        for (float &v : m.quaternion)
            v = r.f32("quaternion");
        return r.finish<UplinkMessage>(m);
    }
    case localization::kExternalPosePacked:
        return decodePackedPoses(r);
    default:
        r.failUnknown("type", 0, type, "3 emergency stop, 4 watchdog, 8 pose, 9 packed poses");
        return r.error();
    }
}

UplinkResult decodeSupervisorCommand(PayloadReader &r)
{
    const std::uint8_t command = r.u8("command");
    if (r.failed())
        return r.error();
    switch (command) {
    case supervisor::kArmSystem: {
        r.setMessage("arming request");
        const bool arm = r.flag("arm");
        return r.finish<UplinkMessage>(ArmingRequest{.arm = arm, .legacy = false});
    }
    case supervisor::kEmergencyStop:
        r.setMessage("emergency stop");
        return r.finish<UplinkMessage>(EmergencyStop{.legacy = false});
    case supervisor::kEmergencyStopWatchdog:
        r.setMessage("emergency-stop watchdog");
        return r.finish<UplinkMessage>(EmergencyStopWatchdog{.legacy = false});
    default:
        r.failUnknown("command", 0, command, "1 arm, 3 emergency stop, 4 watchdog");
        return r.error();
    }
}

UplinkResult decodeHighLevel(PayloadReader &r)
{
    const std::uint8_t command = r.u8("command");
    if (r.failed())
        return r.error();
    switch (command) {
    case highlevel::kStop: {
        r.setMessage("high-level STOP");
        if (!r.expectSize(2))
            return r.error();
        return r.finish<UplinkMessage>(HighLevelStop{.groupMask = r.u8("groupMask")});
    }
    case highlevel::kTakeoff2:
    case highlevel::kLand2: {
        const bool land = command == highlevel::kLand2;
        r.setMessage(land ? "high-level LAND_2" : "high-level TAKEOFF_2");
        if (!r.expectSize(15))
            return r.error();
        HighLevelTakeoffLand m;
        m.land = land;
        m.groupMask = r.u8("groupMask");
        m.height = r.f32("height");
        m.yaw = r.f32("yaw");
        m.useCurrentYaw = r.flag("useCurrentYaw");
        m.duration = r.f32("duration");
        return r.finish<UplinkMessage>(m);
    }
    case highlevel::kGoTo2: {
        r.setMessage("high-level GO_TO_2");
        if (!r.expectSize(24))
            return r.error();
        HighLevelGoTo m;
        m.groupMask = r.u8("groupMask");
        m.relative = r.flag("relative");
        m.linear = r.flag("linear");
        m.x = r.f32("x");
        m.y = r.f32("y");
        m.z = r.f32("z");
        m.yaw = r.f32("yaw");
        m.duration = r.f32("duration");
        return r.finish<UplinkMessage>(m);
    }
    case highlevel::kDefineTrajectory: {
        r.setMessage("high-level DEFINE_TRAJECTORY");
        if (!r.expectSize(9))
            return r.error();
        HighLevelDefineTrajectory m;
        m.trajectoryId = r.u8("trajectoryId");
        m.location = r.u8("location");
        if (!r.failed() && m.location != highlevel::kLocationMemory)
            r.failUnknown("location", 2, m.location, "1 memory");
        m.type = r.u8("type");
        if (!r.failed() && m.type > highlevel::kLastTrajectoryType)
            r.failUnknown("type", 3, m.type, "0 poly4d, 1 compressed");
        m.offset = r.u32("offset");
        m.pieceCount = r.u8("pieceCount");
        return r.finish<UplinkMessage>(m);
    }
    case highlevel::kStartTrajectory2: {
        r.setMessage("high-level START_TRAJECTORY_2");
        if (!r.expectSize(10))
            return r.error();
        HighLevelStartTrajectory m;
        m.groupMask = r.u8("groupMask");
        m.relativePosition = r.flag("relativePosition");
        m.relativeYaw = r.flag("relativeYaw");
        m.reversed = r.flag("reversed");
        m.trajectoryId = r.u8("trajectoryId");
        m.timescale = r.f32("timescale");
        return r.finish<UplinkMessage>(m);
    }
    default:
        r.failUnknown("command", 0, command,
                "3 STOP, 6 DEFINE_TRAJECTORY, 7 TAKEOFF_2, 8 LAND_2, 12 GO_TO_2, 13 START_TRAJECTORY_2");
        return r.error();
    }
}

UplinkResult decodeTocRequest(PayloadReader &r, Port port)
{
    const std::uint8_t command = r.u8("command");
    if (r.failed())
        return r.error();
    switch (command) {
    case toc::kGetInfoV2:
        r.setMessage("TOC GET_INFO_V2");
        return r.finish<UplinkMessage>(TocInfoRequest{.port = port});
    case toc::kGetItemV2: {
        r.setMessage("TOC GET_ITEM_V2");
        if (!r.expectSize(3))
            return r.error();
        return r.finish<UplinkMessage>(TocItemRequest{.port = port, .id = r.u16("id")});
    }
    default:
        r.failUnknown("command", 0, command, "2 GET_ITEM_V2, 3 GET_INFO_V2");
        return r.error();
    }
}

UplinkResult decodeParamRead(PayloadReader &r)
{
    r.setMessage("param read");
    if (!r.expectSize(2))
        return r.error();
    return r.finish<UplinkMessage>(ParamReadRequest{.id = r.u16("id")});
}

// The type byte's bits 0-1 give the value size, 1 << bits (param.h), so the value length is known.
std::size_t paramTypeSize(std::uint8_t type)
{
    return std::size_t{1} << (type & 0x03);
}

UplinkResult decodeParamMisc(PayloadReader &r)
{
    if (!r.expectU8("command", param::kSetByName, "0 SET_BY_NAME"))
        return r.error();
    r.setMessage("param SET_BY_NAME");
    ParamSetByNameRequest m;
    m.group = r.cString("group");
    m.name = r.cString("name");
    const std::uint8_t type = r.u8("type");
    const std::size_t valueAt = r.offset();
    m.value = r.paramValue("value", 1);
    m.value.type = type;
    if (!r.failed() && m.value.size != paramTypeSize(m.value.type)) {
        r.failField("value", valueAt, QStringLiteral("has %1, but type 0x%2 takes %3")
                                          .arg(byteCount(m.value.size))
                                          .arg(m.value.type, 2, 16, QLatin1Char('0'))
                                          .arg(byteCount(paramTypeSize(m.value.type))));
    }
    return r.finish<UplinkMessage>(m);
}

bool isValidLogType(std::uint8_t type)
{
    const auto storage = static_cast<std::uint8_t>(type >> 4);
    const auto fetch = static_cast<std::uint8_t>(type & 0x0F);
    return storage >= logging::kFirstVariableType && storage <= logging::kLastVariableType
        && fetch >= logging::kFirstVariableType && fetch <= logging::kLastVariableType;
}

UplinkResult decodeLogCreateBlock(PayloadReader &r, bool append)
{
    r.setMessage(append ? "log APPEND_BLOCK_V2" : "log CREATE_BLOCK_V2");
    LogCreateBlock m;
    m.append = append;
    m.blockId = r.u8("blockId");
    if (!r.failed() && r.remaining() % logging::kBlockItemSize != 0) {
        r.fail(QStringLiteral("%1 of items after payload offset 2, expected a multiple of %2")
                   .arg(byteCount(r.remaining())).arg(logging::kBlockItemSize));
    }
    while (!r.failed() && r.remaining() > 0) {
        r.setItem(static_cast<int>(m.items.size()));
        const std::size_t at = r.offset();
        LogBlockItem item;
        item.type = r.u8("type");
        if (!r.failed() && !isValidLogType(item.type))
            r.failField("type", at, QStringLiteral("0x%1 is not (storage << 4) | fetch with both in 1..8")
                                        .arg(item.type, 2, 16, QLatin1Char('0')));
        item.variableId = r.u16("variableId");
        m.items.push_back(item);
    }
    return r.finish<UplinkMessage>(std::move(m));
}

UplinkResult decodeLogControl(PayloadReader &r)
{
    const std::uint8_t command = r.u8("command");
    if (r.failed())
        return r.error();
    switch (command) {
    case logging::kCreateBlockV2:
    case logging::kAppendBlockV2:
        return decodeLogCreateBlock(r, command == logging::kAppendBlockV2);
    case logging::kStartBlock: {
        r.setMessage("log START");
        if (!r.expectSize(3))
            return r.error();
        LogStartBlock m;
        m.blockId = r.u8("blockId");
        m.periodMs = static_cast<std::uint16_t>(r.u8("period") * logging::kLegacyPeriodUnitMs);
        m.legacyUnits = true;
        return r.finish<UplinkMessage>(m);
    }
    case logging::kStartBlockV2: {
        r.setMessage("log START_BLOCK_V2");
        if (!r.expectSize(4))
            return r.error();
        LogStartBlock m;
        m.blockId = r.u8("blockId");
        m.periodMs = r.u16("periodMs");
        m.legacyUnits = false;
        return r.finish<UplinkMessage>(m);
    }
    case logging::kStopBlock: {
        r.setMessage("log STOP");
        if (!r.expectSize(2))
            return r.error();
        return r.finish<UplinkMessage>(LogStopBlock{.blockId = r.u8("blockId")});
    }
    case logging::kDeleteBlock: {
        r.setMessage("log DELETE");
        if (!r.expectSize(2))
            return r.error();
        return r.finish<UplinkMessage>(LogDeleteBlock{.blockId = r.u8("blockId")});
    }
    case logging::kReset:
        r.setMessage("log RESET");
        return r.finish<UplinkMessage>(LogReset{});
    default:
        r.failUnknown("command", 0, command, "2 DELETE, 3 START, 4 STOP, 5 RESET, 6 CREATE, 7 APPEND, 8 START_V2");
        return r.error();
    }
}

UplinkResult decodePlatformCommand(PayloadReader &r)
{
    if (!r.expectU8("command", platform::kRequestArming, "1 request arming"))
        return r.error();
    r.setMessage("arming request");
    const bool arm = r.flag("arm");
    return r.finish<UplinkMessage>(ArmingRequest{.arm = arm, .legacy = true});
}

// handleBootloaderCmd switches on data[2]; the nRF ignores the commands it does not know and a
// RESET whose packet is not exactly 4 bytes, so those stay null packets here.
std::optional<UplinkMessage> decodeNrfCommand(const Packet &packet)
{
    const auto payload = packet.payload();
    if (packet.channel() != nrf::kChannel || payload.size() < 2 || payload[0] != nrf::kBootloaderMarker)
        return std::nullopt;
    switch (payload[1]) {
    case static_cast<std::uint8_t>(NrfCommand::AllOff):
    case static_cast<std::uint8_t>(NrfCommand::SysOff):
    case static_cast<std::uint8_t>(NrfCommand::SysOn):
    case static_cast<std::uint8_t>(NrfCommand::ResetInit):
        return UplinkMessage{NrfBootloaderCommand{.command = static_cast<NrfCommand>(payload[1])}};
    case static_cast<std::uint8_t>(NrfCommand::Reset):
        if (payload.size() != 3)
            return std::nullopt;
        return UplinkMessage{NrfBootloaderCommand{.command = NrfCommand::Reset, .toFirmware = payload[2] != 0}};
    default:
        return std::nullopt;
    }
}

UplinkResult decodePlatformVersion(PayloadReader &r)
{
    if (!r.expectU8("command", platform::kGetProtocolVersion, "0 get protocol version"))
        return r.error();
    r.setMessage("get protocol version");
    return r.finish<UplinkMessage>(GetProtocolVersion{});
}

} // namespace

// ---------------------------------------------------------------- public entry points

Packet encode(const UplinkMessage &message)
{
    return std::visit([](const auto &m) { return encodeUplink(m); }, message);
}

Result<UplinkMessage> decodeUplink(const Packet &packet)
{
    if (packet.isNull()) {
        if (std::optional<UplinkMessage> command = decodeNrfCommand(packet))
            return std::move(*command);
        return UplinkMessage{NullPacket{}};
    }
    PayloadReader r(packet);
    const std::uint8_t channel = packet.channel();
    switch (packet.port()) {
    case Port::LinkControl:
        if (channel == kEchoChannel)
            return decodeEcho<EchoRequest, UplinkMessage>(r);
        break;
    case Port::Commander:
        if (channel == kRpytChannel)
            return decodeRpyt(r);
        break;
    case Port::GenericSetpoint:
        if (channel == generic::kSetpointChannel)
            return decodeGenericSetpoint(r);
        if (channel == generic::kMetaChannel)
            return decodeMetaCommand(r);
        break;
    case Port::Localization:
        if (channel == localization::kExternalPositionChannel)
            return decodeExternalPosition(r);
        if (channel == localization::kGenericChannel)
            return decodeLocalizationGeneric(r);
        if (channel == localization::kPackedPositionChannel)
            return decodePackedPositions(r);
        break;
    case Port::Supervisor:
        if (channel == supervisor::kCommandChannel)
            return decodeSupervisorCommand(r);
        break;
    case Port::HighLevelCommander:
        if (channel == highlevel::kChannel)
            return decodeHighLevel(r);
        break;
    case Port::Param:
        if (channel == toc::kChannel)
            return decodeTocRequest(r, Port::Param);
        if (channel == param::kReadChannel)
            return decodeParamRead(r);
        if (channel == param::kWriteChannel)
            return decodeParamWrite<ParamWriteRequest, UplinkMessage>(r, "param write");
        if (channel == param::kMiscChannel)
            return decodeParamMisc(r);
        break;
    case Port::Log:
        if (channel == toc::kChannel)
            return decodeTocRequest(r, Port::Log);
        if (channel == logging::kControlChannel)
            return decodeLogControl(r);
        break;
    case Port::Platform:
        if (channel == platform::kCommandChannel)
            return decodePlatformCommand(r);
        if (channel == platform::kVersionChannel)
            return decodePlatformVersion(r);
        break;
    default:
        break;
    }
    r.failNoMessage("uplink");
    return r.error();
}

} // namespace swarm::crtp
