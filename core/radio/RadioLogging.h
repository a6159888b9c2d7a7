#pragma once

#include <QLoggingCategory>

// The one logging category of core/radio (docs/architecture.md, Style).
Q_DECLARE_LOGGING_CATEGORY(lcRadio)
