#include "report/ReportDocument.h"

#include "report/Html.h"

#include <QBuffer>

namespace swarm::report {

int ReportSection::figureCount() const
{
    int n = 0;
    for (const auto &block : blocks)
        n += std::holds_alternative<Figure>(block) ? 1 : 0;
    return n;
}

ReportDocument::ReportDocument(QString title, QString subtitle)
    : m_title(std::move(title)), m_subtitle(std::move(subtitle))
{
}

int ReportDocument::figureCount() const
{
    int n = 0;
    for (const ReportSection &s : m_sections)
        n += s.figureCount();
    return n;
}

namespace {

QString resourceName(int figure) { return QStringLiteral("figure-%1.png").arg(figure); }

QString dataUri(const QImage &image)
{
    QByteArray png;
    QBuffer buffer(&png);
    buffer.open(QIODevice::WriteOnly);
    image.save(&buffer, "PNG");
    return QStringLiteral("data:image/png;base64,") + QString::fromLatin1(png.toBase64());
}

// Browsers use the <style> block; QTextDocument understands the simple selectors too and
// ignores the rest, so both outputs share one text.
const char *const kStyle = R"(
body { font-family: 'DejaVu Sans', 'Helvetica', 'Arial', sans-serif; font-size: 10pt; color: #1a1a1a;
       max-width: 820px; margin: 24px auto; padding: 0 16px; line-height: 1.35; }
h1 { font-size: 18pt; margin-bottom: 2px; }
h2 { font-size: 14pt; margin-top: 18px; border-bottom: 1px solid #bbbbbb; }
h3 { font-size: 11pt; margin-top: 10px; }
p.subtitle { color: #555555; margin-top: 0; }
p.caption { font-size: 9pt; color: #333333; margin-top: 2px; margin-bottom: 14px; }
p.na { color: #7a4b00; }
p.figure { line-height: 100%; margin-bottom: 0; }
table { font-size: 9pt; }
th { text-align: left; }
img { max-width: 100%; height: auto; }
)";

} // namespace

QString ReportDocument::html(Images images) const
{
    QString out;
    out += QStringLiteral("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>%1</title>\n<style>%2</style>\n</head><body>\n")
               .arg(html::escaped(m_title), QLatin1String(kStyle));
    out += QStringLiteral("<h1>%1</h1>\n<p class=\"subtitle\">%2</p>\n").arg(html::escaped(m_title), html::escaped(m_subtitle));

    int figure = 0;
    bool first = true;
    for (const ReportSection &section : m_sections) {
        const QString pageBreak = first ? QString() : QStringLiteral(" style=\"page-break-before: always\"");
        first = false;
        out += QStringLiteral("<h2 id=\"%1\"%2>%3</h2>\n").arg(section.anchor, pageBreak, html::escaped(section.title));
        for (const auto &block : section.blocks) {
            if (const QString *text = std::get_if<QString>(&block)) {
                out += *text;
                continue;
            }
            // line-height 100 %: QTextDocument applies the body's proportional line height to the
            // image's line too, which opened a gap of a third of the figure under it in the PDF.
            // QTextDocument has no keep-with-next (it splits even a table row across pages), so
            // sections put a figure with a subheading first, right under the section's page break.
            const Figure &f = std::get<Figure>(block);
            ++figure;
            const QString source = images == Images::Embedded ? dataUri(f.image) : resourceName(figure);
            if (!f.heading.isEmpty())
                out += QStringLiteral("<h3>%1</h3>\n").arg(html::escaped(f.heading));
            out += QStringLiteral("<p class=\"figure\" style=\"margin-bottom:0; line-height:100%\"><img src=\"%1\" width=\"%2\" height=\"%3\" alt=\"Figure %4\"></p>\n")
                       .arg(source)
                       .arg(f.size.width())
                       .arg(f.size.height())
                       .arg(figure);
            out += QStringLiteral("<p class=\"caption\"><b>Figure %1.</b> %2</p>\n").arg(figure).arg(f.caption);
        }
    }
    out += QStringLiteral("</body></html>\n");
    return out;
}

std::vector<std::pair<QString, QImage>> ReportDocument::resources() const
{
    std::vector<std::pair<QString, QImage>> out;
    int figure = 0;
    for (const ReportSection &section : m_sections) {
        for (const auto &block : section.blocks) {
            if (const Figure *f = std::get_if<Figure>(&block))
                out.emplace_back(resourceName(++figure), f->image);
        }
    }
    return out;
}

} // namespace swarm::report
