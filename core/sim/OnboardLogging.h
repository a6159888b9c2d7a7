#pragma once

#include "radio/CrtpMessages.h"
#include "sim/DownlinkQueue.h"
#include "vehicle/FirmwareVersion.h"

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace swarm::sim {

/// Values the simulated firmware exposes to the log subsystem, refreshed every stabilizer step.
struct OnboardTelemetry
{
    float batteryVoltage = 0.0f; ///< pm.vbat [V], filtered as the firmware reports it
    std::int8_t powerState = 0;  ///< pm.state: 0 battery, 3 low power
    std::uint8_t batteryLevel = 0; ///< pm.batteryLevel [%]
    float roll = 0.0f, pitch = 0.0f, yaw = 0.0f; ///< stabilizer.* [deg], legacy frame
    float thrust = 0.0f;         ///< stabilizer.thrust, command units
    std::array<std::uint16_t, 4> motors{}; ///< motor.m1..m4
    std::uint16_t supervisorInfo = 0; ///< supervisor.info, the bitfield of supervisor.c
};

/// The log subsystem (log.c): a TOC of variables, V2 block creation with the firmware's limits
/// (26 value bytes per block, 16 blocks, 128 operations), periodic data packets. The TOC types
/// supervisor.info as the firmware version does (FirmwareTraits::supervisorInfo16Bit: u16, or u8).
class OnboardLogging
{
public:
    static constexpr std::size_t kMaxBlocks = 16;
    static constexpr std::size_t kMaxOperations = 128;
    static constexpr std::size_t kMaxBlockBytes = 26;

    /// bootTime [s]: when the firmware booted; LogData timestamps count from it.
    explicit OnboardLogging(vehicle::FirmwareVersion version = vehicle::kDefaultFirmwareVersion, double bootTime = 0.0);

    /// Handles a log-port request; returns the reply the firmware queues.
    std::optional<crtp::DownlinkMessage> handle(const crtp::UplinkMessage &request, double t);
    /// Queues the data packets of started blocks that are due at time t.
    void emitDue(double t, const OnboardTelemetry &telemetry, DownlinkQueue &out);

    std::size_t variableCount() const { return m_variables.size(); }
    int idOf(const std::string &group, const std::string &name) const;

private:
    enum class Source : std::uint8_t {
        Vbat, PowerState, BatteryLevel, Roll, Pitch, Yaw, Thrust, Motor1, Motor2, Motor3, Motor4, Supervisor
    };
    struct Variable
    {
        std::string group;
        std::string name;
        std::uint8_t type; ///< log.h fetch type: 1 u8, 2 u16, 4 i8, 7 float
        Source source;
    };
    struct Block
    {
        std::uint8_t id = 0;
        std::vector<crtp::LogBlockItem> items;
        std::size_t bytes = 0;
        double period = 0.0; ///< s, 0 = not started
        double nextDue = -1.0; ///< s, -1 = not started
    };

    double sourceValue(Source source, const OnboardTelemetry &telemetry) const;
    std::size_t operationCount() const;
    Block *findBlock(std::uint8_t id);

    std::vector<Variable> m_variables;
    std::vector<Block> m_blocks;
    std::uint32_t m_crc = 0;
    double m_bootTime = 0.0;
};

} // namespace swarm::sim
