#include "main/SwarmPanel.h"

#include "main/FlightPreconditions.h"
#include "main/SwarmTableModel.h"

#include <QAction>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QMenu>
#include <QPushButton>
#include <QTableView>
#include <QVBoxLayout>

#include <algorithm>

namespace swarm::ui {

SwarmPanel::SwarmPanel(SwarmTableModel &model, QWidget *parent) : QWidget(parent), m_model(model)
{
    setObjectName(QStringLiteral("swarmPanel"));
    m_table = new QTableView(this);
    m_table->setObjectName(QStringLiteral("swarmTable"));
    m_table->setModel(&m_model);
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_table->setSelectionMode(QAbstractItemView::ExtendedSelection);
    m_table->setContextMenuPolicy(Qt::CustomContextMenu);
    m_table->verticalHeader()->hide();
    m_table->verticalHeader()->setDefaultSectionSize(m_table->fontMetrics().height() + 10);
    m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_table->horizontalHeader()->setStretchLastSection(true);
    m_table->setAlternatingRowColors(true);

    const auto state = [this](int d) { return m_model.state(d); };
    m_arm = addCommand(QStringLiteral("Arm selected"), QStringLiteral("armSelectedAction"), {},
        QStringLiteral("Ask the selected drones on the ground to arm their motors; the firmware may refuse, the event log says why."),
        QStringLiteral("no selected drone is on the ground and connected"), [state](int d) { return canArm(state(d)); },
        &SwarmPanel::armRequested);
    m_disarm = addCommand(QStringLiteral("Disarm selected"), QStringLiteral("disarmSelectedAction"), {},
        QStringLiteral("Disarm the selected drones on the ground; this ends their authorisation."),
        QStringLiteral("no selected drone is on the ground and connected"), [state](int d) { return canArm(state(d)); },
        &SwarmPanel::disarmRequested);
    m_takeOff = addCommand(QStringLiteral("Take off selected"), QStringLiteral("takeOffSelectedAction"), {},
        QStringLiteral("The selected authorised drones climb to the take-off height."),
        QStringLiteral("no selected drone is on the ground and authorised (pre-flight checklist, Authorise)"),
        [this, state](int d) { return canTakeOff(state(d)) && m_model.authorised(d); }, &SwarmPanel::takeOffRequested);
    // The abort levels on the selection: Ctrl+Alt with the letters of the all-drones keys
    // (Skybrush puts its selection commands on Mod+Alt chords too; docs/gui.md).
    m_hold = addCommand(QStringLiteral("Hold selected"), QStringLiteral("holdSelectedAction"), QKeySequence(Qt::CTRL | Qt::ALT | Qt::Key_H),
        QStringLiteral("The selected drones leave the formation and hover where they are."),
        QStringLiteral("no selected drone is taking off or in formation"), [state](int d) { return canHold(state(d)); },
        &SwarmPanel::holdRequested);
    m_land = addCommand(QStringLiteral("Land selected"), QStringLiteral("landSelectedAction"), QKeySequence(Qt::CTRL | Qt::ALT | Qt::Key_L),
        QStringLiteral("The selected drones that fly descend and switch off."), QStringLiteral("no selected drone is flying"),
        [state](int d) { return canLand(state(d)); }, &SwarmPanel::landRequested);
    m_stop = addCommand(QStringLiteral("Stop selected"), QStringLiteral("stopSelectedAction"), QKeySequence(Qt::CTRL | Qt::ALT | Qt::Key_S),
        QStringLiteral("The selected drones' motors off now: they fall. Not locked: no restart needed."),
        QStringLiteral("no selected drone is in the air"), [state](int d) { return canStop(state(d)); }, &SwarmPanel::stopRequested);
    m_restart = addCommand(QStringLiteral("Restart selected"), QStringLiteral("restartSelectedAction"), QKeySequence(Qt::CTRL | Qt::ALT | Qt::Key_B),
        QStringLiteral("Reboot the selected drones over the radio (clears a locked supervisor); they connect again by themselves."),
        QStringLiteral("no selected drone is down and connected (on the ground, stopped, crashed)"),
        [state](int d) { return canRestart(state(d)); }, &SwarmPanel::restartRequested);
    for (QAction *action : actions())
        addAction(action);

    auto *buttons = new QHBoxLayout;
    buttons->addWidget(makeButton(m_arm, QStringLiteral("armSelectedButton")));
    buttons->addWidget(makeButton(m_disarm, QStringLiteral("disarmSelectedButton")));
    buttons->addWidget(makeButton(m_takeOff, QStringLiteral("takeOffSelectedButton")));
    buttons->addWidget(makeButton(m_hold, QStringLiteral("holdSelectedButton")));
    buttons->addWidget(makeButton(m_land, QStringLiteral("landSelectedButton")));
    // Stop kept apart from the routine actions (mavlink/qgroundcontrol#3024), restart after it.
    buttons->addStretch(1);
    QPushButton *stop = makeButton(m_stop, QStringLiteral("stopSelectedButton"));
    stop->setStyleSheet(QStringLiteral("QPushButton:enabled { color: #b71c1c; font-weight: bold; }"));
    buttons->addWidget(stop);
    buttons->addWidget(makeButton(m_restart, QStringLiteral("restartSelectedButton")));
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_table);
    layout->addLayout(buttons);

    connect(m_table, &QWidget::customContextMenuRequested, this, &SwarmPanel::showContextMenu);
    connect(m_table->selectionModel(), &QItemSelectionModel::selectionChanged, this, &SwarmPanel::updateButtons);
    connect(&m_model, &QAbstractItemModel::dataChanged, this, &SwarmPanel::updateButtons);
    connect(&m_model, &QAbstractItemModel::modelReset, this, &SwarmPanel::updateButtons);
    connect(&m_model, &QAbstractItemModel::modelReset, this, &SwarmPanel::fitRows);
    updateButtons();
    fitRows();
}

QAction *SwarmPanel::addCommand(const QString &text, const QString &objectName, const QKeySequence &key, const QString &whatItDoes,
    const QString &whyNot, std::function<bool(int)> applies, void (SwarmPanel::*signal)(const std::vector<int> &))
{
    auto *action = new QAction(text, this);
    action->setObjectName(objectName);
    if (!key.isEmpty()) {
        action->setShortcut(key);
        action->setShortcutContext(Qt::WindowShortcut);
        action->setAutoRepeat(false);
    }
    connect(action, &QAction::triggered, this, [this, applies, signal] {
        // Only the drones it applies to: a stop of a drone on the ground would be refused noisily.
        if (const std::vector<int> drones = applicable(applies); !drones.empty())
            emit(this->*signal)(drones);
    });
    m_commands.push_back({action, std::move(applies), whatItDoes, whyNot});
    return action;
}

QPushButton *SwarmPanel::makeButton(QAction *action, const QString &objectName)
{
    auto *button = new QPushButton(action->text(), this);
    button->setObjectName(objectName);
    // The button mirrors its action: enabled together, the same tooltip.
    const auto mirror = [button, action] {
        button->setEnabled(action->isEnabled());
        button->setToolTip(action->toolTip());
    };
    connect(action, &QAction::changed, button, mirror);
    connect(button, &QPushButton::clicked, action, &QAction::trigger);
    mirror();
    return button;
}

std::vector<int> SwarmPanel::selectedDrones() const
{
    std::vector<int> drones;
    for (const QModelIndex &row : m_table->selectionModel()->selectedRows())
        drones.push_back(row.row());
    std::sort(drones.begin(), drones.end());
    return drones;
}

std::vector<int> SwarmPanel::applicable(const std::function<bool(int)> &applies) const
{
    std::vector<int> drones = selectedDrones();
    std::erase_if(drones, [&](int d) { return !applies(d); });
    return drones;
}

void SwarmPanel::updateButtons()
{
    const bool none = selectedDrones().empty();
    for (const SelectionCommand &c : m_commands) {
        const bool on = !applicable(c.applies).empty();
        c.action->setEnabled(on);
        const QString keys = c.action->shortcut().isEmpty() ? QString()
                                                            : QStringLiteral(" (%1)").arg(c.action->shortcut().toString(QKeySequence::NativeText));
        c.action->setToolTip(none ? QStringLiteral("Select drones in the table first.")
                : on              ? c.whatItDoes + keys
                                  : QStringLiteral("Not now: %1.").arg(c.whyNot));
    }
}

void SwarmPanel::fitRows()
{
    const int rows = std::clamp(m_model.rowCount(), 1, kRowsAlwaysShown);
    const int height = m_table->horizontalHeader()->sizeHint().height() + rows * m_table->verticalHeader()->defaultSectionSize()
        + 2 * m_table->frameWidth() + 2;
    m_table->setMinimumHeight(height);
}

void SwarmPanel::showContextMenu(const QPoint &at)
{
    const QModelIndex index = m_table->indexAt(at);
    if (!index.isValid())
        return;
    const int drone = index.row();
    const QString name = m_model.names().value(drone);
    QMenu menu(this);
    std::vector<std::pair<QAction *, const SelectionCommand *>> entries;
    for (const SelectionCommand &c : m_commands) {
        QString text = c.action->text();
        QAction *entry = menu.addAction(text.replace(QStringLiteral("selected"), name));
        entry->setEnabled(c.applies(drone));
        entries.emplace_back(entry, &c);
    }
    menu.addSeparator();
    QAction *emergency = menu.addAction(QStringLiteral("Emergency stop %1 (locks it: restart needed)").arg(name));
    QAction *chosen = menu.exec(m_table->viewport()->mapToGlobal(at));
    if (chosen == emergency) {
        emit emergencyStopRequested({drone});
        return;
    }
    for (const auto &[entry, command] : entries) {
        if (entry != chosen)
            continue;
        // The context menu acts on the clicked row, whatever else is selected.
        m_table->selectRow(drone);
        command->action->trigger();
    }
}

} // namespace swarm::ui
