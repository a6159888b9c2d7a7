#pragma once

#include <QWidget>

#include <vector>

class QPushButton;
class QTableView;

namespace swarm::ui {

class SwarmTableModel;

/// The swarm table and its per-drone commands: take off, land and emergency stop the selected
/// drones, from the buttons under the table or a row's context menu. Which drones fly at all is
/// the table's "Fly" checkbox.
class SwarmPanel : public QWidget
{
    Q_OBJECT

public:
    explicit SwarmPanel(SwarmTableModel &model, QWidget *parent = nullptr);

    QTableView *table() const { return m_table; }
    /// Rows selected in the table, ascending.
    std::vector<int> selectedDrones() const;

signals:
    void takeOffRequested(const std::vector<int> &drones);
    void landRequested(const std::vector<int> &drones);
    void emergencyStopRequested(const std::vector<int> &drones);

private:
    void showContextMenu(const QPoint &at);
    /// Enables the selection buttons by the selected drones' states.
    void updateButtons();
    /// The table is at least tall enough for every drone (up to kRowsAlwaysShown): a drone the
    /// operator cannot see is a drone they cannot stop by name.
    void fitRows();

    static constexpr int kRowsAlwaysShown = 8;

    SwarmTableModel &m_model;
    QTableView *m_table;
    QPushButton *m_takeOff, *m_land, *m_stop;
};

} // namespace swarm::ui
