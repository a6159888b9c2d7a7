#include "mission/MissionWriter.h"

#include "formation/ShapeKind.h"
#include "formation/Taxonomy.h"
#include "mission/MissionNames.h"

#include <QJsonArray>

#include <cmath>

namespace swarm::mission {

namespace {

using formation::Taxonomy;

QJsonArray array3(const Eigen::Vector3d &v) { return {v.x(), v.y(), v.z()}; }
QJsonArray array2(const Eigen::Vector2d &v) { return {v.x(), v.y()}; }

/// An index from a Mission built in code may be out of range; write it as a number then, so the
/// reader reports it rather than the writer crashing.
QJsonValue droneName(const std::vector<QString> &names, int index)
{
    if (index >= 0 && index < static_cast<int>(names.size()))
        return names[static_cast<std::size_t>(index)];
    return index;
}

QJsonObject writeDrone(const DroneEntry &d)
{
    QJsonObject o{{QStringLiteral("name"), d.name}, {QStringLiteral("uri"), d.uri.toString()},
        {QStringLiteral("rigidBodyId"), d.rigidBodyId},
        {QStringLiteral("initialPosition"), array3(d.initialPosition)},
        {QStringLiteral("initialYaw"), d.initialYaw},
        {QStringLiteral("firmware"), vehicle::toString(d.firmware)}};
    if (!d.vehicle.isEmpty())
        o.insert(QStringLiteral("vehicle"), d.vehicle);
    return o;
}

QJsonObject writeFormation(const formation::FormationSpec &f, const std::vector<QString> &names)
{
    QJsonObject o{{QStringLiteral("shape"), formation::shapeKindName(f.shape.kind)},
                  {QStringLiteral("rotation"), f.shape.rotation},
                  {QStringLiteral("altitude"), f.shape.altitude},
                  {QStringLiteral("centre"), array2(f.shape.centre)},
                  {QStringLiteral("taxonomy"), formation::taxonomyName(f.taxonomy)},
                  {QStringLiteral("slotAssignment"), formation::slotAssignmentName(f.slotAssignment)}};
    if (f.shape.kind == formation::ShapeKind::Custom) {
        QJsonArray slotArray;
        for (const Eigen::Vector3d &slot : f.shape.customSlots)
            slotArray.append(array3(slot));
        o.insert(QStringLiteral("slots"), slotArray);
    } else {
        o.insert(QStringLiteral("spacing"), f.shape.spacing);
    }
    if (f.taxonomy == Taxonomy::LeaderReferenced || f.taxonomy == Taxonomy::FormationLeader)
        o.insert(QStringLiteral("leader"), droneName(names, f.leader));
    if (f.taxonomy == Taxonomy::NeighbourReferenced || f.taxonomy == Taxonomy::FormationLeader) {
        QJsonArray edges;
        for (const formation::GraphEdge &e : f.graph.edges())
            edges.append(QJsonObject{{QStringLiteral("from"), droneName(names, e.from)},
                {QStringLiteral("to"), droneName(names, e.to)}, {QStringLiteral("weight"), e.weight}});
        o.insert(QStringLiteral("graph"), QJsonObject{{QStringLiteral("directed"), f.graph.isDirected()},
                                              {QStringLiteral("edges"), edges}});
    }
    if (f.taxonomy == Taxonomy::NeighbourReferenced) {
        QJsonArray anchors;
        for (int a : f.anchors)
            anchors.append(droneName(names, a));
        o.insert(QStringLiteral("anchors"), anchors);
    }
    if (f.taxonomy == Taxonomy::UnitCentred)
        o.insert(QStringLiteral("maxLead"), f.maxLead);
    return o;
}

QJsonObject writeController(const ControllerSettings &c)
{
    const control::CgmresSettings &s = c.cgmres;
    const QJsonObject cgmres{{QStringLiteral("horizonSteps"), s.horizonSteps},
        {QStringLiteral("finalHorizon"), s.finalHorizon}, {QStringLiteral("horizonGrowthRate"), s.horizonGrowthRate},
        {QStringLiteral("samplingTime"), s.samplingTime}, {QStringLiteral("zeta"), s.zeta},
        {QStringLiteral("finiteDifferenceStep"), s.finiteDifferenceStep}, {QStringLiteral("kmax"), s.kmax},
        {QStringLiteral("warmStart"), warmStartName(s.warmStart)}, {QStringLiteral("maxResidual"), s.maxResidual},
        {QStringLiteral("trustedResidual"), s.trustedResidual}, {QStringLiteral("initMaxIterations"), s.initMaxIterations},
        {QStringLiteral("initTolerance"), s.initTolerance}, {QStringLiteral("zeroHorizonKmax"), s.zeroHorizonKmax},
        {QStringLiteral("newtonKmax"), s.newtonKmax}};
    const control::FormationProblemSettings &p = c.problem;
    const QJsonObject problem{{QStringLiteral("mass"), p.mass}, {QStringLiteral("gravity"), p.gravity},
        {QStringLiteral("positionWeight"), p.positionWeight}, {QStringLiteral("velocityWeight"), p.velocityWeight},
        {QStringLiteral("yawWeight"), p.yawWeight}, {QStringLiteral("accelerationWeight"), p.accelerationWeight},
        {QStringLiteral("yawRateWeight"), p.yawRateWeight},
        {QStringLiteral("terminalPositionWeight"), p.terminalPositionWeight},
        {QStringLiteral("terminalVelocityWeight"), p.terminalVelocityWeight},
        {QStringLiteral("terminalYawWeight"), p.terminalYawWeight},
        {QStringLiteral("collisionRadius"), p.collisionRadius}, {QStringLiteral("collisionWeight"), p.collisionWeight},
        {QStringLiteral("maxTilt"), p.maxTilt}, {QStringLiteral("tiltWeight"), p.tiltWeight},
        {QStringLiteral("speedReference"), p.speedReference}, {QStringLiteral("neighbourCulling"), p.neighbourCulling},
        {QStringLiteral("maxSpeed"), p.maxSpeed}, {QStringLiteral("cullingHorizon"), p.cullingHorizon},
        {QStringLiteral("neighbourSlack"), p.neighbourSlack}};
    const control::DecentralizedMpcSettings &d = c.decentralized;
    const QJsonObject decentralized{{QStringLiteral("sensingRadius"), d.sensingRadius},
                                    {QStringLiteral("maxNeighbours"), d.maxNeighbours},
                                    {QStringLiteral("shareDelay"), d.shareDelay},
                                    {QStringLiteral("shareLoss"), d.shareLoss},
                                    {QStringLiteral("shareLossSeed"), static_cast<qint64>(d.shareLossSeed)},
                                    {QStringLiteral("workers"), d.workers}};
    const control::PotentialFieldSettings &f = c.potentialField;
    const QJsonObject potentialField{{QStringLiteral("deadZone"), f.deadZone},
                                     {QStringLiteral("linearZone"), f.linearZone},
                                     {QStringLiteral("attractionGain"), f.attractionGain},
                                     {QStringLiteral("quadraticGain"), f.quadraticGain},
                                     {QStringLiteral("maxApproachSpeed"), f.maxApproachSpeed},
                                     {QStringLiteral("velocityGain"), f.velocityGain},
                                     {QStringLiteral("repulsionMargin"), f.repulsionMargin},
                                     {QStringLiteral("repulsionGain"), f.repulsionGain},
                                     {QStringLiteral("yawGain"), f.yawGain}};
    const control::ConsensusSettings &g = c.consensus;
    const QJsonObject consensus{{QStringLiteral("form"), control::consensusFormName(g.form)},
                                {QStringLiteral("positionGain"), g.positionGain},
                                {QStringLiteral("velocityGain"), g.velocityGain},
                                {QStringLiteral("referenceWeight"), g.referenceWeight},
                                {QStringLiteral("discreteRate"), g.discreteRate},
                                {QStringLiteral("yawGain"), g.yawGain}};
    const control::CollisionSafetySettings &h = c.safetyFilter;
    const QJsonObject safetyFilter{{QStringLiteral("enabled"), h.enabled},
                                   {QStringLiteral("radiusFactor"), h.radiusFactor},
                                   {QStringLiteral("barrierRate"), h.barrierRate},
                                   {QStringLiteral("sideStepGain"), h.sideStepGain},
                                   {QStringLiteral("cullDistance"), h.cullDistance}};
    return {{QStringLiteral("kind"), controllerKindName(c.kind)},
            {QStringLiteral("cgmres"), cgmres},
            {QStringLiteral("problem"), problem},
            {QStringLiteral("decentralized"), decentralized},
            {QStringLiteral("potentialField"), potentialField},
            {QStringLiteral("consensus"), consensus},
            {QStringLiteral("biasGain"), array3(c.biasGain)},
            {QStringLiteral("biasRadius"), c.biasRadius},
            {QStringLiteral("safetyFilter"), safetyFilter}};
}

QJsonObject writeTrajectory(const formation::Trajectory &t)
{
    QJsonObject o{{QStringLiteral("kind"), trajectoryKindName(t.kind)}};
    switch (t.kind) {
    case TrajectoryKind::Line:
        o.insert(QStringLiteral("end"), array3(t.end));
        break;
    case TrajectoryKind::Circle:
        o.insert(QStringLiteral("centre"), array2(t.centre));
        o.insert(QStringLiteral("radius"), t.radius);
        o.insert(QStringLiteral("turns"), t.turns);
        break;
    case TrajectoryKind::FigureEight:
        o.insert(QStringLiteral("centre"), array2(t.centre));
        o.insert(QStringLiteral("width"), t.width);
        o.insert(QStringLiteral("depth"), t.depth);
        o.insert(QStringLiteral("loops"), t.loops);
        break;
    }
    return o;
}

QJsonObject writePhase(const Phase &p, const std::vector<QString> &names)
{
    QJsonObject o{{QStringLiteral("kind"), phaseKindName(p.kind)}, {QStringLiteral("duration"), p.duration}};
    if (p.kind == Phase::Kind::TakeOff)
        o.insert(QStringLiteral("height"), p.height);
    if (p.kind == Phase::Kind::Trajectory)
        o.insert(QStringLiteral("trajectory"), writeTrajectory(p.trajectory));
    if (p.kind == Phase::Kind::ChangeFormation)
        o.insert(QStringLiteral("formation"), writeFormation(p.formation, names));
    return o;
}

QJsonObject writeSimulation(const SimulationEntry &s)
{
    const QJsonObject mocap{{QStringLiteral("rate"), s.mocap.rate}, {QStringLiteral("latency"), s.mocap.latency},
        {QStringLiteral("positionNoise"), s.mocap.positionNoise}, {QStringLiteral("attitudeNoise"), s.mocap.attitudeNoise},
        {QStringLiteral("dropoutProbability"), s.mocap.dropoutProbability}};
    const QJsonObject radio{{QStringLiteral("uplinkLatency"), s.radio.uplinkLatency},
        {QStringLiteral("downlinkLatency"), s.radio.downlinkLatency},
        {QStringLiteral("lossProbability"), s.radio.lossProbability},
        {QStringLiteral("retransmissions"), s.radio.retransmissions},
        {QStringLiteral("retransmitDelay"), s.radio.retransmitDelay},
        {QStringLiteral("packetBudget"), s.radio.packetBudget}, {QStringLiteral("queueCapacity"), s.radio.queueCapacity}};
    return {{QStringLiteral("seed"), static_cast<double>(s.seed)}, {QStringLiteral("physicsRate"), s.physicsRate},
        {QStringLiteral("mocap"), mocap}, {QStringLiteral("radio"), radio},
        {QStringLiteral("sensors"), QJsonObject{{QStringLiteral("gyroNoise"), s.sensors.gyroNoise}}}};
}

QJsonObject writeSafety(const engine::SafetySettings &s)
{
    const QJsonObject rules{{QStringLiteral("mocapLoss"), s.mocapLossEnabled}, {QStringLiteral("geofence"), s.geofenceEnabled},
        {QStringLiteral("lowBattery"), s.lowBatteryEnabled}, {QStringLiteral("controllerFailure"), s.controllerFailureEnabled},
        {QStringLiteral("radioLoss"), s.radioLossEnabled}, {QStringLiteral("minDistance"), s.minDistanceEnabled},
        {QStringLiteral("droneFailure"), s.droneFailureEnabled}};
    return {{QStringLiteral("rules"), rules}, {QStringLiteral("mocapTimeout"), s.mocapTimeout},
        {QStringLiteral("blindDescentThrustRatio"), s.blindDescentThrustRatio},
        {QStringLiteral("mocapRecovery"), QLatin1String(engine::toString(s.mocapRecovery))},
        {QStringLiteral("leaderLoss"), QLatin1String(engine::toString(s.leaderLoss))},
        {QStringLiteral("geofenceLookahead"), s.geofenceLookahead},
        {QStringLiteral("geofence"), QJsonObject{{QStringLiteral("min"), array3(s.geofence.min())}, {QStringLiteral("max"), array3(s.geofence.max())}}},
        {QStringLiteral("geofenceHardMargin"), s.geofenceHardMargin}, {QStringLiteral("lowBatteryVoltage"), s.lowBatteryVoltage},
        {QStringLiteral("lowBatteryHoldTime"), s.lowBatteryHoldTime},
        {QStringLiteral("maxConsecutiveRejections"), s.maxConsecutiveRejections}, {QStringLiteral("radioTimeout"), s.radioTimeout},
        {QStringLiteral("minDistance"), s.minDistance}, {QStringLiteral("minDistanceResponse"), safetyResponseName(s.minDistanceResponse)}};
}

QJsonObject writeFault(const FaultEntry &f, const std::vector<QString> &names)
{
    QJsonObject o{{QStringLiteral("kind"), faultKindName(f.kind)}, {QStringLiteral("start"), f.start}};
    switch (f.kind) {
    case FaultEntry::Kind::MocapLoss:
    case FaultEntry::Kind::TipOver:
        o.insert(QStringLiteral("end"), f.end);
        o.insert(QStringLiteral("drone"), droneName(names, f.target));
        break;
    case FaultEntry::Kind::RadioBlackout:
        o.insert(QStringLiteral("end"), f.end);
        if (f.target >= 0)
            o.insert(QStringLiteral("dongle"), f.target);
        break;
    case FaultEntry::Kind::MotorFailure:
        o.insert(QStringLiteral("drone"), droneName(names, f.target));
        o.insert(QStringLiteral("motor"), f.motor + 1); // M1..M4 in files
        o.insert(QStringLiteral("value"), f.value);
        break;
    case FaultEntry::Kind::BatteryDrop:
    case FaultEntry::Kind::Displaced:
        o.insert(QStringLiteral("drone"), droneName(names, f.target));
        o.insert(QStringLiteral("value"), f.value);
        break;
    }
    return o;
}

} // namespace

QJsonObject MissionWriter::write(const Mission &m)
{
    const std::vector<QString> names = m.droneNames();
    QJsonArray drones;
    for (const DroneEntry &d : m.drones)
        drones.append(writeDrone(d));
    QJsonArray phases;
    for (const Phase &p : m.phases)
        phases.append(writePhase(p, names));
    QJsonArray faults;
    for (const FaultEntry &f : m.faults)
        faults.append(writeFault(f, names));
    QJsonObject o{{QStringLiteral("name"), m.name}, {QStringLiteral("swarm"), QJsonObject{{QStringLiteral("drones"), drones}}},
        {QStringLiteral("formation"), writeFormation(m.formation, names)},
        {QStringLiteral("controller"), writeController(m.controller)},
        {QStringLiteral("safety"), writeSafety(m.safety)},
        {QStringLiteral("preflight"), QJsonObject{{QStringLiteral("minRestVoltage"), m.preflight.minRestVoltage},
            {QStringLiteral("minAckRate"), m.preflight.minAckRate}, {QStringLiteral("maxPositionSpread"), m.preflight.maxPositionSpread},
            {QStringLiteral("steadyWindow"), m.preflight.steadyWindow}, {QStringLiteral("maxRadioLoad"), m.preflight.maxRadioLoad},
            {QStringLiteral("maxYawError"), m.preflight.maxYawError * 180.0 / M_PI},
            {QStringLiteral("minDrones"), m.preflight.minDrones}}},
        {QStringLiteral("phases"), phases},
        {QStringLiteral("simulation"), writeSimulation(m.simulation)}, {QStringLiteral("faults"), faults}};
    if (!m.description.isEmpty())
        o.insert(QStringLiteral("description"), m.description);
    if (m.study) {
        const formation::Shape &start = m.study->start;
        o.insert(QStringLiteral("study"),
                 QJsonObject{{QStringLiteral("start"),
                              QJsonObject{{QStringLiteral("shape"), formation::shapeKindName(start.kind)},
                                          {QStringLiteral("spacing"), start.spacing},
                                          {QStringLiteral("rotation"), start.rotation},
                                          {QStringLiteral("centre"), array2(start.centre)}}}});
    }
    return o;
}

} // namespace swarm::mission
