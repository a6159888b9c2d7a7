#include "session/RunStoreLocation.h"

#include <QDir>
#include <QFileInfo>
#include <QStandardPaths>

namespace swarm::session {

QString defaultRunStorePath()
{
    return QStandardPaths::writableLocation(QStandardPaths::GenericDataLocation) + QStringLiteral("/swarmstation/runs.db");
}

QString reportDirectoryFor(const QString &runStorePath)
{
    return QFileInfo(runStorePath).absoluteDir().filePath(QStringLiteral("reports"));
}

} // namespace swarm::session
