#pragma once

#include "formation/ShapeKind.h"

#include <Eigen/Core>
#include <QString>

#include <numbers>
#include <vector>

namespace swarm::formation {

/// The unrotated layouts of the built-in shapes, in the formation frame: x forward (the formation
/// heading), y left, z up, metres. Every layout is centred on the centroid of its slots, so the
/// formation reference point is the slots' centre of mass, and the closest two slots are exactly
/// `spacing` apart.
///
/// | shape   | admitted n           | layout (slot 0 first)                                  |
/// |---------|----------------------|--------------------------------------------------------|
/// | line    | n >= 1               | along y, slot 0 leftmost                               |
/// | column  | n >= 1               | along x, slot 0 in front                               |
/// | square  | n = k*k, k >= 2      | k rows of k, row 0 in front, each row left to right    |
/// | diamond | n = k*k, k >= 2      | the square turned -45 deg about z: slot 0 the front    |
/// |         |                      | vertex; for n = 4: front, right, left, back            |
/// | wedge   | n >= 3               | slot 0 the apex in front; slots 1, 3, 5... trail back  |
/// |         |                      | on the left arm, 2, 4, 6... on the right arm, at 45    |
/// |         |                      | deg to the heading; for even n the left arm is longer  |
/// | v       | n >= 3               | the wedge mirrored front to back: apex at the rear     |
/// | circle  | n >= 2               | regular polygon, slot 0 in front, counter-clockwise;   |
/// |         |                      | radius s / (2 sin(pi/n)) so neighbours are s apart     |
/// | grid    | n >= 1               | c = ceil(sqrt n) columns, ceil(n/c) rows, row-major    |
/// |         |                      | like the square; a short last row is centred           |
///
/// The diamond and square generalise the thesis' four-drone diamond to any perfect square; other
/// counts are rejected rather than guessed (the grid takes any count). The 45 deg arm angle of
/// wedge and V keeps the two rank-r drones r*s*sqrt(2) apart, so the arm spacing is the minimum.
class ShapeLayout
{
public:
    static constexpr double kArmHalfAngle = std::numbers::pi / 4.0;

    /// Whether `count` drones fit the built-in shape `kind`; Custom is decided by its slot list.
    static bool admits(ShapeKind kind, int count);

    /// The admitted counts in words, for error messages ("n = k*k with k >= 2: 4, 9, 16, ...").
    static QString admittedCounts(ShapeKind kind);

    /// The slots of a built-in shape. Precondition: admits(kind, count), kind != Custom,
    /// spacing > 0.
    static std::vector<Eigen::Vector3d> offsets(ShapeKind kind, int count, double spacing);
};

} // namespace swarm::formation
