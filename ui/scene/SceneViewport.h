#pragma once

#include "scene/ScenePlane.h"

#include <Eigen/Geometry>
#include <QPointF>
#include <QSizeF>
#include <qcustomplot.h>

#include <optional>

namespace swarm::ui {

/// What part of the world the scene's two views show: one centre and one scale (metres per
/// pixel) for both views, so a metre is as long on every axis of both (equal aspect) and their
/// x ranges share a centre.
///
/// Either it is fitted to a box, which it shows whole again whenever the views change size, or
/// the operator has zoomed or panned it, and then it stays where they put it.
class SceneViewport
{
public:
    /// Closest zoom: 1 mm per pixel; farthest: 25 cm per pixel (a 100 m hall in 400 pixels).
    static constexpr double kMinMetresPerPixel = 0.001;
    static constexpr double kMaxMetresPerPixel = 0.25;

    /// Shows `box` whole, centred, at the largest scale the views' sizes allow (from the next
    /// layOut on, and after every resize until the operator zooms or pans).
    void fit(const Eigen::AlignedBox3d &box);
    /// The box of the last fit while the operator has not zoomed or panned since.
    const std::optional<Eigen::AlignedBox3d> &fitted() const { return m_fitted; }

    /// Takes the views' pixel sizes (top: x by y, side: x by z); a fitted box sets the scale and
    /// centre from them (a side view with height to spare puts the box's bottom at its own).
    void layOut(QSizeF top, QSizeF side);

    /// Zooms by `factor` (above 1 closer) about `world`, the point (x, vertical) of the view of
    /// `plane` under the cursor, which stays under the cursor.
    void zoomAbout(ScenePlane plane, QPointF world, double factor);
    /// Moves the picture of the view of `plane` by `pixels` (screen y points down).
    void panBy(ScenePlane plane, QPointF pixels);

    double metresPerPixel() const { return m_metresPerPixel; }
    const Eigen::Vector3d &centre() const { return m_centre; }
    /// What a view `pixels` long shows along world `axis` (0 x, 1 y, 2 z).
    QCPRange range(int axis, double pixels) const;

private:
    std::optional<Eigen::AlignedBox3d> m_fitted;
    Eigen::Vector3d m_centre = Eigen::Vector3d::Zero();
    double m_metresPerPixel = 0.01;
};

} // namespace swarm::ui
