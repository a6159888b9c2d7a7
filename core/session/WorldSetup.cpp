#include "session/WorldSetup.h"

namespace swarm::session {

namespace {

// A mission that leaves a field out must fly the world the simulator's defaults describe: the two
// sets of defaults are written twice (the mission's file format, the simulator's model), so the
// compiler compares them.
constexpr mission::SimulationEntry kFileDefaults;
constexpr sim::SimulationSettings kWorldDefaults;
static_assert(kFileDefaults.physicsRate == kWorldDefaults.physicsRate && kFileDefaults.seed == kWorldDefaults.seed);
static_assert(kFileDefaults.mocap.rate == kWorldDefaults.mocap.rate
              && kFileDefaults.mocap.latency == kWorldDefaults.mocap.latency
              && kFileDefaults.mocap.positionNoise == kWorldDefaults.mocap.positionNoise
              && kFileDefaults.mocap.attitudeNoise == kWorldDefaults.mocap.attitudeNoise
              && kFileDefaults.mocap.dropoutProbability == kWorldDefaults.mocap.dropoutProbability);
static_assert(kFileDefaults.radio.uplinkLatency == kWorldDefaults.radio.uplinkLatency
              && kFileDefaults.radio.downlinkLatency == kWorldDefaults.radio.downlinkLatency
              && kFileDefaults.radio.lossProbability == kWorldDefaults.radio.lossProbability
              && kFileDefaults.radio.retransmissions == kWorldDefaults.radio.retransmissions
              && kFileDefaults.radio.retransmitDelay == kWorldDefaults.radio.retransmitDelay
              && kFileDefaults.radio.packetBudget == kWorldDefaults.radio.packetBudget
              && kFileDefaults.radio.queueCapacity == kWorldDefaults.radio.queueCapacity);
static_assert(kFileDefaults.sensors.gyroNoise == kWorldDefaults.sensors.gyroNoise);
static_assert(mission::FaultEntry::kMaxDisplacement == sim::Fault::kMaxDisplacement,
              "a displacement the mission accepts must be one the simulated world accepts");

sim::Fault::Kind simulatedKind(mission::FaultEntry::Kind kind)
{
    using K = mission::FaultEntry::Kind;
    switch (kind) {
    case K::MocapLoss: return sim::Fault::Kind::MocapLoss;
    case K::RadioBlackout: return sim::Fault::Kind::RadioBlackout;
    case K::MotorFailure: return sim::Fault::Kind::MotorFailure;
    case K::BatteryDrop: return sim::Fault::Kind::BatteryDrop;
    case K::TipOver: return sim::Fault::Kind::TipOver;
    case K::Displaced: return sim::Fault::Kind::Displaced;
    }
    return sim::Fault::Kind::MocapLoss;
}

} // namespace

sim::DroneSetup droneSetup(const mission::DroneEntry &drone)
{
    sim::DroneSetup setup;
    setup.name = drone.name;
    setup.radioId = drone.uri.lastAddressByte();
    setup.dongle = drone.uri.dongleIndex;
    setup.rigidBodyId = drone.rigidBodyId;
    setup.initialPosition = drone.initialPosition;
    setup.initialYaw = drone.initialYaw;
    setup.vehicle = drone.vehicleParameters;
    setup.firmware.version = drone.firmware;
    return setup;
}

std::vector<sim::DroneSetup> droneSetups(const mission::Mission &mission)
{
    std::vector<sim::DroneSetup> setups;
    setups.reserve(mission.drones.size());
    for (const mission::DroneEntry &drone : mission.drones)
        setups.push_back(droneSetup(drone));
    return setups;
}

sim::SimulationSettings simulationSettings(const mission::SimulationEntry &simulation)
{
    sim::SimulationSettings s;
    s.physicsRate = simulation.physicsRate;
    s.seed = simulation.seed;
    s.mocap.rate = simulation.mocap.rate;
    s.mocap.latency = simulation.mocap.latency;
    s.mocap.positionNoise = simulation.mocap.positionNoise;
    s.mocap.attitudeNoise = simulation.mocap.attitudeNoise;
    s.mocap.dropoutProbability = simulation.mocap.dropoutProbability;
    s.radio.uplinkLatency = simulation.radio.uplinkLatency;
    s.radio.downlinkLatency = simulation.radio.downlinkLatency;
    s.radio.lossProbability = simulation.radio.lossProbability;
    s.radio.retransmissions = simulation.radio.retransmissions;
    s.radio.retransmitDelay = simulation.radio.retransmitDelay;
    s.radio.packetBudget = simulation.radio.packetBudget;
    s.radio.queueCapacity = simulation.radio.queueCapacity;
    s.sensors.gyroNoise = simulation.sensors.gyroNoise;
    return s;
}

sim::Fault simulatedFault(const mission::FaultEntry &fault)
{
    sim::Fault f;
    f.kind = simulatedKind(fault.kind);
    f.start = fault.start;
    f.end = fault.end;
    f.target = fault.target;
    f.motor = fault.motor;
    f.value = fault.value;
    return f;
}

} // namespace swarm::session
