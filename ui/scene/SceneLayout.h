#pragma once

#include <Eigen/Geometry>
#include <QSize>
#include <qcustomplot.h>

namespace swarm::ui {

/// Places the top and side views and gives them equal aspect at one common scale, so a metre
/// has the same length on every axis of both views and their x axes line up.
///
/// Two arrangements; arrange() takes the one that draws a metre larger in the widget's size:
/// - stacked: plan over elevation, x aligned as in an engineering drawing, the legend below;
/// - side by side: the top view on the left, the side view on the right with the legend under
///   it, in the height the top view leaves (a side view is wide and flat).
/// The legend never covers data.
class SceneLayout
{
public:
    enum class Arrangement { Stacked, SideBySide };

    SceneLayout(QCustomPlot &plot, QCPAxisRect *top, QCPAxisRect *side, QCPLegend *legend);

    /// Picks the arrangement for `size` showing `view`; re-lays out only when it changes.
    void arrange(QSize size, const Eigen::AlignedBox3d &view);
    Arrangement arrangement() const { return m_arrangement; }

    /// Sets both views' ranges to show `view` (x-y from above, x-z from the side) at the largest
    /// scale that fits both rects, centred, and a tick step a few tens of pixels apart. Needs the
    /// rects' pixel sizes: call it after QCustomPlot's layout pass (afterLayout).
    void fitRanges(const Eigen::AlignedBox3d &view);

    /// Metres per pixel of the last fit (0 before the first).
    double metresPerPixel() const { return m_metresPerPixel; }

private:
    void place(Arrangement arrangement);

    QCustomPlot &m_plot;
    QCPAxisRect *m_top;
    QCPAxisRect *m_side;
    QCPTextElement *m_topTitle;
    QCPTextElement *m_sideTitle;
    QCPLegend *m_legend;
    QCPLayoutGrid *m_left;   ///< side by side: top title and view
    QCPLayoutGrid *m_right;  ///< side by side: side title and view, legend, filler
    QCPLayoutElement *m_filler; ///< empty, unbounded: takes the right column's spare height
    QSharedPointer<QCPAxisTickerFixed> m_ticker;
    Arrangement m_arrangement = Arrangement::Stacked;
    bool m_placed = false;
    double m_metresPerPixel = 0.0;
};

} // namespace swarm::ui
