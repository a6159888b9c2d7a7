// swarmstation-cli fly on "hardware" without hardware: the command's function called in process
// with the real Crazyradio driver on emulated dongles (tests/radio) that have simulated
// Crazyflies behind them (EmulatedCrazyflies), and the real NatNet client on an emulated Motive
// server (tests/mocap). Each case fails one check on one drone of a mission that needs every
// drone (preflight.minDrones); the command must name that drone, its URI and the check, and
// nothing may take off: judged on the bytes on the wire (no setpoint with thrust) and on the
// simulated drones' true heights and motors. Two cases break the hardware between the checklist
// and the operator's answer (the dongle unplugged, Motive stopped): the engine's checks at the
// authorisation must catch it and name every drone it grounds.

#include "EmulatedCrazyflies.h"
#include "FakeMotiveSettings.h"
#include "FlyCommand.h"

#include "mission/Mission.h"
#include "radio/CrtpMessages.h"
#include "session/WorldSetup.h"

#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

#include <cstdio>
#include <limits>
#include <optional>
#include <thread>

#include <poll.h>
#include <unistd.h>

using namespace swarm;
using namespace std::chrono_literals;
using mocap::test::FakeMotiveServer;

namespace {

/// Output written to a FILE, read back as text.
class CapturedFile
{
public:
    CapturedFile() : m_file(open_memstream(&m_buffer, &m_size)) {}
    ~CapturedFile()
    {
        std::fclose(m_file);
        std::free(m_buffer);
    }
    CapturedFile(const CapturedFile &) = delete;
    CapturedFile &operator=(const CapturedFile &) = delete;
    std::FILE *file() const { return m_file; }
    QString text()
    {
        std::fflush(m_file);
        return QString::fromUtf8(m_buffer, static_cast<qsizetype>(m_size));
    }

private:
    char *m_buffer = nullptr;
    std::size_t m_size = 0;
    std::FILE *m_file;
};

/// The largest thrust of any RPYT setpoint in these radio packets.
int maxThrust(const std::vector<QByteArray> &packets)
{
    int thrust = 0;
    for (const QByteArray &bytes : packets) {
        auto packet = crtp::Packet::fromBytes({reinterpret_cast<const std::uint8_t *>(bytes.constData()), static_cast<std::size_t>(bytes.size())});
        if (!packet)
            continue;
        auto message = crtp::decodeUplink(packet.value());
        if (!message)
            continue;
        if (const auto *rpyt = std::get_if<crtp::RpytSetpoint>(&message.value()))
            thrust = std::max(thrust, static_cast<int>(rpyt->thrust));
    }
    return thrust;
}

/// The default mission, needing all four drones (preflight.minDrones), in `dir`.
std::optional<mission::Mission> allFourMission(const QTemporaryDir &dir, QString &file)
{
    QFile defaultFile(QStringLiteral(SWARM_TEST_RESOURCE_DIR "/missions/default.json"));
    if (!defaultFile.open(QIODevice::ReadOnly))
        return std::nullopt;
    QJsonObject json = QJsonDocument::fromJson(defaultFile.readAll()).object();
    json.insert(QStringLiteral("preflight"), QJsonObject{{QStringLiteral("minDrones"), 4}});
    file = dir.filePath(QStringLiteral("all-four.json"));
    QFile f(file);
    if (!f.open(QIODevice::WriteOnly))
        return std::nullopt;
    f.write(QJsonDocument(json).toJson());
    f.close();
    auto loaded = mission::Mission::fromJsonFile(file);
    if (!loaded) {
        qWarning().noquote() << loaded.error().toString();
        return std::nullopt;
    }
    return loaded.value();
}

/// Motive streaming every rigid body of the mission but `untracked`, where the mission puts the
/// drones (Motive is y-up: world (x, y, z) = Motive (x, -z, y), docs/mocap.md).
FakeMotiveServer::Options motiveFor(const mission::Mission &mission, int untracked)
{
    FakeMotiveServer::Options serverOptions;
    serverOptions.makeFrame = [mission, untracked](std::int32_t frameNumber) {
        mocap::test::TestFrame f = FakeMotiveServer::defaultFrame(frameNumber);
        f.bodies.clear();
        for (std::size_t i = 0; i < mission.drones.size(); ++i) {
            if (static_cast<int>(i) == untracked)
                continue;
            const Eigen::Vector3d p = mission.drones[i].initialPosition;
            mocap::test::TestRigidBody b;
            b.id = mission.drones[i].rigidBodyId;
            b.position = {static_cast<float>(p.x()), static_cast<float>(p.z()), static_cast<float>(-p.y())};
            f.bodies.push_back(b);
        }
        return f;
    };
    return serverOptions;
}

QStringList flyArguments(const QString &missionFile, const QTemporaryDir &dir, const mocap::NatNetSettings &motive, bool yes)
{
    QStringList arguments{QStringLiteral("swarmstation-cli fly"), QStringLiteral("--mission"), missionFile,
                          QStringLiteral("--db"), dir.filePath(QStringLiteral("runs.sqlite")),
                          QStringLiteral("--server"), motive.serverAddress, QStringLiteral("--local"), motive.localAddress,
                          QStringLiteral("--unicast"), QStringLiteral("--command-port"), QString::number(motive.commandPort),
                          QStringLiteral("--data-port"), QStringLiteral("0")};
    if (yes)
        arguments << QStringLiteral("--yes");
    return arguments;
}

cli::FlyEnvironment emulatedEnvironment(const std::shared_ptr<radio::test::EmulatedCrazyradio> &dongle)
{
    cli::FlyEnvironment environment;
    environment.transports = [dongle](int index) -> Result<std::unique_ptr<radio::UsbTransport>> {
        if (index != 0)
            return makeError(QStringLiteral("dongle %1").arg(index), QStringLiteral("not emulated"));
        return dongle->transport();
    };
    return environment;
}

/// The operator at the terminal: fly runs on its own thread with its standard output and input
/// on pipes, so the test reads the checklist and the question as they come and answers when it
/// has broken what it means to break.
class Terminal
{
public:
    Terminal()
    {
        int out[2], in[2];
        QVERIFY(::pipe(out) == 0 && ::pipe(in) == 0);
        m_outRead = out[0];
        m_outWrite = fdopen(out[1], "w");
        m_inRead = in[0];
        m_inWrite = in[1];
    }
    ~Terminal()
    {
        if (m_thread.joinable())
            m_thread.join();
        ::close(m_outRead);
        ::close(m_inRead);
        if (m_inWrite >= 0)
            ::close(m_inWrite);
    }
    Terminal(const Terminal &) = delete;
    Terminal &operator=(const Terminal &) = delete;

    void start(QStringList arguments, cli::FlyEnvironment environment)
    {
        environment.out = m_outWrite;
        environment.err = m_err.file();
        environment.input = m_inRead;
        m_thread = std::thread([this, arguments, environment] {
            m_exitCode = cli::runFly(arguments, environment);
            std::fclose(m_outWrite); // the end of the output
        });
    }
    /// Reads the output until it holds `text` (true) or ends or `timeout` passes (false).
    bool waitFor(const QString &text, std::chrono::milliseconds timeout)
    {
        const auto until = std::chrono::steady_clock::now() + timeout;
        while (!m_out.contains(text)) {
            const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(until - std::chrono::steady_clock::now());
            pollfd fd{m_outRead, POLLIN, 0};
            if (left.count() <= 0 || ::poll(&fd, 1, static_cast<int>(left.count())) <= 0)
                return false;
            char buffer[4096];
            const ssize_t n = ::read(m_outRead, buffer, sizeof buffer);
            if (n <= 0)
                return false;
            m_out += QString::fromUtf8(buffer, n);
        }
        return true;
    }
    void answer(const QByteArray &line)
    {
        QVERIFY(::write(m_inWrite, line.constData(), static_cast<std::size_t>(line.size())) == line.size());
    }
    /// The exit code once fly returned; the rest of its output is read.
    int finish()
    {
        waitFor(QStringLiteral("\x01 (never printed: up to the end of the output)"), 60000ms);
        m_thread.join();
        return m_exitCode;
    }
    const QString &out() const { return m_out; }
    QString err() { return m_err.text().trimmed(); }

private:
    int m_outRead = -1, m_inRead = -1, m_inWrite = -1;
    std::FILE *m_outWrite = nullptr;
    CapturedFile m_err;
    QString m_out;
    std::thread m_thread;
    int m_exitCode = -1;
};

/// What physically happened to every drone: each heard the ground station, none heard a
/// setpoint with thrust, no motor turned, every one is still on the floor.
void verifyNothingTookOff(const mission::Mission &mission, const session::test::EmulatedCrazyflies &crazyflies)
{
    const auto dongle = crazyflies.dongle();
    for (std::size_t i = 0; i < mission.drones.size(); ++i) {
        const std::vector<QByteArray> heard = dongle->received(static_cast<int>(i));
        QVERIFY2(!heard.empty(), qPrintable(QStringLiteral("drone %1 heard nothing").arg(i)));
        QCOMPARE(maxThrust(heard), 0);
        QCOMPARE(crazyflies.maxMotorDuty(i), 0.0);
        QVERIFY(std::abs(crazyflies.height(i) - mission.drones[i].initialPosition.z()) < 0.01);
    }
}

} // namespace

class TestCliFlyHardware : public QObject
{
    Q_OBJECT

private slots:
    void failedCheckIsNamedAndNothingTakesOff_data();
    void failedCheckIsNamedAndNothingTakesOff();
    void dongleUnpluggedBeforeTheAuthorisation();
    void motiveStoppedBeforeTheAuthorisation();
};

void TestCliFlyHardware::failedCheckIsNamedAndNothingTakesOff_data()
{
    QTest::addColumn<int>("untracked");   // the drone whose rigid body Motive does not stream (-1: none)
    QTest::addColumn<int>("lowBattery");  // the drone with an almost empty battery (-1: none)
    QTest::addColumn<QString>("expect");  // in the one-line reason, after the drone's name and URI
    QTest::newRow("rigid body not streamed") << 1 << -1 << QStringLiteral("cf2 (radio://0/80/2M/E7E7E7E702): connected: drone is idle");
    QTest::newRow("rigid body not streamed, tracking") << 1 << -1 << QStringLiteral("tracking: rigid body never streamed");
    QTest::newRow("low battery") << -1 << 2 << QStringLiteral("cf3 (radio://0/80/2M/E7E7E7E703): battery: ");
}

void TestCliFlyHardware::failedCheckIsNamedAndNothingTakesOff()
{
    QFETCH(int, untracked);
    QFETCH(int, lowBattery);
    QFETCH(QString, expect);

    QTemporaryDir dir;
    QString missionFile;
    const std::optional<mission::Mission> loaded = allFourMission(dir, missionFile);
    QVERIFY(loaded);
    const mission::Mission &mission = *loaded;
    std::vector<sim::DroneSetup> setups = session::droneSetups(mission);
    if (lowBattery >= 0)
        setups[static_cast<std::size_t>(lowBattery)].initialCharge = 0.0;
    session::test::EmulatedCrazyflies crazyflies(mission, setups);
    FakeMotiveServer server(motiveFor(mission, untracked));
    const mocap::NatNetSettings motive = mocap::test::unicastSettingsFor(server, 1000ms);

    CapturedFile out, err;
    cli::FlyEnvironment environment = emulatedEnvironment(crazyflies.dongle());
    environment.out = out.file();
    environment.err = err.file();
    const int exitCode = cli::runFly(flyArguments(missionFile, dir, motive, true), environment);
    const QString output = out.text();
    const QString reason = err.text().trimmed();
    qInfo().noquote() << output << "\nstderr:" << reason;
    QCOMPARE(exitCode, 2);
    QCOMPARE(reason.count(QLatin1Char('\n')), 0);
    QVERIFY2(reason.contains(QStringLiteral("nothing takes off")), qPrintable(reason));
    QVERIFY2(reason.contains(expect), qPrintable(reason));
    // The others passed every line, through the real driver and client: the failure is that drone's.
    QVERIFY2(output.count(QStringLiteral(": passed\n")) == 3, qPrintable(output));
    verifyNothingTookOff(mission, crazyflies);
}

void TestCliFlyHardware::dongleUnpluggedBeforeTheAuthorisation()
{
    // Every drone passes the checklist; then the dongle that serves them all is pulled out (every
    // USB transfer fails as libusb reports a vanished device) while the operator reads it, and
    // the operator says yes.
    QTemporaryDir dir;
    QString missionFile;
    const std::optional<mission::Mission> loaded = allFourMission(dir, missionFile);
    QVERIFY(loaded);
    const mission::Mission &mission = *loaded;
    session::test::EmulatedCrazyflies crazyflies(mission, session::droneSetups(mission));
    FakeMotiveServer server(motiveFor(mission, -1));
    const mocap::NatNetSettings motive = mocap::test::unicastSettingsFor(server, 1000ms);

    Terminal terminal;
    terminal.start(flyArguments(missionFile, dir, motive, false), emulatedEnvironment(crazyflies.dongle()));
    const bool asked = terminal.waitFor(QStringLiteral("Authorise 4 drones that passed? [y/N]"), 20000ms);
    QVERIFY2(asked, qPrintable(terminal.out()));
    // The operator reads the checklist for 2 s (about 330 acked exchanges per drone by then),
    // the dongle is pulled out, and the answer comes once 12 exchanges per drone have failed:
    // the check must see a link that just died (12 or a few more of its last 100 exchanges
    // lost), not its good life before (over which it is still above 95 % acked).
    std::this_thread::sleep_for(2s);
    crazyflies.dongle()->failTransfers(std::numeric_limits<int>::max(), "LIBUSB_ERROR_NO_DEVICE");
    const std::size_t heardBefore = crazyflies.dongle()->received(0).size();
    const auto until = std::chrono::steady_clock::now() + 5s;
    while (crazyflies.dongle()->failedTransfers() < 12 * static_cast<int>(mission.drones.size()) && std::chrono::steady_clock::now() < until)
        std::this_thread::sleep_for(2ms);
    terminal.answer("y\n");
    const int exitCode = terminal.finish();
    const QString reason = terminal.err();
    qInfo().noquote() << terminal.out() << "\nstderr:" << reason;

    QCOMPARE(exitCode, 2);
    QCOMPARE(reason.count(QLatin1Char('\n')), 0);
    QVERIFY2(reason.contains(QStringLiteral("nothing takes off")), qPrintable(reason));
    for (std::size_t i = 0; i < mission.drones.size(); ++i) {
        const QString drone = QStringLiteral("%1 (%2): ").arg(mission.drones[i].name, mission.drones[i].uri.toString());
        QVERIFY2(reason.contains(drone + QStringLiteral("authorise: pre-flight failed: radio: ")), qPrintable(reason));
    }
    // ... and the dongle behind them, with what libusb said.
    QVERIFY2(reason.contains(QStringLiteral("dongle 0: ")), qPrintable(reason));
    QVERIFY2(reason.contains(QStringLiteral("the last: emulated Crazyradio: ")), qPrintable(reason));
    QVERIFY2(reason.contains(QStringLiteral("LIBUSB_ERROR_NO_DEVICE")), qPrintable(reason));
    // Nothing crossed the dead dongle after the unplug, and nothing with thrust before it.
    QCOMPARE(crazyflies.dongle()->received(0).size(), heardBefore);
    verifyNothingTookOff(mission, crazyflies);
}

void TestCliFlyHardware::motiveStoppedBeforeTheAuthorisation()
{
    // Every drone passes the checklist; then Motive stops streaming (the server stays up, as
    // when its streaming is switched off) and the operator says yes.
    QTemporaryDir dir;
    QString missionFile;
    const std::optional<mission::Mission> loaded = allFourMission(dir, missionFile);
    QVERIFY(loaded);
    const mission::Mission &mission = *loaded;
    session::test::EmulatedCrazyflies crazyflies(mission, session::droneSetups(mission));
    FakeMotiveServer server(motiveFor(mission, -1));
    const mocap::NatNetSettings motive = mocap::test::unicastSettingsFor(server, 1000ms);

    Terminal terminal;
    terminal.start(flyArguments(missionFile, dir, motive, false), emulatedEnvironment(crazyflies.dongle()));
    const bool asked = terminal.waitFor(QStringLiteral("Authorise 4 drones that passed? [y/N]"), 20000ms);
    QVERIFY2(asked, qPrintable(terminal.out()));
    server.stopStreaming();
    const int framesSent = server.framesSent();
    std::this_thread::sleep_for(500ms); // longer than the engine's mocap timeout
    terminal.answer("y\n");
    const int exitCode = terminal.finish();
    const QString reason = terminal.err();
    qInfo().noquote() << terminal.out() << "\nstderr:" << reason;

    QVERIFY(server.framesSent() <= framesSent + 1);
    QCOMPARE(exitCode, 2);
    QCOMPARE(reason.count(QLatin1Char('\n')), 0);
    QVERIFY2(reason.contains(QStringLiteral("nothing takes off")), qPrintable(reason));
    for (std::size_t i = 0; i < mission.drones.size(); ++i) {
        const QString drone = QStringLiteral("%1 (%2): ").arg(mission.drones[i].name, mission.drones[i].uri.toString());
        QVERIFY2(reason.contains(drone + QStringLiteral("authorise: pre-flight failed: tracking: no pose for ")), qPrintable(reason));
    }
    // ... and the server that went quiet.
    QVERIFY2(reason.contains(QStringLiteral("Motive at 127.0.0.1:%1: no frame for ").arg(server.commandPort())), qPrintable(reason));
    verifyNothingTookOff(mission, crazyflies);
}

QTEST_GUILESS_MAIN(TestCliFlyHardware)
#include "tst_cli_fly_hardware.moc"
