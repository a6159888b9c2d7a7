#include "main/EventLogModel.h"

#include <QBrush>
#include <QFont>

namespace swarm::ui {

EventLogModel::EventLogModel(QObject *parent) : QAbstractTableModel(parent) {}

void EventLogModel::reset(QStringList droneNames)
{
    beginResetModel();
    m_names = std::move(droneNames);
    m_events.clear();
    endResetModel();
}

void EventLogModel::append(const std::vector<engine::EngineEvent> &events)
{
    if (events.empty())
        return;
    // Drop the oldest first, in one block, so the view sees two changes per batch at most.
    const std::size_t total = m_events.size() + events.size();
    if (total > kMaxEvents) {
        const std::size_t drop = std::min(m_events.size(), total - kMaxEvents);
        if (drop > 0) {
            beginRemoveRows({}, 0, static_cast<int>(drop) - 1);
            m_events.erase(m_events.begin(), m_events.begin() + static_cast<std::ptrdiff_t>(drop));
            endRemoveRows();
        }
    }
    const std::size_t keep = std::min(events.size(), kMaxEvents);
    const int first = rowCount();
    beginInsertRows({}, first, first + static_cast<int>(keep) - 1);
    m_events.insert(m_events.end(), events.end() - static_cast<std::ptrdiff_t>(keep), events.end());
    endInsertRows();
}

int EventLogModel::rowCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : static_cast<int>(m_events.size());
}

int EventLogModel::columnCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : ColumnCount;
}

QString EventLogModel::category(const QString &kind)
{
    const qsizetype dot = kind.indexOf(QLatin1Char('.'));
    return dot < 0 ? kind : kind.left(dot);
}

QString EventLogModel::droneName(int drone) const
{
    if (drone < 0)
        return QStringLiteral("swarm");
    return m_names.value(drone, QStringLiteral("#%1").arg(drone));
}

QVariant EventLogModel::data(const QModelIndex &index, int role) const
{
    if (!index.isValid() || index.row() >= rowCount())
        return {};
    const engine::EngineEvent &e = m_events[static_cast<std::size_t>(index.row())];
    const bool safety = category(e.kind) == QLatin1String("safety");
    const bool refused = e.kind == QLatin1String("command.refused");
    switch (role) {
    case Qt::DisplayRole:
        switch (index.column()) {
        case Time: return QStringLiteral("%1 s").arg(e.t, 0, 'f', 2);
        case Drone: return droneName(e.drone);
        case Kind: return e.kind;
        case Message: return e.message;
        default: return {};
        }
    case Qt::ToolTipRole: return index.column() == Message ? e.message : QVariant();
    case kKindRole: return e.kind;
    // Safety rules firing must stand out from the stream of state changes; a refused command
    // is the operator's to read too.
    case Qt::BackgroundRole:
        if (safety)
            return QBrush(QColor(0xff, 0xcd, 0xd2));
        if (refused)
            return QBrush(QColor(0xff, 0xf3, 0xc4));
        return {};
    case Qt::ForegroundRole: return safety || refused ? QBrush(Qt::black) : QVariant();
    case Qt::FontRole:
        if (safety) {
            QFont bold;
            bold.setBold(true);
            return bold;
        }
        return {};
    case Qt::TextAlignmentRole:
        return index.column() == Time ? QVariant::fromValue(Qt::AlignRight | Qt::AlignVCenter) : QVariant();
    default: return {};
    }
}

QVariant EventLogModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
        return {};
    switch (section) {
    case Time: return QStringLiteral("Time");
    case Drone: return QStringLiteral("Drone");
    case Kind: return QStringLiteral("Kind");
    case Message: return QStringLiteral("Message");
    default: return {};
    }
}

} // namespace swarm::ui
