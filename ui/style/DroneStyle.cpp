#include "style/DroneStyle.h"

#include <array>

namespace swarm::ui {

QColor droneColor(int index)
{
    static const std::array<QRgb, 10> palette = {0x1f77b4, 0xff7f0e, 0x2ca02c, 0xd62728, 0x9467bd,
                                                 0x8c564b, 0xe377c2, 0x7f7f7f, 0xbcbd22, 0x17becf};
    const auto i = static_cast<std::size_t>(index < 0 ? 0 : index) % palette.size();
    return QColor::fromRgb(palette[i]);
}

QColor flightStateColor(engine::FlightState state)
{
    using engine::FlightState;
    switch (state) {
    case FlightState::Idle: return QColor(0xd9, 0xd9, 0xd9);
    case FlightState::Connecting: return QColor(0xc5, 0xb0, 0xd5);
    case FlightState::Ready: return QColor(0xb0, 0xc4, 0xde);
    case FlightState::TakingOff: return QColor(0xa6, 0xd8, 0x54);
    case FlightState::Hovering: return QColor(0x4a, 0x90, 0xd9);
    case FlightState::InFormation: return QColor(0x2c, 0xa0, 0x2c);
    case FlightState::Landing: return QColor(0xff, 0xb1, 0x4e);
    case FlightState::Landed: return QColor(0x99, 0x99, 0x99);
    case FlightState::Emergency: return QColor(0xd6, 0x27, 0x28);
    case FlightState::Lost: return QColor(0x8b, 0x00, 0x8b);
    case FlightState::Crashed: return QColor(0x5a, 0x1a, 0x1a);
    }
    return Qt::black;
}

QString flightStateLabel(engine::FlightState state)
{
    return QString::fromLatin1(engine::toString(state)).replace(QLatin1Char('_'), QLatin1Char(' '));
}

QString fallbackDroneName(int index)
{
    return QStringLiteral("drone %1").arg(index);
}

QFont pixelFont(int pixels, bool bold)
{
    QFont f(QStringLiteral("DejaVu Sans"));
    f.setStyleHint(QFont::SansSerif);
    f.setPixelSize(pixels);
    f.setBold(bold);
    return f;
}

QFont tickFont()
{
    return pixelFont(11);
}
QFont labelFont()
{
    return pixelFont(12);
}
QFont titleFont()
{
    return pixelFont(13, true);
}

} // namespace swarm::ui
