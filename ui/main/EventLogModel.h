#pragma once

#include "engine/EngineObserver.h"

#include <QAbstractTableModel>
#include <QStringList>

#include <deque>

namespace swarm::ui {

/// Every engine event of the session, oldest first: time, drone, kind, message. Bounded, so a
/// long session cannot grow it without limit (the run store keeps every event anyway).
class EventLogModel : public QAbstractTableModel
{
    Q_OBJECT

public:
    enum Column { Time, Drone, Kind, Message, ColumnCount };
    static constexpr int kKindRole = Qt::UserRole + 1; ///< the full dotted kind ("safety.geofence")
    static constexpr std::size_t kMaxEvents = 20000;

    explicit EventLogModel(QObject *parent = nullptr);

    /// A new session: its drone names, no events.
    void reset(QStringList droneNames);
    void append(const std::vector<engine::EngineEvent> &events);
    const engine::EngineEvent &event(int row) const { return m_events.at(static_cast<std::size_t>(row)); }

    int rowCount(const QModelIndex &parent = {}) const override;
    int columnCount(const QModelIndex &parent = {}) const override;
    QVariant data(const QModelIndex &index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

    /// "safety.geofence" -> "safety": the category the kind filter offers.
    static QString category(const QString &kind);

private:
    QString droneName(int drone) const;

    QStringList m_names;
    std::deque<engine::EngineEvent> m_events;
};

} // namespace swarm::ui
