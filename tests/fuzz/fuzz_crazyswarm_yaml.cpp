// Crazyswarm2 swarm files (core/mission/CrazyswarmImport.cpp, through yaml-cpp): any crazyflies.yaml
// a user imports, under each rule for rigid-body ids (the first input byte picks it). An import
// that succeeds must give a mission that validates and reads back from its JSON
// (CrazyswarmImport.h: the mission validates).

#include "mission/CrazyswarmImport.h"

#include "FuzzInput.h"

#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    using namespace swarm::mission;
    swarm::fuzz::FuzzInput in(data, size);
    CrazyswarmImport::Options options;
    options.rigidBodyRule = static_cast<RigidBodyRule>(in.byte() % 3);
    const std::span<const std::uint8_t> rest = in.rest();
    const QByteArray yaml(reinterpret_cast<const char *>(rest.data()), static_cast<qsizetype>(rest.size()));
    const auto imported = CrazyswarmImport::fromYaml(yaml, QStringLiteral("crazyflies.yaml"), options);
    if (!imported)
        return 0;
    const Mission &mission = imported.value().mission;
    if (!mission.validate() || !Mission::fromJson(mission.toJson(), QStringLiteral("crazyflies.yaml")))
        std::abort();
    return 0;
}
