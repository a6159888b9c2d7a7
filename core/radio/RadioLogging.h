#pragma once

#include <QLoggingCategory>

// The logging category of the Crazyradio driver library (swarm_crazyradio: scanner, dongle, link);
// the list of all categories is in docs/architecture.md, "Logging categories".
Q_DECLARE_LOGGING_CATEGORY(lcRadio) ///< "swarm.radio"
