#pragma once

#include "engine/EngineObserver.h"

#include <QAbstractTableModel>
#include <QStringList>

#include <deque>

namespace swarm::ui {

/// Every engine event of the window's sessions, oldest first: time, drone, kind, message; each
/// new session (a restart, another mission) under a separator row ("— new run 3 —"), so what
/// led to a restart stays readable after it. Bounded, so a long session cannot grow it without
/// limit (the run store keeps every event anyway).
class EventLogModel : public QAbstractTableModel
{
    Q_OBJECT

public:
    enum Column { Time, Drone, Kind, Message, ColumnCount };
    static constexpr int kKindRole = Qt::UserRole + 1; ///< the full dotted kind ("safety.geofence")
    static constexpr int kSeparatorRole = Qt::UserRole + 2; ///< true on a new run's separator row
    static constexpr std::size_t kMaxEvents = 20000;

    explicit EventLogModel(QObject *parent = nullptr);

    /// A new session: its drone names name the events from now on; when earlier sessions left
    /// events, a separator row saying `separator` comes first.
    void startSession(QStringList droneNames, const QString &separator);
    void append(const std::vector<engine::EngineEvent> &events);

    int rowCount(const QModelIndex &parent = {}) const override;
    int columnCount(const QModelIndex &parent = {}) const override;
    QVariant data(const QModelIndex &index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

    /// "safety.geofence" -> "safety": the category the kind filter offers.
    static QString category(const QString &kind);

private:
    struct Row
    {
        engine::EngineEvent event;
        QString drone; ///< named when it arrived: a later session may name its drones otherwise
        bool separator = false;
    };
    QString droneName(int drone) const;
    static QVariant separatorData(const QModelIndex &index, int role, const QString &text);
    /// Appends `rows`, dropping the oldest beyond kMaxEvents.
    void appendRows(std::vector<Row> rows);

    QStringList m_names;
    std::deque<Row> m_rows;
};

} // namespace swarm::ui
