#include "scene/SceneView.h"

#include "scene/SceneLegend.h"

#include <QVBoxLayout>
#include <qcustomplot.h>

namespace swarm::ui {

namespace {

const QString kBackLayer = QStringLiteral("sceneBack");
const QString kLabelLayer = QStringLiteral("sceneLabels");
/// Room around what is shown: names and collision circles of drones at the fence stay inside.
constexpr double kViewMargin = 0.35;

Eigen::AlignedBox3d grown(const Eigen::AlignedBox3d &box, double by)
{
    return Eigen::AlignedBox3d(box.min().array() - by, box.max().array() + by);
}

} // namespace

SceneView::SceneView(QWidget *parent) : QWidget(parent), m_plot(new QCustomPlot(this))
{
    m_plot->setObjectName(QStringLiteral("scenePlot"));
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_plot);

    // Real-time drawing (qt-codebase-style.md §5): no antialiasing on plottables, cached tick
    // labels, fast polylines; the scene is static between snapshots, so no interactions.
    m_plot->setNotAntialiasedElements(QCP::aePlottables);
    m_plot->setPlottingHints(QCP::phFastPolylines | QCP::phCacheLabels);
    m_plot->setAutoAddPlottableToLegend(false);
    m_plot->addLayer(kBackLayer, m_plot->layer(QStringLiteral("main")), QCustomPlot::limBelow);
    m_plot->addLayer(kLabelLayer, m_plot->layer(QStringLiteral("main")), QCustomPlot::limAbove);

    QCPAxisRect *top = m_plot->axisRect();
    auto *side = new QCPAxisRect(m_plot);
    m_top = std::make_unique<SceneProjection>(*m_plot, top, SceneProjection::Plane::Top, kBackLayer, kLabelLayer);
    m_side = std::make_unique<SceneProjection>(*m_plot, side, SceneProjection::Plane::Side, kBackLayer, kLabelLayer);
    m_legend = std::make_unique<SceneLegend>(*m_plot, top);
    m_layout = std::make_unique<SceneLayout>(*m_plot, top, side, m_plot->legend);
    // Equal aspect needs the rects' pixel sizes, known only once QCustomPlot has laid out.
    connect(m_plot, &QCustomPlot::afterLayout, this, [this] { m_layout->fitRanges(m_viewBox); });

    resetViewBox();
    refresh();
}

SceneView::~SceneView() = default;

void SceneView::setSnapshot(const engine::EngineSnapshot &snapshot)
{
    m_model.update(snapshot);
    refresh();
}

void SceneView::setFormation(const formation::FormationSpec &spec)
{
    m_model.setFormation(spec);
    refresh();
}

void SceneView::setGeofence(const Eigen::AlignedBox3d &box)
{
    m_model.setGeofence(box);
    resetViewBox();
    refresh();
}

void SceneView::setCollisionRadius(double metres)
{
    m_model.setCollisionRadius(metres);
    refresh();
}

void SceneView::setDroneNames(const QStringList &names)
{
    m_model.setDroneNames(names);
    refresh();
}

QStringList SceneView::legendEntries() const { return m_legend->entries(); }

void SceneView::resizeEvent(QResizeEvent *event)
{
    QWidget::resizeEvent(event);
    m_layout->arrange(size(), m_viewBox);
}

void SceneView::refresh()
{
    if (growViewBox())
        m_layout->arrange(size(), m_viewBox);
    m_top->update(m_model);
    m_side->update(m_model);
    m_legend->update(m_model);
    m_plot->replot(QCustomPlot::rpQueuedReplot);
}

void SceneView::resetViewBox()
{
    m_viewBox = grown(m_model.contentBox(), kViewMargin);
    m_layout->arrange(size(), m_viewBox);
}

bool SceneView::growViewBox()
{
    // The view only grows (until the geofence is set again): a scale that followed every drone
    // would make the whole picture breathe at 30 Hz.
    const Eigen::AlignedBox3d content = m_model.contentBox();
    if (m_viewBox.contains(content))
        return false;
    m_viewBox.extend(grown(content, kViewMargin));
    return true;
}

} // namespace swarm::ui
