#include "mission/Mission.h"

#include "mission/MissionReader.h"
#include "mission/MissionValidator.h"
#include "mission/MissionWriter.h"

#include <QFile>
#include <QJsonDocument>

namespace swarm::mission {

Result<Mission> Mission::fromJsonFile(const QString &path)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return makeError(path, QStringLiteral("cannot open: ") + file.errorString());
    return fromJson(file.readAll(), path);
}

Result<Mission> Mission::fromJson(const QByteArray &json, const QString &sourceName)
{
    Result<Mission> mission = MissionReader::read(json, sourceName);
    if (!mission)
        return mission;
    if (Status valid = mission->validate(sourceName); !valid)
        return valid.error();
    return mission;
}

Mission Mission::builtInDefault()
{
    Mission m;
    m.name = QStringLiteral("default");
    m.description = QStringLiteral(
        "Four Crazyflies take off to 1 m, form the thesis diamond and fly a figure-eight under the "
        "centralized C/GMRES MPC, then land.");
    for (int i = 0; i < 4; ++i) {
        DroneEntry drone;
        drone.name = QStringLiteral("cf%1").arg(i + 1);
        drone.uri.dongleIndex = 0;
        drone.uri.channel = 80;
        drone.uri.rate = radio::DataRate::Rate2M;
        drone.uri.address.back() = static_cast<std::uint8_t>(i + 1); // E7E7E7E701..04
        drone.rigidBodyId = i + 1;
        drone.initialPosition = Eigen::Vector3d(-0.75 + 0.5 * i, 0.0, 0.0);
        m.drones.push_back(drone);
    }
    m.formation.shape = formation::Shape::builtIn(formation::ShapeKind::Diamond, 0.5);
    m.formation.shape.altitude = 1.0;
    m.formation.taxonomy = formation::Taxonomy::VirtualStructure;

    Phase takeOff;
    takeOff.kind = Phase::Kind::TakeOff;
    takeOff.height = 1.0;
    takeOff.duration = 3.0;
    Phase toFormation;
    toFormation.kind = Phase::Kind::GoToFormation;
    toFormation.duration = 8.0;
    Phase eight;
    eight.kind = Phase::Kind::Trajectory;
    eight.trajectory.kind = TrajectoryKind::FigureEight;
    eight.trajectory.width = 2.0;
    eight.trajectory.depth = 1.0;
    eight.trajectory.loops = 1.0;
    eight.duration = 30.0;
    Phase hold;
    hold.kind = Phase::Kind::Hold;
    hold.duration = 10.0;
    Phase land;
    land.kind = Phase::Kind::Land;
    land.duration = 5.0;
    m.phases = {takeOff, toFormation, eight, hold, land};
    return m;
}

QJsonObject Mission::toJsonObject() const
{
    return MissionWriter::write(*this);
}

QByteArray Mission::toJson() const
{
    return QJsonDocument(toJsonObject()).toJson(QJsonDocument::Indented);
}

Status Mission::validate(const QString &sourceName) const
{
    return MissionValidator::validate(*this, sourceName);
}

std::vector<QString> Mission::droneNames() const
{
    std::vector<QString> names;
    names.reserve(drones.size());
    for (const DroneEntry &drone : drones)
        names.push_back(drone.name);
    return names;
}

bool operator==(const Mission &a, const Mission &b)
{
    return a.toJsonObject() == b.toJsonObject();
}

} // namespace swarm::mission
