#include "vehicle/FirmwareVersion.h"

#include <QStringList>

#include <array>

namespace swarm::vehicle {

namespace {

struct VersionEntry
{
    FirmwareVersion version;
    const char *name;
    FirmwareTraits traits;
};

// Thrust full scales: motors.c in tags 2021.06/2023.02 (60 g total), platform_defaults_cf2.h
// THRUST_MAX 0.1125 N (2025.09-2025.12) and 0.12 N (2026.04+). Supervisor facts per tag of
// crazyflie-firmware src/modules/src/supervisor.c and supervisor_state_machine.c (FirmwareTraits).
constexpr FirmwareTraits kPreSupervisor{.thrustMeaning = ThrustMeaning::RawDuty,
    .thrustMax = 0.0,
    .timeoutLocks = false,
    .timeoutRearmsThrustLock = true,
    .capKeepsTorque = false,
    .hasSupervisorPort = false,
    .supervisorInfo16Bit = false,
    .supervisorInfoMask = 0x0038,
    .hasCrashedState = false,
    .landingTimeout = 0.0,
    .preflightTimeout = 0.0,
    .platformArmingReplyHasArmed = false};

constexpr FirmwareTraits with(FirmwareTraits t, ThrustMeaning meaning)
{
    t.thrustMeaning = meaning;
    return t;
}

constexpr FirmwareTraits kFw2023_06 = [] {
    FirmwareTraits t = with(kPreSupervisor, ThrustMeaning::TotalSixtyGrams);
    t.timeoutLocks = true;
    t.timeoutRearmsThrustLock = false;
    t.capKeepsTorque = true;
    t.supervisorInfo16Bit = true;
    t.supervisorInfoMask = 0x003F;
    return t;
}();

constexpr FirmwareTraits kFw2025_09 = [] {
    FirmwareTraits t = with(kFw2023_06, ThrustMeaning::PerMotorNewtons);
    t.thrustMax = 0.1125;
    t.supervisorInfoMask = 0x07FF;
    t.hasCrashedState = true;
    t.landingTimeout = 3.0;
    t.preflightTimeout = 30.0;
    return t;
}();

constexpr FirmwareTraits kFw2026_04 = [] {
    FirmwareTraits t = kFw2025_09;
    t.thrustMax = 0.12;
    t.hasSupervisorPort = true;
    t.platformArmingReplyHasArmed = true;
    return t;
}();

constexpr std::array<VersionEntry, 5> kVersions{{
    {FirmwareVersion::Fw2017, "2017", kPreSupervisor},
    {FirmwareVersion::Fw2021_06, "2021.06", with(kPreSupervisor, ThrustMeaning::TotalSixtyGrams)},
    {FirmwareVersion::Fw2023_06, "2023.06", kFw2023_06},
    {FirmwareVersion::Fw2025_09, "2025.09", kFw2025_09},
    {FirmwareVersion::Fw2026_04, "2026.04", kFw2026_04},
}};

const VersionEntry &entryOf(FirmwareVersion version)
{
    for (const VersionEntry &entry : kVersions) {
        if (entry.version == version)
            return entry;
    }
    return kVersions.back();
}

} // namespace

FirmwareTraits traitsOf(FirmwareVersion version)
{
    return entryOf(version).traits;
}

QString toString(FirmwareVersion version)
{
    return QString::fromLatin1(entryOf(version).name);
}

Result<FirmwareVersion> parseFirmwareVersion(const QString &text, const QString &where)
{
    QStringList known;
    for (const VersionEntry &entry : kVersions) {
        if (text == QLatin1String(entry.name))
            return entry.version;
        known << QString::fromLatin1(entry.name);
    }
    return makeError(where, QStringLiteral("unknown firmware version \"%1\", expected one of %2")
                                .arg(text, known.join(QStringLiteral(", "))));
}

} // namespace swarm::vehicle
