#include "main/EventLogModel.h"

#include <QBrush>
#include <QFont>

namespace swarm::ui {

EventLogModel::EventLogModel(QObject *parent) : QAbstractTableModel(parent) {}

void EventLogModel::startSession(QStringList droneNames, const QString &separator)
{
    m_names = std::move(droneNames);
    if (m_rows.empty())
        return;
    Row row;
    row.event.message = separator;
    row.separator = true;
    std::vector<Row> rows;
    rows.push_back(std::move(row));
    appendRows(std::move(rows));
}

void EventLogModel::append(const std::vector<engine::EngineEvent> &events)
{
    std::vector<Row> rows;
    rows.reserve(events.size());
    for (const engine::EngineEvent &e : events)
        rows.push_back({e, droneName(e.drone)});
    appendRows(std::move(rows));
}

void EventLogModel::appendRows(std::vector<Row> rows)
{
    if (rows.empty())
        return;
    // Drop the oldest first, in one block, so the view sees two changes per batch at most.
    const std::size_t total = m_rows.size() + rows.size();
    if (total > kMaxEvents) {
        const std::size_t drop = std::min(m_rows.size(), total - kMaxEvents);
        if (drop > 0) {
            beginRemoveRows({}, 0, static_cast<int>(drop) - 1);
            m_rows.erase(m_rows.begin(), m_rows.begin() + static_cast<std::ptrdiff_t>(drop));
            endRemoveRows();
        }
    }
    const std::size_t keep = std::min(rows.size(), kMaxEvents);
    const int first = rowCount();
    beginInsertRows({}, first, first + static_cast<int>(keep) - 1);
    m_rows.insert(m_rows.end(), std::make_move_iterator(rows.end() - static_cast<std::ptrdiff_t>(keep)),
        std::make_move_iterator(rows.end()));
    endInsertRows();
}

int EventLogModel::rowCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : static_cast<int>(m_rows.size());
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
    const Row &row = m_rows[static_cast<std::size_t>(index.row())];
    const engine::EngineEvent &e = row.event;
    if (row.separator)
        return separatorData(index, role, e.message);
    const bool safety = category(e.kind) == QLatin1String("safety");
    const bool refused = e.kind == QLatin1String("command.refused");
    switch (role) {
    case Qt::DisplayRole:
        switch (index.column()) {
        case Time: return QStringLiteral("%1 s").arg(e.t, 0, 'f', 2);
        case Drone: return row.drone;
        case Kind: return e.kind;
        case Message: return e.message;
        default: return {};
        }
    case Qt::ToolTipRole: return index.column() == Message ? e.message : QVariant();
    case kKindRole: return e.kind;
    case kSeparatorRole: return false;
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

QVariant EventLogModel::separatorData(const QModelIndex &index, int role, const QString &text)
{
    switch (role) {
    case Qt::DisplayRole: return index.column() == Message ? text : QVariant();
    case kSeparatorRole: return true;
    case Qt::BackgroundRole: return QBrush(QColor(0xe0, 0xe0, 0xe0));
    case Qt::ForegroundRole: return QBrush(Qt::black);
    case Qt::FontRole: {
        QFont bold;
        bold.setBold(true);
        return bold;
    }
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
