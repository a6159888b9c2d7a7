#include "main/FlightActions.h"

#include "main/FormationMoves.h"
#include "main/JogKeys.h"
#include "main/SessionController.h"
#include "main/SwarmTableModel.h"

namespace swarm::ui {

namespace {

/// The tooltip text of an action says what it does; its status tip keeps that while the tooltip
/// is replaced by the reason it is off.
constexpr const char *kWhatItDoes = "swarmWhatItDoes";

} // namespace

FlightActions::FlightActions(SessionController &controller, SwarmTableModel &swarm, QObject *parent)
    : QObject(parent), m_controller(controller), m_swarm(swarm)
{
    m_connect = make(QStringLiteral("&Connect"), QStringLiteral("connectAction"),
        QStringLiteral("Open the radio links and start telemetry; the drones become ready."));
    m_connect->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_K));
    m_disconnect = make(QStringLiteral("Dis&connect"), QStringLiteral("disconnectAction"),
        QStringLiteral("Close the radio links of every drone on the ground; Connect opens them again."));
    m_disconnect->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_K));
    m_authorise = make(QStringLiteral("&Authorise"), QStringLiteral("authoriseAction"),
        QStringLiteral("Authorise the enabled drones whose pre-flight checklist passed; the others stay on the ground."));
    // Ctrl+Shift+A, not Ctrl+A: that selects all in the swarm table and in text fields.
    m_authorise->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_A));
    m_arm = make(QStringLiteral("Ar&m all"), QStringLiteral("armAllAction"),
        QStringLiteral("Ask the enabled drones on the ground to arm their motors (needed on firmware without auto-arm, "
                       "e.g. the Crazyflie 2.1 Brushless); the firmware may refuse, the event log says why."));
    m_disarm = make(QStringLiteral("&Disarm all"), QStringLiteral("disarmAllAction"),
        QStringLiteral("Disarm every drone on the ground; this also ends their authorisation."));
    m_takeOff = make(QStringLiteral("&Take off"), QStringLiteral("takeOffAction"),
        QStringLiteral("The authorised drones climb to the take-off height and hover."));
    m_takeOff->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_T));
    m_goToFormation = make(QStringLiteral("Go to &formation"), QStringLiteral("goToFormationAction"),
        QStringLiteral("Every hovering drone flies to its formation slot under the formation controller."));
    m_goToFormation->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_F));
    // The abort levels for every drone (docs/gui.md, "Abort levels"): Ctrl+H, Ctrl+L, and
    // Ctrl+Shift+S for the one that drops the drones, so a habitual Ctrl+S never does.
    m_hold = make(QStringLiteral("&Hold all"), QStringLiteral("holdAction"),
        QStringLiteral("The formation stops where it is (cancels a move or trajectory); drones taking off hover where they are."));
    m_hold->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_H));
    m_land = make(QStringLiteral("&Land all"), QStringLiteral("landAction"),
        QStringLiteral("Every flying drone descends and switches its motors off."));
    m_land->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_L));
    m_stop = make(QStringLiteral("&Stop all"), QStringLiteral("stopAction"),
        QStringLiteral("Every flying drone's motors off now: they fall. Not locked: connect, authorise and fly again, no restart."));
    m_stop->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S));
    m_restart = make(QStringLiteral("&Restart drones"), QStringLiteral("restartDronesAction"),
        QStringLiteral("Reboot every drone that is down (on the ground, stopped, locked, crashed) over the radio; "
                       "this clears a locked supervisor, and they connect again by themselves."));
    // Ctrl+B (reboot), not Ctrl+Shift+R: one slip from Ctrl+R, which starts a new run.
    m_restart->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_B));
    m_circle = make(QStringLiteral("Circle"), QStringLiteral("circleAction"),
        QStringLiteral("Fly to the circle's start, then once around it (mission trajectory)."));
    m_figureEight = make(QStringLiteral("Figure-eight"), QStringLiteral("figureEightAction"),
        QStringLiteral("Fly to the figure-eight's centre, then the mission's figure-eight."));

    m_goToPoint = make(QStringLiteral("Go to point"), QStringLiteral("goToPointAction"),
        QStringLiteral("Fly the formation's reference point to this waypoint at %1 m/s.").arg(formationMoves::kWaypointSpeed));

    // Screen view from above: Right/Left move along x, Up/Down along y; PageUp/PageDown climb.
    addStep(QStringLiteral("+x"), QStringLiteral("stepXPlusAction"), Eigen::Vector3d::UnitX(), QKeySequence(Qt::Key_Right));
    addStep(QStringLiteral("−x"), QStringLiteral("stepXMinusAction"), -Eigen::Vector3d::UnitX(), QKeySequence(Qt::Key_Left));
    addStep(QStringLiteral("+y"), QStringLiteral("stepYPlusAction"), Eigen::Vector3d::UnitY(), QKeySequence(Qt::Key_Up));
    addStep(QStringLiteral("−y"), QStringLiteral("stepYMinusAction"), -Eigen::Vector3d::UnitY(), QKeySequence(Qt::Key_Down));
    addStep(QStringLiteral("Up"), QStringLiteral("stepZPlusAction"), Eigen::Vector3d::UnitZ(), QKeySequence(Qt::Key_PageUp));
    addStep(QStringLiteral("Down"), QStringLiteral("stepZMinusAction"), -Eigen::Vector3d::UnitZ(), QKeySequence(Qt::Key_PageDown));
    std::vector<JogKeys::Key> jogKeys;
    for (std::size_t i = 0; i < m_steps.size(); ++i)
        jogKeys.push_back({m_steps[i], m_stepDirections[i]});
    auto *jog = new JogKeys(std::move(jogKeys), this);
    connect(jog, &JogKeys::held, this, [this](const Eigen::Vector3d &direction) { m_controller.move(formationMoves::heldStep(direction)); });
    connect(jog, &JogKeys::released, this, [this] { m_controller.move(formationMoves::releasedStep()); });

    connect(m_connect, &QAction::triggered, this, [this] { m_controller.connectSwarm(); });
    connect(m_disconnect, &QAction::triggered, this, [this] { m_controller.disconnectSwarm(); });
    // Authorise, arm, take off and restart name their drones: an empty selection would mean every
    // drone to the engine, the failed and the left-out ones too.
    connect(m_authorise, &QAction::triggered, this, [this] {
        if (const std::vector<int> drones = preconditions().authoriseCandidates(); !drones.empty())
            m_controller.authorise(drones);
    });
    connect(m_takeOff, &QAction::triggered, this, [this] {
        if (const std::vector<int> drones = preconditions().takeOffCandidates(); !drones.empty())
            m_controller.takeOff(drones, m_takeOffHeight);
    });
    connect(m_arm, &QAction::triggered, this, [this] {
        if (const std::vector<int> drones = preconditions().armCandidates(true); !drones.empty())
            m_controller.arm(drones, true);
    });
    connect(m_disarm, &QAction::triggered, this, [this] {
        if (const std::vector<int> drones = preconditions().armCandidates(false); !drones.empty())
            m_controller.arm(drones, false);
    });
    connect(m_restart, &QAction::triggered, this, [this] {
        if (const std::vector<int> drones = preconditions().restartCandidates(); !drones.empty())
            m_controller.restartDrones(drones);
    });
    connect(m_goToFormation, &QAction::triggered, this, [this] { m_controller.goToFormation(); });
    connect(m_hold, &QAction::triggered, this, [this] { m_controller.hold(); });
    connect(m_land, &QAction::triggered, this, [this] { m_controller.land(); });
    connect(m_stop, &QAction::triggered, this, [this] { m_controller.stopMotors(); });
    const auto fly = [this](formation::TrajectoryKind kind) {
        const std::optional<double> altitude = formationMoves::formationAltitude(m_controller.snapshot());
        if (!altitude)
            return;
        for (const engine::MoveFormationCommand &move :
            formationMoves::flyTrajectory(formationMoves::missionTrajectory(m_controller.mission(), kind), *altitude))
            m_controller.move(move);
    };
    connect(m_goToPoint, &QAction::triggered, this, [this] { m_controller.move(formationMoves::goTo(m_waypoint)); });
    connect(m_circle, &QAction::triggered, this, [fly] { fly(formation::TrajectoryKind::Circle); });
    connect(m_figureEight, &QAction::triggered, this, [fly] { fly(formation::TrajectoryKind::FigureEight); });
    update();
}

QAction *FlightActions::make(const QString &text, const QString &objectName, const QString &whatItDoes)
{
    auto *action = new QAction(text, this);
    action->setObjectName(objectName);
    action->setProperty(kWhatItDoes, whatItDoes);
    action->setStatusTip(whatItDoes);
    return action;
}

void FlightActions::addStep(const QString &text, const QString &objectName, const Eigen::Vector3d &direction,
    const QKeySequence &key)
{
    QAction *action = make(text, objectName,
        QStringLiteral("Move the formation %1 m (%2).").arg(formationMoves::kStep).arg(key.toString(QKeySequence::NativeText)));
    action->setShortcut(key);
    // Each press is one step; a held key's repeats are JogKeys' (continuous, stopped at release),
    // never dozens of steps.
    action->setAutoRepeat(false);
    connect(action, &QAction::triggered, this, [this, direction] { m_controller.move(formationMoves::step(direction)); });
    m_steps.push_back(action);
    m_stepDirections.push_back(direction);
}

std::vector<QAction *> FlightActions::all() const
{
    std::vector<QAction *> list{m_connect, m_disconnect, m_authorise, m_arm, m_disarm, m_takeOff, m_goToFormation, m_hold, m_land, m_stop, m_restart,
        m_circle, m_figureEight, m_goToPoint};
    list.insert(list.end(), m_steps.begin(), m_steps.end());
    return list;
}

void FlightActions::apply(QAction *action, const Availability &availability)
{
    action->setEnabled(availability.available);
    const QString what = action->property(kWhatItDoes).toString();
    action->setToolTip(availability.available ? what : QStringLiteral("Not now: %1").arg(availability.reason));
}

FlightPreconditions FlightActions::preconditions() const
{
    return FlightPreconditions(m_controller.snapshot(), m_swarm.enabledMask(), m_swarm.names(), m_controller.running());
}

void FlightActions::update()
{
    const FlightPreconditions pre = preconditions();
    apply(m_connect, pre.connect());
    apply(m_disconnect, pre.disconnect());
    apply(m_authorise, pre.authorise());
    apply(m_arm, pre.arm(true));
    apply(m_disarm, pre.arm(false));
    apply(m_takeOff, pre.takeOff());
    if (m_takeOff->isEnabled()) {
        // Say exactly who lifts: the enabled drones on the ground, not every drone.
        QStringList names;
        for (int drone : pre.takeOffCandidates())
            names << m_swarm.names().value(drone);
        m_takeOff->setToolTip(QStringLiteral("%1 climb to %2 m and hover.").arg(names.join(QStringLiteral(", "))).arg(m_takeOffHeight, 0, 'f', 2));
    }
    apply(m_goToFormation, pre.goToFormation());
    apply(m_land, pre.land());
    apply(m_hold, pre.hold());
    apply(m_stop, pre.stop());
    apply(m_restart, pre.restart());
    const Availability moving = pre.moveFormation();
    for (QAction *action : {m_circle, m_figureEight, m_goToPoint})
        apply(action, moving);
    for (QAction *action : m_steps)
        apply(action, moving);
}

} // namespace swarm::ui
