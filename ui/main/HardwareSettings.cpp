#include "main/HardwareSettings.h"

#include <QSettings>

namespace swarm::ui {

namespace {

const QString kGroup = QStringLiteral("hardware");

} // namespace

mocap::NatNetSettings loadMocapSettings()
{
    QSettings settings;
    settings.beginGroup(kGroup);
    mocap::NatNetSettings s;
    s.serverAddress = settings.value(QStringLiteral("mocapServer"), s.serverAddress).toString();
    s.localAddress = settings.value(QStringLiteral("mocapLocalInterface"), s.localAddress).toString();
    s.transport = settings.value(QStringLiteral("mocapUnicast"), false).toBool() ? mocap::NatNetTransport::Unicast
                                                                                   : mocap::NatNetTransport::Multicast;
    s.commandPort = static_cast<std::uint16_t>(settings.value(QStringLiteral("mocapCommandPort"), s.commandPort).toUInt());
    s.dataPort = static_cast<std::uint16_t>(settings.value(QStringLiteral("mocapDataPort"), s.dataPort).toUInt());
    return s;
}

void saveMocapSettings(const mocap::NatNetSettings &s)
{
    QSettings settings;
    settings.beginGroup(kGroup);
    settings.setValue(QStringLiteral("mocapServer"), s.serverAddress);
    settings.setValue(QStringLiteral("mocapLocalInterface"), s.localAddress);
    settings.setValue(QStringLiteral("mocapUnicast"), s.transport == mocap::NatNetTransport::Unicast);
    settings.setValue(QStringLiteral("mocapCommandPort"), s.commandPort);
    settings.setValue(QStringLiteral("mocapDataPort"), s.dataPort);
}

} // namespace swarm::ui
