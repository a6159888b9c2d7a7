#include "report/ReportWriter.h"

#include <QFont>
#include <QPageLayout>
#include <QPageSize>
#include <QPdfWriter>
#include <QSaveFile>
#include <QTextDocument>
#include <QUrl>

namespace swarm::report {

namespace {

/// Both writers go through QSaveFile: a failed or interrupted write never leaves half a report
/// under the final name.
Result<std::unique_ptr<QSaveFile>> openForWriting(const QString &path)
{
    auto file = std::make_unique<QSaveFile>(path);
    if (!file->open(QIODevice::WriteOnly))
        return makeError(path, QStringLiteral("cannot write the report: %1").arg(file->errorString()));
    return file;
}

Status commit(QSaveFile &file)
{
    if (!file.commit())
        return makeError(file.fileName(), QStringLiteral("writing the report failed: %1").arg(file.errorString()));
    return Done{};
}

} // namespace

Status writeHtml(const ReportDocument &document, const QString &path)
{
    auto file = openForWriting(path);
    if (!file)
        return file.error();
    const QByteArray bytes = document.html(ReportDocument::Images::Embedded).toUtf8();
    if (file.value()->write(bytes) != bytes.size()) {
        file.value()->cancelWriting();
        return makeError(path, QStringLiteral("writing the report failed: %1").arg(file.value()->errorString()));
    }
    return commit(*file.value());
}

Status writePdf(const ReportDocument &document, const QString &path)
{
    auto file = openForWriting(path);
    if (!file)
        return file.error();
    {
        QPdfWriter pdf(file.value().get());
        pdf.setTitle(document.title());
        pdf.setCreator(QStringLiteral("SwarmStation"));
        pdf.setResolution(300);
        // QTextDocument::print adds its own 2 cm margins around the text.
        pdf.setPageLayout(QPageLayout(QPageSize(QPageSize::A4), QPageLayout::Portrait, QMarginsF(0, 0, 0, 0)));

        QTextDocument text;
        QFont font(QStringLiteral("DejaVu Sans"));
        font.setStyleHint(QFont::SansSerif);
        font.setPointSizeF(9.5);
        text.setDefaultFont(font);
        for (const auto &[name, image] : document.resources())
            text.addResource(QTextDocument::ImageResource, QUrl(name), image);
        text.setHtml(document.html(ReportDocument::Images::Resources));
        text.print(&pdf);
    } // QPdfWriter finishes the file when it is destroyed
    return commit(*file.value());
}

} // namespace swarm::report
