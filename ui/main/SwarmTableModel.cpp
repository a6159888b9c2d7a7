#include "main/SwarmTableModel.h"

#include "main/FlightStateStyle.h"

#include <QBrush>
#include <QFont>

#include <cmath>

namespace swarm::ui {

namespace {

const QColor kWarning(0xff, 0xcc, 0x80);
const QColor kCritical(0xef, 0x9a, 0x9a);

bool knownVoltage(double v) { return std::isfinite(v) && v > 0.0; }

} // namespace

SwarmTableModel::SwarmTableModel(QObject *parent) : QAbstractTableModel(parent) {}

void SwarmTableModel::setDrones(const std::vector<mission::DroneEntry> &drones)
{
    beginResetModel();
    m_drones = drones;
    m_enabled.assign(drones.size(), true);
    m_snapshot = engine::EngineSnapshot{};
    m_snapshot.drones.resize(drones.size());
    m_snapshot.telemetry.resize(drones.size());
    endResetModel();
    emit enabledChanged();
}

void SwarmTableModel::setSnapshot(const engine::EngineSnapshot &snapshot)
{
    if (snapshot.drones.size() != m_drones.size())
        return; // a snapshot of another session, before setDrones
    m_snapshot = snapshot;
    if (!m_drones.empty())
        emit dataChanged(index(0, State), index(rowCount() - 1, FormationError));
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

std::optional<double> SwarmTableModel::formationError(int row) const
{
    const engine::DroneSample &d = m_snapshot.drones[static_cast<std::size_t>(row)];
    if (!engine::isAirborne(d.state) || !d.estimate.valid)
        return std::nullopt;
    return (d.estimate.position - d.referencePosition).norm();
}

QVariant SwarmTableModel::display(int row, int column) const
{
    const auto r = static_cast<std::size_t>(row);
    const engine::DroneSample &d = m_snapshot.drones[r];
    const engine::DroneTelemetry &tm = m_snapshot.telemetry[r];
    switch (column) {
    case Name: return m_drones[r].name;
    case State: return stateCellText(d.state);
    case Supervisor: return supervisor(r).summaryText();
    case Battery: return knownVoltage(tm.batteryVoltage) ? QStringLiteral("%1 V").arg(tm.batteryVoltage, 0, 'f', 2) : QStringLiteral("–");
    case Link: return d.state == engine::FlightState::Idle ? QStringLiteral("–") : QStringLiteral("%1 %").arg(tm.linkQuality, 0, 'f', 0);
    case Tracked: return d.tracked ? QStringLiteral("yes") : QStringLiteral("NO");
    case FormationError: {
        const std::optional<double> e = formationError(row);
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
    case State: return QBrush(stateCellColour(d.state));
    case Supervisor: {
        const QColor c = supervisorColour(supervisor(r));
        return c.isValid() ? QBrush(c) : QVariant();
    }
    case Battery:
        if (!knownVoltage(tm.batteryVoltage))
            return {};
        return tm.batteryVoltage < 3.2 ? QBrush(kCritical) : tm.batteryVoltage < kBatteryWarning ? QBrush(kWarning) : QVariant();
    case Link:
        return d.state != engine::FlightState::Idle && tm.linkQuality < kLinkWarning ? QBrush(kWarning) : QVariant();
    case Tracked: return d.tracked ? QVariant() : QBrush(kCritical);
    case FormationError: {
        const std::optional<double> e = formationError(row);
        return e && d.state == engine::FlightState::InFormation && *e > kFormationThreshold ? QBrush(kWarning) : QVariant();
    }
    default: return {};
    }
}

QVariant SwarmTableModel::toolTip(int row, int column) const
{
    const auto r = static_cast<std::size_t>(row);
    switch (column) {
    case Fly:
        return engine::isAirborne(m_snapshot.drones[r].state)
            ? QStringLiteral("%1 is flying; it can be left out only on the ground.").arg(m_drones[r].name)
            : QStringLiteral("Ticked: %1 takes off with the swarm. Unticked: it stays on the ground.").arg(m_drones[r].name);
    case Supervisor:
        return QStringLiteral("The firmware supervisor (supervisor.info): \"locked\" after an emergency stop until the drone is "
                              "restarted (Restart); \"unknown\" when its firmware does not report it.");
    case Battery: return QStringLiteral("Battery voltage (pm.vbat). Below %1 V: warning; the engine lands a drone below 3.2 V.").arg(kBatteryWarning);
    case Link: return QStringLiteral("Share of recent radio packets the drone acknowledged.");
    case Tracked: return QStringLiteral("A motion-capture pose arrived within the mocap timeout.");
    case FormationError: return QStringLiteral("Distance from the drone's estimate to its reference; orange above %1 cm in formation.").arg(kFormationThreshold * 100.0);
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
        if (column == Battery || column == Link || column == FormationError || column == RigidBody)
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
        case FormationError: return QStringLiteral("Formation error");
        case Uri: return QStringLiteral("Radio URI");
        case RigidBody: return QStringLiteral("Body");
        default: return {};
        }
    }
    if (role == Qt::ToolTipRole) {
        if (section == Fly)
            return QStringLiteral("Ticked drones take off with the swarm; change it while they are on the ground.");
        return rowCount() > 0 ? toolTip(0, section) : QVariant();
    }
    return {};
}

} // namespace swarm::ui
