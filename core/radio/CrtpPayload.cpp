// PayloadReader's checked reads and error texts, and the little-endian ParamValue builders of
// CrtpMessages.h.

#include "radio/CrtpPayload.h"

#include <bit>
#include <cmath>

namespace swarm::crtp {

namespace detail {

namespace {

const char *portName(std::uint8_t port)
{
    switch (static_cast<Port>(port)) {
    case Port::Console: return "console";
    case Port::Param: return "param";
    case Port::Commander: return "commander";
    case Port::Memory: return "memory";
    case Port::Log: return "log";
    case Port::Localization: return "localization";
    case Port::GenericSetpoint: return "generic setpoint";
    case Port::HighLevelCommander: return "high-level commander";
    case Port::Supervisor: return "supervisor";
    case Port::Platform: return "platform";
    case Port::LinkControl: return "link control";
    }
    return "unassigned";
}

} // namespace

QString byteCount(std::size_t n)
{
    return n == 1 ? QStringLiteral("1 byte") : QStringLiteral("%1 bytes").arg(n);
}

float PayloadReader::f32(const char *field)
{
    const std::size_t at = m_offset;
    const float v = std::bit_cast<float>(little(4, field));
    if (!m_failed && !std::isfinite(v)) {
        failField(field, at, std::isnan(v) ? QStringLiteral("is NaN") : QStringLiteral("is infinite"));
        return 0.0f;
    }
    return v;
}

bool PayloadReader::flag(const char *field)
{
    const std::size_t at = m_offset;
    const std::uint8_t v = u8(field);
    if (!m_failed && v > 1)
        failField(field, at, QStringLiteral("is %1, expected 0 or 1").arg(v));
    return v == 1;
}

std::string PayloadReader::cString(const char *field)
{
    if (m_failed)
        return {};
    const auto rest = m_payload.subspan(m_offset);
    const auto nul = std::find(rest.begin(), rest.end(), std::uint8_t{0});
    if (nul == rest.end()) {
        failField(field, m_offset, QStringLiteral("is not NUL-terminated before the end of the payload"));
        return {};
    }
    if (nul == rest.begin()) {
        failField(field, m_offset, QStringLiteral("is empty"));
        return {};
    }
    std::string text(rest.begin(), nul);
    m_offset += text.size() + 1;
    return text;
}

ParamValue PayloadReader::paramValue(const char *field, std::size_t minSize)
{
    const std::size_t at = m_offset;
    const auto tail = rest();
    ParamValue value;
    if (m_failed)
        return value;
    if (tail.size() < minSize || tail.size() > param::kMaxValueSize) {
        failField(field, at, QStringLiteral("has %1, expected %2..%3 bytes")
                                 .arg(byteCount(tail.size())).arg(minSize).arg(param::kMaxValueSize));
        return value;
    }
    std::copy(tail.begin(), tail.end(), value.bytes.begin());
    value.size = static_cast<std::uint8_t>(tail.size());
    return value;
}

void PayloadReader::fail(QString what)
{
    if (m_failed)
        return;
    m_failed = true;
    m_error = makeError(where(), std::move(what));
}

void PayloadReader::failSize(std::size_t expected)
{
    fail(QStringLiteral("payload is %1, expected %2").arg(byteCount(m_payload.size()), byteCount(expected)));
}

void PayloadReader::failField(const char *field, std::size_t at, const QString &problem)
{
    const QString item = m_item < 0 ? QString() : QStringLiteral("item %1 ").arg(m_item);
    fail(QStringLiteral("%1field '%2' at payload offset %3 %4")
             .arg(item, QLatin1String(field)).arg(at).arg(problem));
}

void PayloadReader::failUnknown(const char *field, std::size_t at, std::uint32_t value, const char *expected)
{
    failField(field, at, QStringLiteral("has unknown value %1 (this codec knows %2)")
                             .arg(value).arg(QLatin1String(expected)));
}

void PayloadReader::failNoMessage(const char *direction)
{
    fail(QStringLiteral("no %1 message on this port and channel in this codec")
             .arg(QLatin1String(direction)));
}

void PayloadReader::failPastEnd(const char *field)
{
    failField(field, m_offset, QStringLiteral("runs past the end of the %1-byte payload")
                                   .arg(m_payload.size()));
}

QString PayloadReader::where() const
{
    QString text = QStringLiteral("CRTP port %1 (%2) channel %3")
                       .arg(m_port).arg(QLatin1String(portName(m_port))).arg(m_channel);
    if (m_message)
        text += QStringLiteral(", %1").arg(QLatin1String(m_message));
    return text;
}

} // namespace detail

ParamValue paramValueU8(std::uint8_t v)
{
    ParamValue value;
    value.type = 0x08; // PARAM_UINT8 (param.h)
    value.bytes[0] = v;
    value.size = 1;
    return value;
}

ParamValue paramValueFloat(float v)
{
    ParamValue value;
    value.type = 0x06; // PARAM_FLOAT (param.h)
    detail::storeLittleEndian(std::bit_cast<std::uint32_t>(v), {value.bytes.data(), 4});
    value.size = 4;
    return value;
}

} // namespace swarm::crtp
