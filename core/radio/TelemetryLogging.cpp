#include "radio/TelemetryLogging.h"

Q_LOGGING_CATEGORY(lcTelemetry, "swarm.radio.telemetry")
Q_LOGGING_CATEGORY(lcTocCache, "swarm.radio.toc")
