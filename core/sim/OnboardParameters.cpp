#include "sim/OnboardParameters.h"

#include "sim/FirmwareErrno.h"

#include <zlib.h>

#include <algorithm>

namespace swarm::sim {

namespace {

std::uint8_t valueSize(std::uint8_t type)
{
    return static_cast<std::uint8_t>(1u << (type & 0x03)); // bits 0-1: 1, 2, 4, 8 bytes
}

crtp::ParamValue makeValue(std::uint8_t type, std::uint64_t raw)
{
    crtp::ParamValue v;
    v.type = type;
    v.size = valueSize(type);
    for (std::uint8_t i = 0; i < v.size; ++i)
        v.bytes[i] = static_cast<std::uint8_t>(raw >> (8 * i));
    return v;
}

} // namespace

OnboardParameters::OnboardParameters()
{
    constexpr std::uint8_t u8 = 0x08, readOnlyFlag = 0x40;
    // A subset of the CF2 firmware's parameters that a ground station sets or reads.
    m_entries = {
        {"stabilizer", "controller", makeValue(u8, 1), false}, // 1 = PID (thesis)
        {"stabilizer", "estimator", makeValue(u8, 1), false},  // 1 = complementary
        {"stabilizer", "stop", makeValue(u8, 0), false},       // != 0: emergency stop
        {"commander", "enHighLevel", makeValue(u8, 0), false}, // deprecated no-op
        {"flightmode", "stabModeYaw", makeValue(u8, 0), false}, // 0 = rate (thesis table 1)
        {"kalman", "resetEstimation", makeValue(u8, 0), false},
        {"locSrv", "extPosStdDev", crtp::paramValueFloat(0.01f), false},
        {"pm", "lowVoltage", crtp::paramValueFloat(3.2f), false},
        {"pm", "criticalLowVoltage", crtp::paramValueFloat(3.0f), false},
        {"firmware", "modified", makeValue(static_cast<std::uint8_t>(u8 | readOnlyFlag), 0), true},
    };
    // The TOC CRC is a chained CRC32 over each entry's type and names (param_logic.c); the ground
    // side only uses it as a cache key.
    uLong crc = crc32(0L, Z_NULL, 0);
    for (const Entry &e : m_entries) {
        const Bytef type = e.value.type;
        crc = crc32(crc, &type, 1);
        crc = crc32(crc, reinterpret_cast<const Bytef *>(e.group.c_str()), static_cast<uInt>(e.group.size() + 1));
        crc = crc32(crc, reinterpret_cast<const Bytef *>(e.name.c_str()), static_cast<uInt>(e.name.size() + 1));
    }
    m_crc = static_cast<std::uint32_t>(crc);
}

const OnboardParameters::Entry *OnboardParameters::find(const std::string &group, const std::string &name) const
{
    const int id = idOf(group, name);
    return id < 0 ? nullptr : &m_entries[static_cast<std::size_t>(id)];
}

int OnboardParameters::idOf(const std::string &group, const std::string &name) const
{
    const auto it = std::find_if(m_entries.begin(), m_entries.end(),
        [&](const Entry &e) { return e.group == group && e.name == name; });
    return it == m_entries.end() ? -1 : static_cast<int>(it - m_entries.begin());
}

std::optional<crtp::DownlinkMessage> OnboardParameters::handle(const crtp::UplinkMessage &request, int &writtenId)
{
    writtenId = -1;
    const auto validId = [this](std::uint16_t id) { return id < m_entries.size(); };

    if (const auto *info = std::get_if<crtp::TocInfoRequest>(&request)) {
        crtp::TocInfoReply reply;
        reply.port = info->port;
        reply.count = static_cast<std::uint16_t>(m_entries.size());
        reply.crc = m_crc;
        return reply;
    }
    if (const auto *item = std::get_if<crtp::TocItemRequest>(&request)) {
        if (!validId(item->id))
            return std::nullopt; // the firmware answers an out-of-range id with a 1-byte reply
        const Entry &e = m_entries[item->id];
        return crtp::TocItemReply{crtp::Port::Param, item->id, e.value.type, e.group, e.name};
    }
    if (const auto *read = std::get_if<crtp::ParamReadRequest>(&request)) {
        if (!validId(read->id))
            return crtp::ParamReadReply{read->id, kNotFound, {}};
        return crtp::ParamReadReply{read->id, 0, m_entries[read->id].value};
    }
    if (const auto *write = std::get_if<crtp::ParamWriteRequest>(&request)) {
        if (!validId(write->id))
            return crtp::ParamWriteReply{write->id, {}};
        Entry &e = m_entries[write->id];
        if (e.readOnly || write->value.size != e.value.size)
            return std::nullopt; // read-only writes get no reply (param_logic.c)
        std::copy_n(write->value.bytes.begin(), e.value.size, e.value.bytes.begin());
        writtenId = write->id;
        return crtp::ParamWriteReply{write->id, e.value};
    }
    if (const auto *byName = std::get_if<crtp::ParamSetByNameRequest>(&request)) {
        const int id = idOf(byName->group, byName->name);
        std::uint8_t error = 0;
        if (id < 0) {
            error = kNotFound;
        } else {
            Entry &e = m_entries[static_cast<std::size_t>(id)];
            if (e.readOnly)
                error = kAccessDenied;
            else if ((byName->value.type & 0x0F) != (e.value.type & 0x0F) || byName->value.size != e.value.size)
                error = kInvalid; // the type must match exactly
            else {
                std::copy_n(byName->value.bytes.begin(), e.value.size, e.value.bytes.begin());
                writtenId = id;
            }
        }
        return crtp::ParamSetByNameReply{byName->group, byName->name, error};
    }
    return std::nullopt;
}

} // namespace swarm::sim
