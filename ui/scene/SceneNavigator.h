#pragma once

#include "scene/ScenePlane.h"

#include <QObject>
#include <QPointF>

#include <optional>

class QCustomPlot;
class QCPAxisRect;
class QMouseEvent;
class QWheelEvent;

namespace swarm::ui {

class SceneViewport;

/// The operator's hand on the scene: the mouse wheel zooms about the cursor (the point under it
/// stays put) and a drag with the left or middle button pans, in whichever view the cursor is.
/// Both move the one SceneViewport of the two views, so they keep one scale and their shared x.
/// It listens to QCustomPlot's mouse signals; QCustomPlot's own range interactions stay off, as
/// they would zoom each axis rect on its own.
class SceneNavigator : public QObject
{
    Q_OBJECT

public:
    /// One wheel notch (120 eighths of a degree, QWheelEvent::angleDelta) zooms by this factor.
    static constexpr double kZoomPerNotch = 1.2;

    SceneNavigator(QCustomPlot &plot, QCPAxisRect *top, QCPAxisRect *side, SceneViewport &viewport);

signals:
    /// The viewport moved: the scene needs a replot.
    void viewportChanged();

private:
    void wheel(QWheelEvent *event);
    void press(QMouseEvent *event);
    void move(QMouseEvent *event);
    void release(QMouseEvent *event);
    /// The view under `pixel`, if any.
    std::optional<ScenePlane> planeAt(QPointF pixel) const;
    QCPAxisRect *rect(ScenePlane plane) const { return plane == ScenePlane::Top ? m_top : m_side; }

    QCustomPlot &m_plot;
    QCPAxisRect *m_top;
    QCPAxisRect *m_side;
    SceneViewport &m_viewport;
    std::optional<ScenePlane> m_dragging;
    QPointF m_lastPixel;
};

} // namespace swarm::ui
