#include "editor/FormationEditor.h"

#include "editor/DraftCommand.h"
#include "editor/EditorLogging.h"
#include "editor/FormationCanvas.h"
#include "editor/FormationFile.h"
#include "editor/FormationForm.h"
#include "editor/SlotNames.h"
#include "mission/ControllerSettings.h"

#include <QAction>
#include <QButtonGroup>
#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QMessageBox>
#include <QPushButton>
#include <QResizeEvent>
#include <QScrollArea>
#include <QSplitter>
#include <QStyle>
#include <QToolButton>
#include <QUndoStack>
#include <QVBoxLayout>

#include <algorithm>

namespace swarm::ui {

using formation::Taxonomy;

namespace {

/// engine::SafetySettings' default geofence; the main window passes the real one.
const Eigen::AlignedBox3d kDefaultGeofence(Eigen::Vector3d(-3.0, -3.0, -0.1), Eigen::Vector3d(3.0, 3.0, 2.5));

/// The editor's first document: the built-in mission's thesis diamond.
FormationDraft defaultDraft()
{
    FormationDraft draft;
    draft.spec.shape = formation::Shape::builtIn(formation::ShapeKind::Diamond, 0.5);
    draft.droneCount = 4;
    draft.spec.graph = formation::InteractionGraph(4, true, {});
    return draft;
}

QToolButton *toolButton(const char *name, const QString &text, const QString &tip)
{
    auto *button = new QToolButton;
    button->setObjectName(QLatin1String(name));
    button->setText(text);
    button->setToolTip(tip);
    button->setCheckable(true);
    button->setToolButtonStyle(Qt::ToolButtonTextOnly);
    return button;
}

} // namespace

FormationEditor::FormationEditor(QWidget *parent)
    : QWidget(parent), m_draft(defaultDraft()), m_geofence(kDefaultGeofence),
      m_collisionRadius(mission::ControllerSettings().problem.collisionRadius)
{
    m_draft.spec.collisionRadius = m_collisionRadius;
    m_undo = new QUndoStack(this);
    m_top = new FormationCanvas(FormationCanvas::Projection::Top);
    m_top->setObjectName(QStringLiteral("topView"));
    m_side = new FormationCanvas(FormationCanvas::Projection::Side);
    m_side->setObjectName(QStringLiteral("sideView"));

    m_views = new QSplitter(Qt::Vertical);
    m_views->setObjectName(QStringLiteral("viewSplitter"));
    m_views->addWidget(m_top);
    m_views->addWidget(m_side);
    m_views->setStretchFactor(0, 3);
    m_views->setStretchFactor(1, 2);
    m_views->setChildrenCollapsible(false);
    m_views->installEventFilter(this);

    // The validation box: a few lines tall, outside every scroll area, so the verdict that
    // decides Apply is always in sight.
    m_messages = new QListWidget;
    m_messages->setObjectName(QStringLiteral("messages"));
    m_messages->setWordWrap(true);
    m_messages->setIconSize(QSize(16, 16));
    m_messages->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    m_messages->setFixedHeight(3 * m_messages->fontMetrics().height() + 14);

    auto *canvasColumn = new QVBoxLayout;
    canvasColumn->setContentsMargins(0, 0, 0, 0);
    canvasColumn->addWidget(buildCanvasTools());
    canvasColumn->addWidget(m_views, 1);

    auto *body = new QHBoxLayout;
    body->addWidget(buildFormColumn());
    body->addLayout(canvasColumn, 1);

    auto *layout = new QVBoxLayout(this);
    layout->addWidget(buildActionBar());
    layout->addLayout(body, 1);
    layout->addWidget(m_messages);

    connect(m_form, &FormationForm::edited, this,
            [this](const FormationDraft &next, const QString &text, int field) { edit(next, text, field); });
    for (FormationCanvas *canvas : {m_top, m_side}) {
        canvas->setToolTip(m_help->text());
        connect(canvas, &FormationCanvas::slotDragged, this, &FormationEditor::onSlotDragged);
        connect(canvas, &FormationCanvas::slotClicked, this, &FormationEditor::onSlotClicked);
        connect(canvas, &FormationCanvas::backgroundClicked, this, [this] {
            m_selected = -1;
            refresh();
        });
    }

    // Shortcuts that work wherever the editor sits (a tab or dock of the main window).
    auto *undo = m_undo->createUndoAction(this, tr("Undo"));
    undo->setShortcuts({QKeySequence(Qt::CTRL | Qt::Key_Z)});
    undo->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    auto *redo = m_undo->createRedoAction(this, tr("Redo"));
    redo->setShortcuts({QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), QKeySequence(Qt::CTRL | Qt::Key_Y)});
    redo->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    addAction(undo);
    addAction(redo);

    showDraft(m_draft);
}

QWidget *FormationEditor::buildActionBar()
{
    auto *bar = new QWidget;
    bar->setObjectName(QStringLiteral("editorActionBar"));
    auto *layout = new QHBoxLayout(bar);
    layout->setContentsMargins(0, 0, 0, 0);

    auto *undo = new QToolButton;
    undo->setObjectName(QStringLiteral("undoButton"));
    undo->setText(tr("Undo"));
    undo->setToolTip(tr("Undo (Ctrl+Z)"));
    connect(undo, &QToolButton::clicked, m_undo, &QUndoStack::undo);
    connect(m_undo, &QUndoStack::canUndoChanged, undo, &QToolButton::setEnabled);
    auto *redo = new QToolButton;
    redo->setObjectName(QStringLiteral("redoButton"));
    redo->setText(tr("Redo"));
    redo->setToolTip(tr("Redo (Ctrl+Shift+Z)"));
    connect(redo, &QToolButton::clicked, m_undo, &QUndoStack::redo);
    connect(m_undo, &QUndoStack::canRedoChanged, redo, &QToolButton::setEnabled);
    undo->setEnabled(false);
    redo->setEnabled(false);

    auto *addSlot = new QPushButton(tr("Add slot"));
    addSlot->setObjectName(QStringLiteral("addSlotButton"));
    addSlot->setToolTip(tr("One more drone, in front of the formation (the shape becomes custom)."));
    connect(addSlot, &QPushButton::clicked, this, [this] { edit(edits::withSlotAdded(m_draft), tr("Add slot")); });
    auto *removeSlot = new QPushButton(tr("Remove slot"));
    removeSlot->setObjectName(QStringLiteral("removeSlotButton"));
    removeSlot->setToolTip(tr("Removes the selected slot (Edges tool), else the last one."));
    connect(removeSlot, &QPushButton::clicked, this, [this] {
        const int index = m_selected >= 0 ? m_selected : m_draft.droneCount - 1;
        m_selected = -1;
        edit(edits::withSlotRemoved(m_draft, index), tr("Remove %1").arg(slotNames::slot(m_names, index)));
    });

    auto *load = new QPushButton(tr("Load…"));
    load->setObjectName(QStringLiteral("loadButton"));
    load->setToolTip(tr("Open a formation file, or the formation of a mission file."));
    connect(load, &QPushButton::clicked, this, &FormationEditor::chooseAndLoad);
    auto *save = new QPushButton(tr("Save…"));
    save->setObjectName(QStringLiteral("saveButton"));
    save->setToolTip(tr("Save as a formation object of the mission format (docs/missions.md)."));
    connect(save, &QPushButton::clicked, this, &FormationEditor::chooseAndSave);
    m_apply = new QPushButton(tr("Apply to swarm"));
    m_apply->setObjectName(QStringLiteral("applyButton"));
    m_apply->setDefault(true);
    connect(m_apply, &QPushButton::clicked, this, &FormationEditor::onApply);

    layout->addWidget(undo);
    layout->addWidget(redo);
    layout->addSpacing(8);
    layout->addWidget(addSlot);
    layout->addWidget(removeSlot);
    layout->addStretch(1);
    layout->addWidget(load);
    layout->addWidget(save);
    layout->addSpacing(8);
    layout->addWidget(m_apply);
    return bar;
}

QWidget *FormationEditor::buildCanvasTools()
{
    auto *tools = new QWidget;
    tools->setObjectName(QStringLiteral("canvasTools"));
    auto *rows = new QVBoxLayout(tools);
    rows->setContentsMargins(0, 0, 0, 0);
    rows->setSpacing(2);

    m_tools = new QButtonGroup(this);
    m_tools->setExclusive(true);
    QToolButton *move = toolButton("moveTool", tr("Move"), tr("Drag slots; a dragged preset becomes a custom shape."));
    QToolButton *leader = toolButton("leaderTool", tr("Leader / anchor"),
                                     tr("Click a slot: its drone becomes the leader (leader-referenced, formation "
                                        "leader) or an anchor on/off (neighbour-referenced)."));
    QToolButton *edges = toolButton("edgeTool", tr("Edges"),
                                    tr("Click slot A, then slot B: adds or removes the edge \"A follows B\" "
                                       "(neighbour-referenced, formation leader)."));
    m_tools->addButton(move, static_cast<int>(Tool::Move));
    m_tools->addButton(leader, static_cast<int>(Tool::Leader));
    m_tools->addButton(edges, static_cast<int>(Tool::Edges));
    move->setChecked(true);
    connect(m_tools, &QButtonGroup::idClicked, this, [this](int id) { setTool(static_cast<Tool>(id)); });

    m_snap = new QCheckBox(tr("Snap to grid"));
    m_snap->setObjectName(QStringLiteral("snapToGrid"));
    m_snap->setChecked(true);
    m_gridSize = new QDoubleSpinBox;
    m_gridSize->setObjectName(QStringLiteral("gridSize"));
    m_gridSize->setRange(0.01, 1.0);
    m_gridSize->setSingleStep(0.05);
    m_gridSize->setValue(0.1);
    m_gridSize->setSuffix(QStringLiteral(" m"));
    m_gridSize->setToolTip(tr("Grid spacing; dragged slots land on it when snapping is on."));
    m_wholeGeofence = new QCheckBox(tr("Whole geofence"));
    m_wholeGeofence->setObjectName(QStringLiteral("wholeGeofence"));
    m_wholeGeofence->setToolTip(tr("Zoom out to the whole geofence; otherwise the views fit the slots."));
    connect(m_wholeGeofence, &QCheckBox::toggled, this, &FormationEditor::refresh);
    connect(m_snap, &QCheckBox::toggled, this, &FormationEditor::refresh);
    connect(m_gridSize, &QDoubleSpinBox::valueChanged, this, &FormationEditor::refresh);

    // Two short rows rather than one long one: the canvas column is about 380 px wide when the
    // editor is 680 px (docs/gui.md, target sizes).
    auto *toolRow = new QHBoxLayout;
    toolRow->addWidget(new QLabel(tr("Tool:")));
    toolRow->addWidget(move);
    toolRow->addWidget(leader);
    toolRow->addWidget(edges);
    toolRow->addStretch(1);
    auto *gridRow = new QHBoxLayout;
    gridRow->addWidget(m_snap);
    gridRow->addWidget(m_gridSize);
    gridRow->addWidget(m_wholeGeofence);
    gridRow->addStretch(1);
    rows->addLayout(toolRow);
    rows->addLayout(gridRow);
    return tools;
}

QScrollArea *FormationEditor::buildFormColumn()
{
    m_form = new FormationForm;
    m_form->setObjectName(QStringLiteral("formationForm"));
    m_hint = new QLabel(tr("Blue: slot, named for the mission's drone drawn there · gold: leader · green ring: anchor "
                           "· arrow A → B: A follows B · red: a problem listed below · discs of diameter R_r touch "
                           "when two slots are R_r apart · orange dashes: geofence"));
    m_hint->setObjectName(QStringLiteral("legend"));
    m_hint->setWordWrap(true);
    m_help = new QLabel(tr("<b>Editing</b><br>Move: drag a slot; it snaps to the grid.<br>Leader / anchor: click a "
                           "slot.<br>Edges: click A, then B, to add or remove \"A follows B\".<br>Ctrl+Z undo, "
                           "Ctrl+Shift+Z redo.<br>Apply is enabled once the list at the bottom is green.<br>In flight "
                           "the engine hands the slots to the drones by least travel; the leader and anchors stay "
                           "the drones named here."));
    m_help->setObjectName(QStringLiteral("editingHelp"));
    m_help->setWordWrap(true);

    auto *column = new QWidget;
    auto *layout = new QVBoxLayout(column);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_form);
    layout->addWidget(m_hint);
    layout->addWidget(m_help);
    layout->addStretch(1);

    // Vertical scrolling only: the column is as wide as the form needs, plus the scroll bar.
    m_formScroll = new QScrollArea;
    m_formScroll->setObjectName(QStringLiteral("formScroll"));
    m_formScroll->setWidget(column);
    m_formScroll->setWidgetResizable(true);
    m_formScroll->setFrameShape(QFrame::NoFrame);
    m_formScroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    m_formScroll->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOn);
    const int scrollBar = m_formScroll->style()->pixelMetric(QStyle::PM_ScrollBarExtent, nullptr, m_formScroll);
    m_formScroll->setFixedWidth(m_form->sizeHint().width() + scrollBar + 4);
    m_formScroll->setMinimumHeight(120);
    return m_formScroll;
}

bool FormationEditor::eventFilter(QObject *watched, QEvent *event)
{
    if (watched == m_views && event->type() == QEvent::Resize) {
        // The views keep equal axis scales, so what limits each is its shorter side: side by side
        // when that gives each view the longer short side.
        const QSize size = static_cast<QResizeEvent *>(event)->size();
        const int besideShortSide = std::min(size.width() / 2, size.height());
        const int stackedShortSide = std::min(size.width(), size.height() / 2);
        m_views->setOrientation(besideShortSide >= stackedShortSide ? Qt::Horizontal : Qt::Vertical);
    }
    return QWidget::eventFilter(watched, event);
}

void FormationEditor::setDroneNames(const QStringList &names)
{
    m_names = names;
    showDraft(m_draft);
}

void FormationEditor::setCollisionRadius(double radius)
{
    m_collisionRadius = radius;
    showDraft(m_draft);
}

void FormationEditor::setFormation(const formation::FormationSpec &spec)
{
    FormationDraft draft;
    draft.spec = spec;
    // A custom shape and a neighbour graph each say how many drones they place; a built-in
    // shape without a graph keeps the editor's count (setDroneCount sets the swarm's).
    draft.droneCount = spec.shape.kind == formation::ShapeKind::Custom ? std::max(static_cast<int>(spec.shape.customSlots.size()), 1)
                       : spec.graph.nodeCount() > 0                     ? spec.graph.nodeCount()
                                                                        : m_draft.droneCount;
    if (draft.spec.graph.nodeCount() != draft.droneCount)
        draft.spec.graph = formation::InteractionGraph(draft.droneCount, true, {});
    m_undo->clear();
    m_selected = -1;
    showDraft(draft);
}

void FormationEditor::setDroneCount(int count)
{
    if (count == m_draft.droneCount)
        return;
    // Sizing a fresh document (setFormation, then the swarm's size) is part of setting it up,
    // not an edit the operator could undo into a formation for the wrong swarm.
    if (m_undo->count() == 0)
        showDraft(edits::withDroneCount(m_draft, count));
    else
        edit(edits::withDroneCount(m_draft, count), tr("Swarm of %1 drones").arg(count));
}

void FormationEditor::setGeofence(const Eigen::AlignedBox3d &geofence)
{
    m_geofence = geofence;
    refresh();
}

void FormationEditor::setApplyAllowed(bool allowed, const QString &reason)
{
    m_applyAllowed = allowed;
    m_applyReason = reason;
    refresh();
}

void FormationEditor::setTool(Tool tool)
{
    m_tool = tool;
    m_selected = -1;
    if (QAbstractButton *button = m_tools->button(static_cast<int>(tool)))
        button->setChecked(true);
    m_top->setDragEnabled(tool == Tool::Move);
    m_side->setDragEnabled(tool == Tool::Move);
    refresh();
}

void FormationEditor::edit(const FormationDraft &next, const QString &description, int mergeId)
{
    m_undo->push(new DraftCommand(description, m_draft, next, [this](const FormationDraft &d) { showDraft(d); }, mergeId));
}

void FormationEditor::showDraft(const FormationDraft &draft)
{
    m_draft = draft;
    // One collision radius per mission: a loaded file (read with the built-in mission's R_r), or
    // an undo step from before R_r changed, gives way to the controller's R_r.
    m_draft.spec.collisionRadius = m_collisionRadius;
    if (m_selected >= m_draft.droneCount)
        m_selected = -1;
    m_form->setDraft(m_draft, m_names);
    refresh();
}

void FormationEditor::refresh()
{
    const bool wasValid = m_check.valid;
    m_check = FormationCheck::of(m_draft, m_geofence, m_names);

    FormationCanvas::Scene scene;
    scene.positions = m_draft.slotPositions().value_or(std::vector<Eigen::Vector3d>{});
    scene.taxonomy = m_draft.spec.taxonomy;
    scene.leader = m_draft.spec.leader;
    scene.anchors = m_draft.spec.anchors;
    scene.edges = m_draft.spec.graph.edges();
    scene.directed = m_draft.spec.graph.isDirected();
    scene.badSlots = m_check.badSlots;
    scene.badEdges = m_check.badEdges;
    scene.geofence = m_geofence;
    scene.collisionRadius = m_draft.spec.collisionRadius;
    scene.names = m_names;
    scene.gridSize = m_gridSize->value();
    scene.snap = m_snap->isChecked();
    scene.selected = m_selected;
    scene.wholeGeofence = m_wholeGeofence->isChecked();
    m_top->setScene(scene);
    m_side->setScene(scene);

    m_messages->clear();
    const QIcon warning = style()->standardIcon(QStyle::SP_MessageBoxWarning);
    for (const FormationIssue &issue : m_check.issues) {
        auto *item = new QListWidgetItem(warning, issue.text, m_messages);
        item->setForeground(QColor(155, 28, 28));
    }
    if (m_check.valid) {
        auto *item = new QListWidgetItem(style()->standardIcon(QStyle::SP_DialogApplyButton), m_check.summary, m_messages);
        item->setForeground(QColor(34, 110, 60));
    }

    const QString blocker = applyBlocker();
    m_apply->setEnabled(blocker.isEmpty());
    m_apply->setToolTip(blocker.isEmpty() ? tr("Send this formation to the flying swarm; the engine reassigns the "
                                               "drones to the new slots")
                                          : tr("Cannot apply: %1").arg(blocker));
    if (wasValid != m_check.valid)
        emit validityChanged(m_check.valid);
}

QString FormationEditor::applyBlocker() const
{
    if (!m_check.valid)
        return m_check.summary;
    if (!m_applyAllowed)
        return m_applyReason.isEmpty() ? tr("the swarm cannot take a new formation now") : m_applyReason;
    return {};
}

void FormationEditor::onSlotDragged(int index, const Eigen::Vector3d &world)
{
    edit(edits::withSlotMoved(m_draft, index, world), tr("Move %1").arg(slotNames::slot(m_names, index)));
}

void FormationEditor::onSlotClicked(int index)
{
    const Taxonomy taxonomy = m_draft.spec.taxonomy;
    switch (m_tool) {
    case Tool::Move:
        break;
    case Tool::Leader:
        if (usesLeader(taxonomy))
            edit(edits::withLeader(m_draft, index), tr("Leader %1").arg(slotNames::drone(m_names, index)));
        else if (taxonomy == Taxonomy::NeighbourReferenced)
            edit(edits::withAnchorToggled(m_draft, index), tr("Anchor %1").arg(slotNames::drone(m_names, index)));
        return;
    case Tool::Edges:
        if (!usesGraph(taxonomy))
            return;
        if (m_selected < 0 || m_selected == index) {
            m_selected = m_selected == index ? -1 : index;
            refresh();
            return;
        }
        {
            const int from = m_selected;
            m_selected = -1;
            edit(edits::withEdgeToggled(m_draft, from, index),
                 tr("Edge %1 → %2").arg(slotNames::drone(m_names, from), slotNames::drone(m_names, index)));
        }
        return;
    }
}

void FormationEditor::onApply()
{
    if (!applyBlocker().isEmpty())
        return;
    qCInfo(lcEditor) << "apply formation" << formation::shapeKindName(m_draft.spec.shape.kind) << "for"
                     << m_draft.droneCount << "drones";
    emit applyRequested(m_draft.spec);
}

Status FormationEditor::save(const QString &path)
{
    Status status = FormationFile::save(path, m_draft, m_names);
    if (!status)
        qCWarning(lcEditor) << status.error().toString();
    else
        m_undo->setClean();
    return status;
}

Status FormationEditor::load(const QString &path)
{
    Result<FormationDraft> loaded = FormationFile::load(path, m_draft.droneCount, m_names);
    if (!loaded) {
        qCWarning(lcEditor) << loaded.error().toString();
        return loaded.error();
    }
    m_selected = -1;
    edit(loaded.value(), tr("Load %1").arg(QFileInfo(path).fileName()));
    return Done{};
}

void FormationEditor::chooseAndSave()
{
    const QString path = QFileDialog::getSaveFileName(this, tr("Save formation"), QString(),
                                                      tr("Formation JSON (*.json)"));
    if (path.isEmpty())
        return;
    if (Status status = save(path); !status)
        QMessageBox::warning(this, tr("Save formation"), status.error().toString());
}

void FormationEditor::chooseAndLoad()
{
    const QString path = QFileDialog::getOpenFileName(this, tr("Load formation"), QString(),
                                                      tr("Formation or mission JSON (*.json)"));
    if (path.isEmpty())
        return;
    if (Status status = load(path); !status)
        QMessageBox::warning(this, tr("Load formation"), status.error().toString());
}

} // namespace swarm::ui
