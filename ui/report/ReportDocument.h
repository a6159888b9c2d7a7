#pragma once

#include "report/ReportSection.h"

#include <QImage>

#include <utility>
#include <vector>

namespace swarm::report {

/// The assembled report: title, run information lines, sections. Renders one HTML text for
/// both outputs; only the image sources differ (data URIs for .html, resource names that
/// QTextDocument resolves for .pdf).
class ReportDocument
{
public:
    enum class Images { Embedded, Resources };

    ReportDocument(QString title, QString subtitle);

    void addSection(ReportSection section) { m_sections.push_back(std::move(section)); }
    const std::vector<ReportSection> &sections() const { return m_sections; }
    const QString &title() const { return m_title; }
    int figureCount() const;

    /// A complete HTML document; figures numbered in order, sections after the first start on
    /// a new page when printed.
    QString html(Images images) const;
    /// "figure-1.png" -> image, for Images::Resources.
    std::vector<std::pair<QString, QImage>> resources() const;

private:
    QString m_title, m_subtitle;
    std::vector<ReportSection> m_sections;
};

} // namespace swarm::report
