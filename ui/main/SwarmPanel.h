#pragma once

#include <QWidget>

#include <functional>
#include <vector>

class QAction;
class QPushButton;
class QTableView;

namespace swarm::ui {

class SwarmTableModel;

/// The swarm table and its per-drone commands on the selected rows: arm, disarm, take off, the
/// abort levels hold, land and stop (keys Ctrl+Alt+H, Ctrl+Alt+L, Ctrl+Alt+S), and restart
/// (Ctrl+Alt+B); the buttons under
/// the table or a row's context menu, which also has the drone's emergency stop. Which drones fly
/// at all is the table's "Fly" checkbox.
class SwarmPanel : public QWidget
{
    Q_OBJECT

public:
    explicit SwarmPanel(SwarmTableModel &model, QWidget *parent = nullptr);

    QTableView *table() const { return m_table; }
    /// Rows selected in the table, ascending.
    std::vector<int> selectedDrones() const;
    /// The per-drone actions with their shortcuts, for the window (shortcuts of a window's actions
    /// work from every dock).
    std::vector<QAction *> actions() const { return {m_hold, m_land, m_stop, m_restart}; }

signals:
    void armRequested(const std::vector<int> &drones);
    void disarmRequested(const std::vector<int> &drones);
    void takeOffRequested(const std::vector<int> &drones);
    void holdRequested(const std::vector<int> &drones);
    void landRequested(const std::vector<int> &drones);
    void stopRequested(const std::vector<int> &drones);
    void restartRequested(const std::vector<int> &drones);
    void emergencyStopRequested(const std::vector<int> &drones);

private:
    /// One command on the selection: its action and to which drones it applies.
    struct SelectionCommand
    {
        QAction *action;
        std::function<bool(int drone)> applies;
        QString whatItDoes, whyNot;
    };

    QAction *addCommand(const QString &text, const QString &objectName, const QKeySequence &key, const QString &whatItDoes,
        const QString &whyNot, std::function<bool(int)> applies, void (SwarmPanel::*signal)(const std::vector<int> &));
    QPushButton *makeButton(QAction *action, const QString &objectName);
    void showContextMenu(const QPoint &at);
    /// Enables the selection's actions by the selected drones' states.
    void updateButtons();
    /// The table is at least tall enough for every drone (up to kRowsAlwaysShown): a drone the
    /// operator cannot see is a drone they cannot stop by name.
    void fitRows();
    /// The selected drones a command applies to (the engine would ignore or refuse the others).
    std::vector<int> applicable(const std::function<bool(int)> &applies) const;

    static constexpr int kRowsAlwaysShown = 8;

    SwarmTableModel &m_model;
    QTableView *m_table;
    std::vector<SelectionCommand> m_commands;
    QAction *m_arm, *m_disarm, *m_takeOff, *m_hold, *m_land, *m_stop, *m_restart;
};

} // namespace swarm::ui
