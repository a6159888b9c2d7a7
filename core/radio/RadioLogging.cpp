#include "radio/RadioLogging.h"

// Info and above by default: the per-device scan details are debug (QT_LOGGING_RULES="swarm.radio.debug=true").
Q_LOGGING_CATEGORY(lcRadio, "swarm.radio", QtInfoMsg)
