#pragma once

#include <QLoggingCategory>

// The logging categories of the swarm_radio library, one per part (the list is in
// docs/architecture.md, "Logging categories"); the Crazyradio driver has its own (RadioLogging.h).
Q_DECLARE_LOGGING_CATEGORY(lcTelemetry) ///< "swarm.radio.telemetry": log blocks, parameters, TOC downloads
Q_DECLARE_LOGGING_CATEGORY(lcTocCache)  ///< "swarm.radio.toc": the on-disk log TOC cache
