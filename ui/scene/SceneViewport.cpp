#include "scene/SceneViewport.h"

#include <algorithm>

namespace swarm::ui {

void SceneViewport::fit(const Eigen::AlignedBox3d &box)
{
    m_fitted = box;
    m_centre = box.center();
}

void SceneViewport::layOut(QSizeF top, QSizeF side)
{
    if (!m_fitted)
        return;
    const Eigen::Vector3d extent = m_fitted->sizes();
    double scale = 0.0;
    for (const auto &[size, vertical] : {std::pair{top, extent.y()}, std::pair{side, extent.z()}}) {
        scale = std::max({scale, extent.x() / std::max(1.0, size.width()), vertical / std::max(1.0, size.height())});
    }
    m_metresPerPixel = std::clamp(scale, kMinMetresPerPixel, kMaxMetresPerPixel);
    m_centre = m_fitted->center();
    // A side view taller than the box needs shows the room above it, not below the floor.
    m_centre.z() = std::max(m_centre.z(), m_fitted->min().z() + 0.5 * m_metresPerPixel * side.height());
}

void SceneViewport::zoomAbout(ScenePlane plane, QPointF world, double factor)
{
    m_fitted.reset();
    const double before = m_metresPerPixel;
    m_metresPerPixel = std::clamp(before / factor, kMinMetresPerPixel, kMaxMetresPerPixel);
    // A point keeps its pixel when its distance from the centre, in pixels, is unchanged:
    // (world - centre) / scale is the same before and after.
    const double k = m_metresPerPixel / before;
    const int v = verticalAxis(plane);
    m_centre.x() = world.x() - (world.x() - m_centre.x()) * k;
    m_centre[v] = world.y() - (world.y() - m_centre[v]) * k;
}

void SceneViewport::panBy(ScenePlane plane, QPointF pixels)
{
    m_fitted.reset();
    m_centre.x() -= pixels.x() * m_metresPerPixel;
    m_centre[verticalAxis(plane)] += pixels.y() * m_metresPerPixel;
}

QCPRange SceneViewport::range(int axis, double pixels) const
{
    const double half = 0.5 * m_metresPerPixel * pixels;
    return QCPRange(m_centre[axis] - half, m_centre[axis] + half);
}

} // namespace swarm::ui
