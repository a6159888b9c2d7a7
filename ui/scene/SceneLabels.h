#pragma once

#include <QColor>
#include <QPointF>
#include <QRectF>
#include <QString>
#include <qcustomplot.h>

#include <vector>

namespace swarm::ui {

/// The drones' names in one view, placed apart from each other and from the markers
/// (LabelPlacer) once the view's ranges are known, with a leader line to the drone for a name
/// that had to move away from it. A name on a half-opaque white box stays readable over trails
/// and grid lines.
class SceneLabels
{
public:
    SceneLabels(QCustomPlot &plot, QCPAxisRect *rect, const QString &layer, const QString &namePrefix);

    /// Label i names the drone drawn at `at` (plot coordinates); hidden when not `visible`.
    void set(int i, bool visible, const QString &text, QPointF at, const QColor &colour);
    /// Hides the labels from `count` on (kept for reuse).
    void truncate(int count);

    /// Places the visible labels in the rect's current ranges, avoiding the round marks given
    /// (pixel centre and radius). Call after the ranges are final for this frame.
    void place(const std::vector<std::pair<QPointF, double>> &marks);

    QString text(int i) const;
    /// The box the label is painted in, in widget pixels, as QCustomPlot computes it from the
    /// text item's anchors; empty when hidden.
    QRectF paintedBox(int i) const;
    bool hasLeaderLine(int i) const;

private:
    struct Label
    {
        QCPItemText *text = nullptr;
        QCPItemLine *leader = nullptr;
        QPointF at;
    };
    Label &label(int i);

    QCustomPlot &m_plot;
    QCPAxisRect *m_rect;
    QString m_layer, m_prefix;
    std::vector<Label> m_labels;
};

} // namespace swarm::ui
