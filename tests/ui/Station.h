// The main window on the real-time simulated swarm, for the GUI tests: a session recording into
// the test's store, the window on it (shown and active: keyboard shortcuts need an active
// window), and a view of the simulated world's truth (heights, motor commands) taken on the
// engine thread, where the world stands still between ticks.

#pragma once

#include "engine/EngineObserver.h"
#include "main/MainWindow.h"
#include "main/SessionController.h"
#include "mission/Mission.h"
#include "radio/CrtpMessages.h"
#include "session/SimulatedSession.h"

#include <QAbstractButton>
#include <QSettings>
#include <QStandardPaths>
#include <QTableView>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <limits>
#include <memory>
#include <mutex>
#include <vector>

namespace swarm::testing {

/// What the simulated drones physically do, sampled at every engine tick (100 Hz: 10 ms
/// resolution): true heights and motor commands, the true distance from the reference the engine
/// sent at that tick, the battery's true state of charge, the world time of each drone's first
/// emergency-stop packet since clearEmergencyStops(), and the last tick its motors still ran.
class WorldTruth : public engine::EngineObserver
{
public:
    void attach(sim::SimulatedWorld &world)
    {
        std::lock_guard lock(m_mutex);
        m_world = &world;
        const std::size_t n = world.droneCount();
        m_height.assign(n, 0.0);
        m_referenceError.assign(n, 0.0);
        m_charge.assign(n, 0.0);
        m_motorMax.assign(n, 0);
        m_boots.assign(n, 0);
        m_armed.assign(n, 0);
        m_estopAt.assign(n, kNever);
        m_uplinks.assign(n, 0);
        m_lastSpinning.assign(n, kNever);
    }

    void tickCompleted(const engine::TickTiming &, std::span<const engine::DroneSample> drones) override
    {
        std::lock_guard lock(m_mutex);
        if (!m_world)
            return;
        for (std::size_t i = 0; i < m_world->droneCount(); ++i) {
            const sim::SimulatedCrazyflie &cf = m_world->drone(i);
            m_height[i] = cf.state().body.position.z();
            if (i < drones.size())
                m_referenceError[i] = (cf.state().body.position - drones[i].referencePosition).norm();
            m_charge[i] = cf.battery().stateOfCharge();
            int top = 0;
            for (std::uint16_t m : cf.firmware().motorCommands())
                top = std::max<int>(top, m);
            m_motorMax[i] = top;
            m_boots[i] = cf.boots();
            m_armed[i] = cf.firmware().supervisor().armed() ? 1 : 0;
            if (top > 0)
                m_lastSpinning[i] = m_world->time();
        }
    }
    void packetExchanged(double, int drone, bool up, const crtp::Packet &packet) override
    {
        if (!up)
            return;
        {
            std::lock_guard lock(m_mutex);
            ++m_uplinks.at(static_cast<std::size_t>(drone));
        }
        Result<crtp::UplinkMessage> message = crtp::decodeUplink(packet);
        if (!message || !std::holds_alternative<crtp::EmergencyStop>(message.value()))
            return;
        std::lock_guard lock(m_mutex);
        auto &at = m_estopAt.at(static_cast<std::size_t>(drone));
        // The packet leaves at this tick; the world is at the tick's time.
        if (at == kNever && m_world)
            at = m_world->time();
    }
    void eventRaised(const engine::EngineEvent &) override {}
    void telemetryReceived(double, int, const engine::DroneTelemetry &) override {}

    double height(std::size_t drone) const { return read(m_height, drone); }
    /// m from the true position to the reference of the same tick.
    double referenceError(std::size_t drone) const { return read(m_referenceError, drone); }
    /// The simulated battery's state of charge, 0..1.
    double charge(std::size_t drone) const { return read(m_charge, drone); }
    int motorMax(std::size_t drone) const { return read(m_motorMax, drone); }
    int boots(std::size_t drone) const { return read(m_boots, drone); }
    /// The simulated firmware's own supervisor has armed the motors.
    bool armed(std::size_t drone) const { return read(m_armed, drone) != 0; }
    double emergencyStopAt(std::size_t drone) const { return read(m_estopAt, drone); }
    double lastSpinning(std::size_t drone) const { return read(m_lastSpinning, drone); }
    /// Packets the station has sent this drone so far: a closed link sends none.
    long long uplinks(std::size_t drone) const { return read(m_uplinks, drone); }
    std::size_t droneCount() const
    {
        std::lock_guard lock(m_mutex);
        return m_height.size();
    }

    static constexpr double kNever = -std::numeric_limits<double>::infinity();

private:
    template <typename T>
    T read(const std::vector<T> &values, std::size_t drone) const
    {
        std::lock_guard lock(m_mutex);
        return values.at(drone);
    }

    mutable std::mutex m_mutex;
    sim::SimulatedWorld *m_world = nullptr;
    std::vector<double> m_height, m_referenceError, m_charge, m_estopAt, m_lastSpinning;
    std::vector<int> m_motorMax, m_boots, m_armed;
    std::vector<long long> m_uplinks;
};

/// The user's saved layout must not shape the test's window, nor the test's the user's: settings
/// and standard paths of the test's own.
inline void useTestSettings(const QString &folder)
{
    QStandardPaths::setTestModeEnabled(true);
    QSettings::setDefaultFormat(QSettings::IniFormat);
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, folder);
}

/// The GUI tests' fixture: a run store and settings of the test's own, the settings cleared
/// before each test function. Test classes derive from it (Qt Test runs inherited private slots).
class StationTest : public QObject
{
    Q_OBJECT

protected:
    QString db() const { return testFile(QStringLiteral("runs.db")); }
    QString testFile(const QString &name) const { return m_dir.filePath(name); }

private slots:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        useTestSettings(m_dir.filePath(QStringLiteral("settings")));
    }
    void init() { QSettings().clear(); }

private:
    QTemporaryDir m_dir;
};

/// A session recording into the test's store and the window on it, shown and active.
struct Station
{
    /// `size`: the window's size when it is first shown, so the first-start layout is the one
    /// for that screen.
    explicit Station(const QString &db, const mission::Mission &mission = mission::Mission::builtInDefault(),
        QSize size = QSize(1600, 1000))
    {
        ui::SessionControllerOptions options;
        options.databasePath = db;
        // Each simulated session shows its world to the truth observer before its engine starts.
        options.beforeStart = [this](session::FlightSession &flight) {
            if (auto *simulated = dynamic_cast<session::SimulatedSession *>(&flight)) {
                truth.attach(simulated->world());
                simulated->engine().addObserver(&truth);
            }
        };
        controller = std::make_unique<ui::SessionController>(options);
        started = controller->start(mission).ok();
        window = std::make_unique<ui::MainWindow>(*controller);
        window->resize(size);
        window->show();
        window->activateWindow();
    }
    ~Station()
    {
        window.reset();
        controller.reset();
    }

    template <typename T = QAbstractButton>
    T *find(const char *name) const { return window->findChild<T *>(QLatin1String(name)); }

    bool all(engine::FlightState state) const
    {
        const engine::EngineSnapshot &s = controller->snapshot();
        if (s.drones.empty())
            return false;
        for (const engine::DroneSample &d : s.drones) {
            if (d.state != state)
                return false;
        }
        return true;
    }
    int count(engine::FlightState state) const
    {
        int n = 0;
        for (const engine::DroneSample &d : controller->snapshot().drones)
            n += d.state == state ? 1 : 0;
        return n;
    }
    engine::FlightState state(int drone) const { return controller->snapshot().drones.at(static_cast<std::size_t>(drone)).state; }
    QString states() const
    {
        QStringList list;
        for (const engine::DroneSample &d : controller->snapshot().drones)
            list << QLatin1String(engine::toString(d.state));
        return list.join(QStringLiteral(", "));
    }
    /// The table's text of one cell.
    QString cell(int row, int column) const
    {
        auto *table = find<QTableView>("swarmTable");
        return table->model()->index(row, column).data().toString();
    }
    /// The true heights, "0.99, 1.01, ..." for failure messages.
    QString heights() const
    {
        QStringList list;
        for (std::size_t i = 0; i < truth.droneCount(); ++i)
            list << QString::number(truth.height(i), 'f', 3);
        return list.join(QStringLiteral(", "));
    }

    // Declared before the controller: the engine thread writes into it until the session ends.
    WorldTruth truth;
    std::unique_ptr<ui::SessionController> controller;
    std::unique_ptr<ui::MainWindow> window;
    bool started = false;
};

} // namespace swarm::testing

/// Declares Station `station` on these arguments, started and its window active, or fails the test.
#define OPEN_STATION(station, ...)                                                                                     \
    Station station(__VA_ARGS__);                                                                                      \
    QVERIFY((station).started);                                                                                        \
    QVERIFY(QTest::qWaitForWindowActive((station).window.get()))

/// Clicks a button once it is enabled (the snapshot that enables it arrives at 30 Hz).
#define CLICK(station, name)                                                                                           \
    do {                                                                                                               \
        QAbstractButton *button_ = (station).find(name);                                                               \
        QVERIFY2(button_, name);                                                                                       \
        QTRY_VERIFY2_WITH_TIMEOUT(button_->isEnabled(), qPrintable(button_->toolTip()), 3000);                         \
        QTest::mouseClick(button_, Qt::LeftButton);                                                                    \
    } while (false)

/// The operator's way into the air: authorise the drones whose checklist passed, then take off.
#define AUTHORISE_AND_TAKE_OFF(station)                                                                                \
    do {                                                                                                               \
        CLICK(station, "authoriseButton");                                                                             \
        CLICK(station, "takeOffButton");                                                                               \
    } while (false)

#define WAIT_ALL(station, state, ms) QTRY_VERIFY2_WITH_TIMEOUT((station).all(state), qPrintable((station).states()), ms)
