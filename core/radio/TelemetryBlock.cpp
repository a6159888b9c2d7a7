#include "radio/TelemetryBlock.h"

#include "radio/LogVariableType.h"

#include <QStringList>

#include <algorithm>
#include <cassert>
#include <charconv>
#include <cmath>
#include <limits>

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
    {"pm", "state", false}, // cfclient ui/main.py shows it next to the voltage; a firmware may lack it
}};

QString nameOf(const Wanted &w)
{
    return QStringLiteral("%1.%2").arg(QLatin1String(w.group), QLatin1String(w.name));
}

} // namespace

namespace telemetry_detail {

// Named, not anonymous: unity builds join this file with others of core/radio.

bool isFloatType(std::uint8_t type)
{
    return type == 7 || type == 8; // float, fp16 (log.h)
}

// The value as the reason quotes it: "NaN", "inf", "-1", and for float types the shortest text
// that reads back as the same float ("1e+30" for the float nearest 1e30, not 1.00000002e+30).
QString logValueText(std::uint8_t type, double v)
{
    if (std::isnan(v))
        return QStringLiteral("NaN");
    if (std::isinf(v))
        return v > 0.0 ? QStringLiteral("inf") : QStringLiteral("-inf");
    if (!isFloatType(type))
        return QString::number(static_cast<qint64>(v)); // integer types: |v| < 2^32, exact
    std::array<char, 32> text{};
    const std::to_chars_result r = std::to_chars(text.data(), text.data() + text.size(), static_cast<float>(v));
    return QString::fromLatin1(text.data(), static_cast<qsizetype>(r.ptr - text.data()));
}

// An integer in lo..hi. Checked on the double before any conversion: casting a double outside
// the target's range (1e30 to an integer) is undefined behaviour.
bool isIntegerIn(double v, double lo, double hi)
{
    return std::isfinite(v) && v >= lo && v <= hi && std::trunc(v) == v;
}

} // namespace telemetry_detail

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

void TelemetryBlock::decode(std::uint8_t blockId, std::span<const std::uint8_t> values, Telemetry &out) const
{
    using namespace telemetry_detail;
    assert(values.size() == m_valueBytes);
    out.batteryVoltage = std::numeric_limits<float>::quiet_NaN();
    out.supervisorState = 0;
    out.supervisorBits = 0;
    out.powerState = -1;
    out.batteryVoltageRejected = out.supervisorRejected = out.powerStateRejected = false;
    out.problem.clear(); // frees at most: the good path allocates nothing

    const auto reject = [&](std::size_t k, std::uint8_t type, double v, const QString &why) {
        if (!out.problem.isEmpty())
            out.problem += QStringLiteral("; ");
        out.problem += QStringLiteral("%1: %2 %3 in LogData of block %4 %5")
                           .arg(nameOf(kWanted[k]), QLatin1String(logTypeName(type)), logValueText(type, v))
                           .arg(blockId)
                           .arg(why);
    };

    std::size_t offset = 0;
    for (std::size_t k = 0; k < m_slots.size(); ++k) {
        const Slot &slot = m_slots[k];
        if (!slot.found)
            continue;
        const std::size_t size = logTypeSize(slot.type);
        // Exact for every log type: integers up to 32 bits, float and fp16 widen losslessly.
        const double v = readLogValue(slot.type, values.subspan(offset, size));
        offset += size;
        switch (static_cast<Variable>(k)) {
        case Vbat:
            // NaN compares false with everything: it would pass a "v < threshold" low-battery
            // test as a healthy battery. So it is rejected here, with inf and the implausible.
            if (std::isfinite(v) && v >= kMinBatteryVoltage && v <= kMaxBatteryVoltage) {
                out.batteryVoltage = static_cast<float>(v);
            } else {
                out.batteryVoltageRejected = true;
                reject(k, slot.type, v,
                    QStringLiteral("is not a voltage in %1..%2 V").arg(kMinBatteryVoltage).arg(kMaxBatteryVoltage));
            }
            break;
        case Supervisor:
            // A float type is accepted when it carries an integer the u16 field can hold (a
            // firmware may declare it so); anything else is no bitfield at all.
            if (isIntegerIn(v, 0.0, 65535.0)) {
                out.supervisorState = static_cast<std::uint16_t>(v);
                out.supervisorBits = size == 1 ? 8 : 16;
            } else {
                out.supervisorRejected = true;
                reject(k, slot.type, v, QStringLiteral("is not a 16-bit integer (0..65535)"));
            }
            break;
        case PowerState:
            if (isIntegerIn(v, 0.0, kMaxPowerState)) {
                out.powerState = static_cast<std::int8_t>(v);
            } else {
                out.powerStateRejected = true;
                reject(k, slot.type, v, QStringLiteral("is not a power state (0..%1, pm.h)").arg(kMaxPowerState));
            }
            break;
        case VariableCount:
            break;
        }
    }
    if (out.batteryVoltageRejected || out.supervisorRejected || out.powerStateRejected)
        ++out.rejectedSamples;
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
