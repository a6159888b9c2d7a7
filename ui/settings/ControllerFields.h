#pragma once

#include "mission/ControllerSettings.h"

#include <QString>

#include <algorithm>
#include <functional>
#include <vector>

namespace swarm::ui {

/// One numeric parameter of the controller as the settings dialog shows it: the thesis §4.4
/// symbol, unit, range and what it does, and how to read and write it in ControllerSettings.
struct ControllerField
{
    /// A controller's own parameters get a group of their own (as Decentralized), shown for that
    /// kind only: the potential field's and the consensus's settings plug in the same way.
    enum class Group {
        Horizon,
        Initialisation,
        Weights,
        Constraints,
        Culling,
        Model,
        Decentralized
    };

    Group group;
    /// The field's path under "controller." as the mission validator names it ("cgmres.zeta");
    /// several fields may share one (the three bias gains are "biasGain").
    QString key;
    QString objectName;
    QString label; ///< symbol and name, e.g. "ζ  continuation gain"
    QString unit;  ///< as displayed; empty for dimensionless
    QString range; ///< the accepted values, in the displayed unit
    QString help;  ///< what the parameter does
    std::function<double(const mission::ControllerSettings &)> get; ///< SI
    std::function<void(mission::ControllerSettings &, double)> set; ///< SI
    bool integer = false;
    double displayScale = 1.0; ///< displayed = SI * scale (degrees for the tilt bound)
    bool continuesRow = false; ///< shown beside the previous field (the y and z bias gains)
    /// The controllers that use it; the dialog shows the field for these kinds only.
    std::vector<mission::ControllerKind> kinds;

    bool usedBy(mission::ControllerKind kind) const
    {
        return std::find(kinds.begin(), kinds.end(), kind) != kinds.end();
    }
};

/// Every numeric parameter of mission::ControllerSettings, in display order.
const std::vector<ControllerField> &controllerFields();

QString groupTitle(ControllerField::Group group);

} // namespace swarm::ui
