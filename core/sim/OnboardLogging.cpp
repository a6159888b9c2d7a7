#include "sim/OnboardLogging.h"

#include "sim/FirmwareErrno.h"

#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace swarm::sim {

namespace {

// Log control command bytes (crtp_log.md).
constexpr std::uint8_t kCreateBlockV2 = 0x06, kAppendBlockV2 = 0x07, kStart = 0x03, kStartV2 = 0x08,
                       kStop = 0x04, kDelete = 0x02, kReset = 0x05;

/// Size in bytes of a log fetch type (log.h): 1 u8, 2 u16, 3 u32, 4 i8, 5 i16, 6 i32, 7 float.
std::size_t fetchSize(std::uint8_t type)
{
    switch (type & 0x0F) {
    case 1:
    case 4:
        return 1;
    case 2:
    case 5:
        return 2;
    case 3:
    case 6:
    case 7:
        return 4;
    default:
        return 0; // fp16 (8) and unknown types are not supported here
    }
}

void writeValue(std::uint8_t type, double value, std::uint8_t *out)
{
    std::uint32_t bits = 0;
    switch (type & 0x0F) {
    case 1:
    case 2:
    case 3:
        bits = static_cast<std::uint32_t>(std::max(0.0, std::round(value)));
        break;
    case 4:
    case 5:
    case 6:
        bits = static_cast<std::uint32_t>(static_cast<std::int32_t>(std::round(value)));
        break;
    case 7: {
        const auto f = static_cast<float>(value);
        std::memcpy(&bits, &f, sizeof bits);
        break;
    }
    default:
        break;
    }
    for (std::size_t i = 0; i < fetchSize(type); ++i)
        out[i] = static_cast<std::uint8_t>(bits >> (8 * i));
}

} // namespace

OnboardLogging::OnboardLogging(vehicle::FirmwareVersion version, double bootTime) : m_bootTime(bootTime)
{
    // log.h types: 1 u8, 2 u16 (supervisor.c logs info as LOG_UINT16 since 2023.06; the older
    // releases are modelled with a u8, FirmwareTraits::supervisorInfoMask).
    const std::uint8_t supervisorType = vehicle::traitsOf(version).supervisorInfo16Bit ? 2 : 1;
    m_variables = {
        {"pm", "vbat", 7, Source::Vbat},
        {"pm", "state", 4, Source::PowerState},
        {"pm", "batteryLevel", 1, Source::BatteryLevel},
        {"stabilizer", "roll", 7, Source::Roll},
        {"stabilizer", "pitch", 7, Source::Pitch},
        {"stabilizer", "yaw", 7, Source::Yaw},
        {"stabilizer", "thrust", 7, Source::Thrust},
        {"motor", "m1", 2, Source::Motor1},
        {"motor", "m2", 2, Source::Motor2},
        {"motor", "m3", 2, Source::Motor3},
        {"motor", "m4", 2, Source::Motor4},
        {"supervisor", "info", supervisorType, Source::Supervisor},
    };
    uLong crc = crc32(0L, Z_NULL, 0);
    for (const Variable &v : m_variables) {
        crc = crc32(crc, &v.type, 1);
        crc = crc32(crc, reinterpret_cast<const Bytef *>(v.group.c_str()), static_cast<uInt>(v.group.size() + 1));
        crc = crc32(crc, reinterpret_cast<const Bytef *>(v.name.c_str()), static_cast<uInt>(v.name.size() + 1));
    }
    m_crc = static_cast<std::uint32_t>(crc);
}

int OnboardLogging::idOf(const std::string &group, const std::string &name) const
{
    const auto it = std::find_if(m_variables.begin(), m_variables.end(),
        [&](const Variable &v) { return v.group == group && v.name == name; });
    return it == m_variables.end() ? -1 : static_cast<int>(it - m_variables.begin());
}

std::size_t OnboardLogging::operationCount() const
{
    std::size_t count = 0;
    for (const Block &b : m_blocks)
        count += b.items.size();
    return count;
}

OnboardLogging::Block *OnboardLogging::findBlock(std::uint8_t id)
{
    const auto it = std::find_if(m_blocks.begin(), m_blocks.end(), [id](const Block &b) { return b.id == id; });
    return it == m_blocks.end() ? nullptr : &*it;
}

std::optional<crtp::DownlinkMessage> OnboardLogging::handle(const crtp::UplinkMessage &request, double t)
{
    if (const auto *info = std::get_if<crtp::TocInfoRequest>(&request)) {
        crtp::TocInfoReply reply;
        reply.port = info->port;
        reply.count = static_cast<std::uint16_t>(m_variables.size());
        reply.crc = m_crc;
        reply.maxBlocks = static_cast<std::uint8_t>(kMaxBlocks);
        reply.maxOps = static_cast<std::uint8_t>(kMaxOperations);
        return reply;
    }
    if (const auto *item = std::get_if<crtp::TocItemRequest>(&request)) {
        if (item->id >= m_variables.size())
            return std::nullopt;
        const Variable &v = m_variables[item->id];
        return crtp::TocItemReply{crtp::Port::Log, item->id, v.type, v.group, v.name};
    }
    if (const auto *create = std::get_if<crtp::LogCreateBlock>(&request)) {
        const std::uint8_t command = create->append ? kAppendBlockV2 : kCreateBlockV2;
        Block *block = findBlock(create->blockId);
        if (!create->append && block)
            return crtp::LogControlReply{command, create->blockId, kExists};
        if (create->append && !block)
            return crtp::LogControlReply{command, create->blockId, kNotFound};
        if (!create->append && m_blocks.size() == kMaxBlocks)
            return crtp::LogControlReply{command, create->blockId, kNoMemory};
        if (operationCount() + create->items.size() > kMaxOperations)
            return crtp::LogControlReply{command, create->blockId, kNoMemory};
        std::size_t bytes = block ? block->bytes : 0;
        for (const crtp::LogBlockItem &i : create->items) {
            if (i.variableId >= m_variables.size())
                return crtp::LogControlReply{command, create->blockId, kNotFound};
            const std::size_t size = fetchSize(i.type);
            if (size == 0)
                return crtp::LogControlReply{command, create->blockId, kInvalid};
            bytes += size;
        }
        if (bytes > kMaxBlockBytes)
            return crtp::LogControlReply{command, create->blockId, kTooBig};
        if (!block) {
            m_blocks.push_back(Block{create->blockId, {}, 0, 0.0, -1.0});
            block = &m_blocks.back();
        }
        block->items.insert(block->items.end(), create->items.begin(), create->items.end());
        block->bytes = bytes;
        return crtp::LogControlReply{command, create->blockId, 0};
    }
    if (const auto *start = std::get_if<crtp::LogStartBlock>(&request)) {
        const std::uint8_t command = start->legacyUnits ? kStart : kStartV2;
        Block *block = findBlock(start->blockId);
        if (!block)
            return crtp::LogControlReply{command, start->blockId, kNotFound};
        // A period of 0 means one shot: send once, now.
        block->period = start->periodMs / 1000.0;
        block->nextDue = t;
        return crtp::LogControlReply{command, start->blockId, 0};
    }
    if (const auto *stop = std::get_if<crtp::LogStopBlock>(&request)) {
        Block *block = findBlock(stop->blockId);
        if (!block)
            return crtp::LogControlReply{kStop, stop->blockId, kNotFound};
        block->period = 0.0;
        block->nextDue = -1.0;
        return crtp::LogControlReply{kStop, stop->blockId, 0};
    }
    if (const auto *remove = std::get_if<crtp::LogDeleteBlock>(&request)) {
        const auto it = std::find_if(m_blocks.begin(), m_blocks.end(),
            [id = remove->blockId](const Block &b) { return b.id == id; });
        if (it == m_blocks.end())
            return crtp::LogControlReply{kDelete, remove->blockId, kNotFound};
        m_blocks.erase(it);
        return crtp::LogControlReply{kDelete, remove->blockId, 0};
    }
    if (std::holds_alternative<crtp::LogReset>(request)) {
        m_blocks.clear();
        return crtp::LogControlReply{kReset, 0, 0};
    }
    return std::nullopt;
}

double OnboardLogging::sourceValue(Source source, const OnboardTelemetry &telemetry) const
{
    switch (source) {
    case Source::Vbat:
        return telemetry.batteryVoltage;
    case Source::PowerState:
        return telemetry.powerState;
    case Source::BatteryLevel:
        return telemetry.batteryLevel;
    case Source::Roll:
        return telemetry.roll;
    case Source::Pitch:
        return telemetry.pitch;
    case Source::Yaw:
        return telemetry.yaw;
    case Source::Thrust:
        return telemetry.thrust;
    case Source::Motor1:
        return telemetry.motors[0];
    case Source::Motor2:
        return telemetry.motors[1];
    case Source::Motor3:
        return telemetry.motors[2];
    case Source::Motor4:
        return telemetry.motors[3];
    case Source::Supervisor:
        // A u8 slot takes the low byte, as log.c copies the first byte of a little-endian field.
        return telemetry.supervisorInfo;
    }
    return 0.0;
}

void OnboardLogging::emitDue(double t, const OnboardTelemetry &telemetry, DownlinkQueue &out)
{
    for (Block &block : m_blocks) {
        if (block.nextDue < 0.0 || t + 1e-9 < block.nextDue)
            continue;
        crtp::LogData data;
        data.blockId = block.id;
        // ms since boot, u24 on the wire
        data.timestampMs = static_cast<std::uint32_t>(std::max(0.0, t - m_bootTime) * 1000.0) & 0xFFFFFFu;
        std::size_t offset = 0;
        for (const crtp::LogBlockItem &item : block.items) {
            const Variable &v = m_variables[item.variableId];
            writeValue(item.type, sourceValue(v.source, telemetry), data.values.data() + offset);
            offset += fetchSize(item.type);
        }
        data.size = static_cast<std::uint8_t>(offset);
        out.push(crtp::encode(crtp::DownlinkMessage{data}));
        block.nextDue = block.period > 0.0 ? block.nextDue + block.period : -1.0;
    }
}

} // namespace swarm::sim
