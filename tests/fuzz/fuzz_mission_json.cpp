// Mission files (core/mission/MissionReader.cpp, JsonReader, MissionValidator): any bytes a user
// may open. A mission that reads must read again from its own canonical form and give the same
// canonical form (Mission.h: fromJson(toJson()) is the same mission).

#include "mission/Mission.h"

#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    using swarm::mission::Mission;
    const QByteArray json(reinterpret_cast<const char *>(data), static_cast<qsizetype>(size));
    const auto mission = Mission::fromJson(json, QStringLiteral("fuzz.json"));
    if (!mission)
        return 0;
    const QByteArray canonical = mission.value().toJson();
    const auto again = Mission::fromJson(canonical, QStringLiteral("fuzz.json"));
    if (!again || again.value().toJson() != canonical)
        std::abort();
    return 0;
}
