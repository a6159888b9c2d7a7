#pragma once

namespace swarm::ui {

/// The two orthographic views of the scene: from above (x right, y up) and from the side (x
/// right, z up, looking along +y).
enum class ScenePlane { Top, Side };

/// The world axis (0 x, 1 y, 2 z) a view draws upwards; both draw x to the right.
constexpr int verticalAxis(ScenePlane plane) { return plane == ScenePlane::Top ? 1 : 2; }

} // namespace swarm::ui
