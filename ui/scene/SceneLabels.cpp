#include "scene/SceneLabels.h"

#include "scene/LabelPlacer.h"
#include "style/DroneStyle.h"

#include <algorithm>
#include <cmath>

namespace swarm::ui {

namespace {

const QMargins kPadding(2, 0, 2, 1);
/// Pixels from a drone's centre to the outside of its marker (10 px and a 2 px ring).
constexpr double kMarkerRim = 6.0;

/// The point of `box` nearest to `p`: where a leader line from the drone meets its label.
QPointF nearestPoint(const QRectF &box, QPointF p)
{
    return {std::clamp(p.x(), box.left(), box.right()), std::clamp(p.y(), box.top(), box.bottom())};
}

} // namespace

SceneLabels::SceneLabels(QCustomPlot &plot, QCPAxisRect *rect, const QString &layer, const QString &namePrefix)
    : m_plot(plot), m_rect(rect), m_layer(layer), m_prefix(namePrefix)
{
}

SceneLabels::Label &SceneLabels::label(int i)
{
    QCPAxis *x = m_rect->axis(QCPAxis::atBottom);
    QCPAxis *y = m_rect->axis(QCPAxis::atLeft);
    while (static_cast<int>(m_labels.size()) <= i) {
        const QString suffix = QStringLiteral(".%1").arg(m_labels.size());
        Label l;
        l.leader = new QCPItemLine(&m_plot);
        l.leader->setObjectName(m_prefix + QStringLiteral("leader") + suffix);
        l.leader->setLayer(m_layer);
        l.leader->setClipAxisRect(m_rect);
        for (QCPItemPosition *p : {l.leader->start, l.leader->end})
            p->setAxes(x, y);
        l.leader->setVisible(false);

        l.text = new QCPItemText(&m_plot);
        l.text->setObjectName(m_prefix + QStringLiteral("label") + suffix);
        l.text->setLayer(m_layer);
        l.text->setClipAxisRect(m_rect);
        l.text->position->setAxes(x, y);
        l.text->setFont(labelFont());
        l.text->setPadding(kPadding);
        l.text->setBrush(QColor(255, 255, 255, 190));
        l.text->setPositionAlignment(Qt::AlignLeft | Qt::AlignTop);
        m_labels.push_back(l);
    }
    return m_labels[static_cast<std::size_t>(i)];
}

void SceneLabels::set(int i, bool visible, const QString &text, QPointF at, const QColor &colour)
{
    Label &l = label(i);
    l.text->setVisible(visible);
    if (!visible) {
        l.leader->setVisible(false);
        return;
    }
    l.text->setText(text);
    l.text->setColor(colour.darker(135));
    l.leader->setPen(QPen(colour, 1.0));
    l.at = at;
    // Until place() runs in this frame's layout, next to the drone.
    l.text->position->setCoords(at);
}

void SceneLabels::truncate(int count)
{
    for (std::size_t i = static_cast<std::size_t>(std::max(count, 0)); i < m_labels.size(); ++i) {
        m_labels[i].text->setVisible(false);
        m_labels[i].leader->setVisible(false);
    }
}

void SceneLabels::place(const std::vector<std::pair<QPointF, double>> &marks)
{
    LabelPlacer placer(QRectF(m_rect->rect()));
    for (const auto &[centre, radius] : marks)
        placer.addMark(centre, radius);
    QCPAxis *x = m_rect->axis(QCPAxis::atBottom);
    QCPAxis *y = m_rect->axis(QCPAxis::atLeft);
    for (Label &l : m_labels) {
        if (!l.text->visible())
            continue;
        // The box QCPItemText paints: the font's bounding rect of the text plus the padding.
        const QRect text = QFontMetrics(l.text->font()).boundingRect(0, 0, 0, 0, Qt::TextDontClip | l.text->textAlignment(), l.text->text());
        const QSizeF size(text.width() + kPadding.left() + kPadding.right(), text.height() + kPadding.top() + kPadding.bottom());
        const QPointF drone(x->coordToPixel(l.at.x()), y->coordToPixel(l.at.y()));
        const LabelPlacer::Placement p = placer.place(drone, size);
        l.text->position->setPixelPosition(p.box.topLeft());
        l.leader->setVisible(p.leader);
        if (p.leader) {
            // From the marker's rim, so the line does not cross the marker drawn below it.
            const QPointF end = nearestPoint(p.box, drone);
            const QPointF d = end - drone;
            const double length = std::hypot(d.x(), d.y());
            l.leader->start->setPixelPosition(length > kMarkerRim ? drone + d * (kMarkerRim / length) : drone);
            l.leader->end->setPixelPosition(end);
        }
    }
}

QString SceneLabels::text(int i) const
{
    if (i >= static_cast<int>(m_labels.size()))
        return {};
    const QCPItemText *t = m_labels[static_cast<std::size_t>(i)].text;
    return t->visible() ? t->text() : QString();
}

QRectF SceneLabels::paintedBox(int i) const
{
    if (i >= static_cast<int>(m_labels.size()) || !m_labels[static_cast<std::size_t>(i)].text->visible())
        return {};
    const QCPItemText *t = m_labels[static_cast<std::size_t>(i)].text;
    return QRectF(t->topLeft->pixelPosition(), t->bottomRight->pixelPosition()).normalized();
}

bool SceneLabels::hasLeaderLine(int i) const
{
    return i < static_cast<int>(m_labels.size()) && m_labels[static_cast<std::size_t>(i)].leader->visible();
}

} // namespace swarm::ui
