#include "runs/ReportLine.h"

#include "runs/RunsLogging.h"

#include <QDesktopServices>
#include <QDir>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>

namespace swarm::ui {

ReportLine::ReportLine(QWidget *parent) : QWidget(parent), m_open([](const QUrl &url) { return QDesktopServices::openUrl(url); })
{
    setObjectName(QStringLiteral("reportLine"));
    m_label = new QLabel;
    m_label->setObjectName(QStringLiteral("reportPathLabel"));
    m_label->setTextFormat(Qt::PlainText);
    m_label->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_label->setWordWrap(true);
    m_label->setCursor(Qt::IBeamCursor);
    m_showFolder = new QPushButton(tr("Show in folder"));
    m_showFolder->setObjectName(QStringLiteral("showInFolderButton"));
    m_showFolder->setToolTip(tr("Open the folder holding the report in the file manager"));
    connect(m_showFolder, &QPushButton::clicked, this, &ReportLine::showFolder);

    auto *layout = new QHBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_label, 1);
    layout->addWidget(m_showFolder);
    hide(); // until the first report
}

void ReportLine::open(const QString &path)
{
    m_path = path;
    const bool opened = m_open(QUrl::fromLocalFile(path));
    if (!opened)
        qCWarning(lcRuns) << "no viewer opened" << path;
    showText(opened ? QString() : tr("no browser opened it; open the file from this path."));
    show();
}

void ReportLine::showFolder()
{
    const QString folder = QFileInfo(m_path).absolutePath();
    if (!m_open(QUrl::fromLocalFile(folder))) {
        qCWarning(lcRuns) << "no file manager opened" << folder;
        showText(tr("no file manager opened its folder; copy the path."));
    }
}

void ReportLine::showText(const QString &problem)
{
    const QString where = tr("Report: %1").arg(QDir::toNativeSeparators(m_path));
    m_label->setText(problem.isEmpty() ? where : where + QStringLiteral(" — ") + problem);
    m_label->setToolTip(m_label->text());
}

} // namespace swarm::ui
