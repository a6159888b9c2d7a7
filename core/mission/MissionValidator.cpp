#include "mission/MissionValidator.h"

#include "formation/ReferenceGeneratorFactory.h"
#include "formation/Taxonomy.h"
#include "mission/JsonReader.h"
#include "mission/MissionNames.h"

#include <QRegularExpression>

#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <set>
#include <tuple>

namespace swarm::mission {

namespace {

/// Ranges of the mission's own numbers (docs/missions.md): an arena-sized flight of at most an
/// hour. They catch unit mistakes (ms for s, cm for m) rather than encode physics.
constexpr double kMaxDuration = 3600.0;  // s
constexpr double kMinHeight = 0.1;       // m, below this the ground effect dominates
constexpr double kMaxHeight = 5.0;       // m
constexpr double kMaxExtent = 50.0;      // m, horizontal arena half-size
constexpr double kMinDroneDistance = 0.1; // m, a Crazyflie is 92 mm motor to motor
constexpr int kMaxDrones = 64;

class Checker
{
public:
    explicit Checker(const QString &source) : m_context(source) {}

    bool failed() const { return m_context.failed(); }
    const Error &error() const { return m_context.error(); }
    void fail(const QString &path, const QString &what) { m_context.fail(path, what); }
    void fail(const Error &error) { m_context.fail(error); }
    QString where(const QString &path) const { return m_context.where(path); }

    /// value in [min, max] (open ends when the flags say so), finite.
    void range(const QString &path, double value, double min, double max, const QString &unit,
               bool minOpen = false, bool maxOpen = false)
    {
        const bool below = minOpen ? !(value > min) : !(value >= min);
        const bool above = maxOpen ? !(value < max) : !(value <= max);
        if (!std::isfinite(value) || below || above) {
            fail(path, QStringLiteral("expected a finite number in %1%2, %3%4%5, got %6")
                           .arg(minOpen ? QLatin1Char('(') : QLatin1Char('['))
                           .arg(min)
                           .arg(max)
                           .arg(maxOpen ? QLatin1Char(')') : QLatin1Char(']'))
                           .arg(unit.isEmpty() ? QString() : QLatin1Char(' ') + unit)
                           .arg(value));
        }
    }
    void intRange(const QString &path, qint64 value, qint64 min, qint64 max)
    {
        if (value < min || value > max)
            fail(path, QStringLiteral("expected an integer in [%1, %2], got %3").arg(min).arg(max).arg(value));
    }
    void finite(const QString &path, const Eigen::Ref<const Eigen::VectorXd> &v, const QString &what)
    {
        if (!v.allFinite())
            fail(path, QStringLiteral("expected finite %1").arg(what));
    }

private:
    JsonContext m_context;
};

void checkDrones(Checker &c, const Mission &m)
{
    const int n = static_cast<int>(m.drones.size());
    if (n < 1 || n > kMaxDrones) {
        c.fail(QStringLiteral("swarm.drones"), QStringLiteral("expected 1 to %1 drones, got %2").arg(kMaxDrones).arg(n));
        return;
    }
    static const QRegularExpression namePattern(QStringLiteral("^[A-Za-z0-9_.-]{1,32}$"));
    std::map<QString, int> names;
    std::map<int, int> bodies;
    std::map<std::tuple<int, int, int>, int> radioIds;
    for (int i = 0; i < n && !c.failed(); ++i) {
        const DroneEntry &d = m.drones[static_cast<std::size_t>(i)];
        const QString path = elementPath(QStringLiteral("swarm.drones"), i);
        if (!namePattern.match(d.name).hasMatch())
            c.fail(path + QStringLiteral(".name"), QStringLiteral("expected 1-32 letters, digits, '_', '.' or '-', got '%1'").arg(d.name));
        else if (const auto [it, inserted] = names.emplace(d.name, i); !inserted)
            c.fail(path + QStringLiteral(".name"), QStringLiteral("duplicate name '%1', also swarm.drones[%2]; expected unique names").arg(d.name).arg(it->second));
        if (d.uri.dongleIndex < 0 || d.uri.dongleIndex > 15 || d.uri.channel < 0 || d.uri.channel > 125)
            c.fail(path + QStringLiteral(".uri"), QStringLiteral("expected dongle 0..15 and channel 0..125, got %1").arg(d.uri.toString()));
        // The packed broadcast setpoint addresses drones by the last address byte (firmware
        // locSrvInit: address & 0xFF), so two drones on one dongle and channel must differ in it.
        const auto radioKey = std::make_tuple(d.uri.dongleIndex, d.uri.channel, int{d.uri.lastAddressByte()});
        if (const auto [it, inserted] = radioIds.emplace(radioKey, i); !inserted)
            c.fail(path + QStringLiteral(".uri"),
                QStringLiteral("address byte %1 is already used by swarm.drones[%2] on dongle %3, channel %4; "
                               "expected a unique last address byte per dongle and channel (the packed-broadcast id)")
                    .arg(d.uri.lastAddressByte(), 2, 16, QLatin1Char('0')).arg(it->second)
                    .arg(d.uri.dongleIndex).arg(d.uri.channel));
        c.intRange(path + QStringLiteral(".rigidBodyId"), d.rigidBodyId, 1, std::numeric_limits<int>::max());
        if (const auto [it, inserted] = bodies.emplace(d.rigidBodyId, i); !inserted)
            c.fail(path + QStringLiteral(".rigidBodyId"), QStringLiteral("rigid body %1 is already swarm.drones[%2]; expected unique ids").arg(d.rigidBodyId).arg(it->second));
        const QString position = path + QStringLiteral(".initialPosition");
        c.finite(position, d.initialPosition, QStringLiteral("[x, y, z] in metres"));
        c.range(elementPath(position, 0), d.initialPosition.x(), -kMaxExtent, kMaxExtent, QStringLiteral("m"));
        c.range(elementPath(position, 1), d.initialPosition.y(), -kMaxExtent, kMaxExtent, QStringLiteral("m"));
        c.range(elementPath(position, 2), d.initialPosition.z(), 0.0, kMaxHeight, QStringLiteral("m"));
        c.range(path + QStringLiteral(".initialYaw"), d.initialYaw, -2.0 * std::numbers::pi, 2.0 * std::numbers::pi, QStringLiteral("rad"));
        for (int j = 0; j < i && !c.failed(); ++j) {
            const double distance = (m.drones[static_cast<std::size_t>(j)].initialPosition - d.initialPosition).norm();
            if (distance < kMinDroneDistance)
                c.fail(position, QStringLiteral("%1 m from swarm.drones[%2]; expected at least %3 m between drones")
                                     .arg(distance).arg(j).arg(kMinDroneDistance));
        }
        if (!c.failed()) {
            if (Status s = d.vehicleParameters.validate(c.where(path + QStringLiteral(".vehicle"))); !s)
                c.fail(s.error());
        }
    }
}

void checkFormation(Checker &c, const formation::FormationSpec &spec, int droneCount, const QString &path)
{
    c.range(path + QStringLiteral(".altitude"), spec.shape.altitude, kMinHeight, kMaxHeight, QStringLiteral("m"));
    c.range(path + QStringLiteral(".rotation"), spec.shape.rotation, -2.0 * std::numbers::pi, 2.0 * std::numbers::pi, QStringLiteral("rad"));
    c.finite(path + QStringLiteral(".centre"), spec.shape.centre, QStringLiteral("[x, y] in metres"));
    if (spec.taxonomy == formation::Taxonomy::UnitCentred)
        c.range(path + QStringLiteral(".maxLead"), spec.maxLead, 0.0, kMaxExtent, QStringLiteral("m"), true);
    if (c.failed())
        return;
    // The factory runs every formation check (shape admits the count, slot separation, leader,
    // follow graph reaching the anchors) and names the field under the context we give it.
    auto generator = formation::ReferenceGeneratorFactory::create(spec, droneCount, {}, c.where(path));
    if (!generator)
        c.fail(generator.error());
}

/// CgmresSettings, FormationProblemSettings and DecentralizedMpcSettings name their fields "<Type>.<field>"; re-home
/// them under the mission path.
Error rehome(const Error &error, const QString &typePrefix, const QString &where)
{
    QString field = error.where;
    if (field.startsWith(typePrefix))
        field = field.mid(typePrefix.size());
    return makeError(where + QLatin1Char('.') + field, error.what);
}

void checkController(Checker &c, const ControllerSettings &s)
{
    if (Status v = control::validate(s.cgmres); !v)
        c.fail(rehome(v.error(), QStringLiteral("CgmresSettings."), c.where(QStringLiteral("controller.cgmres"))));
    if (Status v = s.problem.validate(); !v)
        c.fail(rehome(v.error(), QStringLiteral("FormationProblemSettings."), c.where(QStringLiteral("controller.problem"))));
    if (Status v = s.decentralized.validate(); !v)
        c.fail(rehome(v.error(), QStringLiteral("DecentralizedMpcSettings."),
                      c.where(QStringLiteral("controller.decentralized"))));
    if (Status v = s.potentialField.validate(); !v)
        c.fail(rehome(v.error(), QStringLiteral("PotentialFieldSettings."),
                      c.where(QStringLiteral("controller.potentialField"))));
    if (Status v = s.consensus.validate(); !v)
        c.fail(
            rehome(v.error(), QStringLiteral("ConsensusSettings."), c.where(QStringLiteral("controller.consensus"))));
    c.finite(QStringLiteral("controller.biasGain"), s.biasGain, QStringLiteral("gains"));
    if (!c.failed() && (s.biasGain.array() < 0.0).any())
        c.fail(QStringLiteral("controller.biasGain"), QStringLiteral("expected gains >= 0 [1/s^3]"));
    c.range(QStringLiteral("controller.biasRadius"), s.biasRadius, 0.0, 1.0, QStringLiteral("m"), true);
    if (Status v = control::validate(s.safetyFilter); !v)
        c.fail(rehome(v.error(), QStringLiteral("CollisionSafetySettings."),
                      c.where(QStringLiteral("controller.safetyFilter"))));
    else if (const double barrier = s.safetyFilter.radiusFactor * s.problem.collisionRadius;
             s.safetyFilter.cullDistance <= barrier)
        c.fail(QStringLiteral("controller.safetyFilter.cullDistance"),
               QStringLiteral("%1 m; expected more than the barrier distance radiusFactor * collisionRadius = %2 m")
                   .arg(s.safetyFilter.cullDistance)
                   .arg(barrier));
}

/// The smallest distance between two slots of `spec` for `drones` drones; +inf for one drone.
double smallestSlotSpacing(const formation::FormationSpec &spec, int drones)
{
    double smallest = std::numeric_limits<double>::infinity();
    Result<std::vector<Eigen::Vector3d>> offsets = spec.shape.slotOffsets(drones);
    if (!offsets)
        return smallest; // checkFormation has reported it
    const std::vector<Eigen::Vector3d> &o = offsets.value();
    for (std::size_t i = 0; i < o.size(); ++i)
        for (std::size_t j = i + 1; j < o.size(); ++j)
            smallest = std::min(smallest, (o[i] - o[j]).norm());
    return smallest;
}

/// The controller against every formation the mission flies (docs/missions.md, "Controller"):
/// the Laplacian consensus needs an interaction graph, which a leader-referenced formation does
/// not have (every follower references the leader alone, thesis §4.1); the decentralized MPC must
/// sense the drones of the neighbouring slots, or its collision terms miss the nearest drones.
void checkControllerFitsFormations(Checker &c, const Mission &m)
{
    const ControllerKind kind = m.controller.kind;
    if (kind != ControllerKind::Consensus && kind != ControllerKind::DecentralizedMpc)
        return;
    std::vector<std::pair<QString, const formation::FormationSpec *>> formations{
        {QStringLiteral("formation"), &m.formation}};
    for (std::size_t i = 0; i < m.phases.size(); ++i) {
        if (m.phases[i].kind == Phase::Kind::ChangeFormation)
            formations.emplace_back(elementPath(QStringLiteral("phases"), static_cast<int>(i))
                                        + QStringLiteral(".formation"),
                                    &m.phases[i].formation);
    }
    const int drones = static_cast<int>(m.drones.size());
    for (const auto &[path, spec] : formations) {
        if (c.failed())
            return;
        if (kind == ControllerKind::Consensus && spec->taxonomy == formation::Taxonomy::LeaderReferenced) {
            c.fail(QStringLiteral("controller.kind"),
                   QStringLiteral("consensus needs the formation's interaction graph, and %1 is leader-referenced, "
                                  "which has none; expected a virtual-structure, unit-centred, neighbour-referenced "
                                  "or formation-leader formation (the last two with %1.graph)")
                       .arg(path));
        }
        // The slot offsets carry rounding (a diamond's come from sines and cosines): a radius
        // written as the spacing is the spacing.
        const double spacing = smallestSlotSpacing(*spec, drones) * (1.0 - 1e-9);
        if (kind == ControllerKind::DecentralizedMpc && m.controller.decentralized.sensingRadius < spacing) {
            c.fail(QStringLiteral("controller.decentralized.sensingRadius"),
                   QStringLiteral("%1 m is below the %2 m between the closest slots of %3; expected at least %2 m, so "
                                  "that each drone senses the drones of its neighbouring slots")
                       .arg(m.controller.decentralized.sensingRadius)
                       .arg(spacing)
                       .arg(path));
        }
    }
}

void checkSafety(Checker &c, const engine::SafetySettings &s)
{
    c.range(QStringLiteral("safety.mocapTimeout"), s.mocapTimeout, 0.0, 5.0, QStringLiteral("s"), true);
    c.range(QStringLiteral("safety.blindDescentThrustRatio"), s.blindDescentThrustRatio, 0.5, 1.0, QString(), false, true);
    c.finite(QStringLiteral("safety.geofence.min"), s.geofence.min(), QStringLiteral("[x, y, z] in metres"));
    c.finite(QStringLiteral("safety.geofence.max"), s.geofence.max(), QStringLiteral("[x, y, z] in metres"));
    if (!c.failed() && !(s.geofence.min().array() < s.geofence.max().array()).all())
        c.fail(QStringLiteral("safety.geofence"), QStringLiteral("expected min < max on every axis"));
    c.range(QStringLiteral("safety.geofenceHardMargin"), s.geofenceHardMargin, 0.0, 5.0, QStringLiteral("m"));
    c.range(QStringLiteral("safety.geofenceLookahead"), s.geofenceLookahead, 0.0, 2.0, QStringLiteral("s"));
    c.range(QStringLiteral("safety.lowBatteryVoltage"), s.lowBatteryVoltage, 2.5, 4.2, QStringLiteral("V"));
    c.range(QStringLiteral("safety.lowBatteryHoldTime"), s.lowBatteryHoldTime, 0.0, 60.0, QStringLiteral("s"));
    c.range(QStringLiteral("safety.radioTimeout"), s.radioTimeout, 0.0, 5.0, QStringLiteral("s"), true);
    c.range(QStringLiteral("safety.minDistance"), s.minDistance, 0.0, 5.0, QStringLiteral("m"));
}

/// A drone that starts outside the geofence is landed (or stopped, beyond the hard margin) by the
/// safety supervisor on its first tracked tick, so it never flies and the mission "completes"
/// without it; refuse such a mission at load instead. Only while the geofence rule is on: with it
/// off the box means nothing.
void checkStartsInsideGeofence(Checker &c, const Mission &m)
{
    const engine::SafetySettings &s = m.safety;
    if (!s.geofenceEnabled)
        return;
    const auto metres = [](const Eigen::Vector3d &v) {
        return QStringLiteral("[%1, %2, %3]").arg(v.x()).arg(v.y()).arg(v.z());
    };
    for (std::size_t i = 0; i < m.drones.size() && !c.failed(); ++i) {
        const DroneEntry &d = m.drones[i];
        if (s.geofence.contains(d.initialPosition))
            continue;
        c.fail(elementPath(QStringLiteral("swarm.drones"), static_cast<qsizetype>(i)) + QStringLiteral(".initialPosition"),
            QStringLiteral("drone '%1' starts at %2 m, outside safety.geofence (min %3, max %4 m); expected a start "
                           "inside the fence, or the safety supervisor stops it on the ground")
                .arg(d.name, metres(d.initialPosition), metres(s.geofence.min()), metres(s.geofence.max())));
    }
}

void checkTrajectory(Checker &c, const formation::Trajectory &t, const QString &path)
{
    switch (t.kind) {
    case TrajectoryKind::Line:
        c.finite(path + QStringLiteral(".end"), t.end, QStringLiteral("[x, y, z] in metres"));
        c.range(elementPath(path + QStringLiteral(".end"), 0), t.end.x(), -kMaxExtent, kMaxExtent, QStringLiteral("m"));
        c.range(elementPath(path + QStringLiteral(".end"), 1), t.end.y(), -kMaxExtent, kMaxExtent, QStringLiteral("m"));
        c.range(elementPath(path + QStringLiteral(".end"), 2), t.end.z(), kMinHeight, kMaxHeight, QStringLiteral("m"));
        break;
    case TrajectoryKind::Circle:
        c.finite(path + QStringLiteral(".centre"), t.centre, QStringLiteral("[x, y] in metres"));
        c.range(path + QStringLiteral(".radius"), t.radius, 0.0, kMaxExtent, QStringLiteral("m"), true);
        c.range(path + QStringLiteral(".turns"), t.turns, -100.0, 100.0, QString());
        if (!c.failed() && t.turns == 0.0)
            c.fail(path + QStringLiteral(".turns"), QStringLiteral("expected a non-zero number of turns"));
        break;
    case TrajectoryKind::FigureEight:
        c.finite(path + QStringLiteral(".centre"), t.centre, QStringLiteral("[x, y] in metres"));
        c.range(path + QStringLiteral(".width"), t.width, 0.0, 2.0 * kMaxExtent, QStringLiteral("m"), true);
        c.range(path + QStringLiteral(".depth"), t.depth, 0.0, 2.0 * kMaxExtent, QStringLiteral("m"), true);
        c.range(path + QStringLiteral(".loops"), t.loops, 0.0, 100.0, QString(), true);
        break;
    }
}

void checkPhases(Checker &c, const Mission &m)
{
    const int count = static_cast<int>(m.phases.size());
    if (count < 2) {
        c.fail(QStringLiteral("phases"), QStringLiteral("expected at least take_off and land, got %1 phase(s)").arg(count));
        return;
    }
    bool inFormation = false;
    for (int i = 0; i < count && !c.failed(); ++i) {
        const Phase &p = m.phases[static_cast<std::size_t>(i)];
        const QString path = elementPath(QStringLiteral("phases"), i);
        const QString kind = path + QStringLiteral(".kind");
        const QString name = phaseKindName(p.kind);
        // Flying order: the swarm leaves the ground once, at the start, and lands once, at the end;
        // trajectories and formation changes need the swarm in formation first.
        if (i == 0 && p.kind != Phase::Kind::TakeOff)
            c.fail(kind, QStringLiteral("the first phase must be take_off, got %1").arg(name));
        else if (i == count - 1 && p.kind != Phase::Kind::Land)
            c.fail(kind, QStringLiteral("the last phase must be land, got %1").arg(name));
        else if (i != 0 && p.kind == Phase::Kind::TakeOff)
            c.fail(kind, QStringLiteral("take_off is only allowed as the first phase"));
        else if (i != count - 1 && p.kind == Phase::Kind::Land)
            c.fail(kind, QStringLiteral("land is only allowed as the last phase"));
        else if ((p.kind == Phase::Kind::Trajectory || p.kind == Phase::Kind::ChangeFormation) && !inFormation)
            c.fail(kind, QStringLiteral("%1 needs the swarm in formation; expected a go_to_formation before it").arg(name));
        if (p.kind == Phase::Kind::GoToFormation)
            inFormation = true;

        c.range(path + QStringLiteral(".duration"), p.duration, 0.0, kMaxDuration, QStringLiteral("s"), true);
        if (p.kind == Phase::Kind::TakeOff)
            c.range(path + QStringLiteral(".height"), p.height, kMinHeight, kMaxHeight, QStringLiteral("m"));
        if (p.kind == Phase::Kind::Trajectory)
            checkTrajectory(c, p.trajectory, path + QStringLiteral(".trajectory"));
        if (p.kind == Phase::Kind::ChangeFormation && !c.failed())
            checkFormation(c, p.formation, static_cast<int>(m.drones.size()), path + QStringLiteral(".formation"));
    }
}

void checkSimulation(Checker &c, const SimulationEntry &s)
{
    const QString p = QStringLiteral("simulation.");
    c.range(p + QStringLiteral("physicsRate"), s.physicsRate, 100.0, 100000.0, QStringLiteral("Hz"));
    // JSON numbers are doubles: a larger seed would not survive the file.
    if (s.seed > (std::uint64_t{1} << 53))
        c.fail(p + QStringLiteral("seed"), QStringLiteral("expected an integer in [0, 2^53], got %1").arg(s.seed));
    const QString mo = p + QStringLiteral("mocap.");
    c.range(mo + QStringLiteral("rate"), s.mocap.rate, 0.0, 10000.0, QStringLiteral("Hz"), true);
    c.range(mo + QStringLiteral("latency"), s.mocap.latency, 0.0, 1.0, QStringLiteral("s"));
    c.range(mo + QStringLiteral("positionNoise"), s.mocap.positionNoise, 0.0, 0.1, QStringLiteral("m"));
    c.range(mo + QStringLiteral("attitudeNoise"), s.mocap.attitudeNoise, 0.0, 0.5, QStringLiteral("rad"));
    c.range(mo + QStringLiteral("dropoutProbability"), s.mocap.dropoutProbability, 0.0, 1.0, QString());
    const QString ra = p + QStringLiteral("radio.");
    c.range(ra + QStringLiteral("uplinkLatency"), s.radio.uplinkLatency, 0.0, 1.0, QStringLiteral("s"));
    c.range(ra + QStringLiteral("downlinkLatency"), s.radio.downlinkLatency, 0.0, 1.0, QStringLiteral("s"));
    c.range(ra + QStringLiteral("lossProbability"), s.radio.lossProbability, 0.0, 1.0, QString());
    c.intRange(ra + QStringLiteral("retransmissions"), s.radio.retransmissions, 0, 15); // ARC is 4 bits
    c.range(ra + QStringLiteral("retransmitDelay"), s.radio.retransmitDelay, 0.0, 0.004, QStringLiteral("s")); // ARD <= 4000 us
    c.range(ra + QStringLiteral("packetBudget"), s.radio.packetBudget, 0.0, 100000.0, QStringLiteral("packets/s"), true);
    c.intRange(ra + QStringLiteral("queueCapacity"), s.radio.queueCapacity, 1, 65536);
    c.range(p + QStringLiteral("sensors.gyroNoise"), s.sensors.gyroNoise, 0.0, 100.0, QStringLiteral("deg/s"));
}

void checkFaults(Checker &c, const Mission &m)
{
    std::set<int> dongles;
    for (const DroneEntry &d : m.drones)
        dongles.insert(d.uri.dongleIndex);
    const int n = static_cast<int>(m.drones.size());
    for (std::size_t i = 0; i < m.faults.size() && !c.failed(); ++i) {
        const FaultEntry &f = m.faults[i];
        const QString path = elementPath(QStringLiteral("faults"), static_cast<qsizetype>(i));
        c.range(path + QStringLiteral(".start"), f.start, 0.0, kMaxDuration, QStringLiteral("s"));
        switch (f.kind) {
        case FaultEntry::Kind::MocapLoss:
        case FaultEntry::Kind::RadioBlackout:
        case FaultEntry::Kind::TipOver:
            if (!c.failed() && !(std::isfinite(f.end) && f.end > f.start && f.end <= kMaxDuration))
                c.fail(path + QStringLiteral(".end"), QStringLiteral("expected a time after start (%1 s) and at most %2 s, got %3")
                                                     .arg(f.start).arg(kMaxDuration).arg(f.end));
            break;
        case FaultEntry::Kind::MotorFailure:
            c.intRange(path + QStringLiteral(".motor"), f.motor + 1, 1, 4);
            c.range(path + QStringLiteral(".value"), f.value, 0.0, 1.0, QStringLiteral("(remaining thrust share)"));
            break;
        case FaultEntry::Kind::BatteryDrop:
            c.range(path + QStringLiteral(".value"), f.value, 0.0, 1.0, QStringLiteral("(charge fraction lost)"));
            break;
        case FaultEntry::Kind::Displaced:
            c.range(path + QStringLiteral(".value"), f.value, -FaultEntry::kMaxDisplacement,
                    FaultEntry::kMaxDisplacement, QStringLiteral("m (along +x)"));
            break;
        }
        if (c.failed())
            return;
        if (f.kind == FaultEntry::Kind::RadioBlackout) {
            if (f.target != -1 && !dongles.contains(f.target))
                c.fail(path + QStringLiteral(".dongle"), QStringLiteral("no drone uses dongle %1; expected one of the swarm's dongles or no field (all)").arg(f.target));
        } else if (f.target < 0 || f.target >= n) {
            c.fail(path + QStringLiteral(".drone"), QStringLiteral("drone index %1 is not in the swarm of %2").arg(f.target).arg(n));
        }
    }
}

/// The study block (docs/missions.md, "Study"): a start layout any count can be made from, and
/// formations that scale with the count. A graph or a slot list names its drones one by one, so
/// a mission with either cannot be resized.
void checkStudy(Checker &c, const Mission &m)
{
    if (!m.study)
        return;
    const formation::Shape &start = m.study->start;
    if (start.kind == formation::ShapeKind::Custom)
        c.fail(QStringLiteral("study.start.shape"), QStringLiteral("expected a built-in shape, not custom slots"));
    c.range(QStringLiteral("study.start.spacing"), start.spacing, kMinDroneDistance, 10.0, QStringLiteral("m"));
    c.range(QStringLiteral("study.start.rotation"), start.rotation, -2.0 * std::numbers::pi, 2.0 * std::numbers::pi,
            QStringLiteral("rad"));
    c.finite(QStringLiteral("study.start.centre"), start.centre, QStringLiteral("[x, y] in metres"));
    c.range(QStringLiteral("study.start.centre[0]"), start.centre.x(), -kMaxExtent, kMaxExtent, QStringLiteral("m"));
    c.range(QStringLiteral("study.start.centre[1]"), start.centre.y(), -kMaxExtent, kMaxExtent, QStringLiteral("m"));
    const auto checkScalable = [&c](const formation::FormationSpec &f, const QString &path) {
        if (f.shape.kind == formation::ShapeKind::Custom)
            c.fail(path + QStringLiteral(".shape"),
                   QStringLiteral("custom slots do not scale with the drone count; expected a built-in shape in a "
                                  "mission with a study block"));
        else if (f.taxonomy == formation::Taxonomy::NeighbourReferenced
                 || f.taxonomy == formation::Taxonomy::FormationLeader)
            c.fail(path + QStringLiteral(".taxonomy"),
                   QStringLiteral(
                       "a %1 formation's graph names its drones, so it does not scale with the drone count; "
                       "expected leader-referenced, unit-centred or virtual-structure in a mission with a study block")
                       .arg(formation::taxonomyName(f.taxonomy)));
    };
    checkScalable(m.formation, QStringLiteral("formation"));
    for (std::size_t i = 0; i < m.phases.size() && !c.failed(); ++i) {
        if (m.phases[i].kind == Phase::Kind::ChangeFormation)
            checkScalable(m.phases[i].formation,
                          elementPath(QStringLiteral("phases"), static_cast<qsizetype>(i))
                              + QStringLiteral(".formation"));
    }
}

} // namespace

Status MissionValidator::validate(const Mission &mission, const QString &source)
{
    Checker c(source);
    if (mission.name.trimmed().isEmpty())
        c.fail(QStringLiteral("name"), QStringLiteral("expected a non-empty mission name"));
    checkDrones(c, mission);
    if (!c.failed())
        checkFormation(c, mission.formation, static_cast<int>(mission.drones.size()), QStringLiteral("formation"));
    checkController(c, mission.controller);
    checkSafety(c, mission.safety);
    c.range(QStringLiteral("preflight.minRestVoltage"), mission.preflight.minRestVoltage, 2.5, 4.35, QStringLiteral("V"));
    c.range(QStringLiteral("preflight.minAckRate"), mission.preflight.minAckRate, 0.0, 1.0, QString());
    c.range(QStringLiteral("preflight.maxPositionSpread"), mission.preflight.maxPositionSpread, 0.0, 0.5, QStringLiteral("m"), true);
    c.range(QStringLiteral("preflight.steadyWindow"), mission.preflight.steadyWindow, 0.0, 1.2, QStringLiteral("s"), true);
    c.range(QStringLiteral("preflight.maxYawError"), mission.preflight.maxYawError * 180.0 / M_PI, 0.0, 180.0, QStringLiteral("deg"), true);
    c.range(QStringLiteral("preflight.maxRadioLoad"), mission.preflight.maxRadioLoad, 0.0, 1.0, QStringLiteral("(share of the control period)"), true);
    if (mission.preflight.minDrones > static_cast<int>(mission.drones.size()))
        c.fail(QStringLiteral("preflight.minDrones"), QStringLiteral("expected at most the mission's %1 drones, got %2")
                                                          .arg(mission.drones.size()).arg(mission.preflight.minDrones));
    if (!c.failed())
        checkStartsInsideGeofence(c, mission);
    if (!c.failed())
        checkPhases(c, mission);
    if (!c.failed())
        checkControllerFitsFormations(c, mission);
    checkSimulation(c, mission.simulation);
    if (!c.failed())
        checkFaults(c, mission);
    if (!c.failed())
        checkStudy(c, mission);
    if (c.failed())
        return c.error();
    return Done{};
}

} // namespace swarm::mission
