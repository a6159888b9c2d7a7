#include "scene/SceneNavigator.h"

#include "scene/SceneViewport.h"

#include <QMouseEvent>
#include <QWheelEvent>
#include <qcustomplot.h>

#include <cmath>

namespace swarm::ui {

SceneNavigator::SceneNavigator(QCustomPlot &plot, QCPAxisRect *top, QCPAxisRect *side, SceneViewport &viewport)
    : QObject(&plot), m_plot(plot), m_top(top), m_side(side), m_viewport(viewport)
{
    connect(&m_plot, &QCustomPlot::mouseWheel, this, &SceneNavigator::wheel);
    connect(&m_plot, &QCustomPlot::mousePress, this, &SceneNavigator::press);
    connect(&m_plot, &QCustomPlot::mouseMove, this, &SceneNavigator::move);
    connect(&m_plot, &QCustomPlot::mouseRelease, this, &SceneNavigator::release);
}

std::optional<ScenePlane> SceneNavigator::planeAt(QPointF pixel) const
{
    for (ScenePlane plane : {ScenePlane::Top, ScenePlane::Side}) {
        if (QRectF(rect(plane)->rect()).contains(pixel))
            return plane;
    }
    return std::nullopt;
}

void SceneNavigator::wheel(QWheelEvent *event)
{
    const std::optional<ScenePlane> plane = planeAt(event->position());
    const double notches = event->angleDelta().y() / 120.0;
    if (!plane || notches == 0.0)
        return;
    const QCPAxisRect *r = rect(*plane);
    const QPointF world(r->axis(QCPAxis::atBottom)->pixelToCoord(event->position().x()),
                        r->axis(QCPAxis::atLeft)->pixelToCoord(event->position().y()));
    m_viewport.zoomAbout(*plane, world, std::pow(kZoomPerNotch, notches));
    emit viewportChanged();
}

void SceneNavigator::press(QMouseEvent *event)
{
    if (event->button() != Qt::LeftButton && event->button() != Qt::MiddleButton)
        return;
    m_dragging = planeAt(event->position());
    m_lastPixel = event->position();
    if (m_dragging)
        m_plot.setCursor(Qt::ClosedHandCursor);
}

void SceneNavigator::move(QMouseEvent *event)
{
    if (!m_dragging)
        return;
    const QPointF delta = event->position() - m_lastPixel;
    m_lastPixel = event->position();
    if (delta.isNull())
        return;
    m_viewport.panBy(*m_dragging, delta);
    emit viewportChanged();
}

void SceneNavigator::release(QMouseEvent *event)
{
    if (!m_dragging || (event->buttons() & (Qt::LeftButton | Qt::MiddleButton)))
        return;
    m_dragging.reset();
    m_plot.unsetCursor();
}

} // namespace swarm::ui
