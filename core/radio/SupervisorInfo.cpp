#include "radio/SupervisorInfo.h"

#include <algorithm>

namespace swarm::radio {

SupervisorInfo::SupervisorInfo(std::uint16_t value, int validBits, std::uint16_t knownMask)
{
    const int bits = std::clamp(validBits, 0, 16);
    const std::uint32_t width = bits >= 16 ? 0xFFFFu : ((1u << bits) - 1u);
    m_known = static_cast<std::uint16_t>(width & knownMask & kDefinedBits);
    m_value = static_cast<std::uint16_t>(value & m_known);
}

bool SupervisorInfo::known(SupervisorFlag which) const
{
    return (m_known >> static_cast<unsigned>(which)) & 1u;
}

std::optional<bool> SupervisorInfo::flag(SupervisorFlag which) const
{
    if (!known(which))
        return std::nullopt;
    return ((m_value >> static_cast<unsigned>(which)) & 1u) != 0;
}

// What stops a flight comes first: a locked drone is also not armed and cannot fly, and what it
// needs (a restart) is what the operator must hear. A state the known bits cannot pin down is
// "unknown" rather than a guess: with the locked bit unknown (firmware before 2023.11) a drone
// that cannot fly and cannot be armed may be locked, so it is not reported as merely "not armed".
SupervisorSummary SupervisorInfo::summary() const
{
    using F = SupervisorFlag;
    if (m_known == 0)
        return SupervisorSummary::Unknown;
    if (isSet(F::Locked))
        return SupervisorSummary::Locked;
    if (isSet(F::Crashed))
        return SupervisorSummary::Crashed;
    if (isSet(F::Tumbled))
        return SupervisorSummary::Tumbled;
    if (isSet(F::Flying))
        return SupervisorSummary::Flying;
    if (isSet(F::CanFly))
        return SupervisorSummary::ReadyToFly;
    if (flag(F::CanFly) != std::optional<bool>(false) || flag(F::Armed) != std::optional<bool>(false))
        return SupervisorSummary::Unknown;
    // Cannot fly, not armed: "not armed" when that is the whole story, i.e. it can be armed now, or
    // every reason that would say otherwise is known to be absent.
    if (isSet(F::CanBeArmed))
        return SupervisorSummary::NotArmed;
    const bool otherwiseKnown = known(F::Locked) && known(F::Crashed) && known(F::Tumbled);
    return otherwiseKnown ? SupervisorSummary::NotArmed : SupervisorSummary::Unknown;
}

const char *toString(SupervisorSummary summary)
{
    switch (summary) {
    case SupervisorSummary::Unknown:
        return "unknown";
    case SupervisorSummary::Locked:
        return "locked: restart the drone";
    case SupervisorSummary::Crashed:
        return "crashed";
    case SupervisorSummary::Tumbled:
        return "tumbled";
    case SupervisorSummary::NotArmed:
        return "not armed";
    case SupervisorSummary::ReadyToFly:
        return "ready to fly";
    case SupervisorSummary::Flying:
        return "flying";
    }
    return "unknown";
}

QString SupervisorInfo::summaryText() const
{
    return QString::fromLatin1(toString(summary()));
}

} // namespace swarm::radio
