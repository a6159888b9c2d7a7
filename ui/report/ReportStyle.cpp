#include "report/ReportStyle.h"

#include "style/DroneStyle.h"

namespace swarm::report::style {

QColor shadeColor()
{
    return QColor(0x2c, 0xa0, 0x2c, 40);
}
QColor alertColor()
{
    return QColor(0xc0, 0x10, 0x10);
}

QFont tickFont()
{
    return ui::pixelFont(12);
}
QFont labelFont()
{
    return ui::pixelFont(13);
}
QFont legendFont()
{
    return ui::pixelFont(12);
}

} // namespace swarm::report::style
