#pragma once

#include "engine/FormationLoop.h"
#include "engine/FormationMotion.h"
#include "formation/FormationSpec.h"

#include <memory>
#include <vector>

namespace swarm::engine {

/// The drones flying in formation and the controller that flies them. Membership changes (a
/// drone joins, lands on low battery, is lost) re-assign the slots among the members by least
/// total travel (formation::SlotAssigner) and rebuild the formation controller for that many
/// drones; a change of formation in flight re-assigns the same way. With the spec's
/// SlotAssignment::AsListed every member flies the slot of its own mission index instead. Rebuilding allocates, so it
/// happens on events, never on every tick.
class FormationManager
{
public:
    FormationManager(FormationLoop::Settings settings, const vehicle::VehicleParameters &vehicle,
                     vehicle::FirmwareVersion firmware, std::vector<int> rigidBodyIds);

    /// Sets the formation flown from the next (re)assignment; the shape's reference point is
    /// where go-to-formation takes the swarm.
    void setSpec(const formation::FormationSpec &spec)
    {
        m_spec = spec;
        m_formationSize = 0;
    }
    const formation::FormationSpec &spec() const { return m_spec; }
    /// The controller of the next (re)assignment; assign() with the current members applies it
    /// in flight.
    void setSettings(FormationLoop::Settings settings) { m_settings = std::move(settings); }
    const FormationLoop::Settings &settings() const { return m_settings; }

    /// Flies `members` (drone indices) in formation from their current estimates; keeps the
    /// reference point where it is if the formation already flies, else moves it to the shape's
    /// reference point. The shape keeps the size it was first flown with: when drones leave,
    /// the others take the nearest of its slots and the rest stay empty. The leader and the
    /// interaction graph follow the members (formation::specForMembers): a leader that left is
    /// replaced when `promoteLeader`, else the error is at "formation.leader". Error when the
    /// shape cannot take the drones.
    Status assign(std::vector<int> members, std::span<const DroneEstimate> all, double t, bool promoteLeader = true);
    /// No drone in formation any more.
    void clear();

    /// One step over dt [s] for the members; setpoint(k)/reference(k) are then valid for members()[k].
    /// `obstacles`: the airborne drones that are not members (at most the swarm's other drones),
    /// which the members' safety filter keeps clear of.
    const FormationTick &step(double t, double dt, std::span<const DroneEstimate> all,
                              std::span<const control::SafetyObstacle> obstacles);

    const std::vector<int> &members() const { return m_members; }
    /// The drone that leads the formation as flown (leader-referenced, formation leader); -1 for
    /// the other taxonomies or when none flies.
    int leaderDrone() const { return m_leaderDrone; }
    bool flying() const { return static_cast<bool>(m_loop); }
    /// k-th member's setpoint and reference, after step().
    const crtp::RpytSetpoint &setpoint(std::size_t k) const { return m_loop->lastSetpoint(k); }
    const formation::SlotReference &reference(std::size_t k) const { return m_loop->reference(k); }
    int consecutiveRejections() const { return m_loop ? m_loop->consecutiveRejections() : 0; }
    void injectRejections(int count);
    FormationMotion &motion() { return m_motion; }
    /// Where the members' slots are (reference point + offsets), for the UI.
    const std::vector<int> &slotOfMember() const { return m_slotOfMember; }

private:
    FormationLoop::Settings m_settings;
    vehicle::VehicleParameters m_vehicle;
    vehicle::FirmwareVersion m_firmware;
    std::vector<int> m_rigidBodyIds; ///< one per drone of the swarm
    formation::FormationSpec m_spec;
    std::vector<int> m_members, m_slotOfMember;
    std::vector<DroneEstimate> m_memberEstimates;
    std::unique_ptr<FormationLoop> m_loop;
    FormationMotion m_motion;
    int m_pendingRejections = 0;
    int m_formationSize = 0; ///< slots of the shape as flown; 0 until the first assignment
    int m_leaderDrone = -1;
};

} // namespace swarm::engine
