#include "MotiveToWorld.h"

namespace swarm::mocap {

Eigen::Vector3d motiveToWorld(const Eigen::Vector3d &motive)
{
    return {motive.x(), -motive.z(), motive.y()};
}

Eigen::Quaterniond motiveToWorld(const Eigen::Quaterniond &motive)
{
    // The vector part rotates like a position; w is invariant under the similarity transform.
    Eigen::Quaterniond q(motive.w(), motive.x(), -motive.z(), motive.y());
    q.normalize();
    return q;
}

RigidBodyPose toWorldPose(const natnet::RigidBodyRecord &record)
{
    RigidBodyPose pose;
    pose.id = record.id;
    pose.position = motiveToWorld(Eigen::Vector3d(record.position[0], record.position[1], record.position[2]));
    // Wire order x, y, z, w (NatNet SDK NatNetTypes.h sRigidBodyData); Eigen's constructor takes w first.
    pose.orientation = motiveToWorld(Eigen::Quaterniond(record.quaternion[3], record.quaternion[0], record.quaternion[1], record.quaternion[2]));
    pose.tracked = record.trackingValid();
    pose.meanMarkerError = record.meanError;
    return pose;
}

void toMocapFrame(const natnet::FrameOfData &frame, double arrivalTime, std::uint64_t clockFrequency, MocapFrame &out)
{
    out.frameNumber = static_cast<std::uint64_t>(static_cast<std::uint32_t>(frame.frameNumber));
    out.arrivalTime = arrivalTime;
    out.captureTime = arrivalTime;
    const natnet::FrameTiming &t = frame.timing;
    if (clockFrequency > 0 && t.cameraMidExposure != 0 && t.transmit >= t.cameraMidExposure)
        out.captureTime -= static_cast<double>(t.transmit - t.cameraMidExposure) / static_cast<double>(clockFrequency);
    out.bodies.clear();
    for (const natnet::RigidBodyRecord &record : frame.rigidBodies)
        out.bodies.push_back(toWorldPose(record));
}

} // namespace swarm::mocap
