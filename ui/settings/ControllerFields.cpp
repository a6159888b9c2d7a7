#include "settings/ControllerFields.h"

#include <QCoreApplication>

#include <numbers>

namespace swarm::ui {

namespace {

using Group = ControllerField::Group;
using Settings = mission::ControllerSettings;

QString tr(const char *text) { return QCoreApplication::translate("ControllerSettingsDialog", text); }

/// A double member reached through `member` of the settings.
template <typename Member>
ControllerField number(Group group, const char *key, const char *name, const QString &label, const QString &unit,
                       const QString &range, const QString &help, Member member, double scale = 1.0)
{
    ControllerField f{group, QLatin1String(key), QLatin1String(name), label, unit, range, help, {}, {}, false, scale};
    f.get = [member](const Settings &s) { return static_cast<double>(member(s)); };
    f.set = [member](Settings &s, double v) { member(s) = v; };
    return f;
}

template <typename Member>
ControllerField integer(Group group, const char *key, const char *name, const QString &label, const QString &range,
                        const QString &help, Member member)
{
    ControllerField f{group, QLatin1String(key), QLatin1String(name), label, QString(), range, help, {}, {}, true, 1.0};
    f.get = [member](const Settings &s) { return static_cast<double>(member(s)); };
    f.set = [member](Settings &s, double v) { member(s) = static_cast<int>(v); };
    return f;
}

std::vector<ControllerField> makeFields()
{
    const double degrees = 180.0 / std::numbers::pi;
    std::vector<ControllerField> f;
    // C/GMRES (control/CgmresSettings.h, docs/controller.md).
    f.push_back(integer(Group::Horizon, "cgmres.horizonSteps", "horizonSteps", tr("N  horizon grid points"), tr("1 … 100000"),
                        tr("Points of the prediction grid over the horizon; the work per update grows with N."),
                        [](auto &s) -> auto & { return s.cgmres.horizonSteps; }));
    f.push_back(number(Group::Horizon, "cgmres.finalHorizon", "finalHorizon", tr("T_f  final horizon"), tr("s"), tr("> 0"),
                       tr("Length the prediction horizon grows to (thesis §4.4)."),
                       [](auto &s) -> auto & { return s.cgmres.finalHorizon; }));
    f.push_back(number(Group::Horizon, "cgmres.horizonGrowthRate", "horizonGrowthRate", tr("α  horizon growth rate"), tr("1/s"),
                       tr("any; ≤ 0: fixed T_f"),
                       tr("T(t) = T_f (1 − e^(−α t)): the horizon starts at zero, where the solution is known, and grows."),
                       [](auto &s) -> auto & { return s.cgmres.horizonGrowthRate; }));
    f.push_back(number(Group::Horizon, "cgmres.samplingTime", "samplingTime", tr("Δt_s  sampling time"), tr("s"), tr("> 0"),
                       tr("Euler step of the input sequence: the control period (0.01 s at 100 Hz)."),
                       [](auto &s) -> auto & { return s.cgmres.samplingTime; }));
    f.push_back(number(Group::Horizon, "cgmres.zeta", "zeta", tr("ζ  continuation gain"), tr("1/s"), tr("> 0, ζ · Δt_s < 2"),
                       tr("dF/dt = −ζ F: how fast the optimality residual is driven to zero; ζ Δt_s = 1 is deadbeat, "
                          "≥ 2 diverges."),
                       [](auto &s) -> auto & { return s.cgmres.zeta; }));
    f.push_back(integer(Group::Horizon, "cgmres.kmax", "kmax", tr("k_max  GMRES iterations"), tr("1 … 1000"),
                        tr("Krylov iterations per update: more is more accurate and slower."),
                        [](auto &s) -> auto & { return s.cgmres.kmax; }));
    f.push_back(number(Group::Horizon, "cgmres.finiteDifferenceStep", "finiteDifferenceStep", tr("h  finite-difference step"),
                       QString(), tr("0 < h < 1"), tr("Step of the forward differences of F (1e-6 on this problem)."),
                       [](auto &s) -> auto & { return s.cgmres.finiteDifferenceStep; }));
    f.push_back(number(Group::Horizon, "cgmres.maxResidual", "maxResidual", tr("‖F‖ rejection bound"), QString(), tr("> 0"),
                       tr("An update whose residual exceeds this is rejected as diverged."),
                       [](auto &s) -> auto & { return s.cgmres.maxResidual; }));
    f.push_back(number(Group::Horizon, "cgmres.trustedResidual", "trustedResidual", tr("‖F‖ trusted bound"), QString(),
                       tr("0 < · ≤ rejection bound"), tr("Accepted updates above this are marked untrusted."),
                       [](auto &s) -> auto & { return s.cgmres.trustedResidual; }));
    f.push_back(integer(Group::Initialisation, "cgmres.initMaxIterations", "initMaxIterations", tr("Newton iterations"),
                        tr("≥ 0"), tr("Newton iterations of the initial solution (0 keeps the guess)."),
                        [](auto &s) -> auto & { return s.cgmres.initMaxIterations; }));
    f.push_back(number(Group::Initialisation, "cgmres.initTolerance", "initTolerance", tr("Newton tolerance"), QString(),
                       tr("> 0"), tr("The initial Newton solve stops when ‖F‖ is below this."),
                       [](auto &s) -> auto & { return s.cgmres.initTolerance; }));
    f.push_back(integer(Group::Initialisation, "cgmres.zeroHorizonKmax", "zeroHorizonKmax", tr("k_max at zero horizon"),
                        tr("0 … 1000; 0: min(ν, 32)"), tr("GMRES iterations per zero-horizon Newton step."),
                        [](auto &s) -> auto & { return s.cgmres.zeroHorizonKmax; }));
    f.push_back(integer(Group::Initialisation, "cgmres.newtonKmax", "newtonKmax", tr("k_max of full-horizon Newton"),
                        tr("0 … 100000; 0: k_max"), tr("GMRES iterations per full-horizon Newton step."),
                        [](auto &s) -> auto & { return s.cgmres.newtonKmax; }));

    // Formation problem (control/FormationProblemSettings.h): weights in acceleration units.
    f.push_back(number(Group::Weights, "problem.positionWeight", "positionWeight", tr("Q_p  position"), QString(), tr("≥ 0"),
                       tr("Stage weight on the position error."), [](auto &s) -> auto & { return s.problem.positionWeight; }));
    f.push_back(number(Group::Weights, "problem.velocityWeight", "velocityWeight", tr("Q_v  velocity"), QString(), tr("≥ 0"),
                       tr("Stage weight on the velocity error."), [](auto &s) -> auto & { return s.problem.velocityWeight; }));
    f.push_back(number(Group::Weights, "problem.yawWeight", "yawWeight", tr("Q_ψ  yaw"), QString(), tr("≥ 0"),
                       tr("Stage weight on the yaw error."), [](auto &s) -> auto & { return s.problem.yawWeight; }));
    f.push_back(number(Group::Weights, "problem.accelerationWeight", "accelerationWeight", tr("R_a  thrust deviation"), QString(),
                       tr("> 0"), tr("Input weight on the specific force away from hover; > 0 keeps F_U invertible."),
                       [](auto &s) -> auto & { return s.problem.accelerationWeight; }));
    f.push_back(number(Group::Weights, "problem.yawRateWeight", "yawRateWeight", tr("R_dψ  yaw rate"), QString(), tr("> 0"),
                       tr("Input weight on the yaw rate; > 0 keeps F_U invertible."),
                       [](auto &s) -> auto & { return s.problem.yawRateWeight; }));
    f.push_back(number(Group::Weights, "problem.terminalPositionWeight", "terminalPositionWeight", tr("S_p  terminal position"),
                       QString(), tr("≥ 0"), tr("Terminal weight on the position error at the end of the horizon."),
                       [](auto &s) -> auto & { return s.problem.terminalPositionWeight; }));
    f.push_back(number(Group::Weights, "problem.terminalVelocityWeight", "terminalVelocityWeight", tr("S_v  terminal velocity"),
                       QString(), tr("≥ 0"), tr("Terminal weight on the velocity error."),
                       [](auto &s) -> auto & { return s.problem.terminalVelocityWeight; }));
    f.push_back(number(Group::Weights, "problem.terminalYawWeight", "terminalYawWeight", tr("S_ψ  terminal yaw"), QString(),
                       tr("≥ 0"), tr("Terminal weight on the yaw error."),
                       [](auto &s) -> auto & { return s.problem.terminalYawWeight; }));
    f.push_back(number(Group::Constraints, "problem.collisionRadius", "collisionRadius", tr("R_r  collision radius"), tr("m"),
                       tr("> 0"), tr("Distance below which two drones are penalised (thesis §4.4, Constraints)."),
                       [](auto &s) -> auto & { return s.problem.collisionRadius; }));
    f.push_back(number(Group::Constraints, "problem.collisionWeight", "collisionWeight", tr("γ_r  collision weight"), QString(),
                       tr("≥ 0"), tr("γ_r max(0, R_r² − |p_i − p_j|²)²: stiffness of the collision penalty."),
                       [](auto &s) -> auto & { return s.problem.collisionWeight; }));
    f.push_back(number(Group::Constraints, "problem.maxTilt", "maxTilt", tr("α_max  maximum tilt"), tr("°"), tr("0 < · < 90"),
                       tr("Bound on the horizontal force, |a_xy| ≤ g α_max (small-angle tilt; stored in radians)."),
                       [](auto &s) -> auto & { return s.problem.maxTilt; }, degrees));
    f.push_back(number(Group::Constraints, "problem.tiltWeight", "tiltWeight", tr("γ_u  tilt weight"), QString(), tr("≥ 0"),
                       tr("Weight of the penalty on tilt beyond α_max."), [](auto &s) -> auto & { return s.problem.tiltWeight; }));
    f.push_back(number(Group::Culling, "problem.maxSpeed", "maxSpeed", tr("v_max  speed bound"), tr("m/s"), tr("≥ 0"),
                       tr("Speed bound of the pair culling: farther pairs cannot meet within the horizon."),
                       [](auto &s) -> auto & { return s.problem.maxSpeed; }));
    f.push_back(number(Group::Culling, "problem.cullingHorizon", "cullingHorizon", tr("T  culling horizon"), tr("s"),
                       tr("> 0, ≥ T_f"), tr("Horizon of the pair culling; keep it at least T_f."),
                       [](auto &s) -> auto & { return s.problem.cullingHorizon; }));
    f.push_back(number(Group::Culling, "problem.neighbourSlack", "neighbourSlack", tr("Culling slack"), tr("m"), tr("≥ 0"),
                       tr("Extra distance kept in the culling radius for motion within one tick."),
                       [](auto &s) -> auto & { return s.problem.neighbourSlack; }));
    f.push_back(number(Group::Model, "problem.mass", "mass", tr("m  mass"), tr("kg"), tr("> 0"),
                       tr("Drone mass of the prediction model (with markers)."), [](auto &s) -> auto & { return s.problem.mass; }));
    f.push_back(number(Group::Model, "problem.gravity", "gravity", tr("g  gravity"), tr("m/s²"), tr("> 0"),
                       tr("Gravitational acceleration of the model."), [](auto &s) -> auto & { return s.problem.gravity; }));
    const char *axes[] = {"biasGainX", "biasGainY", "biasGainZ"};
    const QString axisNames[] = {tr("x"), tr("y"), tr("z")};
    for (int a = 0; a < 3; ++a) {
        f.push_back(number(Group::Model, "biasGain", axes[a], a == 0 ? tr("Force-bias gains x, y, z") : axisNames[a],
                           tr("1/s³"), tr("≥ 0"),
                           tr("Integral gain of the slow force-bias estimator on the %1 axis (0 turns it off).").arg(axisNames[a]),
                           [a](auto &s) -> auto & { return s.biasGain[a]; }));
        f.back().continuesRow = a > 0;
    }
    f.push_back(number(Group::Model, "biasRadius", "biasRadius", tr("Force-bias radius"), tr("m"), tr("0 < · ≤ 1"),
                       tr("Deviation within which the force-bias estimator integrates."),
                       [](auto &s) -> auto & { return s.biasRadius; }));

    // Decentralized MPC (control/DecentralizedMpcSettings.h; thesis §4.2, local perception).
    f.push_back(number(
        Group::Decentralized, "decentralized.sensingRadius", "sensingRadius", tr("Sensing radius"), tr("m"),
        tr("> 0, ≥ the closest slot spacing"),
        tr("A drone's collision terms use only the drones measured closer than this (local perception)."),
        [](auto &s) -> auto & { return s.decentralized.sensingRadius; }));
    f.push_back(integer(
        Group::Decentralized, "decentralized.shareDelay", "shareDelay", tr("Share delay"),
        tr("0 … %1 ticks").arg(control::DecentralizedMpcSettings::kMaxShareDelay),
        tr("Age of the neighbours' shared predictions beyond the one tick every share has."),
        [](auto &s) -> auto & { return s.decentralized.shareDelay; }));
    f.push_back(number(
        Group::Decentralized, "decentralized.shareLoss", "shareLoss", tr("Share loss"), QString(), tr("0 … 1"),
        tr("Probability that one shared prediction is lost; a lost share is extrapolated from the last one."),
        [](auto &s) -> auto & { return s.decentralized.shareLoss; }));

    // Which controllers use each field: the C/GMRES and the problem's settings are the MPCs';
    // R_r (the mission's one collision radius) and α_max (the bound of every setpoint) are
    // everyone's; the force bias is every model-based controller's (the hover PID integrates
    // itself, engine::FormationLoop).
    using Kind = mission::ControllerKind;
    const std::vector<Kind> mpcs{Kind::CentralizedMpc, Kind::DecentralizedMpc};
    const std::vector<Kind> all{Kind::CentralizedMpc, Kind::HoverPid, Kind::DecentralizedMpc, Kind::PotentialField,
                                Kind::Consensus};
    for (ControllerField &field : f) {
        if (field.group == Group::Decentralized)
            field.kinds = {Kind::DecentralizedMpc};
        else if (field.key == QLatin1String("problem.collisionRadius") || field.key == QLatin1String("problem.maxTilt"))
            field.kinds = all;
        else if (field.key == QLatin1String("biasGain") || field.key == QLatin1String("biasRadius"))
            field.kinds = {Kind::CentralizedMpc, Kind::DecentralizedMpc, Kind::PotentialField, Kind::Consensus};
        else
            field.kinds = mpcs;
    }
    return f;
}

} // namespace

const std::vector<ControllerField> &controllerFields()
{
    static const std::vector<ControllerField> fields = makeFields();
    return fields;
}

QString groupTitle(ControllerField::Group group)
{
    switch (group) {
    case Group::Horizon: return tr("Horizon and solver (C/GMRES)");
    case Group::Initialisation: return tr("Initialisation");
    case Group::Weights: return tr("Cost weights (§4.4, Cost function)");
    case Group::Constraints: return tr("Collision and tilt (§4.4, Constraints)");
    case Group::Culling: return tr("Pair culling");
    case Group::Model: return tr("Model and force bias");
    case Group::Decentralized: return tr("Decentralized MPC (§4.2, local perception)");
    }
    return {};
}

} // namespace swarm::ui
