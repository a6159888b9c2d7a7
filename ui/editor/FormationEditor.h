#pragma once

#include "editor/FormationCheck.h"
#include "editor/FormationDraft.h"
#include "formation/FormationSpec.h"
#include "util/Result.h"

#include <Eigen/Geometry>
#include <QStringList>
#include <QWidget>

class QButtonGroup;
class QScrollArea;
class QSplitter;
class QCheckBox;
class QDoubleSpinBox;
class QLabel;
class QListWidget;
class QPushButton;
class QToolButton;
class QUndoStack;

namespace swarm::ui {

class FormationCanvas;
class FormationForm;

/**
 * The formation editor (issue 5, "Formation editor"): top and side views where slots are
 * dragged (snapped to a grid), presets of every shape, spacing, rotation, altitude, drone count,
 * the taxonomy with its leader, anchors and neighbour graph, live validation on the canvas and
 * as text, undo and redo of every edit, formation files in the mission format, and "Apply to
 * swarm", enabled only for a formation the engine accepts.
 *
 * Layout (docs/gui.md, "Formation editor"): an action bar on top (undo, redo, slots, load, save,
 * Apply) and the validation list at the bottom are never scrolled; between them the form scrolls
 * vertically on the left and the two views share what is left, side by side when wide.
 *
 * Canvas tools: Move drags slots; Leader / anchor picks the leader (leader-referenced,
 * formation leader) or toggles an anchor (neighbour-referenced); Edges takes two clicks, A then
 * B, and adds or removes "A follows B".
 */
class FormationEditor : public QWidget
{
    Q_OBJECT

public:
    enum class Tool { Move, Leader, Edges };

    explicit FormationEditor(QWidget *parent = nullptr);

    /// A new document: the undo history is cleared. A custom shape or an interaction graph
    /// brings its own drone count.
    void setFormation(const formation::FormationSpec &spec);
    formation::FormationSpec formation() const { return m_draft.spec; }
    /// The swarm size: part of a fresh document (no undo history yet), else an undoable edit.
    void setDroneCount(int count);
    int droneCount() const { return m_draft.droneCount; }
    /// The mission's drone names: slot labels, the leader, anchors, messages and formation files
    /// (default cf1..cfN, as the built-in mission).
    void setDroneNames(const QStringList &names);
    /// The mission's controller R_r (mission::ControllerSettings::problem.collisionRadius, m): the
    /// one collision radius of a mission. Slots closer than it are refused, and the formation
    /// applied or saved carries it as its collisionRadius.
    void setCollisionRadius(double radius);
    double collisionRadius() const { return m_collisionRadius; }
    /// The engine's geofence (engine::SafetySettings::geofence); slots outside it are errors.
    void setGeofence(const Eigen::AlignedBox3d &geofence);
    /// The main window's own condition for applying (e.g. "the swarm is not flying"), on top of
    /// validity; the reason is the Apply button's tooltip.
    void setApplyAllowed(bool allowed, const QString &reason = {});

    /// Writes the formation object of docs/missions.md; the error names the file.
    Status save(const QString &path);
    /// Reads a formation object or a mission file, as one undoable edit.
    Status load(const QString &path);

    const FormationCheck &check() const { return m_check; }
    QUndoStack *undoStack() const { return m_undo; }
    void setTool(Tool tool);

signals:
    /// "Apply to swarm": the main window sends it as engine::ChangeFormationCommand.
    void applyRequested(const swarm::formation::FormationSpec &spec);
    void validityChanged(bool valid);

protected:
    /// The views sit side by side or one above the other, whichever gives each the larger scale.
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    QWidget *buildActionBar();
    QWidget *buildCanvasTools();
    QScrollArea *buildFormColumn();
    /// Pushes an edit onto the undo stack (which shows it).
    void edit(const FormationDraft &next, const QString &description, int mergeId = -1);
    /// Shows a draft: form, canvases, validation, buttons. Used by the undo commands.
    void showDraft(const FormationDraft &draft);
    void refresh();
    void onSlotDragged(int index, const Eigen::Vector3d &world);
    void onSlotClicked(int index);
    void onApply();
    void chooseAndSave();
    void chooseAndLoad();
    QString applyBlocker() const;

    FormationDraft m_draft;
    FormationCheck m_check;
    Eigen::AlignedBox3d m_geofence;
    QStringList m_names;
    double m_collisionRadius;
    Tool m_tool = Tool::Move;
    int m_selected = -1; ///< first click of the Edges tool
    bool m_applyAllowed = true;
    QString m_applyReason;

    QUndoStack *m_undo = nullptr;
    FormationForm *m_form = nullptr;
    FormationCanvas *m_top = nullptr;
    FormationCanvas *m_side = nullptr;
    QButtonGroup *m_tools = nullptr;
    QCheckBox *m_snap = nullptr;
    QDoubleSpinBox *m_gridSize = nullptr;
    QCheckBox *m_wholeGeofence = nullptr;
    QListWidget *m_messages = nullptr;
    QLabel *m_hint = nullptr;
    QLabel *m_help = nullptr;
    QScrollArea *m_formScroll = nullptr;
    QSplitter *m_views = nullptr;
    QPushButton *m_apply = nullptr;
};

} // namespace swarm::ui
