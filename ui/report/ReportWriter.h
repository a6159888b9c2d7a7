#pragma once

#include "report/ReportDocument.h"
#include "util/Result.h"

namespace swarm::report {

/// Writes a self-contained HTML file: one text, figures embedded as PNG data URIs.
Status writeHtml(const ReportDocument &document, const QString &path);
/// Writes an A4 PDF through QTextDocument (2 cm margins, page numbers, a page break before
/// every section after the first).
Status writePdf(const ReportDocument &document, const QString &path);

} // namespace swarm::report
