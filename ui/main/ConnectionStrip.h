#pragma once

#include "engine/EngineSnapshot.h"
#include "main/BatteryHealth.h"
#include "main/LoopRate.h"
#include "mission/Mission.h"

#include <QStringList>
#include <QWidget>

class QComboBox;
class QLabel;

namespace swarm::ui {

/// The strip along the top of the window (cfclient's connection bar): which backend flies the
/// swarm, and at a glance whether the inputs and outputs are healthy: motion capture, the
/// control loop, the radio links and batteries, and where the flight is recorded.
class ConnectionStrip : public QWidget
{
    Q_OBJECT

public:
    explicit ConnectionStrip(QWidget *parent = nullptr);

    /// A new session: its mission (mocap rate, drone count), run store and run.
    void setSession(const mission::Mission &mission, const QString &databasePath, qint64 runId);
    /// The session ended: the recording closed, the engine stopped.
    void setStopped(qint64 runId);
    void setSnapshot(const engine::EngineSnapshot &snapshot);

    /// Shows the backend that flies (no signal).
    void setHardware(bool hardware);
    /// The backend can change only on the ground; `why` is the tooltip when it cannot.
    void setBackendChangeAllowed(bool allowed, const QString &why);

signals:
    /// "Setup…": the mocap server, the radios, and the drones they cover.
    void hardwareSetupRequested();
    /// The operator picked the other backend.
    void backendRequested(bool hardware);

private:
    QLabel *addField(const QString &title, const QString &objectName, const QString &toolTip);

    QComboBox *m_backend;
    QString m_backendToolTip;
    QLabel *m_mocap, *m_loop, *m_links, *m_battery, *m_recording;
    double m_mocapRate = 0.0;
    double m_minAckRate = 0.0;
    QStringList m_names;
    BatteryHealth m_batteries;
    LoopRate m_loopRate;
    QString m_databasePath;
};

} // namespace swarm::ui
