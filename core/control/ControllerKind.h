#pragma once

#include <QString>
#include <QStringList>

#include <optional>

namespace swarm::control {

/// The formation controllers the engine can fly (controller.kind in docs/missions.md). Declared
/// here, below the engine and the mission layer, so both name the same values; the engine builds
/// one with engine::makeFormationController.
enum class ControllerKind {
    CentralizedMpc,   ///< one C/GMRES formation MPC for the whole swarm (thesis §4.4), the default
    HoverPid,         ///< per-drone position PID towards each slot, no coupling (fallback, tests)
    DecentralizedMpc, ///< one C/GMRES MPC per drone, local perception and shared predictions (§4.2)
    PotentialField,   ///< attraction to the slot with the dead zone of figure 8b, repulsion (§4.3)
    Consensus,        ///< Laplacian feedback on the interaction graph (§4.3)
};

/// The name of a kind in mission files ("centralized_mpc", ...; docs/missions.md). Parsing is
/// exact (case-sensitive), so a written file round-trips.
QString controllerKindName(ControllerKind kind);
std::optional<ControllerKind> controllerKindFromName(const QString &name);
/// Every name, in the order of the enumeration.
QStringList controllerKindNames();

} // namespace swarm::control
