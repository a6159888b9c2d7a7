#include "mission/MissionNames.h"

#include <array>
#include <utility>

namespace swarm::mission {

namespace {

template <typename E, std::size_t N>
QString nameOf(const std::array<std::pair<E, const char *>, N> &table, E value)
{
    for (const auto &[v, name] : table) {
        if (v == value)
            return QString::fromLatin1(name);
    }
    return QStringLiteral("unknown");
}

template <typename E, std::size_t N>
std::optional<E> valueOf(const std::array<std::pair<E, const char *>, N> &table, const QString &name)
{
    for (const auto &[v, n] : table) {
        if (name == QLatin1String(n))
            return v;
    }
    return std::nullopt;
}

template <typename E, std::size_t N>
QStringList namesOf(const std::array<std::pair<E, const char *>, N> &table)
{
    QStringList names;
    for (const auto &entry : table)
        names << QString::fromLatin1(entry.second);
    return names;
}

using PK = Phase::Kind;
constexpr std::array<std::pair<PK, const char *>, 6> kPhases{{{PK::TakeOff, "take_off"},
    {PK::GoToFormation, "go_to_formation"}, {PK::Trajectory, "trajectory"},
    {PK::ChangeFormation, "change_formation"}, {PK::Hold, "hold"}, {PK::Land, "land"}}};

constexpr std::array<std::pair<TrajectoryKind, const char *>, 3> kTrajectories{{
    {TrajectoryKind::Line, "line"}, {TrajectoryKind::Circle, "circle"},
    {TrajectoryKind::FigureEight, "figure_eight"}}};

using FK = FaultEntry::Kind;
constexpr std::array<std::pair<FK, const char *>, 6> kFaults{{{FK::MocapLoss, "mocap_loss"},
    {FK::RadioBlackout, "radio_blackout"}, {FK::MotorFailure, "motor_failure"},
    {FK::BatteryDrop, "battery_drop"}, {FK::TipOver, "tip_over"}, {FK::Displaced, "displaced"}}};

using WS = control::WarmStart;
constexpr std::array<std::pair<WS, const char *>, 4> kWarmStarts{{{WS::Zero, "zero"},
    {WS::Previous, "previous"}, {WS::ShiftedOneBlock, "shifted_one_block"},
    {WS::ShiftedBySample, "shifted_by_sample"}}};

} // namespace

QString phaseKindName(Phase::Kind kind) { return nameOf(kPhases, kind); }
std::optional<Phase::Kind> phaseKindFromName(const QString &name) { return valueOf(kPhases, name); }
QStringList phaseKindNames() { return namesOf(kPhases); }

QString trajectoryKindName(TrajectoryKind kind) { return nameOf(kTrajectories, kind); }
std::optional<TrajectoryKind> trajectoryKindFromName(const QString &name) { return valueOf(kTrajectories, name); }
QStringList trajectoryKindNames() { return namesOf(kTrajectories); }

using SR = engine::SafetyResponse;
constexpr std::array<std::pair<SR, const char *>, 4> kResponses{{{SR::Land, "land"}, {SR::LandAll, "land_all"},
    {SR::Stop, "stop"}, {SR::StopAll, "stop_all"}}};
QString safetyResponseName(SR response) { return nameOf(kResponses, response); }
std::optional<SR> safetyResponseFromName(const QString &name) { return valueOf(kResponses, name); }
QStringList safetyResponseNames() { return namesOf(kResponses); }

QString faultKindName(FaultEntry::Kind kind)
{
    return nameOf(kFaults, kind);
}
std::optional<FaultEntry::Kind> faultKindFromName(const QString &name)
{
    return valueOf(kFaults, name);
}
QStringList faultKindNames() { return namesOf(kFaults); }

QString warmStartName(control::WarmStart warmStart) { return nameOf(kWarmStarts, warmStart); }
std::optional<control::WarmStart> warmStartFromName(const QString &name) { return valueOf(kWarmStarts, name); }
QStringList warmStartNames() { return namesOf(kWarmStarts); }

} // namespace swarm::mission
