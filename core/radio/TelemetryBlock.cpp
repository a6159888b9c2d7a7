#include "radio/TelemetryBlock.h"

#include "radio/LogVariableType.h"

#include <QStringList>

#include <algorithm>
#include <cassert>
#include <cmath>

namespace swarm::radio {

namespace {

struct Wanted
{
    const char *group;
    const char *name;
    bool required;
};
// In TelemetryBlock::Variable order.
constexpr std::array<Wanted, 3> kWanted{{
    {"pm", "vbat", true},
    {"supervisor", "info", true},
    {"pm", "state", false}, // cfclient shows it next to the voltage (§6.3); a firmware may lack it
}};

QString nameOf(const Wanted &w)
{
    return QStringLiteral("%1.%2").arg(QLatin1String(w.group), QLatin1String(w.name));
}

// The simulated firmware logs its supervisor state as u8; the real one logs supervisor.info as a
// u16 bitfield whose low byte holds the can-arm/armed/can-fly/flying/tumbled/locked bits
// (supervisor.c). Either way the low byte is what fits the Telemetry field.
std::uint8_t lowByte(double v)
{
    return std::isfinite(v) ? static_cast<std::uint8_t>(static_cast<std::int64_t>(v) & 0xFF) : 0;
}

std::int8_t toInt8(double v)
{
    return std::isfinite(v) ? static_cast<std::int8_t>(std::clamp(v, -128.0, 127.0)) : -1;
}

} // namespace

Status TelemetryBlock::offer(const crtp::TocItemReply &item)
{
    for (std::size_t k = 0; k < kWanted.size(); ++k) {
        if (item.group != kWanted[k].group || item.name != kWanted[k].name)
            continue;
        if (logTypeSize(item.type) == 0)
            return makeError(nameOf(kWanted[k]),
                QStringLiteral("has log type %1: expected 1..8 (log.h)").arg(item.type));
        m_slots[k] = Slot{true, item.id, item.type};
    }
    m_valueBytes = 0;
    for (const Slot &slot : m_slots)
        m_valueBytes += slot.found ? logTypeSize(slot.type) : 0;
    return Done{};
}

bool TelemetryBlock::complete() const
{
    return std::all_of(m_slots.begin(), m_slots.end(), [](const Slot &s) { return s.found; });
}

QString TelemetryBlock::missing() const
{
    QStringList names;
    for (std::size_t k = 0; k < kWanted.size(); ++k) {
        if (kWanted[k].required && !m_slots[k].found)
            names << nameOf(kWanted[k]);
    }
    return names.join(QStringLiteral(" or "));
}

crtp::LogCreateBlock TelemetryBlock::createRequest(std::uint8_t blockId) const
{
    crtp::LogCreateBlock create;
    create.blockId = blockId;
    for (const Slot &slot : m_slots) {
        // Stored as fetched, as cflib does for TOC variables: type byte (t << 4) | t (log.py).
        if (slot.found)
            create.items.push_back({static_cast<std::uint8_t>(slot.type << 4 | slot.type), slot.id});
    }
    return create;
}

void TelemetryBlock::decode(std::span<const std::uint8_t> values, Telemetry &out) const
{
    assert(values.size() == m_valueBytes);
    std::size_t offset = 0;
    for (std::size_t k = 0; k < m_slots.size(); ++k) {
        const Slot &slot = m_slots[k];
        if (!slot.found)
            continue;
        const std::size_t size = logTypeSize(slot.type);
        const double v = readLogValue(slot.type, values.subspan(offset, size));
        offset += size;
        switch (static_cast<Variable>(k)) {
        case Vbat:
            out.batteryVoltage = static_cast<float>(v);
            break;
        case Supervisor:
            out.supervisorState = lowByte(v);
            break;
        case PowerState:
            out.powerState = toInt8(v);
            break;
        case VariableCount:
            break;
        }
    }
}

QString TelemetryBlock::layout() const
{
    QStringList parts;
    for (std::size_t k = 0; k < kWanted.size(); ++k) {
        if (m_slots[k].found)
            parts << nameOf(kWanted[k]) + QLatin1Char(' ') + QLatin1String(logTypeName(m_slots[k].type));
    }
    return parts.join(QStringLiteral(", "));
}

} // namespace swarm::radio
