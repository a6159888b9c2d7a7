#pragma once

#include "report/Figure.h"

#include <QString>

#include <variant>
#include <vector>

namespace swarm::report {

/// One section of a report: a heading and, in order, HTML blocks and figures. A section whose
/// data the run lacks keeps its heading and says why in one line (html::unavailable).
struct ReportSection
{
    QString anchor; ///< HTML id, e.g. "radio-delay"
    QString title;  ///< "2. Radio delay estimation (§6.3)"
    std::vector<std::variant<QString, Figure>> blocks;

    void addHtml(const QString &html) { blocks.emplace_back(html); }
    void addFigure(Figure figure) { blocks.emplace_back(std::move(figure)); }
    int figureCount() const;
};

} // namespace swarm::report
