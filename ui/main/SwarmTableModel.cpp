#include "main/SwarmTableModel.h"

#include "main/FlightStateStyle.h"

#include <QBrush>
#include <QFont>

#include <cmath>

namespace swarm::ui {

namespace {

const QColor kWarning(0xff, 0xcc, 0x80);
const QColor kCritical(0xef, 0x9a, 0x9a);

const QString kBatteryHelp = QStringLiteral("State of charge and hovering time left, from pm.vbat and the battery model "
                                            "(docs/simulation.md). Orange: below the charge the pre-flight check needs for a "
                                            "take-off; red: the low-battery rule lands it.");
const QString kLinkHelp = QStringLiteral("Link quality (cflib: 100 % means no retransmissions) and the share of the last 100 "
                                         "packets lost; the tooltip of a connected drone adds retries and the session's totals.");

/// What the Error column measures in each state: the reference the engine flies the drone to.
QString targetOf(engine::FlightState state)
{
    using S = engine::FlightState;
    switch (state) {
    case S::TakingOff: return QStringLiteral("its take-off climb's reference");
    case S::Hovering: return QStringLiteral("the spot it holds");
    case S::InFormation: return QStringLiteral("its formation slot");
    case S::Landing: return QStringLiteral("its descent's reference");
    case S::Lost: return QStringLiteral("the reference it had when it was lost");
    default: return {};
    }
}

} // namespace

SwarmTableModel::SwarmTableModel(QObject *parent) : QAbstractTableModel(parent) {}

void SwarmTableModel::setMission(const mission::Mission &mission)
{
    beginResetModel();
    m_drones = mission.drones;
    m_enabled.assign(m_drones.size(), true);
    m_snapshot = engine::EngineSnapshot{};
    m_snapshot.drones.resize(m_drones.size());
    m_snapshot.telemetry.resize(m_drones.size());
    m_convergence.reset(m_drones.size());
    m_battery.setMission(mission);
    m_minAckRate = mission.preflight.minAckRate;
    endResetModel();
    emit enabledChanged();
}

void SwarmTableModel::setSnapshot(const engine::EngineSnapshot &snapshot)
{
    if (snapshot.drones.size() != m_drones.size())
        return; // a snapshot of another session, before setMission
    m_snapshot = snapshot;
    m_convergence.update(m_snapshot.drones);
    if (!m_drones.empty())
        emit dataChanged(index(0, State), index(rowCount() - 1, TargetError));
}

QStringList SwarmTableModel::names() const
{
    QStringList list;
    for (const mission::DroneEntry &d : m_drones)
        list << d.name;
    return list;
}

std::vector<int> SwarmTableModel::enabledDrones() const
{
    std::vector<int> drones;
    for (std::size_t i = 0; i < m_enabled.size(); ++i) {
        if (m_enabled[i])
            drones.push_back(static_cast<int>(i));
    }
    return drones;
}

void SwarmTableModel::setDroneEnabled(int drone, bool enabled)
{
    if (drone < 0 || drone >= rowCount() || m_enabled[static_cast<std::size_t>(drone)] == enabled)
        return;
    m_enabled[static_cast<std::size_t>(drone)] = enabled;
    emit dataChanged(index(drone, Fly), index(drone, Fly));
    emit enabledChanged();
}

radio::SupervisorInfo SwarmTableModel::supervisor(std::size_t drone) const
{
    // Every flag unknown before the first readiness report: the table says "unknown".
    return drone < m_snapshot.readiness.size() ? m_snapshot.readiness[drone].supervisor : radio::SupervisorInfo();
}

bool SwarmTableModel::authorised(int drone) const
{
    const auto d = static_cast<std::size_t>(drone);
    return d < m_snapshot.readiness.size() && m_snapshot.readiness[d].authorised;
}

engine::FlightState SwarmTableModel::state(int drone) const
{
    return m_snapshot.drones.at(static_cast<std::size_t>(drone)).state;
}

int SwarmTableModel::rowCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : static_cast<int>(m_drones.size());
}

int SwarmTableModel::columnCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : ColumnCount;
}

std::optional<BatteryReading> SwarmTableModel::battery(int drone) const
{
    const auto d = static_cast<std::size_t>(drone);
    return m_battery.read(d, m_snapshot.telemetry.at(d), m_snapshot.drones.at(d).state);
}

QString SwarmTableModel::linkText(int row) const
{
    const engine::DroneTelemetry &tm = m_snapshot.telemetry[static_cast<std::size_t>(row)];
    return QStringLiteral("%1 % · %2 % lost").arg(tm.linkQuality, 0, 'f', 0).arg((1.0 - tm.ackRate) * 100.0, 0, 'f', 0);
}

QString SwarmTableModel::linkDetails(int row) const
{
    const engine::DroneTelemetry &tm = m_snapshot.telemetry[static_cast<std::size_t>(row)];
    const double lostShare = tm.packetsSent == 0 ? 0.0 : 100.0 * static_cast<double>(tm.packetsLost) / static_cast<double>(tm.packetsSent);
    return QStringLiteral("Link quality %1 % (%2 retries per acked packet); %3 % of the last 100 packets lost "
                          "(the pre-flight check needs at most %4 %); %5 of %6 lost this session (%7 %).")
        .arg(tm.linkQuality, 0, 'f', 0)
        .arg(tm.meanRetries, 0, 'f', 1)
        .arg((1.0 - tm.ackRate) * 100.0, 0, 'f', 0)
        .arg((1.0 - m_minAckRate) * 100.0, 0, 'f', 0)
        .arg(tm.packetsLost)
        .arg(tm.packetsSent)
        .arg(lostShare, 0, 'f', 1);
}

QVariant SwarmTableModel::display(int row, int column) const
{
    const auto r = static_cast<std::size_t>(row);
    const engine::DroneSample &d = m_snapshot.drones[r];
    switch (column) {
    case Name: return m_drones[r].name;
    case State:
        return d.state == engine::FlightState::InFormation && !inFormation(row) ? convergingCellText() : stateCellText(d.state);
    case Supervisor: return supervisor(r).summaryText();
    case Battery: {
        const std::optional<BatteryReading> b = battery(row);
        return b ? b->text() : QStringLiteral("–");
    }
    case Link: return d.state == engine::FlightState::Idle ? QStringLiteral("–") : linkText(row);
    case Tracked: return d.tracked ? QStringLiteral("yes") : QStringLiteral("NO");
    case TargetError: {
        const std::optional<double> e = FormationConvergence::error(d);
        return e ? QStringLiteral("%1 cm").arg(*e * 100.0, 0, 'f', 1) : QStringLiteral("–");
    }
    case Uri: return m_drones[r].uri.toString();
    case RigidBody: return m_drones[r].rigidBodyId;
    default: return {};
    }
}

QVariant SwarmTableModel::background(int row, int column) const
{
    const auto r = static_cast<std::size_t>(row);
    const engine::DroneSample &d = m_snapshot.drones[r];
    const engine::DroneTelemetry &tm = m_snapshot.telemetry[r];
    switch (column) {
    case State:
        return QBrush(d.state == engine::FlightState::InFormation && !inFormation(row) ? convergingCellColour() : stateCellColour(d.state));
    case Supervisor: {
        const QColor c = supervisorColour(supervisor(r));
        return c.isValid() ? QBrush(c) : QVariant();
    }
    case Battery: {
        const std::optional<BatteryReading> b = battery(row);
        const QColor c = b ? BatteryHealth::colour(b->level) : QColor();
        return c.isValid() ? QBrush(c) : QVariant();
    }
    case Link:
        return d.state != engine::FlightState::Idle && (tm.linkQuality < kLinkWarning || tm.ackRate < m_minAckRate) ? QBrush(kWarning)
                                                                                                                     : QVariant();
    case Tracked: return d.tracked ? QVariant() : QBrush(kCritical);
    case TargetError: {
        const std::optional<double> e = FormationConvergence::error(d);
        return e && d.state == engine::FlightState::InFormation && *e > FormationConvergence::threshold() ? QBrush(kWarning) : QVariant();
    }
    default: return {};
    }
}

QVariant SwarmTableModel::toolTip(int row, int column) const
{
    const auto r = static_cast<std::size_t>(row);
    const engine::FlightState state = m_snapshot.drones[r].state;
    const double thresholdCm = FormationConvergence::threshold() * 100.0;
    switch (column) {
    case Fly:
        return engine::isAirborne(m_snapshot.drones[r].state)
            ? QStringLiteral("%1 is flying; it can be left out only on the ground.").arg(m_drones[r].name)
            : QStringLiteral("Ticked: %1 takes off with the swarm. Unticked: it stays on the ground.").arg(m_drones[r].name);
    case Supervisor:
        return QStringLiteral("The firmware supervisor (supervisor.info): \"locked\" after an emergency stop until the drone is "
                              "restarted (Restart); \"unknown\" when its firmware does not report it.");
    case State:
        return QStringLiteral("The drone's flight state. A drone the formation controller flies is \"converging\" until it is within "
                              "%1 cm of its slot (the metrics' formation threshold), then \"in formation\"; beyond %2 cm it is "
                              "converging again.").arg(thresholdCm).arg(thresholdCm + FormationConvergence::kHysteresis * 100.0);
    case Battery: {
        const std::optional<BatteryReading> b = battery(row);
        return b ? b->details() + QStringLiteral("\n") + kBatteryHelp : kBatteryHelp;
    }
    case Link: return state == engine::FlightState::Idle ? kLinkHelp : linkDetails(row);
    case Tracked: return QStringLiteral("A motion-capture pose arrived within the mocap timeout.");
    case TargetError: {
        const QString target = targetOf(state);
        return target.isEmpty() ? QStringLiteral("Distance from the drone's estimate to the reference it flies to, while it flies.")
                                : QStringLiteral("Distance from the drone's estimate to %1; orange above %2 cm in formation.")
                                      .arg(target)
                                      .arg(thresholdCm);
    }
    case Uri: return QStringLiteral("Crazyradio address (radio://dongle/channel/rate/address).");
    case RigidBody: return QStringLiteral("Motion-capture rigid-body id.");
    default: return {};
    }
}

QVariant SwarmTableModel::data(const QModelIndex &index, int role) const
{
    if (!index.isValid() || index.row() >= rowCount())
        return {};
    const int row = index.row(), column = index.column();
    switch (role) {
    case Qt::DisplayRole: return display(row, column);
    case Qt::CheckStateRole:
        if (column == Fly)
            return m_enabled[static_cast<std::size_t>(row)] ? Qt::Checked : Qt::Unchecked;
        return {};
    case Qt::BackgroundRole: return background(row, column);
    case Qt::ForegroundRole:
        // The coloured cells keep dark text in a dark desktop theme too.
        return background(row, column).isValid() ? QBrush(Qt::black) : QVariant();
    case Qt::FontRole:
        if (column == State || column == Name) {
            QFont bold;
            bold.setBold(true);
            return bold;
        }
        return {};
    case Qt::TextAlignmentRole:
        if (column == Battery || column == Link || column == TargetError || column == RigidBody)
            return QVariant::fromValue(Qt::AlignRight | Qt::AlignVCenter);
        return {};
    case Qt::ToolTipRole: return toolTip(row, column);
    default: return {};
    }
}

bool SwarmTableModel::setData(const QModelIndex &index, const QVariant &value, int role)
{
    if (!index.isValid() || index.column() != Fly || role != Qt::CheckStateRole || !(flags(index) & Qt::ItemIsEnabled))
        return false;
    setDroneEnabled(index.row(), value.value<Qt::CheckState>() == Qt::Checked);
    return true;
}

Qt::ItemFlags SwarmTableModel::flags(const QModelIndex &index) const
{
    Qt::ItemFlags f = QAbstractTableModel::flags(index);
    if (index.isValid() && index.column() == Fly) {
        f |= Qt::ItemIsUserCheckable;
        if (engine::isAirborne(m_snapshot.drones[static_cast<std::size_t>(index.row())].state))
            f &= ~Qt::ItemIsEnabled;
    }
    return f;
}

QVariant SwarmTableModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal)
        return {};
    if (role == Qt::DisplayRole) {
        switch (section) {
        case Fly: return QStringLiteral("Fly");
        case Name: return QStringLiteral("Drone");
        case State: return QStringLiteral("State");
        case Supervisor: return QStringLiteral("Supervisor");
        case Battery: return QStringLiteral("Battery");
        case Link: return QStringLiteral("Link");
        case Tracked: return QStringLiteral("Tracked");
        case TargetError: return QStringLiteral("Error to target");
        case Uri: return QStringLiteral("Radio URI");
        case RigidBody: return QStringLiteral("Body");
        default: return {};
        }
    }
    if (role == Qt::ToolTipRole) {
        if (section == Fly)
            return QStringLiteral("Ticked drones take off with the swarm; change it while they are on the ground.");
        if (section == Battery)
            return kBatteryHelp;
        if (section == Link)
            return kLinkHelp;
        if (section == TargetError)
            return QStringLiteral("Distance from each drone's estimate to the reference it flies to now: the take-off climb, the "
                                  "hover spot, its formation slot or the descent (the cell's tooltip says which).");
        return rowCount() > 0 ? toolTip(0, section) : QVariant();
    }
    return {};
}

} // namespace swarm::ui
