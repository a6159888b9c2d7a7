#include "main/ConnectionStrip.h"

#include "main/SwarmTableModel.h"

#include <QComboBox>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace swarm::ui {

namespace {

/// Small grey headings over the values, dark enough to read on a light or a dark theme's grey.
const QString kHeadingStyle = QStringLiteral("color: #5f6368; font-size: 8pt;");

QString coloured(const QString &text, bool bad)
{
    return bad ? QStringLiteral("<span style=\"color:#c62828; font-weight:bold\">%1</span>").arg(text) : text;
}

} // namespace

ConnectionStrip::ConnectionStrip(QWidget *parent) : QWidget(parent)
{
    setObjectName(QStringLiteral("connectionStrip"));
    auto *layout = new QHBoxLayout(this);
    layout->setContentsMargins(6, 4, 6, 4);
    layout->setSpacing(10); // with the stop button the strip fits 1280 px

    auto *backendBox = new QVBoxLayout;
    auto *backendTitle = new QLabel(QStringLiteral("Backend"), this);
    backendTitle->setStyleSheet(kHeadingStyle);
    m_backend = new QComboBox(this);
    m_backend->setObjectName(QStringLiteral("backendCombo"));
    m_backend->addItem(QStringLiteral("Simulation"));
    m_backend->addItem(QStringLiteral("Hardware"));
    m_backendToolTip = QStringLiteral("Simulation: the simulated swarm, radio and motion capture. Hardware: the mission's "
                                      "Crazyflies over the Crazyradios, positions from the Motive server of Setup…");
    m_backend->setToolTip(m_backendToolTip);
    connect(m_backend, &QComboBox::activated, this, [this](int index) { emit backendRequested(index == 1); });
    auto *setup = new QToolButton(this); // compact: the strip fits a 1280 px wide window
    setup->setText(QStringLiteral("Setup…"));
    setup->setObjectName(QStringLiteral("hardwareSetupButton"));
    setup->setToolTip(QStringLiteral("Mocap server address and test, Crazyradio scan, and which of the mission's drones they cover."));
    connect(setup, &QToolButton::clicked, this, &ConnectionStrip::hardwareSetupRequested);
    auto *backendRow = new QHBoxLayout;
    backendRow->addWidget(m_backend);
    backendRow->addWidget(setup);
    backendBox->addWidget(backendTitle);
    backendBox->addLayout(backendRow);
    layout->addLayout(backendBox);

    m_mocap = addField(QStringLiteral("Motion capture"), QStringLiteral("mocapStatus"),
        QStringLiteral("Frame rate of the mocap system, drones tracked, and the age of the newest pose at the last tick (ms)."));
    m_loop = addField(QStringLiteral("Control loop"), QStringLiteral("loopStatus"),
        QStringLiteral("Measured rate of the engine's control loop (nominal 100 Hz) and the formation controller's time per tick."));
    m_links = addField(QStringLiteral("Radio links"), QStringLiteral("linkStatus"),
        QStringLiteral("Link quality (cflib: 100 % means no retransmissions) of the worst drone, and the most packets lost "
                       "of the last 100 by any drone."));
    m_battery = addField(QStringLiteral("Batteries"), QStringLiteral("batteryStatus"),
        QStringLiteral("The emptiest drone's state of charge and hovering time left, from pm.vbat and the battery model "
                       "(docs/simulation.md)."));
    m_recording = addField(QStringLiteral("Recording"), QStringLiteral("recordingStatus"), QString());
    layout->addStretch(1);
}

void ConnectionStrip::setHardware(bool hardware)
{
    const QSignalBlocker quiet(m_backend);
    m_backend->setCurrentIndex(hardware ? 1 : 0);
}

void ConnectionStrip::setBackendChangeAllowed(bool allowed, const QString &why)
{
    m_backend->setEnabled(allowed);
    m_backend->setToolTip(allowed ? m_backendToolTip : why);
}

QLabel *ConnectionStrip::addField(const QString &title, const QString &objectName, const QString &toolTip)
{
    auto *box = new QVBoxLayout;
    box->setSpacing(1);
    auto *heading = new QLabel(title, this);
    heading->setStyleSheet(kHeadingStyle);
    auto *value = new QLabel(QStringLiteral("–"), this);
    value->setObjectName(objectName);
    value->setTextFormat(Qt::RichText);
    value->setToolTip(toolTip);
    heading->setToolTip(toolTip);
    QFont bigger = value->font();
    bigger.setPointSizeF(bigger.pointSizeF() * 1.1);
    value->setFont(bigger);
    box->addWidget(heading);
    box->addWidget(value);
    static_cast<QHBoxLayout *>(layout())->addLayout(box);
    return value;
}

void ConnectionStrip::setSession(const mission::Mission &mission, const QString &databasePath, qint64 runId)
{
    m_mocapRate = mission.simulation.mocap.rate;
    m_minAckRate = mission.preflight.minAckRate;
    m_names.clear();
    for (const mission::DroneEntry &d : mission.drones)
        m_names << d.name;
    m_batteries.setMission(mission);
    m_loopRate.reset();
    m_databasePath = databasePath;
    if (databasePath.isEmpty()) {
        m_recording->setText(coloured(QStringLiteral("not recording"), true));
        m_recording->setToolTip(QStringLiteral("This session writes no run store."));
    } else {
        m_recording->setText(QStringLiteral("● run %1 · %2").arg(runId).arg(QFileInfo(databasePath).fileName()));
        m_recording->setToolTip(QStringLiteral("Recording run %1 of mission \"%2\" into %3").arg(runId).arg(mission.name, databasePath));
    }
}

void ConnectionStrip::setStopped(qint64 runId)
{
    m_recording->setText(m_databasePath.isEmpty() ? QStringLiteral("stopped")
                                                  : QStringLiteral("stopped · run %1 saved").arg(runId));
    m_loop->setText(coloured(QStringLiteral("stopped"), true));
}

void ConnectionStrip::setSnapshot(const engine::EngineSnapshot &snapshot)
{
    const engine::TickTiming &timing = snapshot.timing;
    int tracked = 0;
    double newestPose = -1.0;
    for (const engine::DroneSample &d : snapshot.drones) {
        tracked += d.tracked ? 1 : 0;
        newestPose = std::max(newestPose, d.estimate.captureTime);
    }
    const int count = static_cast<int>(snapshot.drones.size());
    const QString age = newestPose >= 0.0 ? QStringLiteral(" · %1 ms").arg((timing.t - newestPose) * 1000.0, 0, 'f', 0) : QString();
    m_mocap->setText(QStringLiteral("%1 fps · %2 tracked%3")
                         .arg(m_mocapRate, 0, 'f', 0)
                         .arg(coloured(QStringLiteral("%1/%2").arg(tracked).arg(count), tracked < count))
                         .arg(age));

    m_loopRate.add(timing.loopPeriod);
    if (m_loopRate.known()) {
        const double rate = m_loopRate.hz();
        // Nominal 100 Hz; more than 10 % slow means ticks are being missed.
        m_loop->setText(QStringLiteral("%1 · MPC %2 ms")
                            .arg(coloured(QStringLiteral("%1 Hz").arg(rate, 0, 'f', 0), rate < 90.0))
                            .arg(timing.controllerTime * 1000.0, 0, 'f', 2));
    }

    double worstLink = 100.0, worstAck = 1.0;
    int linked = 0;
    std::optional<BatteryReading> emptiest;
    QString emptiestName;
    for (std::size_t i = 0; i < snapshot.telemetry.size() && i < snapshot.drones.size(); ++i) {
        const engine::DroneTelemetry &t = snapshot.telemetry[i];
        if (snapshot.drones[i].state != engine::FlightState::Idle) {
            worstLink = std::min(worstLink, t.linkQuality);
            worstAck = std::min(worstAck, t.ackRate);
            ++linked;
        }
        const std::optional<BatteryReading> b = m_batteries.read(i, t, snapshot.drones[i].state);
        if (b && (!emptiest || b->charge < emptiest->charge)) {
            emptiest = b;
            emptiestName = m_names.value(static_cast<int>(i));
        }
    }
    m_links->setText(linked == 0 ? QStringLiteral("not connected")
                                 : QStringLiteral("min %1 · %2 lost")
                                       .arg(coloured(QStringLiteral("%1 %").arg(worstLink, 0, 'f', 0), worstLink < SwarmTableModel::kLinkWarning))
                                       .arg(coloured(QStringLiteral("%1 %").arg((1.0 - worstAck) * 100.0, 0, 'f', 0), worstAck < m_minAckRate)));
    if (!emptiest) {
        m_battery->setText(QStringLiteral("no telemetry yet"));
        return;
    }
    m_battery->setText(QStringLiteral("min %1 · %2").arg(coloured(emptiest->text(), emptiest->level != BatteryReading::Level::Ok), emptiestName));
    m_battery->setToolTip(QStringLiteral("%1: %2").arg(emptiestName, emptiest->details()));
}

} // namespace swarm::ui
