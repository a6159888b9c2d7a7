#include "main/FlightControls.h"

#include "main/FlightActions.h"
#include "main/FormationMoves.h"

#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QToolButton>
#include <QVBoxLayout>

namespace swarm::ui {

FlightControls::FlightControls(FlightActions &actions, QWidget *parent) : QWidget(parent), m_actions(actions)
{
    setObjectName(QStringLiteral("flightControls"));
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addWidget(createSequence());
    layout->addWidget(createAbort());
    layout->addWidget(createMovePad());
    layout->addWidget(createWaypoint());
    layout->addWidget(createTrajectories());
    layout->addStretch(1);
}

namespace {

/// The groups' layouts a little tighter than the style's default, so every group fits a 800 px
/// high window without scrolling.
template <typename Layout>
Layout *compact(Layout *layout)
{
    layout->setContentsMargins(6, 4, 6, 4);
    layout->setSpacing(4);
    return layout;
}

} // namespace

QToolButton *FlightControls::button(QAction *action, const QString &objectName)
{
    auto *b = new QToolButton(this);
    b->setObjectName(objectName);
    b->setDefaultAction(action);
    b->setToolButtonStyle(Qt::ToolButtonTextOnly);
    b->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
    b->setMinimumHeight(26);
    return b;
}

QWidget *FlightControls::createSequence()
{
    auto *box = new QGroupBox(QStringLiteral("Flight"), this);
    auto *layout = compact(new QGridLayout(box));
    layout->addWidget(button(m_actions.connectAction(), QStringLiteral("connectButton")), 0, 0);
    layout->addWidget(button(m_actions.disconnectAction(), QStringLiteral("disconnectButton")), 0, 1);
    // Arming sits between connect and take off, where cfclient's Arm button is in the flow.
    layout->addWidget(button(m_actions.armAction(), QStringLiteral("armAllButton")), 1, 0);
    layout->addWidget(button(m_actions.disarmAction(), QStringLiteral("disarmAllButton")), 1, 1);

    m_height = new QDoubleSpinBox(box);
    m_height->setObjectName(QStringLiteral("takeOffHeight"));
    // 0.2 m .. 2.4 m: the engine refuses heights outside [0.2 m, geofence top - 0.1 m].
    m_height->setRange(0.2, 2.4);
    m_height->setSingleStep(0.1);
    m_height->setDecimals(2);
    m_height->setSuffix(QStringLiteral(" m"));
    m_height->setValue(m_actions.takeOffHeight());
    m_height->setToolTip(QStringLiteral("Height above the take-off spot the drones climb to."));
    connect(m_height, &QDoubleSpinBox::valueChanged, this, [this](double h) { m_actions.setTakeOffHeight(h); });
    layout->addWidget(button(m_actions.takeOffAction(), QStringLiteral("takeOffButton")), 2, 0);
    layout->addWidget(m_height, 2, 1);

    layout->addWidget(button(m_actions.goToFormationAction(), QStringLiteral("goToFormationButton")), 3, 0, 1, 2);
    return box;
}

QWidget *FlightControls::createAbort()
{
    auto *box = new QGroupBox(QStringLiteral("Abort (all drones)"), this);
    auto *layout = compact(new QGridLayout(box));
    layout->addWidget(button(m_actions.holdAction(), QStringLiteral("holdButton")), 0, 0);
    layout->addWidget(button(m_actions.landAction(), QStringLiteral("landButton")), 0, 1);
    // Stop on its own row, apart from hold and land (mavlink/qgroundcontrol#3024: the level that
    // drops the drones is never next to the routine ones).
    QToolButton *stop = button(m_actions.stopAction(), QStringLiteral("stopAllButton"));
    stop->setStyleSheet(QStringLiteral("QToolButton:enabled { color: #b71c1c; font-weight: bold; }"));
    layout->setRowMinimumHeight(1, 8);
    layout->addWidget(stop, 2, 0);
    layout->addWidget(button(m_actions.restartAction(), QStringLiteral("restartDronesButton")), 2, 1);
    auto *hint = new QLabel(QStringLiteral("Ctrl+H hold · Ctrl+L land · Ctrl+Shift+S stop · Ctrl+B restart; "
                                           "with Alt: the drones selected in the swarm table"), box);
    hint->setWordWrap(true);
    hint->setStyleSheet(QStringLiteral("color: #5f6368;"));
    layout->addWidget(hint, 3, 0, 1, 2);
    return box;
}

QWidget *FlightControls::createMovePad()
{
    auto *box = new QGroupBox(QStringLiteral("Move formation"), this);
    auto *layout = compact(new QGridLayout(box));
    const std::vector<QAction *> &steps = m_actions.stepActions(); // +x, -x, +y, -y, +z, -z
    const QStringList names{QStringLiteral("stepXPlusButton"), QStringLiteral("stepXMinusButton"),
        QStringLiteral("stepYPlusButton"), QStringLiteral("stepYMinusButton"), QStringLiteral("stepZPlusButton"),
        QStringLiteral("stepZMinusButton")};
    // The pad is the top view (x right, y up), the altitude pair beside it.
    const int row[] = {1, 1, 0, 2, 0, 2}, column[] = {2, 0, 1, 1, 4, 4};
    for (std::size_t i = 0; i < steps.size(); ++i) {
        QToolButton *b = button(steps[i], names.value(static_cast<qsizetype>(i)));
        b->setMinimumWidth(40);
        layout->addWidget(b, row[i], column[i]);
    }
    layout->setColumnMinimumWidth(3, 12);
    auto *hint = new QLabel(QStringLiteral("%1 m a press, held: on until let go · ← → ↑ ↓ PgUp PgDn").arg(formationMoves::kStep), box);
    hint->setWordWrap(true);
    hint->setStyleSheet(QStringLiteral("color: #5f6368;"));
    layout->addWidget(hint, 3, 0, 1, 5);
    return box;
}

QWidget *FlightControls::createWaypoint()
{
    auto *box = new QGroupBox(QStringLiteral("Waypoint"), this);
    // The fields in a row, the button under them: the dock stays as narrow as two buttons.
    auto *layout = compact(new QGridLayout(box));
    const Eigen::Vector3d start(0.0, 0.0, 1.0);
    const QString axes[] = {QStringLiteral("x"), QStringLiteral("y"), QStringLiteral("z")};
    for (int axis = 0; axis < 3; ++axis) {
        auto *field = new QDoubleSpinBox(box);
        field->setObjectName(QStringLiteral("waypoint%1").arg(axes[axis].toUpper()));
        field->setPrefix(QStringLiteral("%1 ").arg(axes[axis]));
        field->setSuffix(QStringLiteral(" m"));
        field->setDecimals(2);
        field->setSingleStep(0.1);
        // The engine refuses a waypoint outside the mission's geofence, and says so.
        field->setRange(axis == 2 ? 0.2 : -10.0, axis == 2 ? 5.0 : 10.0);
        field->setValue(start[axis]);
        field->setToolTip(QStringLiteral("Waypoint %1 of the formation's reference point, world frame (z up).").arg(axes[axis]));
        connect(field, &QDoubleSpinBox::valueChanged, this, [this] {
            m_actions.setWaypoint(Eigen::Vector3d(m_waypoint[0]->value(), m_waypoint[1]->value(), m_waypoint[2]->value()));
        });
        m_waypoint[axis] = field;
        layout->addWidget(field, 0, axis);
    }
    m_actions.setWaypoint(start);
    layout->addWidget(button(m_actions.goToPointAction(), QStringLiteral("goToPointButton")), 1, 0, 1, 3);
    return box;
}

QWidget *FlightControls::createTrajectories()
{
    auto *box = new QGroupBox(QStringLiteral("Trajectory"), this);
    auto *layout = compact(new QHBoxLayout(box));
    layout->addWidget(button(m_actions.circleAction(), QStringLiteral("circleButton")));
    layout->addWidget(button(m_actions.figureEightAction(), QStringLiteral("figureEightButton")));
    return box;
}

} // namespace swarm::ui
