#include "main/FlightActions.h"

#include "main/FormationMoves.h"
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
    m_takeOff = make(QStringLiteral("&Take off"), QStringLiteral("takeOffAction"),
        QStringLiteral("The enabled drones climb to the take-off height and hover."));
    m_takeOff->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_T));
    m_goToFormation = make(QStringLiteral("Go to &formation"), QStringLiteral("goToFormationAction"),
        QStringLiteral("Every hovering drone flies to its formation slot under the formation controller."));
    m_goToFormation->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_F));
    m_hold = make(QStringLiteral("&Hold"), QStringLiteral("holdAction"),
        QStringLiteral("The formation stops where it is (cancels a move or trajectory)."));
    m_hold->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_H));
    m_land = make(QStringLiteral("&Land all"), QStringLiteral("landAction"),
        QStringLiteral("Every flying drone descends and switches its motors off."));
    m_land->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_L));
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

    connect(m_connect, &QAction::triggered, this, [this] { m_controller.connectSwarm(); });
    connect(m_takeOff, &QAction::triggered, this, [this] {
        const FlightPreconditions pre(m_controller.snapshot(), m_swarm.enabledMask(), m_swarm.names(), m_controller.running());
        m_controller.takeOff(pre.takeOffCandidates(), m_takeOffHeight);
    });
    connect(m_goToFormation, &QAction::triggered, this, [this] { m_controller.goToFormation(); });
    connect(m_hold, &QAction::triggered, this, [this] { m_controller.hold(); });
    connect(m_land, &QAction::triggered, this, [this] { m_controller.land(); });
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
    // Each press is one step; a held key must not queue dozens of them.
    action->setAutoRepeat(false);
    connect(action, &QAction::triggered, this, [this, direction] { m_controller.move(formationMoves::step(direction)); });
    m_steps.push_back(action);
}

std::vector<QAction *> FlightActions::all() const
{
    std::vector<QAction *> list{m_connect, m_takeOff, m_goToFormation, m_hold, m_land, m_circle, m_figureEight, m_goToPoint};
    list.insert(list.end(), m_steps.begin(), m_steps.end());
    return list;
}

void FlightActions::apply(QAction *action, const Availability &availability)
{
    action->setEnabled(availability.available);
    const QString what = action->property(kWhatItDoes).toString();
    action->setToolTip(availability.available ? what : QStringLiteral("Not now: %1").arg(availability.reason));
}

void FlightActions::update()
{
    const FlightPreconditions pre(m_controller.snapshot(), m_swarm.enabledMask(), m_swarm.names(), m_controller.running());
    apply(m_connect, pre.connect());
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
    const Availability moving = pre.moveFormation();
    for (QAction *action : {m_hold, m_circle, m_figureEight, m_goToPoint})
        apply(action, moving);
    for (QAction *action : m_steps)
        apply(action, moving);
}

} // namespace swarm::ui
