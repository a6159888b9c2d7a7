#pragma once

#include <qcustomplot.h>

namespace swarm::ui {

/// A legend entry that is only a line sample and a text: the live plots' key names each drone
/// once (its colour) and the line styles once (measured solid, reference dashed), instead of
/// one entry per graph, and must not depend on which axis rects are shown.
class LegendLineItem : public QCPAbstractLegendItem
{
    Q_OBJECT

public:
    LegendLineItem(QCPLegend *parent, const QString &text, const QPen &pen);

    QString text() const { return m_text; }

protected:
    void draw(QCPPainter *painter) override;
    QSize minimumOuterSizeHint() const override;

private:
    QString m_text;
    QPen m_pen;
};

} // namespace swarm::ui
