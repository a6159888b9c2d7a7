#include "engine/FormationManager.h"

#include "engine/FormationControllerFactory.h"
#include "formation/MemberSpec.h"
#include "formation/ReferenceGeneratorFactory.h"
#include "formation/SlotAssigner.h"
#include "formation/Taxonomy.h"
#include "formation/Yaw.h"

#include <algorithm>

namespace swarm::engine {

FormationManager::FormationManager(FormationLoop::Settings settings, const vehicle::VehicleParameters &vehicle,
                                   vehicle::FirmwareVersion firmware, std::vector<int> rigidBodyIds)
    : m_settings(std::move(settings)), m_vehicle(vehicle), m_firmware(firmware), m_rigidBodyIds(std::move(rigidBodyIds))
{}

Status FormationManager::assign(std::vector<int> members, std::span<const DroneEstimate> all, double t,
                                bool promoteLeader)
{
    if (members.empty()) {
        clear();
        return Done{};
    }
    const int n = static_cast<int>(members.size());
    // The shape is the mission's, for its whole swarm: drones that never took off (a failed
    // pre-flight) or left leave their slots empty, the others fly the rest of it.
    m_formationSize = std::max({m_formationSize, n, static_cast<int>(m_rigidBodyIds.size())});
    if (!m_loop)
        m_motion.holdAt(formation::MissionReference::hover(m_spec.shape.referencePoint()));

    // Slots where the formation is now (its reference point, this spec's offsets).
    const bool shrunk = m_formationSize > n;
    // The leader and the graph name drones of the swarm; the generator numbers members.
    Result<formation::FormationSpec> forMembers =
        formation::specForMembers(m_spec, members, static_cast<int>(m_rigidBodyIds.size()), promoteLeader);
    if (!forMembers)
        return forMembers.error();
    int promoted = -1; // the member index of a new leader
    if (const bool led = m_spec.taxonomy == formation::Taxonomy::LeaderReferenced
            || m_spec.taxonomy == formation::Taxonomy::FormationLeader;
        led && m_loop) {
        const int leader = members[static_cast<std::size_t>(forMembers.value().leader)];
        if (leader != m_spec.leader) {
            promoted = forMembers.value().leader;
            m_spec.leader = leader;
        }
    }
    const formation::MissionReference point = m_motion.at(t);
    Result<std::vector<Eigen::Vector3d>> offsets = m_spec.shape.slotOffsets(m_formationSize);
    if (!offsets)
        return offsets.error();
    std::vector<Eigen::Vector3d> positions, slotPositions;
    for (int drone : members)
        positions.push_back(all[static_cast<std::size_t>(drone)].position);
    for (const Eigen::Vector3d &o : offsets.value())
        slotPositions.push_back(point.position + o);
    // as_listed: drone d of the mission flies slot d, whoever else flies (docs/missions.md);
    // the shape has a slot for every drone of the swarm (m_formationSize above).
    Result<std::vector<int>> slotOfMember = m_spec.slotAssignment == formation::SlotAssignment::AsListed
        ? Result<std::vector<int>>(members)
        : formation::SlotAssigner::assign(positions, slotPositions);
    if (!slotOfMember)
        return slotOfMember.error();
    if (promoted >= 0) {
        // A promoted leader flies its slot around the reference point (LeaderReferenced.h): the
        // point moves so that slot is where the new leader is, so nobody jumps a slot (into a drone
        // that just left, perhaps), and the new leader keeps leading when the old one comes back as
        // a follower.
        const std::size_t k = static_cast<std::size_t>(promoted);
        const Eigen::Vector3d slot =
            formation::YawRotation(point.yaw).apply(offsets.value()[static_cast<std::size_t>(slotOfMember.value()[k])]);
        m_motion.shift(all[static_cast<std::size_t>(members[k])].position - (point.position + slot));
    }
    // The members' slots as a custom shape of exactly n slots (already turned: rotation 0).
    formation::FormationSpec flown = std::move(forMembers).value();
    // One collision radius per mission (docs/missions.md): the slots are checked against the R_r
    // the controller flies with, also after Controller settings changed it.
    flown.collisionRadius = m_settings.problem.collisionRadius;
    if (shrunk) {
        flown.shape =
            formation::Shape::custom(formation::SlotAssigner::slotsForDrones(offsets.value(), slotOfMember.value()));
        flown.shape.altitude = m_spec.shape.altitude;
        flown.shape.centre = m_spec.shape.centre;
    }
    Result<std::unique_ptr<formation::ReferenceGenerator>> generator = shrunk
        ? formation::ReferenceGeneratorFactory::create(flown, n)
        : formation::ReferenceGeneratorFactory::create(flown, n, slotOfMember.value());
    if (!generator)
        return generator.error();

    Result<std::unique_ptr<control::FormationController>> controller =
        makeFormationController(m_settings, flown, n, m_vehicle);
    if (!controller)
        return controller.error();
    Result<std::unique_ptr<FormationLoop>> loop =
        FormationLoop::create(members.size(), m_rigidBodyIds.size() - members.size(), m_vehicle, m_firmware, m_settings,
                              std::move(generator).value(), std::move(controller).value());
    if (!loop)
        return loop.error();
    m_loop = std::move(loop).value();
    m_loop->injectRejections(m_pendingRejections);
    m_pendingRejections = 0;
    const bool led = flown.taxonomy == formation::Taxonomy::LeaderReferenced
        || flown.taxonomy == formation::Taxonomy::FormationLeader;
    m_leaderDrone = led ? members[static_cast<std::size_t>(flown.leader)] : -1;
    m_members = std::move(members);
    m_slotOfMember = std::move(slotOfMember).value();
    m_memberEstimates.assign(m_members.size(), DroneEstimate{});
    return Done{};
}

void FormationManager::clear()
{
    m_loop.reset();
    m_formationSize = 0;
    m_leaderDrone = -1;
    m_members.clear();
    m_slotOfMember.clear();
}

void FormationManager::injectRejections(int count)
{
    m_pendingRejections = count;
    if (m_loop)
        m_loop->injectRejections(count);
}

const FormationTick &FormationManager::step(double t, double dt, std::span<const DroneEstimate> all,
                                            std::span<const control::SafetyObstacle> obstacles)
{
    Q_ASSERT(m_loop);
    for (std::size_t k = 0; k < m_members.size(); ++k)
        m_memberEstimates[k] = all[static_cast<std::size_t>(m_members[k])];
    m_loop->setMission(m_motion.at(t));
    return m_loop->step(t, dt, m_memberEstimates, obstacles);
}

} // namespace swarm::engine
