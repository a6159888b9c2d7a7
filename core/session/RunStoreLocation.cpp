#include "session/RunStoreLocation.h"

#include <QStandardPaths>

namespace swarm::session {

QString defaultRunStorePath()
{
    return QStandardPaths::writableLocation(QStandardPaths::GenericDataLocation) + QStringLiteral("/swarmstation/runs.db");
}

} // namespace swarm::session
