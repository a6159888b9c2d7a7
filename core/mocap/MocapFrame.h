#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <vector>

namespace swarm::mocap {

/// One rigid body in a frame, already in the world frame (z up, metres): the NatNet client
/// converts from Motive's y-up frame once, at the boundary (docs/mocap.md, Frame conversion).
struct RigidBodyPose
{
    int id = 0; ///< the rigid-body id of the mocap system (the mission maps it to a drone)
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
    bool tracked = false; ///< false when the system lost the body in this frame
    double meanMarkerError = 0.0; ///< m, as NatNet reports it
};

/// A motion-capture frame, produced by the NatNet client and by the simulated mocap alike.
struct MocapFrame
{
    std::uint64_t frameNumber = 0;
    double captureTime = 0.0; ///< s on the run clock: when the cameras exposed
    double arrivalTime = 0.0; ///< s on the run clock: when the frame reached the station
    std::vector<RigidBodyPose> bodies; ///< capacity reserved once, reused frame after frame

    const RigidBodyPose *body(int id) const
    {
        for (const RigidBodyPose &b : bodies) {
            if (b.id == id)
                return &b;
        }
        return nullptr;
    }
};

/// Where the engine gets motion capture from: a keep-latest slot, so a slow consumer reads the
/// newest frame and never a backlog.
class MocapSource
{
public:
    virtual ~MocapSource() = default;
    /// Copies the newest frame not yet taken into out (reusing its storage); false if none.
    virtual bool takeLatest(MocapFrame &out) = 0;
};

} // namespace swarm::mocap
