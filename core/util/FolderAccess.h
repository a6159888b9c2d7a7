#pragma once

// Whether a folder accepts new files, asked before work that would otherwise fail late (a report
// rendered for seconds, then refused) or leave files behind (a run store reader's -wal/-shm).

#include "util/Result.h"

#include <QFile>
#include <QFileInfo>
#include <QString>

#include <sys/stat.h>
#include <unistd.h>

namespace swarm {

/// Done when `folder` exists, is a directory and new files can be made in it; else an Error whose
/// `where` is the folder. access(W_OK) alone is not enough: for root (CI, containers) it ignores
/// the permission bits, so a 0555 folder would look writable and root would litter it. A folder
/// no write bit allows is treated as read-only for everyone, root included; a read-only mount
/// fails access() for root too (EROFS).
inline Status checkFolderWritable(const QString &folder)
{
    const QFileInfo info(folder);
    if (!info.exists())
        return makeError(folder, QStringLiteral("no such folder"));
    if (!info.isDir())
        return makeError(folder, QStringLiteral("not a folder"));
    const QByteArray name = QFile::encodeName(info.absoluteFilePath());
    struct stat st = {};
    if (::stat(name.constData(), &st) != 0)
        return makeError(folder, QStringLiteral("cannot read the folder's permissions"));
    if ((st.st_mode & (S_IWUSR | S_IWGRP | S_IWOTH)) == 0 || ::access(name.constData(), W_OK | X_OK) != 0)
        return makeError(folder, QStringLiteral("folder is not writable"));
    return Done{};
}

} // namespace swarm
