#include "scene/SceneLayout.h"

#include "style/DroneStyle.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace swarm::ui {

namespace {

/// Pixels the layout spends outside the data in each direction (axis labels, tick labels,
/// titles): enough to choose the arrangement, which is all this is used for.
constexpr double kAxisPixels = 60.0;
constexpr double kTitlePixels = 22.0;
constexpr double kLegendPixels = 60.0;
/// Grid lines at least this far apart.
constexpr double kMinTickPixels = 45.0;
/// Stacked: the top view gets this share of the height at least and at most, in proportion to
/// the geofence's depth (y) against its height (z) in between.
constexpr double kMinTopShare = 0.55;
constexpr double kMaxTopShare = 0.7;

bool sameRange(const QCPRange &a, const QCPRange &b)
{
    const double tolerance = 1e-9 * std::max(1.0, b.size());
    return std::abs(a.lower - b.lower) <= tolerance && std::abs(a.upper - b.upper) <= tolerance;
}

QCPTextElement *title(QCustomPlot &plot, const QString &text)
{
    auto *t = new QCPTextElement(&plot, text, titleFont());
    t->setTextColor(QColor(0x30, 0x30, 0x30));
    t->setMargins(QMargins(0, 4, 0, 0));
    return t;
}

} // namespace

SceneLayout::SceneLayout(QCustomPlot &plot, QCPAxisRect *top, QCPAxisRect *side, QCPLegend *legend)
    : m_plot(plot), m_top(top), m_side(side), m_legend(legend), m_left(new QCPLayoutGrid),
      m_right(new QCPLayoutGrid), m_ticker(new QCPAxisTickerFixed)
{
    m_topTitle = title(plot, QStringLiteral("Top view (x–y, from above)"));
    m_sideTitle = title(plot, QStringLiteral("Side view (x–z, looking along +y)"));
    m_legend->setMargins(QMargins(10, 2, 10, 6));
    for (QCPLayoutGrid *grid : {plot.plotLayout(), m_left, m_right})
        grid->setRowSpacing(0);

    auto *margins = new QCPMarginGroup(&plot);
    for (QCPAxisRect *rect : {m_top, m_side}) {
        rect->setupFullAxesBox(true);
        rect->setMarginGroup(QCP::msAll, margins);
        for (QCPAxis *axis : rect->axes()) {
            axis->setTicker(m_ticker);
            axis->setTickLabelFont(tickFont());
            axis->setLabelFont(labelFont());
            axis->grid()->setPen(QPen(QColor(0xdd, 0xdd, 0xdd), 1.0));
            axis->grid()->setZeroLinePen(QPen(QColor(0xb0, 0xb0, 0xb0), 1.0));
        }
        rect->axis(QCPAxis::atBottom)->setLabel(QStringLiteral("x [m]"));
    }
    // Minimum data areas (QCPAxisRect constrains its inner rect): QCustomPlot's minimum size
    // hint then includes them, and a scroll area around the scene scrolls instead of squashing.
    m_top->setMinimumSize(kMinTopWidth, kMinTopHeight);
    m_side->setMinimumSize(kMinTopWidth, kMinSideHeight);
    // The left margin fits the widest tick label of a zoom (QCPAxis lays out padding, tick
    // label padding, tick labels, label padding and label from the rect outwards): a margin
    // that followed each zoom's labels would shift the view under the cursor by a few pixels.
    const QCPAxis *left = m_top->axis(QCPAxis::atLeft);
    const int leftMargin = left->padding() + left->offset() + left->tickLabelPadding()
        + QFontMetrics(tickFont()).horizontalAdvance(QStringLiteral("-88.88")) + left->labelPadding()
        + QFontMetrics(labelFont()).height();
    for (QCPAxisRect *rect : {m_top, m_side})
        rect->setMinimumMargins(QMargins(leftMargin, 0, 0, 0));
    // The legend wraps to the width it gets (arrange), so its one-row width must not hold the
    // plot wide: a minimum width here replaces its size hint's.
    m_legend->setMinimumSize(1, 0);
    m_top->axis(QCPAxis::atLeft)->setLabel(QStringLiteral("y [m]"));
    m_side->axis(QCPAxis::atLeft)->setLabel(QStringLiteral("z [m]"));
    place(Arrangement::Stacked);
}

void SceneLayout::arrange(QSize size, const Eigen::AlignedBox3d &fence)
{
    const Eigen::Vector3d extent = fence.sizes().cwiseMax(Eigen::Vector3d::Constant(0.1));
    const double w = std::max(1.0, size.width() - kAxisPixels);
    const double h = std::max(1.0, size.height() - kTitlePixels - kAxisPixels);
    // Pixels per metre of each arrangement: stacked shares the height between y and z (and
    // the legend), side by side shares the width between two x extents.
    const double stacked = std::min(w / extent.x(), (h - kTitlePixels - kAxisPixels - kLegendPixels) / (extent.y() + extent.z()));
    const double sideBySide = std::min((w - kAxisPixels) / (2.0 * extent.x()), h / extent.y());
    const Arrangement wanted = sideBySide > stacked ? Arrangement::SideBySide : Arrangement::Stacked;
    bool changed = !m_placed || wanted != m_arrangement;
    if (changed)
        place(wanted);

    // The titles and the legend are as tall as their text (tiny stretch, bounded by their size).
    constexpr double kText = 0.001;
    int legendWidth = size.width();
    if (m_arrangement == Arrangement::Stacked) {
        const double topShare = std::clamp(extent.y() / (extent.y() + extent.z()), kMinTopShare, kMaxTopShare);
        m_plot.plotLayout()->setRowStretchFactors({kText, topShare, kText, 1.0 - topShare, kText});
    } else {
        m_right->setRowStretchFactors({kText, 1.0, kText});
        legendWidth = size.width() / 2;
    }
    // As many columns as the widest entry allows.
    int column = 1;
    for (int i = 0; i < m_legend->itemCount(); ++i) {
        if (const QCPAbstractLegendItem *item = m_legend->item(i)) // a cell may be empty
            column = std::max(column, item->minimumOuterSizeHint().width() + m_legend->columnSpacing());
    }
    const QMargins margins = m_legend->margins();
    const int legendColumns = std::max(1, (legendWidth - margins.left() - margins.right()) / column);
    if (legendColumns != m_legend->wrap()) {
        // A new wrap applies to the entries already there only when they are rearranged.
        m_legend->setWrap(legendColumns);
        m_legend->setFillOrder(m_legend->fillOrder(), true);
        changed = true;
    }
    // QCustomPlot's minimum size hint is its layout's, which just changed; a Qt layout caches
    // a widget's hint until the widget says it changed.
    if (changed)
        m_plot.updateGeometry();
}

void SceneLayout::place(Arrangement arrangement)
{
    const std::array<QCPLayoutElement *, 7> all = {m_topTitle, m_top, m_sideTitle, m_side, m_legend, m_left, m_right};
    for (QCPLayoutElement *e : all) {
        if (e->layout())
            e->layout()->take(e);
    }
    for (QCPLayoutGrid *grid : {m_plot.plotLayout(), m_left, m_right})
        grid->simplify();
    QCPLayoutGrid *root = m_plot.plotLayout();
    if (arrangement == Arrangement::Stacked) {
        root->addElement(0, 0, m_topTitle);
        root->addElement(1, 0, m_top);
        root->addElement(2, 0, m_sideTitle);
        root->addElement(3, 0, m_side);
        root->addElement(4, 0, m_legend);
        root->setColumnStretchFactors({1.0});
    } else {
        // The columns join the plot first, so what they adopt learns its parent plot.
        root->addElement(0, 0, m_left);
        root->addElement(0, 1, m_right);
        m_left->addElement(0, 0, m_topTitle);
        m_left->addElement(1, 0, m_top);
        m_left->setRowStretchFactors({0.001, 1.0});
        m_right->addElement(0, 0, m_sideTitle);
        m_right->addElement(1, 0, m_side);
        m_right->addElement(2, 0, m_legend);
        root->setRowStretchFactors({1.0});
        root->setColumnStretchFactors({1.0, 1.0});
    }
    m_arrangement = arrangement;
    m_placed = true;
}

void SceneLayout::applyViewport(SceneViewport &viewport)
{
    viewport.layOut(QSizeF(m_top->width(), m_top->height()), QSizeF(m_side->width(), m_side->height()));
    bool moved = false;
    for (QCPAxisRect *rect : {m_top, m_side}) {
        const QCPRange x = viewport.range(0, rect->width());
        const QCPRange y = viewport.range(rect == m_top ? 1 : 2, rect->height());
        QCPAxis *bottom = rect->axis(QCPAxis::atBottom);
        QCPAxis *left = rect->axis(QCPAxis::atLeft);
        moved = moved || !sameRange(bottom->range(), x) || !sameRange(left->range(), y);
        bottom->setRange(x);
        left->setRange(y);
    }

    // One tick step for all four axes, so the grid is made of squares.
    const double scale = viewport.metresPerPixel();
    double step = 50.0;
    for (double s : {0.01, 0.02, 0.05, 0.1, 0.2, 0.25, 0.5, 1.0, 2.0, 5.0, 10.0, 20.0}) {
        if (s / scale >= kMinTickPixels) {
            step = s;
            break;
        }
    }
    moved = moved || step != m_ticker->tickStep();
    m_ticker->setTickStep(step);
    if (!moved)
        return;
    // The layout pass has already placed the ticks for the old ranges: place them again for
    // this frame, and lay out once more next time round, since tick labels of another width
    // change the margins. Steady ranges queue nothing.
    for (QCPAxisRect *rect : {m_top, m_side})
        rect->update(QCPLayoutElement::upPreparation);
    m_plot.replot(QCustomPlot::rpQueuedReplot);
}

} // namespace swarm::ui
