#include "report/Html.h"

#include <cmath>

namespace swarm::report::html {

QString escaped(const QString &text) { return text.toHtmlEscaped(); }

QString paragraph(const QString &text) { return QStringLiteral("<p>%1</p>\n").arg(escaped(text)); }

QString number(std::optional<double> value, int decimals)
{
    if (!value || !std::isfinite(*value))
        return QStringLiteral("–");
    return QString::number(*value, 'f', decimals);
}

QString quantity(std::optional<double> value, double scale, int decimals, const QString &unit)
{
    if (!value || !std::isfinite(*value))
        return QStringLiteral("–");
    return QString::number(*value * scale, 'f', decimals) + QChar(0x00a0) + unit;
}

QString passMark(std::optional<bool> pass)
{
    if (!pass)
        return QStringLiteral("–");
    return *pass ? QStringLiteral("<span style=\"color:#1a7f37\"><b>✓ pass</b></span>")
                 : QStringLiteral("<span style=\"color:#c01010\"><b>✗ FAIL</b></span>");
}

QString unavailable(const QString &why, const QString &scope)
{
    return QStringLiteral("<p class=\"na\"><i>not available in %1: %2</i></p>\n").arg(escaped(scope), escaped(why));
}

Table::Table(QStringList header) : m_header(std::move(header)) {}

void Table::addRow(const QStringList &cells, const QString &highlight)
{
    QString row = highlight.isEmpty() ? QStringLiteral("<tr>") : QStringLiteral("<tr style=\"background-color:%1\">").arg(highlight);
    for (const QString &cell : cells)
        row += QStringLiteral("<td>") + cell + QStringLiteral("</td>");
    m_rows << row + QStringLiteral("</tr>\n");
}

QString Table::toHtml() const
{
    QString out = QStringLiteral("<table border=\"1\" cellspacing=\"0\" cellpadding=\"3\" "
                                 "style=\"border-collapse:collapse; border-color:#999999; margin-bottom:8px\">\n<tr>");
    for (const QString &h : m_header)
        out += QStringLiteral("<th style=\"background-color:#eeeeee\">") + h + QStringLiteral("</th>");
    out += QStringLiteral("</tr>\n");
    for (const QString &row : m_rows)
        out += row;
    return out + QStringLiteral("</table>\n");
}

} // namespace swarm::report::html
