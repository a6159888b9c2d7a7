#include "main/FlightStateStyle.h"

#include "style/DroneStyle.h"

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

QString convergingCellText()
{
    return QStringLiteral("converging");
}

QColor convergingCellColour()
{
    return QColor(0xff, 0xe0, 0x82);
}

QColor passedColour()
{
    return QColor(0xc8, 0xe6, 0xc9);
}

QColor failedColour()
{
    return QColor(0xef, 0x9a, 0x9a); // the swarm table's critical red
}

QColor supervisorColour(const radio::SupervisorInfo &supervisor)
{
    using radio::SupervisorSummary;
    switch (supervisor.summary()) {
    case SupervisorSummary::Locked:
    case SupervisorSummary::Crashed:
    case SupervisorSummary::Tumbled: return failedColour();
    case SupervisorSummary::NotArmed: return QColor(0xff, 0xcc, 0x80);
    case SupervisorSummary::ReadyToFly:
    case SupervisorSummary::Flying: return passedColour();
    case SupervisorSummary::Unknown: return {};
    }
    return {};
}

} // namespace swarm::ui
