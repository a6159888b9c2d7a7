// swarmstation-cli fly on "hardware" without hardware: the command's function called in process
// with the real Crazyradio driver on emulated dongles (tests/radio) that have simulated
// Crazyflies behind them (EmulatedCrazyflies), and the real NatNet client on an emulated Motive
// server (tests/mocap). Each case fails one check on one drone of a mission that needs every
// drone (preflight.minDrones); the command must name that drone, its URI and the check, and
// nothing may take off: judged on the bytes on the wire (no setpoint with thrust) and on the
// simulated drones' true heights and motors.

#include "EmulatedCrazyflies.h"
#include "FakeMotiveSettings.h"
#include "FlyCommand.h"

#include "mission/Mission.h"
#include "radio/CrtpMessages.h"

#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

#include <cstdio>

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

} // namespace

class TestCliFlyHardware : public QObject
{
    Q_OBJECT

private slots:
    void failedCheckIsNamedAndNothingTakesOff_data();
    void failedCheckIsNamedAndNothingTakesOff();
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

    // The default mission, needing all four drones.
    QFile defaultFile(QStringLiteral(SWARM_TEST_RESOURCE_DIR "/missions/default.json"));
    QVERIFY(defaultFile.open(QIODevice::ReadOnly));
    QJsonObject json = QJsonDocument::fromJson(defaultFile.readAll()).object();
    json.insert(QStringLiteral("preflight"), QJsonObject{{QStringLiteral("minDrones"), 4}});
    QTemporaryDir dir;
    const QString missionFile = dir.filePath(QStringLiteral("all-four.json"));
    {
        QFile f(missionFile);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(QJsonDocument(json).toJson());
    }
    auto loaded = mission::Mission::fromJsonFile(missionFile);
    QVERIFY2(loaded, loaded ? "" : qPrintable(loaded.error().toString()));
    const mission::Mission mission = loaded.value();

    std::vector<sim::DroneSetup> setups = mission.droneSetups();
    if (lowBattery >= 0)
        setups[static_cast<std::size_t>(lowBattery)].initialCharge = 0.0;
    session::test::EmulatedCrazyflies crazyflies(mission, setups);

    // Motive streams every rigid body but `untracked`, where the mission puts the drones
    // (Motive is y-up: world (x, y, z) = Motive (x, -z, y), natnet-protocol.md §5.1).
    FakeMotiveServer::Options serverOptions;
    serverOptions.makeFrame = [&mission, untracked](std::int32_t frameNumber) {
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
    FakeMotiveServer server(serverOptions);
    const mocap::NatNetSettings motive = mocap::test::unicastSettingsFor(server, 1000ms);

    CapturedFile out, err;
    cli::FlyEnvironment environment;
    const auto dongle = crazyflies.dongle();
    environment.transports = [dongle](int index) -> Result<std::unique_ptr<radio::UsbTransport>> {
        if (index != 0)
            return makeError(QStringLiteral("dongle %1").arg(index), QStringLiteral("not emulated"));
        return dongle->transport();
    };
    environment.out = out.file();
    environment.err = err.file();
    const int exitCode = cli::runFly({QStringLiteral("swarmstation-cli fly"), QStringLiteral("--mission"), missionFile,
                                      QStringLiteral("--db"), dir.filePath(QStringLiteral("runs.sqlite")), QStringLiteral("--yes"),
                                      QStringLiteral("--server"), motive.serverAddress, QStringLiteral("--local"), motive.localAddress,
                                      QStringLiteral("--unicast"), QStringLiteral("--command-port"), QString::number(motive.commandPort),
                                      QStringLiteral("--data-port"), QStringLiteral("0")},
                                     environment);
    const QString output = out.text();
    const QString reason = err.text().trimmed();
    qInfo().noquote() << output << "\nstderr:" << reason;
    QCOMPARE(exitCode, 2);
    QCOMPARE(reason.count(QLatin1Char('\n')), 0);
    QVERIFY2(reason.contains(QStringLiteral("nothing takes off")), qPrintable(reason));
    QVERIFY2(reason.contains(expect), qPrintable(reason));
    // The others passed every line, through the real driver and client: the failure is that drone's.
    QVERIFY2(output.count(QStringLiteral(": passed\n")) == 3, qPrintable(output));

    for (std::size_t i = 0; i < mission.drones.size(); ++i) {
        const std::vector<QByteArray> heard = dongle->received(static_cast<int>(i));
        QVERIFY2(!heard.empty(), qPrintable(QStringLiteral("drone %1 heard nothing").arg(i)));
        QCOMPARE(maxThrust(heard), 0);
        QCOMPARE(crazyflies.maxMotorDuty(i), 0.0);
        QVERIFY(std::abs(crazyflies.height(i) - mission.drones[i].initialPosition.z()) < 0.01);
    }
}

QTEST_GUILESS_MAIN(TestCliFlyHardware)
#include "tst_cli_fly_hardware.moc"
