#pragma once

#include "engine/EngineSnapshot.h"
#include "mission/DroneEntry.h"

#include <QAbstractTableModel>
#include <QStringList>

#include <vector>

namespace swarm::ui {

/// One row per drone of the session: whether it flies this time, its flight state, its firmware
/// supervisor's state (supervisor.info, "unknown" until reported), battery,
/// link, tracking and formation error from the latest snapshot, and where it is configured
/// (radio URI, rigid body). The "Fly" checkbox can change only while the drone is on the ground.
class SwarmTableModel : public QAbstractTableModel
{
    Q_OBJECT

public:
    enum Column { Fly, Name, State, Supervisor, Battery, Link, Tracked, FormationError, RigidBody, Uri, ColumnCount };

    /// A drone's formation error above this is shown as a warning: the metrics' "in formation"
    /// threshold (docs/metrics.md).
    static constexpr double kFormationThreshold = 0.05; ///< m
    static constexpr double kBatteryWarning = 3.5;      ///< V; the engine lands a drone below 3.2 V
    static constexpr double kLinkWarning = 80.0;        ///< % of packets acked

    explicit SwarmTableModel(QObject *parent = nullptr);

    /// A new session: its drones, every one enabled.
    void setDrones(const std::vector<mission::DroneEntry> &drones);
    void setSnapshot(const engine::EngineSnapshot &snapshot);

    QStringList names() const;
    std::vector<bool> enabledMask() const { return m_enabled; }
    /// The enabled drones' indices: what take-off commands lift.
    std::vector<int> enabledDrones() const;
    void setDroneEnabled(int drone, bool enabled);
    engine::FlightState state(int drone) const;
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
    /// m; none while the drone is on the ground (its reference is meaningless there).
    std::optional<double> formationError(int row) const;

    std::vector<mission::DroneEntry> m_drones;
    std::vector<bool> m_enabled;
    engine::EngineSnapshot m_snapshot;
};

} // namespace swarm::ui
