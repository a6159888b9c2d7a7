#pragma once

// Shared by the run store's read-only tests (tests/log) and the CLI's (tests/cli).

#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QString>
#include <QStringList>

#include <utility>

/// Every entry of `folder` with its size and modification time, hidden files included.
inline QStringList folderListing(const QString &folder)
{
    QStringList entries;
    const QFileInfoList infos =
        QDir(folder).entryInfoList(QDir::AllEntries | QDir::Hidden | QDir::System | QDir::NoDotAndDotDot, QDir::Name);
    for (const QFileInfo &info : infos) {
        entries << QStringLiteral("%1 %2 %3").arg(info.fileName()).arg(info.size())
                       .arg(info.lastModified().toMSecsSinceEpoch());
    }
    return entries;
}

/// Folder 0555 (and, if given, the file 0444) for one scope; 0755 / 0644 again on the way out,
/// also when a check fails (QTemporaryDir cannot remove a read-only folder's contents).
class FolderMadeReadOnly
{
public:
    explicit FolderMadeReadOnly(QString folder, QString file = {}) : m_folder(std::move(folder)), m_file(std::move(file))
    {
        m_ok = QFile::setPermissions(m_folder, QFile::ReadOwner | QFile::ExeOwner | QFile::ReadGroup | QFile::ExeGroup
                                                   | QFile::ReadOther | QFile::ExeOther)
               && (m_file.isEmpty() || QFile::setPermissions(m_file, QFile::ReadOwner | QFile::ReadGroup | QFile::ReadOther));
    }
    ~FolderMadeReadOnly()
    {
        QFile::setPermissions(m_folder, QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner | QFile::ReadGroup
                                            | QFile::ExeGroup | QFile::ReadOther | QFile::ExeOther);
        if (!m_file.isEmpty())
            QFile::setPermissions(m_file, QFile::ReadOwner | QFile::WriteOwner | QFile::ReadGroup | QFile::ReadOther);
    }
    FolderMadeReadOnly(const FolderMadeReadOnly &) = delete;
    FolderMadeReadOnly &operator=(const FolderMadeReadOnly &) = delete;
    bool ok() const { return m_ok; }

private:
    QString m_folder, m_file;
    bool m_ok = false;
};
