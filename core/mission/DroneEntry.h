#pragma once

#include "radio/RadioUri.h"
#include "vehicle/FirmwareVersion.h"
#include "vehicle/VehicleParameters.h"

#include <Eigen/Core>
#include <QString>

namespace swarm::mission {

/// One Crazyflie of a mission's swarm (docs/missions.md, "swarm.drones[i]").
struct DroneEntry
{
    QString name;                 ///< unique in the swarm; formations and faults refer to it
    radio::RadioUri uri;          ///< dongle, channel, rate, address; the last address byte is the
                                  ///< packed-broadcast id and must be unique per dongle and channel
    int rigidBodyId = 1;          ///< the mocap rigid-body id (NatNet streaming id), unique
    Eigen::Vector3d initialPosition = Eigen::Vector3d::Zero(); ///< [m] where simulation places it
    double initialYaw = 0.0;      ///< [rad] how it stands: the simulation places it so, the pre-flight expects it
    /// The vehicle parameter set as written in the file: empty (the built-in Crazyflie 2.x), a
    /// preset name under resources/vehicles, or a .json path relative to the mission file.
    QString vehicle;
    vehicle::VehicleParameters vehicleParameters; ///< what `vehicle` resolved to
    vehicle::FirmwareVersion firmware = vehicle::kDefaultFirmwareVersion;
};

} // namespace swarm::mission
