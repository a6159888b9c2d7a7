#include "plots/LegendLineItem.h"

#include <algorithm>

namespace swarm::ui {

LegendLineItem::LegendLineItem(QCPLegend *parent, const QString &text, const QPen &pen)
    : QCPAbstractLegendItem(parent), m_text(text), m_pen(pen)
{
}

void LegendLineItem::draw(QCPPainter *painter)
{
    const QSize icon = mParentLegend->iconSize();
    const QRect r = mRect;
    const int y = r.top() + r.height() / 2;
    painter->setPen(m_pen);
    painter->drawLine(QLineF(r.left(), y, r.left() + icon.width(), y));
    painter->setFont(mFont);
    painter->setPen(QPen(mTextColor));
    const QRect textRect(r.left() + icon.width() + mParentLegend->iconTextPadding(), r.top(),
                         r.width() - icon.width() - mParentLegend->iconTextPadding(), r.height());
    painter->drawText(textRect, Qt::AlignLeft | Qt::AlignVCenter, m_text);
}

QSize LegendLineItem::minimumOuterSizeHint() const
{
    const QFontMetrics metrics(mFont);
    const QSize icon = mParentLegend->iconSize();
    const int width = icon.width() + mParentLegend->iconTextPadding() + metrics.horizontalAdvance(m_text);
    const int height = std::max(icon.height(), metrics.height());
    return QSize(width + mMargins.left() + mMargins.right(), height + mMargins.top() + mMargins.bottom());
}

} // namespace swarm::ui
