#include "editor/FormationForm.h"

#include "editor/SlotNames.h"

#include "formation/ShapeKind.h"
#include "formation/Taxonomy.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QStringList>
#include <QVBoxLayout>

#include <array>
#include <numbers>

namespace swarm::ui {

using formation::ShapeKind;
using formation::Taxonomy;

namespace {

constexpr std::array kShapes{ShapeKind::Line, ShapeKind::Column, ShapeKind::Diamond, ShapeKind::Square, ShapeKind::Wedge,
                             ShapeKind::V, ShapeKind::Circle, ShapeKind::Grid, ShapeKind::Custom};
constexpr std::array kTaxonomies{Taxonomy::VirtualStructure, Taxonomy::UnitCentred, Taxonomy::LeaderReferenced,
                                 Taxonomy::NeighbourReferenced, Taxonomy::FormationLeader};
constexpr int kMaxDrones = 64; // MissionValidator's swarm limit
constexpr double kDegreesPerRadian = 180.0 / std::numbers::pi;

QString shapeTitle(ShapeKind kind)
{
    switch (kind) {
    case ShapeKind::Line: return FormationForm::tr("Line (abreast)");
    case ShapeKind::Column: return FormationForm::tr("Column");
    case ShapeKind::Diamond: return FormationForm::tr("Diamond (n = 4, 9, …)");
    case ShapeKind::Square: return FormationForm::tr("Square (n = 4, 9, …)");
    case ShapeKind::Wedge: return FormationForm::tr("Wedge (n ≥ 3)");
    case ShapeKind::V: return FormationForm::tr("V (n ≥ 3)");
    case ShapeKind::Circle: return FormationForm::tr("Circle (n ≥ 2)");
    case ShapeKind::Grid: return FormationForm::tr("Grid");
    case ShapeKind::Custom: return FormationForm::tr("Custom (listed slots)");
    }
    return formation::shapeKindName(kind);
}

QString taxonomyTitle(Taxonomy taxonomy)
{
    switch (taxonomy) {
    case Taxonomy::VirtualStructure: return FormationForm::tr("Virtual structure");
    case Taxonomy::UnitCentred: return FormationForm::tr("Unit-centred");
    case Taxonomy::LeaderReferenced: return FormationForm::tr("Leader-referenced");
    case Taxonomy::NeighbourReferenced: return FormationForm::tr("Neighbour-referenced");
    case Taxonomy::FormationLeader: return FormationForm::tr("Formation leader");
    }
    return formation::taxonomyName(taxonomy);
}

QString taxonomyHelp(Taxonomy taxonomy)
{
    switch (taxonomy) {
    case Taxonomy::VirtualStructure: return FormationForm::tr("Every drone tracks its slot on the known trajectory (thesis §4.1, fig. 6e).");
    case Taxonomy::UnitCentred: return FormationForm::tr("Slots around the swarm's centre of mass, which leads the trajectory by at most the maximum lead (fig. 6d).");
    case Taxonomy::LeaderReferenced: return FormationForm::tr("One leader tracks the mission; every follower tracks the leader's measured state plus its offset (fig. 6a).");
    case Taxonomy::NeighbourReferenced: return FormationForm::tr("Each drone follows its graph neighbours; anchors also track the mission (fig. 6b).");
    case Taxonomy::FormationLeader: return FormationForm::tr("Neighbour-referenced with one leader that follows nobody (fig. 6c).");
    }
    return {};
}

QDoubleSpinBox *metresBox(const char *name, double min, double max, double step, const QString &tip)
{
    auto *box = new QDoubleSpinBox;
    box->setObjectName(QLatin1String(name));
    box->setRange(min, max);
    box->setSingleStep(step);
    box->setDecimals(2);
    box->setSuffix(QStringLiteral(" m"));
    box->setKeyboardTracking(false); // one value (and one undo step) per entry, not per keystroke
    box->setToolTip(tip);
    return box;
}

} // namespace

FormationForm::FormationForm(QWidget *parent) : QWidget(parent)
{
    m_preset = new QComboBox;
    m_preset->setObjectName(QStringLiteral("presetCombo"));
    for (const ShapeKind kind : kShapes)
        m_preset->addItem(shapeTitle(kind), static_cast<int>(kind));
    m_preset->setToolTip(tr("The built-in shapes of the formation module (core/formation/ShapeLayout.h). Dragging a "
                            "slot turns any preset into a custom shape."));

    m_droneCount = new QSpinBox;
    m_droneCount->setObjectName(QStringLiteral("droneCount"));
    m_droneCount->setRange(1, kMaxDrones);
    m_droneCount->setKeyboardTracking(false);
    m_droneCount->setToolTip(tr("Drones the formation places (one slot each); must match the swarm to apply."));

    m_spacing = metresBox("spacing", 0.05, 10.0, 0.05, tr("Distance between the two closest slots of a built-in shape."));
    m_rotation = new QDoubleSpinBox;
    m_rotation->setObjectName(QStringLiteral("rotation"));
    m_rotation->setRange(-360.0, 360.0); // the mission's [-2 pi, 2 pi]
    m_rotation->setSingleStep(15.0);
    m_rotation->setDecimals(1);
    m_rotation->setSuffix(QStringLiteral(" °"));
    m_rotation->setKeyboardTracking(false);
    m_rotation->setToolTip(tr("Turn of the whole formation about z, counter-clockwise seen from above (stored in radians)."));
    m_altitude = metresBox("altitude", 0.1, 5.0, 0.1, tr("Height of the formation reference point (docs/missions.md: 0.1 to 5 m)."));
    m_centreX = metresBox("centreX", -50.0, 50.0, 0.1, tr("x of the formation reference point when there is no trajectory."));
    m_centreY = metresBox("centreY", -50.0, 50.0, 0.1, tr("y of the formation reference point when there is no trajectory."));
    m_collisionRadius = new QLabel;
    m_collisionRadius->setObjectName(QStringLiteral("collisionRadius"));
    m_collisionRadius->setToolTip(tr("The mission's controller R_r (Run > Controller settings): the MPC pushes two drones "
                                     "apart when their centres come closer than R_r (docs/controller.md), so slots must "
                                     "be at least R_r apart. The discs on the canvas have the diameter R_r: overlapping "
                                     "discs are too close."));

    m_taxonomy = new QComboBox;
    m_taxonomy->setObjectName(QStringLiteral("taxonomyCombo"));
    for (const Taxonomy t : kTaxonomies) {
        m_taxonomy->addItem(taxonomyTitle(t), static_cast<int>(t));
        m_taxonomy->setItemData(m_taxonomy->count() - 1, taxonomyHelp(t), Qt::ToolTipRole);
    }
    m_leader = new QComboBox;
    m_leader->setObjectName(QStringLiteral("leaderCombo"));
    m_leader->setToolTip(tr("The leader (also: pick it on the canvas with the Leader / anchor tool)."));
    m_directed = new QCheckBox(tr("Directed edges"));
    m_directed->setObjectName(QStringLiteral("directedCheck"));
    m_directed->setToolTip(tr("Directed: an edge A → B means A follows B. Undirected: both follow each other."));
    m_maxLead = metresBox("maxLead", 0.05, 50.0, 0.1, tr("Unit-centred: how far the centre of mass may lag the trajectory."));
    m_anchors = new QLabel;
    m_anchors->setObjectName(QStringLiteral("anchorsLabel"));
    m_anchors->setWordWrap(true);

    auto *shapeBox = new QGroupBox(tr("Shape"));
    auto *shapeForm = new QFormLayout(shapeBox);
    shapeForm->addRow(tr("Preset"), m_preset);
    shapeForm->addRow(tr("Drones"), m_droneCount);
    shapeForm->addRow(tr("Spacing"), m_spacing);
    shapeForm->addRow(tr("Rotation"), m_rotation);
    shapeForm->addRow(tr("Altitude"), m_altitude);
    shapeForm->addRow(tr("Centre x"), m_centreX);
    shapeForm->addRow(tr("Centre y"), m_centreY);
    shapeForm->addRow(tr("Collision radius R_r"), m_collisionRadius);

    auto *taxonomyBox = new QGroupBox(tr("Taxonomy (thesis §4.1)"));
    auto *taxonomyForm = new QFormLayout(taxonomyBox);
    taxonomyForm->addRow(tr("Scheme"), m_taxonomy);
    taxonomyForm->addRow(tr("Leader"), m_leader);
    taxonomyForm->addRow(QString(), m_directed);
    taxonomyForm->addRow(tr("Max lead"), m_maxLead);
    taxonomyForm->addRow(m_anchors);

    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(shapeBox);
    layout->addWidget(taxonomyBox);

    connect(m_preset, &QComboBox::activated, this, [this] {
        const auto kind = static_cast<ShapeKind>(m_preset->currentData().toInt());
        propose(edits::withPreset(m_draft, kind), tr("Preset %1").arg(formation::shapeKindName(kind)), Preset);
    });
    connect(m_droneCount, &QSpinBox::valueChanged, this, [this](int n) {
        propose(edits::withDroneCount(m_draft, n), tr("%1 drones").arg(n), DroneCount);
    });
    connect(m_spacing, &QDoubleSpinBox::valueChanged, this, [this](double v) {
        FormationDraft next = m_draft;
        next.spec.shape.spacing = v;
        propose(next, tr("Spacing %1 m").arg(v), Spacing);
    });
    connect(m_rotation, &QDoubleSpinBox::valueChanged, this, [this](double degrees) {
        FormationDraft next = m_draft;
        next.spec.shape.rotation = degrees / kDegreesPerRadian;
        propose(next, tr("Rotation %1°").arg(degrees), Rotation);
    });
    connect(m_altitude, &QDoubleSpinBox::valueChanged, this, [this](double v) {
        FormationDraft next = m_draft;
        next.spec.shape.altitude = v;
        propose(next, tr("Altitude %1 m").arg(v), Altitude);
    });
    connect(m_centreX, &QDoubleSpinBox::valueChanged, this, [this](double v) {
        FormationDraft next = m_draft;
        next.spec.shape.centre.x() = v;
        propose(next, tr("Centre x %1 m").arg(v), CentreX);
    });
    connect(m_centreY, &QDoubleSpinBox::valueChanged, this, [this](double v) {
        FormationDraft next = m_draft;
        next.spec.shape.centre.y() = v;
        propose(next, tr("Centre y %1 m").arg(v), CentreY);
    });
    connect(m_taxonomy, &QComboBox::activated, this, [this] {
        const auto t = static_cast<Taxonomy>(m_taxonomy->currentData().toInt());
        propose(edits::withTaxonomy(m_draft, t), tr("Taxonomy %1").arg(formation::taxonomyName(t)), TaxonomyField);
    });
    connect(m_leader, &QComboBox::activated, this, [this](int leader) {
        propose(edits::withLeader(m_draft, leader), tr("Leader %1").arg(m_leader->itemText(leader)), Leader);
    });
    connect(m_directed, &QCheckBox::toggled, this, [this](bool on) {
        propose(edits::withDirectedGraph(m_draft, on), on ? tr("Directed graph") : tr("Undirected graph"), Directed);
    });
    connect(m_maxLead, &QDoubleSpinBox::valueChanged, this, [this](double v) {
        FormationDraft next = m_draft;
        next.spec.maxLead = v;
        propose(next, tr("Max lead %1 m").arg(v), MaxLead);
    });
}

void FormationForm::propose(FormationDraft next, const QString &description, Field field)
{
    emit edited(next, description, field);
}

void FormationForm::setDraft(const FormationDraft &draft, const QStringList &names)
{
    m_draft = draft;
    const formation::FormationSpec &spec = draft.spec;
    const QSignalBlocker b1(m_preset), b2(m_droneCount), b3(m_spacing), b4(m_rotation), b5(m_altitude),
        b6(m_centreX), b7(m_centreY), b9(m_taxonomy), b10(m_leader), b11(m_directed), b12(m_maxLead);
    m_preset->setCurrentIndex(m_preset->findData(static_cast<int>(spec.shape.kind)));
    m_droneCount->setValue(draft.droneCount);
    m_spacing->setValue(spec.shape.spacing);
    m_rotation->setValue(spec.shape.rotation * kDegreesPerRadian);
    m_altitude->setValue(spec.shape.altitude);
    m_centreX->setValue(spec.shape.centre.x());
    m_centreY->setValue(spec.shape.centre.y());
    m_collisionRadius->setText(tr("%1 m (controller)").arg(spec.collisionRadius, 0, 'f', 2));
    m_taxonomy->setCurrentIndex(m_taxonomy->findData(static_cast<int>(spec.taxonomy)));
    m_taxonomy->setToolTip(taxonomyHelp(spec.taxonomy));
    m_leader->clear();
    for (int i = 0; i < draft.droneCount; ++i)
        m_leader->addItem(slotNames::drone(names, i));
    m_leader->setCurrentIndex(spec.leader);
    m_directed->setChecked(spec.graph.isDirected());
    m_maxLead->setValue(spec.maxLead);
    QStringList anchors;
    for (const int a : spec.anchors)
        anchors << slotNames::drone(names, a);
    m_anchors->setText(spec.taxonomy == Taxonomy::NeighbourReferenced
                           ? tr("Anchors (track the mission): %1").arg(anchors.isEmpty() ? tr("none") : anchors.join(QStringLiteral(", ")))
                           : QString());
    m_anchors->setVisible(spec.taxonomy == Taxonomy::NeighbourReferenced);
    updateEnabled();
}

void FormationForm::updateEnabled()
{
    const Taxonomy t = m_draft.spec.taxonomy;
    m_spacing->setEnabled(m_draft.spec.shape.kind != ShapeKind::Custom);
    m_spacing->setToolTip(m_draft.spec.shape.kind == ShapeKind::Custom
                              ? tr("Custom shapes list their slots; pick a preset to lay them out by spacing.")
                              : tr("Distance between the two closest slots of a built-in shape."));
    m_leader->setEnabled(usesLeader(t));
    m_directed->setEnabled(usesGraph(t));
    m_maxLead->setEnabled(t == Taxonomy::UnitCentred);
}

} // namespace swarm::ui
