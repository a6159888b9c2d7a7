#pragma once

#include <QString>
#include <QStringList>

namespace swarm::ui::slotNames {

/// The mission's name of drone `index` (0-based), or "cf<index + 1>" as the built-in mission
/// names its drones (FormationFile::defaultNames) when the mission gives none.
inline QString drone(const QStringList &names, int index)
{
    return index >= 0 && index < names.size() ? names[index] : QStringLiteral("cf%1").arg(index + 1);
}

/// Slot `index` as the operator reads it: numbered from 1 like the drones, with the drone it
/// is drawn for ("slot 2 (cf2)"). The leader, anchors and edges name drones; in flight the
/// engine hands the slots to the drones by least travel (docs/engine.md, "go to formation": SlotAssigner).
inline QString slot(const QStringList &names, int index)
{
    return QStringLiteral("slot %1 (%2)").arg(index + 1).arg(drone(names, index));
}

} // namespace swarm::ui::slotNames
