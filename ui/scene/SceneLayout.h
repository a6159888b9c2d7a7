#pragma once

#include "scene/SceneViewport.h"

#include <Eigen/Geometry>
#include <QSize>
#include <qcustomplot.h>

namespace swarm::ui {

/// Places the top and side views and the legend, and sets both views' ranges from one
/// SceneViewport, so a metre has the same length on every axis of both views and their x axes
/// share a centre (and line up when stacked).
///
/// Two arrangements; arrange() takes the one that draws the geofence larger in the widget's
/// size:
/// - stacked: plan over elevation, x aligned as in an engineering drawing, the legend below;
/// - side by side: the top view on the left, the side view on the right with the legend under
///   it.
/// Each view keeps a minimum data area (the side view too: a strip a few pixels tall shows no
/// height), so a small tab scrolls rather than squashes them. The legend never covers data.
class SceneLayout
{
public:
    enum class Arrangement { Stacked, SideBySide };

    /// Smallest data areas, in pixels.
    static constexpr int kMinTopWidth = 160;
    static constexpr int kMinTopHeight = 170;
    static constexpr int kMinSideHeight = 120;

    SceneLayout(QCustomPlot &plot, QCPAxisRect *top, QCPAxisRect *side, QCPLegend *legend);

    /// Picks the arrangement for `size` showing `fence`; re-lays out only when it changes.
    void arrange(QSize size, const Eigen::AlignedBox3d &fence);
    Arrangement arrangement() const { return m_arrangement; }

    /// Gives `viewport` the views' pixel sizes and sets both views' ranges from it, with one
    /// tick step a few tens of pixels apart. Needs the rects' pixel sizes: call it after
    /// QCustomPlot's layout pass (afterLayout).
    void applyViewport(SceneViewport &viewport);

private:
    void place(Arrangement arrangement);

    QCustomPlot &m_plot;
    QCPAxisRect *m_top;
    QCPAxisRect *m_side;
    QCPTextElement *m_topTitle;
    QCPTextElement *m_sideTitle;
    QCPLegend *m_legend;
    QCPLayoutGrid *m_left;  ///< side by side: top title and view
    QCPLayoutGrid *m_right; ///< side by side: side title and view, legend
    QSharedPointer<QCPAxisTickerFixed> m_ticker;
    Arrangement m_arrangement = Arrangement::Stacked;
    bool m_placed = false;
};

} // namespace swarm::ui
