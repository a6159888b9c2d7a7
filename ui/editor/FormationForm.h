#pragma once

#include "editor/FormationDraft.h"

#include <QStringList>
#include <QWidget>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QSpinBox;

namespace swarm::ui {

/// The numeric side of the formation editor: preset, drone count, spacing, rotation (degrees
/// here, radians in the spec), altitude, centre and the taxonomy with its leader (by drone
/// name), graph direction and maximum lead. The collision radius is shown, not edited: it is the
/// mission's controller R_r (Run > Controller settings). It shows a draft and proposes the next
/// one; the editor decides (undo stack) and shows it back.
class FormationForm : public QWidget
{
    Q_OBJECT

public:
    /// Merge ids of DraftCommand: steps of one field collapse into one undo step.
    enum Field { Preset = 1, DroneCount, Spacing, Rotation, Altitude, CentreX, CentreY, TaxonomyField, Leader,
                 Directed, MaxLead };

    explicit FormationForm(QWidget *parent = nullptr);

    /// Shows `draft` without proposing anything; drones are named from `names` (SlotNames.h).
    void setDraft(const FormationDraft &draft, const QStringList &names);

signals:
    void edited(const swarm::ui::FormationDraft &draft, const QString &description, int field);

private:
    void propose(FormationDraft next, const QString &description, Field field);
    void updateEnabled();

    FormationDraft m_draft;
    QComboBox *m_preset = nullptr;
    QSpinBox *m_droneCount = nullptr;
    QDoubleSpinBox *m_spacing = nullptr;
    QDoubleSpinBox *m_rotation = nullptr;
    QDoubleSpinBox *m_altitude = nullptr;
    QDoubleSpinBox *m_centreX = nullptr;
    QDoubleSpinBox *m_centreY = nullptr;
    QLabel *m_collisionRadius = nullptr;
    QComboBox *m_taxonomy = nullptr;
    QComboBox *m_leader = nullptr;
    QCheckBox *m_directed = nullptr;
    QDoubleSpinBox *m_maxLead = nullptr;
    QLabel *m_anchors = nullptr;
};

} // namespace swarm::ui
