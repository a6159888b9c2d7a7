#pragma once

#include <QWidget>

class QComboBox;
class QLineEdit;
class QTableView;

namespace swarm::ui {

class EventLogModel;
class EventLogFilter;

/// The event log: a table of the session's events, a text filter (any column) and a kind filter
/// (state, command, safety, mission). It follows new events while scrolled to the bottom.
class EventLogView : public QWidget
{
    Q_OBJECT

public:
    explicit EventLogView(EventLogModel &model, QWidget *parent = nullptr);

    QTableView *table() const { return m_table; }
    /// Rows that pass the filters.
    int visibleRows() const;

private:
    EventLogModel &m_model;
    EventLogFilter *m_filter;
    QLineEdit *m_text;
    QComboBox *m_kind;
    QTableView *m_table;
    bool m_following = true;
};

} // namespace swarm::ui
