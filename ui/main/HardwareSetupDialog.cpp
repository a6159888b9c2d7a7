#include "main/HardwareSetupDialog.h"

#include "main/HardwareSettings.h"
#include "main/MocapServerPanel.h"
#include "main/RadioScanPanel.h"

#include <QDialogButtonBox>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>

namespace swarm::ui {

namespace {

enum DroneColumn { Drone, Uri, Dongle, Body, DroneColumnCount };

QTableWidgetItem *droneCell(const QString &text, bool bad = false)
{
    auto *cell = new QTableWidgetItem(text);
    if (bad)
        cell->setForeground(QColor(0xc6, 0x28, 0x28));
    return cell;
}

} // namespace

HardwareSetupDialog::HardwareSetupDialog(const mission::Mission &mission, QWidget *parent)
    : QDialog(parent), m_drones(mission.drones), m_mocap(new MocapServerPanel(this)), m_radios(new RadioScanPanel(this))
{
    setObjectName(QStringLiteral("hardwareSetupDialog"));
    setWindowTitle(QStringLiteral("Hardware setup"));
    setModal(false);
    m_mocap->setSettings(loadMocapSettings());

    m_droneTable = new QTableWidget(static_cast<int>(m_drones.size()), DroneColumnCount, this);
    m_droneTable->setObjectName(QStringLiteral("hardwareDroneTable"));
    m_droneTable->setHorizontalHeaderLabels(
        {QStringLiteral("Drone"), QStringLiteral("Radio URI"), QStringLiteral("Dongle"), QStringLiteral("Rigid body")});
    m_droneTable->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_droneTable->horizontalHeader()->setStretchLastSection(true);
    m_droneTable->verticalHeader()->hide();
    m_droneTable->setEditTriggers(QAbstractItemView::NoEditTriggers);

    auto *note = new QLabel(QStringLiteral(
        "<b>To fly these drones</b>, pick <i>Hardware</i> in the backend list: a new run over the Crazyradios, "
        "positions from this Motive server, the same engine and safety rules as the simulation. Until a flight "
        "with real drones has been logged, treat it as untried: the driver and the NatNet client are tested "
        "against emulated dongles and an emulated Motive only."));
    note->setObjectName(QStringLiteral("hardwareFlyNote"));
    note->setWordWrap(true);
    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::close);

    auto *layout = new QVBoxLayout(this);
    layout->addWidget(m_mocap);
    layout->addWidget(m_radios);
    auto *dronesTitle = new QLabel(QStringLiteral("<b>The mission's drones</b>"), this);
    layout->addWidget(dronesTitle);
    layout->addWidget(m_droneTable, 1);
    layout->addWidget(note);
    layout->addWidget(buttons);

    connect(m_mocap, &MocapServerPanel::testFinished, this, [this] {
        saveSettings();
        updateDrones();
    });
    connect(m_radios, &RadioScanPanel::scanFinished, this, &HardwareSetupDialog::updateDrones);
    updateDrones();
    resize(760, 640);
}

HardwareSetupDialog::~HardwareSetupDialog()
{
    saveSettings();
}

void HardwareSetupDialog::updateDrones()
{
    const std::vector<int> &seen = m_mocap->seenBodies();
    for (std::size_t i = 0; i < m_drones.size(); ++i) {
        const mission::DroneEntry &d = m_drones[i];
        const int row = static_cast<int>(i);
        m_droneTable->setItem(row, Drone, droneCell(d.name));
        m_droneTable->setItem(row, Uri, droneCell(d.uri.toString()));
        if (!m_radios->scanned())
            m_droneTable->setItem(row, Dongle, droneCell(QStringLiteral("not scanned")));
        else if (d.uri.dongleIndex < m_radios->usableCount())
            m_droneTable->setItem(row, Dongle, droneCell(QStringLiteral("dongle %1 found").arg(d.uri.dongleIndex)));
        else
            m_droneTable->setItem(row, Dongle, droneCell(QStringLiteral("no dongle %1").arg(d.uri.dongleIndex), true));
        const bool streamed = std::find(seen.begin(), seen.end(), d.rigidBodyId) != seen.end();
        if (!m_mocap->testPassed())
            m_droneTable->setItem(row, Body, droneCell(QStringLiteral("%1 · not tested").arg(d.rigidBodyId)));
        else
            m_droneTable->setItem(row, Body, droneCell(QStringLiteral("%1 · %2").arg(d.rigidBodyId)
                                                      .arg(streamed ? QStringLiteral("streamed") : QStringLiteral("not streamed")),
                                                  !streamed));
    }
}

void HardwareSetupDialog::saveSettings() const
{
    saveMocapSettings(m_mocap->settings());
}

} // namespace swarm::ui
