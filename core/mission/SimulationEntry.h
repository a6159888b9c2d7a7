#pragma once

#include <cstdint>

namespace swarm::mission {

// The mission's "simulation" section (docs/missions.md): the world the operator asks for when the
// mission is simulated. core/session turns it into the simulator's SimulationEntry; the
// defaults here are the file's defaults, and core/session/WorldSetup.cpp checks at compile time
// that they are the simulator's own.

/// Simulated motion capture (defaults: the thesis' OptiTrack, §2.2: 240 FPS, 4.2 ms latency).
struct MocapEntry
{
    double rate = 240.0;                                         ///< frames per second
    double latency = 0.0042;                                     ///< s from exposure to arrival at the station
    double positionNoise = 0.0003;                               ///< m, standard deviation per axis
    double attitudeNoise = 0.2 * 3.14159265358979323846 / 180.0; ///< rad, per axis
    double dropoutProbability = 0.001;                           ///< per body per frame
};

/// Simulated Crazyradio link.
struct RadioEntry
{
    double uplinkLatency = 0.0015;   ///< s from leaving the queue to reaching the Crazyflie
    double downlinkLatency = 0.0015; ///< s from the Crazyflie's ack to the station
    double lossProbability = 0.01;   ///< per radio attempt, each direction
    int retransmissions = 3;         ///< ARC
    double retransmitDelay = 0.0005; ///< s, ARD sized for a 32-byte ack at 2 Mbit/s
    double packetBudget = 1000.0;    ///< exchanges per second per dongle
    int queueCapacity = 32;          ///< packets per dongle queue
};

/// Sensor noise seen by the onboard estimator.
struct SensorEntry
{
    double gyroNoise = 0.15; ///< deg/s per sample, white
};

struct SimulationEntry
{
    double physicsRate = 1000.0; ///< Hz, RK4 steps; the firmware runs at every second step
    std::uint64_t seed = 1;
    MocapEntry mocap;
    RadioEntry radio;
    SensorEntry sensors;
};

} // namespace swarm::mission
