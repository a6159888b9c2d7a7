#pragma once

// Typed CRTP messages and their byte codec, shared by the ground side (encodes uplink, decodes
// downlink) and the simulated Crazyflie (decodes uplink, encodes downlink), so both speak exactly
// the same bytes. Layouts: bitcraze/crazyflie-firmware src/modules/src/crtp_*.c, param_logic.c,
// log.c (and cflib's matching encoders); all little-endian, packed. Values are on-wire values (degrees, the firmware's
// sign conventions); converting from SI and the world frame is the caller's job. Every message compares field by field
// (defaulted operator==), so round trips can be checked directly.

#include "radio/CrtpPacket.h"

#include <array>
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

namespace swarm::crtp {

// ---------------------------------------------------------------- uplink (PC -> Crazyflie)

/// Null/poll packet (port 15 channel 3), also the "empty" ack payload byte 0xF3 from the nRF.
/// Decoding maps every port-15-channel-3 packet to this, whatever its link bits and payload, except
/// the nRF power/reset commands of NrfCommand: the payload forms (safelink FF 05 01, scan probe FF
/// FF FF, other bootloader commands FF FE .., the RSSI ack F3 01 rssi) are link-layer traffic that
/// the radio chips consume (crazyflie2-nrf-firmware src/esb.c; firmware
/// docs/functional-areas/crtp/crtp_link.md), so they never reach a CRTP port.
struct NullPacket
{
    bool operator==(const NullPacket &) const = default;
};

/// Link echo (port 15 channel 0): the Crazyflie returns the payload unchanged.
struct EchoRequest
{
    std::array<std::uint8_t, kMaxPayload> data{};
    std::uint8_t size = 0;

    bool operator==(const EchoRequest &) const = default;
};

/// Legacy RPYT setpoint, port 3 channel 0, 14 bytes: float roll, pitch (deg), yaw (deg/s in the
/// default rate mode), uint16 thrust. On-wire signs: the firmware negates yaw rate, and its legacy
/// frame has pitch inverted (cflib sends -pitch), crtp_commander_rpyt.c.
struct RpytSetpoint
{
    float roll = 0.0f;
    float pitch = 0.0f;
    float yawRate = 0.0f;
    std::uint16_t thrust = 0;

    bool operator==(const RpytSetpoint &) const = default;
};

/// Generic setpoint type 0 (port 7 ch 0): motors off.
struct StopSetpoint
{
    bool operator==(const StopSetpoint &) const = default;
};

/// Port 7 channel 1, type 0: relax the priority so the high-level commander can take over.
struct NotifySetpointStop
{
    std::uint32_t remainValidMs = 0;

    bool operator==(const NotifySetpointStop &) const = default;
};

/// Generic setpoint type 10 (hover): body-frame vx, vy [m/s], yaw rate [deg/s], absolute z [m].
struct HoverSetpoint
{
    float vx = 0, vy = 0, yawRate = 0, z = 0;

    bool operator==(const HoverSetpoint &) const = default;
};

/// Generic setpoint type 7: absolute x, y, z [m], yaw [deg].
struct PositionSetpoint
{
    float x = 0, y = 0, z = 0, yawDeg = 0;

    bool operator==(const PositionSetpoint &) const = default;
};

/// Generic setpoint type 6, quantised on the wire: mm, mm/s, mm/s^2, compressed quaternion,
/// body rates in milli-rad/s.
struct FullStateSetpoint
{
    std::array<float, 3> position{};     ///< m
    std::array<float, 3> velocity{};     ///< m/s
    std::array<float, 3> acceleration{}; ///< m/s^2
    std::array<float, 4> quaternion{0, 0, 0, 1}; ///< x, y, z, w
    std::array<float, 3> bodyRate{};     ///< rad/s

    bool operator==(const FullStateSetpoint &) const = default;
};

/// Emergency stop: supervisor port 9 ch 1 cmd 0x03 (protocol >= 12) or the legacy localization
/// port 6 ch 1 type 3. Latches until reboot.
struct EmergencyStop
{
    bool legacy = false;

    bool operator==(const EmergencyStop &) const = default;
};

/// Arm (arm = true) or disarm: supervisor port 9 ch 1 [0x01, arm] (crtp_supervisor.c
/// CMD_ARM_SYSTEM, CRTP protocol >= 12, firmware 2026.04) or, legacy, platform port 13 ch 0
/// [0x01, arm] (platformservice.c armSystem, 2023.06+, deprecated but kept in 2026.04). cflib's
/// supervisor.send_arming_request picks the legacy form for protocol < 12. The firmware calls
/// supervisorRequestArming(): arming is refused unless the supervisor is in PreFlChecksPassed.
struct ArmingRequest
{
    bool arm = true;
    bool legacy = false;

    bool operator==(const ArmingRequest &) const = default;
};

/// The nRF51's power and reset commands, port 15 channel 3 [0xFE, command, ...]: what cflib's
/// utils/power_switch.py PowerSwitch sends (BOOTLOADER_CMD_*) and crazyflie2-nrf-firmware
/// src/main.c handleBootloaderCmd executes. The nRF consumes them; they never reach the STM32.
enum class NrfCommand : std::uint8_t {
    AllOff = 0x01,    ///< platform power down (nRF and STM32), like the power button
    SysOff = 0x02,    ///< STM32 and decks off, the nRF stays up (stm_power_down)
    SysOn = 0x03,     ///< STM32 and decks on: boots the firmware (stm_power_up)
    Reset = 0xF0,     ///< [0xF0, 1] reboot the whole platform into the firmware, [0xF0, 0] into the bootloader; only after ResetInit
    ResetInit = 0xFF, ///< arms Reset; the nRF answers [FE FF + its 6-byte address]
};

/// One nRF command. cflib restarts a Crazyflie with ResetInit then Reset{toFirmware}
/// (reboot_to_fw), or power-cycles the STM32 with SysOff, 1 s, SysOn (stm_power_cycle).
struct NrfBootloaderCommand
{
    NrfCommand command = NrfCommand::ResetInit;
    bool toFirmware = true; ///< Reset only: boot into the firmware rather than the bootloader

    bool operator==(const NrfBootloaderCommand &) const = default;
};

/// Emergency-stop keep-alive watchdog (port 9 ch 1 cmd 0x04, legacy port 6 ch 1 type 4).
struct EmergencyStopWatchdog
{
    bool legacy = false;

    bool operator==(const EmergencyStopWatchdog &) const = default;
};

/// Localization port 6 channel 0: external position x, y, z [m] as float32.
struct ExternalPosition
{
    float x = 0, y = 0, z = 0;

    bool operator==(const ExternalPosition &) const = default;
};

/// Localization port 6 channel 1 type 8: external pose, float32 x, y, z and qx, qy, qz, qw.
struct ExternalPose
{
    std::array<float, 3> position{};
    std::array<float, 4> quaternion{0, 0, 0, 1};

    bool operator==(const ExternalPose &) const = default;
};

/// One item of the packed broadcast (port 6 ch 2): id = last address byte, position in mm.
struct PackedPositionItem
{
    std::uint8_t id = 0;
    std::array<std::int16_t, 3> positionMm{};

    bool operator==(const PackedPositionItem &) const = default;
};

/// Port 6 channel 2, up to 4 items of 7 bytes.
struct PackedPositions
{
    std::array<PackedPositionItem, 4> items{};
    std::uint8_t count = 0;

    bool operator==(const PackedPositions &) const = default;
};

/// One item of a packed pose (port 6 ch 1 type 9): position in mm plus compressed quaternion.
struct PackedPoseItem
{
    std::uint8_t id = 0;
    std::array<std::int16_t, 3> positionMm{};
    std::uint32_t quaternion = 0xC0000000u;

    bool operator==(const PackedPoseItem &) const = default;
};

struct PackedPoses
{
    std::array<PackedPoseItem, 2> items{};
    std::uint8_t count = 0;

    bool operator==(const PackedPoses &) const = default;
};

/// High-level commander (port 8): TAKEOFF_2 (id 7) and LAND_2 (id 8) share this layout.
struct HighLevelTakeoffLand
{
    bool land = false;
    std::uint8_t groupMask = 0;
    float height = 0;   ///< m, absolute
    float yaw = 0;      ///< rad
    bool useCurrentYaw = false;
    float duration = 0; ///< s

    bool operator==(const HighLevelTakeoffLand &) const = default;
};

struct HighLevelStop
{
    std::uint8_t groupMask = 0;

    bool operator==(const HighLevelStop &) const = default;
};

/// GO_TO_2 (id 12).
struct HighLevelGoTo
{
    std::uint8_t groupMask = 0;
    bool relative = false;
    bool linear = false;
    float x = 0, y = 0, z = 0; ///< m
    float yaw = 0;             ///< rad
    float duration = 0;        ///< s

    bool operator==(const HighLevelGoTo &) const = default;
};

/// DEFINE_TRAJECTORY (id 6).
struct HighLevelDefineTrajectory
{
    std::uint8_t trajectoryId = 0;
    std::uint8_t location = 1; ///< 1 = memory
    std::uint8_t type = 0;     ///< 0 poly4d, 1 compressed
    std::uint32_t offset = 0;
    std::uint8_t pieceCount = 0;

    bool operator==(const HighLevelDefineTrajectory &) const = default;
};

/// START_TRAJECTORY_2 (id 13).
struct HighLevelStartTrajectory
{
    std::uint8_t groupMask = 0;
    bool relativePosition = false;
    bool relativeYaw = false;
    bool reversed = false;
    std::uint8_t trajectoryId = 0;
    float timescale = 1.0f;

    bool operator==(const HighLevelStartTrajectory &) const = default;
};

/// Param and log TOC requests on channel 0 of port 2 or 5 (V2, 16-bit ids).
struct TocInfoRequest
{
    Port port = Port::Param;

    bool operator==(const TocInfoRequest &) const = default;
};
struct TocItemRequest
{
    Port port = Port::Param;
    std::uint16_t id = 0;

    bool operator==(const TocItemRequest &) const = default;
};

/// Param value bytes as stored on the wire (1, 2, 4 or 8 bytes, little-endian), with the TOC type
/// byte that says how to read them (param.h: 0x08 u8 ... 0x06 float, 0x07 double).
struct ParamValue
{
    std::uint8_t type = 0x08;
    std::array<std::uint8_t, 8> bytes{};
    std::uint8_t size = 0;

    bool operator==(const ParamValue &) const = default;
};

/// Port 2 ch 1: read parameter id.
struct ParamReadRequest
{
    std::uint16_t id = 0;

    bool operator==(const ParamReadRequest &) const = default;
};

/// Port 2 ch 2: write parameter id; the size of the value comes from the TOC (value.type unknown
/// on decode, so the decoder fills only bytes and size).
struct ParamWriteRequest
{
    std::uint16_t id = 0;
    ParamValue value{};

    bool operator==(const ParamWriteRequest &) const = default;
};

/// Port 2 ch 3 misc 0x00: set by name, no TOC needed; the type must match the parameter's.
struct ParamSetByNameRequest
{
    std::string group{};
    std::string name{};
    ParamValue value{};

    bool operator==(const ParamSetByNameRequest &) const = default;
};

/// Log variable reference in a block: log type byte (storage<<4 | fetch) and TOC id.
struct LogBlockItem
{
    std::uint8_t type = 0x77;
    std::uint16_t variableId = 0;

    bool operator==(const LogBlockItem &) const = default;
};

/// Log control (port 5 ch 1): CREATE_BLOCK_V2 (0x06) / APPEND_BLOCK_V2 (0x07).
struct LogCreateBlock
{
    bool append = false;
    std::uint8_t blockId = 0;
    std::vector<LogBlockItem> items{};

    bool operator==(const LogCreateBlock &) const = default;
};

/// START (0x03, period in 10 ms units) or START_BLOCK_V2 (0x08, period in ms). periodMs holds
/// milliseconds in both cases; 'legacyUnits' chooses the wire form.
struct LogStartBlock
{
    std::uint8_t blockId = 0;
    std::uint16_t periodMs = 0;
    bool legacyUnits = true;

    bool operator==(const LogStartBlock &) const = default;
};

struct LogStopBlock
{
    std::uint8_t blockId = 0;

    bool operator==(const LogStopBlock &) const = default;
};
struct LogDeleteBlock
{
    std::uint8_t blockId = 0;

    bool operator==(const LogDeleteBlock &) const = default;
};
struct LogReset
{
    bool operator==(const LogReset &) const = default;
};

/// Platform port 13 ch 1 cmd 0: get the CRTP protocol version.
struct GetProtocolVersion
{
    bool operator==(const GetProtocolVersion &) const = default;
};

using UplinkMessage = std::variant<NullPacket, EchoRequest, RpytSetpoint, StopSetpoint,
    NotifySetpointStop, HoverSetpoint, PositionSetpoint, FullStateSetpoint, EmergencyStop,
    EmergencyStopWatchdog, ExternalPosition, ExternalPose, PackedPositions, PackedPoses,
    HighLevelTakeoffLand, HighLevelStop, HighLevelGoTo, HighLevelDefineTrajectory,
    HighLevelStartTrajectory, TocInfoRequest, TocItemRequest, ParamReadRequest, ParamWriteRequest,
    ParamSetByNameRequest, LogCreateBlock, LogStartBlock, LogStopBlock, LogDeleteBlock, LogReset,
    GetProtocolVersion, ArmingRequest, NrfBootloaderCommand>;

/// Encodes one uplink message. Every alternative has a byte-exact form (tests/radio/tst_crtpcodec.cpp).
/// Floats quantised to int16 (full state: mm, mm/s, mm/s^2, mrad/s) round to nearest and saturate
/// at the int16 range. A message that cannot fit a packet (strings or item lists too long) or a
/// non-finite value to quantise is a programming error and asserted.
Packet encode(const UplinkMessage &message);

/// Decodes what a Crazyflie would receive. Malformed input (wrong length, NaN or infinite floats,
/// unknown type byte, port or channel this codec does not know) is an Error naming the port,
/// channel and byte offset or field; it never asserts. The link bits of the header (3..2) are
/// ignored, since safelink toggles them. ParamWriteRequest takes every byte after the id as the
/// value (1..8 bytes) and leaves value.type at its default, as only the TOC knows it.
Result<UplinkMessage> decodeUplink(const Packet &packet);

// ---------------------------------------------------------------- downlink (Crazyflie -> PC)

struct EchoReply
{
    std::array<std::uint8_t, kMaxPayload> data{};
    std::uint8_t size = 0;

    bool operator==(const EchoReply &) const = default;
};

/// TOC info (cmd 0x03): param [count u16, crc u32]; log adds [max blocks u8, max ops u8].
struct TocInfoReply
{
    Port port = Port::Param;
    std::uint16_t count = 0;
    std::uint32_t crc = 0;
    std::uint8_t maxBlocks = 0; ///< log only
    std::uint8_t maxOps = 0;    ///< log only

    bool operator==(const TocInfoReply &) const = default;
};

/// TOC item (cmd 0x02): [id u16, type u8, group\0, name\0].
struct TocItemReply
{
    Port port = Port::Param;
    std::uint16_t id = 0;
    std::uint8_t type = 0;
    std::string group{};
    std::string name{};

    bool operator==(const TocItemReply &) const = default;
};

/// Param read reply (ch 1): [id u16, status u8, value].
struct ParamReadReply
{
    std::uint16_t id = 0;
    std::uint8_t status = 0;
    ParamValue value{};

    bool operator==(const ParamReadReply &) const = default;
};

/// Param write reply (ch 2): echoes [id u16, value].
struct ParamWriteReply
{
    std::uint16_t id = 0;
    ParamValue value{};

    bool operator==(const ParamWriteReply &) const = default;
};

/// Set-by-name reply (ch 3, 0x00): [0x00, group\0, name\0, errno].
struct ParamSetByNameReply
{
    std::string group{};
    std::string name{};
    std::uint8_t errorCode = 0;

    bool operator==(const ParamSetByNameReply &) const = default;
};

/// Log control reply (port 5 ch 1): [cmd, block id, errno].
struct LogControlReply
{
    std::uint8_t command = 0;
    std::uint8_t blockId = 0;
    std::uint8_t errorCode = 0;

    bool operator==(const LogControlReply &) const = default;
};

/// Log data (port 5 ch 2): [block id, timestamp u24 ms since boot, up to 26 value bytes].
struct LogData
{
    std::uint8_t blockId = 0;
    std::uint32_t timestampMs = 0;
    std::array<std::uint8_t, 26> values{};
    std::uint8_t size = 0;

    bool operator==(const LogData &) const = default;
};

struct ProtocolVersionReply
{
    std::uint8_t version = 0;

    bool operator==(const ProtocolVersionReply &) const = default;
};

/// The answer to an ArmingRequest: supervisor port 9 ch 1 [0x81, success, armed]
/// (crtp_supervisor.c sendSupervisorResponse), or the platform command echoed on port 13 ch 0:
/// [0x01, success, armed] in 2026.04, [0x01, success] before (platformservice.c set p->size = 2,
/// cutting the armed byte off), so armedKnown is false then.
struct ArmingReply
{
    bool legacy = false;
    bool success = false;
    bool armed = false;
    bool armedKnown = true;

    bool operator==(const ArmingReply &) const = default;
};

/// Console text (port 0).
struct ConsoleText
{
    std::string text{};

    bool operator==(const ConsoleText &) const = default;
};

using DownlinkMessage = std::variant<NullPacket, EchoReply, TocInfoReply, TocItemReply,
    ParamReadReply, ParamWriteReply, ParamSetByNameReply, LogControlReply, LogData,
    ProtocolVersionReply, ConsoleText, ArmingReply>;

Packet encode(const DownlinkMessage &message);

/// Decodes what the ground station receives in an ack payload. Same error rules as decodeUplink;
/// the value type of ParamReadReply and ParamWriteReply is likewise left at its default. Replies
/// this codec has no message for (high-level commander results on port 8, the 1-byte answer to a
/// TOC item id past the end, param VALUE_UPDATED pushes) are Errors that say so.
Result<DownlinkMessage> decodeDownlink(const Packet &packet);

// ---------------------------------------------------------------- helpers

/// Compressed quaternion (cflib utils/encoding.py, firmware quatcompress.h): 2 bits index of the
/// largest component (x, y, z, w = 0..3), then for each other component 1 sign bit + 9 bits
/// round(511 |q_i| sqrt 2). Input is a unit quaternion x, y, z, w; q and -q give the same code.
/// Decompression returns the largest component positive; a code whose three small components exceed
/// unit length yields 0 for the largest (decodeUplink rejects such codes).
std::uint32_t compressQuaternion(const std::array<float, 4> &q);
std::array<float, 4> decompressQuaternion(std::uint32_t packed);

/// Little-endian param value helpers for the common types.
ParamValue paramValueU8(std::uint8_t v);
ParamValue paramValueFloat(float v);

} // namespace swarm::crtp
