#include "control/ControllerKind.h"

#include <array>
#include <utility>

namespace swarm::control {

namespace {

constexpr std::array<std::pair<ControllerKind, const char *>, 5> kControllerNames{
    {{ControllerKind::CentralizedMpc, "centralized_mpc"},
     {ControllerKind::HoverPid, "hover_pid"},
     {ControllerKind::DecentralizedMpc, "decentralized_mpc"},
     {ControllerKind::PotentialField, "potential_field"},
     {ControllerKind::Consensus, "consensus"}}};

} // namespace

QString controllerKindName(ControllerKind kind)
{
    for (const auto &[value, name] : kControllerNames) {
        if (value == kind)
            return QString::fromLatin1(name);
    }
    return QStringLiteral("unknown");
}

std::optional<ControllerKind> controllerKindFromName(const QString &name)
{
    for (const auto &[value, n] : kControllerNames) {
        if (name == QLatin1String(n))
            return value;
    }
    return std::nullopt;
}

QStringList controllerKindNames()
{
    QStringList names;
    for (const auto &entry : kControllerNames)
        names << QString::fromLatin1(entry.second);
    return names;
}

} // namespace swarm::control
