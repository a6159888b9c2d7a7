#include "main/FlightStateStyle.h"

namespace swarm::ui {

QString stateCellText(engine::FlightState state)
{
    using S = engine::FlightState;
    switch (state) {
    case S::Idle: return QStringLiteral("idle");
    case S::Connecting: return QStringLiteral("connecting");
    case S::Ready: return QStringLiteral("ready");
    case S::TakingOff: return QStringLiteral("taking off");
    case S::Hovering: return QStringLiteral("hovering");
    case S::InFormation: return QStringLiteral("in formation");
    case S::Landing: return QStringLiteral("landing");
    case S::Landed: return QStringLiteral("landed");
    case S::Emergency: return QStringLiteral("EMERGENCY STOP");
    case S::Lost: return QStringLiteral("LOST");
    }
    return QStringLiteral("unknown");
}

QColor stateCellColour(engine::FlightState state)
{
    using S = engine::FlightState;
    switch (state) {
    case S::Idle: return QColor(0xe0, 0xe0, 0xe0);
    case S::Connecting: return QColor(0xff, 0xf1, 0xb8);
    case S::Ready:
    case S::Landed: return QColor(0xd6, 0xea, 0xf8);
    case S::TakingOff:
    case S::Landing: return QColor(0xae, 0xd6, 0xf1);
    case S::Hovering: return QColor(0xc8, 0xe6, 0xc9);
    case S::InFormation: return QColor(0x81, 0xc7, 0x84);
    case S::Emergency:
    case S::Lost: return QColor(0xef, 0x9a, 0x9a);
    }
    return QColor(Qt::white);
}

} // namespace swarm::ui
