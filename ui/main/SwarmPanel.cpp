#include "main/SwarmPanel.h"

#include "main/FlightPreconditions.h"
#include "main/SwarmTableModel.h"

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

    m_takeOff = new QPushButton(QStringLiteral("Take off selected"), this);
    m_takeOff->setObjectName(QStringLiteral("takeOffSelectedButton"));
    m_land = new QPushButton(QStringLiteral("Land selected"), this);
    m_land->setObjectName(QStringLiteral("landSelectedButton"));
    m_stop = new QPushButton(QStringLiteral("Stop selected"), this);
    m_stop->setObjectName(QStringLiteral("stopSelectedButton"));
    m_stop->setToolTip(QStringLiteral("Stops the motors of the selected drones now (they fall)."));
    m_stop->setStyleSheet(QStringLiteral("QPushButton:enabled { color: #b71c1c; font-weight: bold; }"));

    auto *buttons = new QHBoxLayout;
    buttons->addWidget(m_takeOff);
    buttons->addWidget(m_land);
    // Kept apart from take off and land (operator UX §4.2: stop never next to the routine actions).
    buttons->addStretch(1);
    buttons->addWidget(m_stop);
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_table);
    layout->addLayout(buttons);

    connect(m_takeOff, &QPushButton::clicked, this, [this] { emit takeOffRequested(selectedDrones()); });
    connect(m_land, &QPushButton::clicked, this, [this] { emit landRequested(selectedDrones()); });
    connect(m_stop, &QPushButton::clicked, this, [this] { emit emergencyStopRequested(selectedDrones()); });
    connect(m_table, &QWidget::customContextMenuRequested, this, &SwarmPanel::showContextMenu);
    connect(m_table->selectionModel(), &QItemSelectionModel::selectionChanged, this, &SwarmPanel::updateButtons);
    connect(&m_model, &QAbstractItemModel::dataChanged, this, &SwarmPanel::updateButtons);
    connect(&m_model, &QAbstractItemModel::modelReset, this, &SwarmPanel::updateButtons);
    connect(&m_model, &QAbstractItemModel::modelReset, this, &SwarmPanel::fitRows);
    updateButtons();
    fitRows();
}

std::vector<int> SwarmPanel::selectedDrones() const
{
    std::vector<int> drones;
    for (const QModelIndex &row : m_table->selectionModel()->selectedRows())
        drones.push_back(row.row());
    std::sort(drones.begin(), drones.end());
    return drones;
}

void SwarmPanel::updateButtons()
{
    const std::vector<int> drones = selectedDrones();
    const auto anyIs = [&](bool (*test)(engine::FlightState)) {
        return std::any_of(drones.begin(), drones.end(), [&](int d) { return test(m_model.state(d)); });
    };
    const QString none = QStringLiteral("Select drones in the table first.");
    m_takeOff->setEnabled(anyIs(canTakeOff));
    m_takeOff->setToolTip(drones.empty() ? none
            : m_takeOff->isEnabled() ? QStringLiteral("The selected drones that are ready climb to the take-off height.")
                                     : QStringLiteral("Not now: no selected drone is ready or landed."));
    m_land->setEnabled(anyIs(canLand));
    m_land->setToolTip(drones.empty() ? none
            : m_land->isEnabled() ? QStringLiteral("The selected drones that fly descend and switch off.")
                                  : QStringLiteral("Not now: no selected drone is flying."));
    m_stop->setEnabled(!drones.empty());
    if (drones.empty())
        m_stop->setToolTip(none);
    else
        m_stop->setToolTip(QStringLiteral("Stops the motors of the selected drones now (they fall)."));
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
    const engine::FlightState state = m_model.state(drone);
    QMenu menu(this);
    QAction *takeOff = menu.addAction(QStringLiteral("Take off %1").arg(name));
    takeOff->setEnabled(canTakeOff(state));
    QAction *land = menu.addAction(QStringLiteral("Land %1").arg(name));
    land->setEnabled(canLand(state));
    menu.addSeparator();
    QAction *stop = menu.addAction(QStringLiteral("Emergency stop %1").arg(name));
    QAction *chosen = menu.exec(m_table->viewport()->mapToGlobal(at));
    if (chosen == takeOff)
        emit takeOffRequested({drone});
    else if (chosen == land)
        emit landRequested({drone});
    else if (chosen == stop)
        emit emergencyStopRequested({drone});
}

} // namespace swarm::ui
