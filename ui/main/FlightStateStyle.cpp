#include "main/FlightStateStyle.h"

#include "scene/DroneStyle.h"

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
    case S::Crashed: return QStringLiteral("CRASHED");
    }
    return QStringLiteral("unknown");
}

QColor stateCellColour(engine::FlightState state)
{
    // The scene's marker colour of the state, lightened so black text stays readable on it: a
    // drone's state has one colour in the table, the scene, the plots and the report.
    const QColor marker = flightStateColor(state);
    const auto lighten = [](int channel) { return static_cast<int>(0.55 * channel + 0.45 * 255.0); };
    return QColor(lighten(marker.red()), lighten(marker.green()), lighten(marker.blue()));
}

} // namespace swarm::ui
