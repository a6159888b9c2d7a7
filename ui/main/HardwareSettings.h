#pragma once

#include "mocap/NatNetSettings.h"

namespace swarm::ui {

/// The Motive server settings of the hardware setup, kept in QSettings (group "hardware") for the
/// next start and for the Hardware backend.
mocap::NatNetSettings loadMocapSettings();
void saveMocapSettings(const mocap::NatNetSettings &settings);

} // namespace swarm::ui
