#pragma once

#include "engine/EngineSnapshot.h"
#include "main/BatteryHealth.h"
#include "main/FormationConvergence.h"
#include "mission/Mission.h"

#include <QAbstractTableModel>
#include <QStringList>

#include <vector>

namespace swarm::ui {

/// One row per drone of the session: whether it flies this time, its flight state ("converging"
/// until a drone the formation controller flies is within the metrics' formation threshold,
/// FormationConvergence), its firmware supervisor's state (supervisor.info, "unknown" until
/// reported), battery (charge and hover time left, BatteryHealth), link (quality, loss, retries),
/// tracking and the distance to its present target from the latest snapshot, and where it is
/// configured (radio URI, rigid body). The "Fly" checkbox can change only on the ground.
class SwarmTableModel : public QAbstractTableModel
{
    Q_OBJECT

public:
    enum Column { Fly, Name, State, Supervisor, Battery, Link, Tracked, TargetError, RigidBody, Uri, ColumnCount };

    /// [%] link quality below this is a warning: cflib's link quality counts retransmissions, so
    /// 80 % means two retries per packet on average.
    static constexpr double kLinkWarning = 80.0;

    explicit SwarmTableModel(QObject *parent = nullptr);

    /// A new session: its drones, every one enabled, and the mission's battery and link limits.
    void setMission(const mission::Mission &mission);
    void setSnapshot(const engine::EngineSnapshot &snapshot);
    const engine::EngineSnapshot &snapshot() const { return m_snapshot; }

    QStringList names() const;
    std::vector<bool> enabledMask() const { return m_enabled; }
    /// The enabled drones' indices: what take-off commands lift.
    std::vector<int> enabledDrones() const;
    void setDroneEnabled(int drone, bool enabled);
    engine::FlightState state(int drone) const;
    /// Flown by the formation controller and within the formation threshold.
    bool inFormation(int drone) const { return m_convergence.arrived(static_cast<std::size_t>(drone)); }
    std::optional<BatteryReading> battery(int drone) const;
    radio::SupervisorInfo supervisor(std::size_t drone) const;
    /// The operator authorised its next take-off (AuthoriseCommand) and it passed its check.
    bool authorised(int drone) const;

    int rowCount(const QModelIndex &parent = {}) const override;
    int columnCount(const QModelIndex &parent = {}) const override;
    QVariant data(const QModelIndex &index, int role = Qt::DisplayRole) const override;
    bool setData(const QModelIndex &index, const QVariant &value, int role = Qt::EditRole) override;
    Qt::ItemFlags flags(const QModelIndex &index) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

signals:
    void enabledChanged();

private:
    QVariant display(int row, int column) const;
    QVariant background(int row, int column) const;
    QVariant toolTip(int row, int column) const;
    QString linkText(int row) const;
    QString linkDetails(int row) const;

    std::vector<mission::DroneEntry> m_drones;
    std::vector<bool> m_enabled;
    engine::EngineSnapshot m_snapshot;
    FormationConvergence m_convergence;
    BatteryHealth m_battery;
    double m_minAckRate = engine::PreflightSettings{}.minAckRate;
};

} // namespace swarm::ui
