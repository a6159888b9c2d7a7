#pragma once

// Motive streams in a right-handed y-up frame (OptiTrack Motive documentation, coordinate system);
// SwarmStation's world is right-handed z-up (docs/architecture.md, Frames and units). This is the
// only place the two meet.

#include "mocap/MocapFrame.h"
#include "mocap/NatNetMessages.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace swarm::mocap {

/// The y-up -> z-up change of frame: a +90 degree rotation about x (as ros-drivers/mocap_optitrack
/// getRosPose does for Motive >= 2.0): world (x, y, z) = motive (x, -z, y). Motive's up axis y becomes z,
/// Motive's z (the calibration square's long leg) becomes -y; x stays. Determinant +1, so
/// handedness is kept.
Eigen::Vector3d motiveToWorld(const Eigen::Vector3d &motive);

/// The same rotation applied to an attitude by similarity (R q R^-1): for a body defined aligned
/// with Motive's axes, q_world = (w; x, -z, y) of q_motive = (w; x, y, z). Normalised.
Eigen::Quaterniond motiveToWorld(const Eigen::Quaterniond &motive);

/// One NatNet rigid-body record as a world-frame pose.
RigidBodyPose toWorldPose(const natnet::RigidBodyRecord &record);

/// Fills `out` (reusing its storage) from a decoded frame. arrivalTime is on the run clock;
/// captureTime is arrivalTime minus Motive's system latency ((transmit - mid-exposure) / clock
/// frequency, NatNet SDK SampleClient.cpp) when both are known, else arrivalTime (the network
/// transit is not known without clock sync; OptiTrack's "Latency Measurements" page).
void toMocapFrame(const natnet::FrameOfData &frame, double arrivalTime, std::uint64_t clockFrequency, MocapFrame &out);

} // namespace swarm::mocap
