#pragma once

#include <QString>
#include <QStringList>

#include <optional>

namespace swarm::report::html {

QString escaped(const QString &text);
/// "<p>text</p>" with the text escaped.
QString paragraph(const QString &text);

/// Number with `decimals` digits, or "–" for none/NaN.
QString number(std::optional<double> value, int decimals);
/// value * scale with a unit: "12.3 mm"; "–" for none/NaN.
QString quantity(std::optional<double> value, double scale, int decimals, const QString &unit);
/// "✓ pass" in green or "✗ FAIL" in red; "–" when the check cannot be made.
QString passMark(std::optional<bool> pass);
/// "not available in this run: <why>" as the one-line note of a missing section or figure.
QString unavailable(const QString &why, const QString &scope = QStringLiteral("this run"));

/// A table that renders the same in a browser and in QTextDocument (PDF): explicit border,
/// padding and widths instead of CSS QTextDocument ignores. Cells are HTML (escape yourself).
class Table
{
public:
    explicit Table(QStringList header);
    /// `highlight`: a background colour for the row (e.g. safety events), or empty.
    void addRow(const QStringList &cells, const QString &highlight = {});
    bool isEmpty() const { return m_rows.isEmpty(); }
    QString toHtml() const;

private:
    QStringList m_header;
    QStringList m_rows;
};

} // namespace swarm::report::html
