#pragma once

// Internal to core/radio: the port, channel, command and type numbers of every CRTP message the
// codec knows, shared by the uplink and downlink codecs. Ids come from the firmware files named per
// group (bitcraze/crazyflie-firmware src/modules/).

#include "radio/CrtpPacket.h"

#include <cstddef>
#include <cstdint>

namespace swarm::crtp::detail {

inline constexpr std::uint8_t kEchoChannel = 0; // port 15 (crtp_link.md)
inline constexpr std::uint8_t kConsoleChannel = 0;
inline constexpr std::uint8_t kRpytChannel = 0; // port 3 (crtp_commander_rpyt.c)

namespace generic { // port 7 channel 0 setpoint types (crtp_commander_generic.c)
inline constexpr std::uint8_t kSetpointChannel = 0;
inline constexpr std::uint8_t kMetaChannel = 1;
inline constexpr std::uint8_t kStop = 0;
inline constexpr std::uint8_t kFullState = 6;
inline constexpr std::uint8_t kPosition = 7;
inline constexpr std::uint8_t kHover = 10;
inline constexpr std::uint8_t kNotifySetpointStop = 0; // meta-command on channel 1 (crtp_commander.c)
} // namespace generic

namespace localization { // port 6 (crtp_localization_service.h)
inline constexpr std::uint8_t kExternalPositionChannel = 0;
inline constexpr std::uint8_t kGenericChannel = 1;
inline constexpr std::uint8_t kPackedPositionChannel = 2;
inline constexpr std::uint8_t kEmergencyStop = 3;
inline constexpr std::uint8_t kEmergencyStopWatchdog = 4;
inline constexpr std::uint8_t kExternalPose = 8;
inline constexpr std::uint8_t kExternalPosePacked = 9;
inline constexpr std::size_t kPackedPositionItemSize = 7; // id u8 + 3 x int16 mm
inline constexpr std::size_t kPackedPoseItemSize = 11;    // id u8 + 3 x int16 mm + quat u32
} // namespace localization

namespace supervisor { // port 9 channel 1 commands (crtp_supervisor.h, crtp_supervisor.c)
inline constexpr std::uint8_t kCommandChannel = 1;
inline constexpr std::uint8_t kArmSystem = 0x01;
inline constexpr std::uint8_t kResponse = 0x80; // CMD_RESPONSE, ORed into a reply's command byte
inline constexpr std::uint8_t kEmergencyStop = 0x03;
inline constexpr std::uint8_t kEmergencyStopWatchdog = 0x04;
} // namespace supervisor

namespace highlevel { // port 8 channel 0 command ids (crtp_commander_high_level.c)
inline constexpr std::uint8_t kChannel = 0;
inline constexpr std::uint8_t kStop = 3;
inline constexpr std::uint8_t kDefineTrajectory = 6;
inline constexpr std::uint8_t kTakeoff2 = 7;
inline constexpr std::uint8_t kLand2 = 8;
inline constexpr std::uint8_t kGoTo2 = 12;
inline constexpr std::uint8_t kStartTrajectory2 = 13;
inline constexpr std::uint8_t kLocationMemory = 1; // TRAJECTORY_LOCATION_MEM
inline constexpr std::uint8_t kLastTrajectoryType = 1; // 0 poly4d, 1 compressed
} // namespace highlevel

namespace toc { // channel 0 of ports 2 and 5, V2 commands (crtp_parameters.md, crtp_log.md)
inline constexpr std::uint8_t kChannel = 0;
inline constexpr std::uint8_t kGetItemV2 = 0x02;
inline constexpr std::uint8_t kGetInfoV2 = 0x03;
} // namespace toc

namespace param { // port 2 (param_logic.c)
inline constexpr std::uint8_t kReadChannel = 1;
inline constexpr std::uint8_t kWriteChannel = 2;
inline constexpr std::uint8_t kMiscChannel = 3;
inline constexpr std::uint8_t kSetByName = 0x00;
inline constexpr std::size_t kMaxValueSize = 8;
} // namespace param

namespace logging { // port 5 (log.c)
inline constexpr std::uint8_t kControlChannel = 1;
inline constexpr std::uint8_t kDataChannel = 2;
inline constexpr std::uint8_t kDeleteBlock = 0x02;
inline constexpr std::uint8_t kStartBlock = 0x03;
inline constexpr std::uint8_t kStopBlock = 0x04;
inline constexpr std::uint8_t kReset = 0x05;
inline constexpr std::uint8_t kCreateBlockV2 = 0x06;
inline constexpr std::uint8_t kAppendBlockV2 = 0x07;
inline constexpr std::uint8_t kStartBlockV2 = 0x08;
inline constexpr std::uint16_t kLegacyPeriodUnitMs = 10;
inline constexpr std::size_t kBlockItemSize = 3; // log type u8 + variable id u16
inline constexpr std::uint8_t kFirstVariableType = 1; // fetch/storage types 1 u8 ... 8 fp16 (log.h)
inline constexpr std::uint8_t kLastVariableType = 8;
} // namespace logging

namespace platform { // port 13 (crtp_platform.md, platformservice.c)
inline constexpr std::uint8_t kCommandChannel = 0; // platformCommand
inline constexpr std::uint8_t kRequestArming = 0x01; // armSystem (2023.06+), cflib PLATFORM_REQUEST_ARMING
inline constexpr std::uint8_t kVersionChannel = 1;
inline constexpr std::uint8_t kGetProtocolVersion = 0;
} // namespace platform

namespace nrf { // port 15 channel 3 packets [0xFE, cmd, ...] the nRF51 consumes (crazyflie2-nrf-firmware main.c)
inline constexpr std::uint8_t kChannel = 3;
inline constexpr std::uint8_t kBootloaderMarker = 0xFE;
} // namespace nrf

// TOC requests and replies exist on the param and log ports only.
inline constexpr bool isTocPort(Port port)
{
    return port == Port::Param || port == Port::Log;
}

} // namespace swarm::crtp::detail
