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
// THRUST_MAX 0.1125 N (2025.09-2025.12) and 0.12 N (2026.04+).
constexpr std::array<VersionEntry, 5> kVersions{{
    {FirmwareVersion::Fw2017, "2017", {ThrustMeaning::RawDuty, 0.0, false, true, false, false, false}},
    {FirmwareVersion::Fw2021_06, "2021.06", {ThrustMeaning::TotalSixtyGrams, 0.0, false, true, false, false, false}},
    {FirmwareVersion::Fw2023_06, "2023.06", {ThrustMeaning::TotalSixtyGrams, 0.0, true, false, true, false, true}},
    {FirmwareVersion::Fw2025_09, "2025.09", {ThrustMeaning::PerMotorNewtons, 0.1125, true, false, true, false, true}},
    {FirmwareVersion::Fw2026_04, "2026.04", {ThrustMeaning::PerMotorNewtons, 0.12, true, false, true, true, true}},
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
