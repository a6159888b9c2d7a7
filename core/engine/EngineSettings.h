#pragma once

#include "engine/FormationLoop.h"
#include "engine/PreflightSettings.h"
#include "engine/SafetySettings.h"
#include "formation/FormationSpec.h"
#include "util/Result.h"
#include "vehicle/FirmwareVersion.h"
#include "vehicle/VehicleParameters.h"

#include <QString>

#include <vector>


namespace swarm::engine {

/// One drone as the engine knows it; its index in EngineSettings::drones is its index on the
/// RadioLink and in every record.
struct EngineDrone
{
    QString name;
    int rigidBodyId = 1;
    vehicle::VehicleParameters vehicle;
    vehicle::FirmwareVersion firmware = vehicle::kDefaultFirmwareVersion;
    double expectedYaw = 0.0; ///< rad: how the mission expects it to stand on the floor (pre-flight)
};

/// Everything the engine needs to fly; the session layer fills it from a mission.
struct EngineSettings
{
    std::vector<EngineDrone> drones;
    double controlPeriod = 0.01;           ///< s (100 Hz, thesis §2)
    formation::FormationSpec formation;    ///< flown by go-to-formation
    FormationLoop::Settings controller;    ///< the formation MPC (or per-drone PID)
    SafetySettings safety;
    PreflightSettings preflight;           ///< checked before every take-off
    double takeOffSpeed = 0.5;             ///< m/s of the climb ramp
    double landingSpeed = 0.4;             ///< m/s of the descent ramp
    double arrivalTolerance = 0.05;        ///< m: take-off is over within this of the height
    double hoverMaxTilt = 20.0 * 3.14159265358979323846 / 180.0; ///< rad, hover controller limit
    double connectTimeout = 5.0;           ///< s for the link and telemetry to come up
    double telemetryPeriod = 0.1;          ///< s between telemetry records per drone
    /// s of zero thrust after touchdown, longer than the firmware supervisor's 2 s "is flying"
    /// hysteresis, so stopping the stream afterwards does not lock the drone (firmware#1297).
    double disarmTime = 2.5;
    double readinessPeriod = 0.2;          ///< s between DroneReadiness publications (the checklist)
    double armTimeout = 1.0;               ///< s a take-off waits for the drone to confirm its arming
    /// s from a restart request to the new connect: the nRF resets the platform after 0.1 s and
    /// the STM32 firmware boots in about a second (crazyflie2-nrf-firmware main.c, system.c).
    double restartTime = 1.5;
    /// s a landing may take beyond its height / landingSpeed before it is reported overdue.
    double landingMargin = 5.0;
    bool recordPackets = true;             ///< report every radio packet to the observers

    /// Ranges and consistency; Error.where names the field ("engine.controlPeriod").
    Status validate() const;
};

} // namespace swarm::engine
