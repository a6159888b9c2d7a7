#include "scene/SceneView.h"

#include "scene/SceneLegend.h"
#include "scene/SceneNavigator.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QShortcut>
#include <QToolButton>
#include <QVBoxLayout>
#include <qcustomplot.h>

namespace swarm::ui {

namespace {

const QString kBackLayer = QStringLiteral("sceneBack");
const QString kLabelLayer = QStringLiteral("sceneLabels");
/// Room around the geofence: names and collision circles of drones at the fence stay inside.
constexpr double kFenceMargin = 0.35;
/// Room around the swarm beyond its collision circles.
constexpr double kSwarmMargin = 0.15;
/// A fitted swarm spans at least this much on each axis: one drone, or a swarm on the ground,
/// is not blown up to fill the view.
constexpr double kMinSwarmExtent = 1.0;

Eigen::AlignedBox3d grown(const Eigen::AlignedBox3d &box, double by)
{
    return Eigen::AlignedBox3d(box.min().array() - by, box.max().array() + by);
}

QToolButton *toolButton(QWidget *parent, const QString &name, const QString &text, const QString &toolTip)
{
    auto *b = new QToolButton(parent);
    b->setObjectName(name);
    b->setText(text);
    b->setToolTip(toolTip);
    b->setToolButtonStyle(Qt::ToolButtonTextOnly);
    return b;
}

} // namespace

SceneView::SceneView(QWidget *parent) : QWidget(parent), m_plot(new QCustomPlot(this))
{
    setObjectName(QStringLiteral("sceneView"));
    m_plot->setObjectName(QStringLiteral("scenePlot"));

    auto *hint = new QLabel(QStringLiteral("Wheel: zoom · drag: pan"), this);
    hint->setObjectName(QStringLiteral("sceneNavigationHint"));
    hint->setEnabled(false); // greyed: a hint, not a value
    auto *fitSwarmButton = toolButton(this, QStringLiteral("sceneFitSwarmButton"), QStringLiteral("Fit swarm"),
                                      QStringLiteral("Frame the drones, their references and slots (F)"));
    auto *fitFenceButton = toolButton(this, QStringLiteral("sceneFitGeofenceButton"), QStringLiteral("Fit geofence"),
                                      QStringLiteral("Frame the whole geofence (G)"));
    auto *bar = new QHBoxLayout;
    bar->setContentsMargins(6, 2, 6, 0);
    bar->addWidget(hint);
    bar->addStretch(1);
    bar->addWidget(fitSwarmButton);
    bar->addWidget(fitFenceButton);
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
    layout->addLayout(bar);
    layout->addWidget(m_plot, 1);

    // Keys of the whole window while the scene is shown (a QShortcut on a hidden widget does
    // not fire); a text field keeps its letters (ShortcutOverride). docs/gui.md lists them.
    auto *fitSwarmKey = new QShortcut(QKeySequence(Qt::Key_F), this);
    auto *fitFenceKey = new QShortcut(QKeySequence(Qt::Key_G), this);
    connect(fitSwarmButton, &QToolButton::clicked, this, &SceneView::fitSwarm);
    connect(fitSwarmKey, &QShortcut::activated, this, &SceneView::fitSwarm);
    connect(fitFenceButton, &QToolButton::clicked, this, &SceneView::fitGeofence);
    connect(fitFenceKey, &QShortcut::activated, this, &SceneView::fitGeofence);

    // Real-time drawing (QCustomPlot's "Performance improvement" page): no antialiasing on
    // plottables, cached tick labels, fast polylines. Zoom and pan are SceneNavigator's, not QCustomPlot's
    // interactions.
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
    auto *navigator = new SceneNavigator(*m_plot, top, side, m_viewport);
    connect(navigator, &SceneNavigator::viewportChanged, this, [this] { m_plot->replot(QCustomPlot::rpQueuedReplot); });

    // The arrangement follows the plot's size; the ranges (equal aspect) and the names' places
    // need the rects' pixel sizes, known only once QCustomPlot has laid out.
    connect(m_plot, &QCustomPlot::beforeReplot, this,
            [this] { m_layout->arrange(m_plot->size(), grown(m_model.geofence(), kFenceMargin)); });
    connect(m_plot, &QCustomPlot::afterLayout, this, [this] {
        m_layout->applyViewport(m_viewport);
        m_top->placeLabels();
        m_side->placeLabels();
    });

    fitGeofence();
    refresh();
}

SceneView::~SceneView() = default;

void SceneView::setSnapshot(const engine::EngineSnapshot &snapshot)
{
    m_model.update(snapshot);
    if (m_fitOnData && m_model.anyLocated()) {
        m_fitOnData = false;
        fitSwarm();
    }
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
    m_fitOnData = true;
    fitGeofence();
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

void SceneView::fitSwarm()
{
    Eigen::AlignedBox3d box = m_model.swarmBox();
    if (box.isEmpty()) {
        fitGeofence();
        return;
    }
    // From the floor up: a height reads against the ground.
    box.extend(Eigen::Vector3d(box.center().x(), box.center().y(), 0.0));
    box = grown(box, m_model.collisionRadius() + kSwarmMargin);
    const Eigen::Vector3d shortfall = (Eigen::Vector3d::Constant(kMinSwarmExtent) - box.sizes()).cwiseMax(0.0);
    fit(Eigen::AlignedBox3d(box.min() - 0.5 * shortfall, box.max() + 0.5 * shortfall));
}

void SceneView::fitGeofence()
{
    Eigen::AlignedBox3d box = m_model.geofence();
    box.extend(m_model.swarmBox());
    fit(grown(box, kFenceMargin));
}

void SceneView::fit(const Eigen::AlignedBox3d &box)
{
    m_viewport.fit(box);
    m_plot->replot(QCustomPlot::rpQueuedReplot);
}

void SceneView::keepDronesInSight()
{
    // Only while fitted, and only growing: a view that followed every drone would make the
    // whole picture breathe at 30 Hz, and one the operator zoomed or panned stays theirs.
    const std::optional<Eigen::AlignedBox3d> &fitted = m_viewport.fitted();
    const Eigen::AlignedBox3d swarm = m_model.swarmBox();
    if (!fitted || swarm.isEmpty())
        return;
    const Eigen::AlignedBox3d needed = grown(swarm, m_model.collisionRadius());
    if (fitted->contains(needed))
        return;
    Eigen::AlignedBox3d box = *fitted;
    box.extend(grown(needed, kSwarmMargin));
    fit(box);
}

void SceneView::refresh()
{
    keepDronesInSight();
    m_top->update(m_model);
    m_side->update(m_model);
    m_legend->update(m_model);
    m_plot->replot(QCustomPlot::rpQueuedReplot);
}

} // namespace swarm::ui
