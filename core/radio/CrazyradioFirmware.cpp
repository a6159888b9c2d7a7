#include "radio/CrazyradioFirmware.h"

#include <QStringList>

namespace swarm::radio {

namespace {
constexpr double kPaDevelopmentMajor = 99.0; // PA builds after 0.53 (crazyradio-firmware history)
constexpr double kPaBroadcast = 99.54;
constexpr double kCr2Broadcast = 3.2;
} // namespace

CrazyradioFirmware CrazyradioFirmware::fromBcdDevice(std::uint16_t bcdDevice)
{
    CrazyradioFirmware firmware;
    firmware.bcdDevice = bcdDevice;
    // cflib: float("{0:x}.{1:x}".format(bcd >> 8, bcd & 0xFF)), hex digits read as decimal ones.
    firmware.text = QStringLiteral("%1.%2").arg(bcdDevice >> 8, 0, 16).arg(bcdDevice & 0xFF, 0, 16);
    firmware.number = firmware.text.toDouble();
    const int major = static_cast<int>(firmware.number);
    firmware.model = (major == 0 || major == static_cast<int>(kPaDevelopmentMajor))
        ? CrazyradioModel::CrazyradioPA
        : CrazyradioModel::Crazyradio2;
    return firmware;
}

bool CrazyradioFirmware::broadcasts() const
{
    return model == CrazyradioModel::CrazyradioPA ? number >= kPaBroadcast : number >= kCr2Broadcast;
}

QString CrazyradioFirmware::describe() const
{
    QString result = QStringLiteral("%1 (%2)").arg(text,
        model == CrazyradioModel::CrazyradioPA ? QStringLiteral("Crazyradio PA") : QStringLiteral("Crazyradio 2.0"));
    QStringList missing;
    if (!usable())
        missing << QStringLiteral("too old to use (below 0.3)");
    else if (!configurable())
        missing << QStringLiteral("no ARC/ARD/power/ack requests (below 0.4)");
    if (!broadcasts())
        missing << (model == CrazyradioModel::CrazyradioPA ? QStringLiteral("no broadcast (needs 99.54+)")
                                                           : QStringLiteral("no broadcast (needs 3.2+)"));
    if (!missing.isEmpty())
        result += QStringLiteral(": ") + missing.join(QStringLiteral(", "));
    return result;
}

} // namespace swarm::radio
