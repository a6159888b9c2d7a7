#pragma once

#include "mission/Mission.h"

#include <QDialog>

class QLabel;
class QTableWidget;

namespace swarm::ui {

class MocapServerPanel;
class RadioScanPanel;

/// The hardware side of the connection strip ("Setup…" next to the backend): where the mocap server is, which radios this PC
/// has, and whether the mission's drones are covered (each drone's dongle found, its rigid body
/// streamed). Not modal: the emergency stop stays one click away. The mocap settings persist
/// (QSettings, group "hardware").
class HardwareSetupDialog : public QDialog
{
    Q_OBJECT

public:
    explicit HardwareSetupDialog(const mission::Mission &mission, QWidget *parent = nullptr);
    ~HardwareSetupDialog() override;

    MocapServerPanel *mocap() const { return m_mocap; }
    RadioScanPanel *radios() const { return m_radios; }

private:
    void updateDrones();
    void saveSettings() const;

    std::vector<mission::DroneEntry> m_drones;
    MocapServerPanel *m_mocap;
    RadioScanPanel *m_radios;
    QTableWidget *m_droneTable;
};

} // namespace swarm::ui
