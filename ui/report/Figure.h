#pragma once

#include <QImage>
#include <QSize>
#include <QString>

namespace swarm::report {

/// A rendered figure: the image at `scale` times its logical size, and the caption (HTML).
struct Figure
{
    QImage image;
    QSize size;        ///< logical size in CSS pixels (1/96 in), what the document lays out
    QString caption;   ///< one paragraph: what is shown and how it is computed; HTML
    QString heading;   ///< optional subheading above it, kept on the same page (plain text)
};

} // namespace swarm::report
