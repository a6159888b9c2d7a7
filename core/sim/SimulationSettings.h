#pragma once

#include <cstdint>

namespace swarm::sim {

/// Simulated motion capture (defaults: the thesis' OptiTrack, §2.2: 240 FPS, 4.2 ms latency;
/// noise of the order of a Vicon's static error, 0.15 mm: Merriaux et al., Sensors 17(7), 2017).
struct MocapSettings
{
    double rate = 240.0;             ///< frames per second
    double latency = 0.0042;         ///< s from exposure to arrival at the station
    double positionNoise = 0.0003;   ///< m, standard deviation per axis
    double attitudeNoise = 0.2 * 3.14159265358979323846 / 180.0; ///< rad, per axis
    double dropoutProbability = 0.001; ///< per body per frame
};

/// Simulated Crazyradio link (defaults from IMRCLab/crazyswarm2#392: about 1300
/// packets/s per radio, a few ms one way).
struct RadioSettings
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
struct OnboardSensorSettings
{
    double gyroNoise = 0.15; ///< deg/s per sample, white (CrazyS MPU-9250 model: 1.75e-4 rad/s/sqrt(Hz))
};

struct SimulationSettings
{
    double physicsRate = 1000.0; ///< Hz, RK4 steps; the firmware runs at every second step
    std::uint64_t seed = 1;
    MocapSettings mocap;
    RadioSettings radio;
    OnboardSensorSettings sensors;
};

} // namespace swarm::sim
