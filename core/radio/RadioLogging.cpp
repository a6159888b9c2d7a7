#include "radio/RadioLogging.h"

Q_LOGGING_CATEGORY(lcRadio, "swarm.radio")
