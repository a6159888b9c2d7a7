#pragma once

#include <QString>
#include <QUrl>
#include <QWidget>

#include <functional>

class QLabel;
class QPushButton;

namespace swarm::ui {

/// The line under the runs browser's buttons that says where the last report went: the path in
/// a selectable label (copy it into a browser when none opens), "Show in folder", and what went
/// wrong when the desktop opened neither. It stays until the next report, unlike the status line.
class ReportLine : public QWidget
{
    Q_OBJECT

public:
    /// Opens a URL in the desktop's handler; false when there is none (QDesktopServices::openUrl).
    using UrlOpener = std::function<bool(const QUrl &)>;

    explicit ReportLine(QWidget *parent = nullptr);

    void setUrlOpener(UrlOpener opener) { m_open = std::move(opener); }
    /// Shows `path` and opens it in the desktop's viewer.
    void open(const QString &path);
    QString path() const { return m_path; }

private:
    void showFolder();
    void showText(const QString &problem);

    UrlOpener m_open;
    QString m_path;
    QLabel *m_label = nullptr;
    QPushButton *m_showFolder = nullptr;
};

} // namespace swarm::ui
