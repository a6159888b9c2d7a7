#include "radio/CrtpMessages.h"
#include "sim/SimulatedCrazyflie.h"

#include <QtTest>

#include <cmath>
#include <cstring>

using namespace swarm;
using namespace swarm::sim;

namespace {

crtp::Packet bytes(std::initializer_list<std::uint8_t> list)
{
    const std::vector<std::uint8_t> v(list);
    return crtp::Packet::fromBytes(v).value();
}

crtp::Packet rpyt(float roll, float pitch, float yawRate, std::uint16_t thrust)
{
    return crtp::encode(crtp::UplinkMessage{crtp::RpytSetpoint{roll, pitch, yawRate, thrust}});
}

DroneSetup setupFor(vehicle::FirmwareVersion version)
{
    DroneSetup setup;
    setup.firmware.version = version;
    return setup;
}

/// Steps the drone's firmware and physics from t0 to t1 as the world does (1 kHz / 500 Hz).
void run(SimulatedCrazyflie &cf, double t0, double t1)
{
    for (double t = t0; t < t1 - 1e-9; t += 0.002) {
        cf.stepFirmware(t);
        cf.stepPhysics(0.001);
        cf.stepPhysics(0.001);
    }
}

/// Polls with null packets until the nRF answers with its empty ack; returns what came back.
std::vector<crtp::Packet> drain(SimulatedCrazyflie &cf, double t)
{
    std::vector<crtp::Packet> out;
    for (int i = 0; i < 64; ++i) {
        const crtp::Packet ack = cf.receive(crtp::Packet{}, t);
        if (ack.size() == 1 && ack.header() == 0xF3)
            break;
        out.push_back(ack);
    }
    return out;
}

QByteArray toBytes(const crtp::Packet &packet)
{
    return QByteArray(reinterpret_cast<const char *>(packet.bytes().data()), static_cast<int>(packet.size()));
}

crtp::Packet fromBytes(const QByteArray &bytes)
{
    return crtp::Packet::fromBytes({reinterpret_cast<const std::uint8_t *>(bytes.constData()),
                                       static_cast<std::size_t>(bytes.size())})
        .value();
}

/// No motor is driven: the firmware commands 0 (or does not run) and the duty is 0.
bool motorsStopped(const SimulatedCrazyflie &cf)
{
    const bool commandsZero = !cf.firmwareRunning() || cf.firmware().motorCommands() == vehicle::MotorCommands{0, 0, 0, 0};
    return commandsZero && cf.motorDuty().isZero();
}

/// Sends `thrust` as RPYT every 10 ms from t0 to t1 while the drone runs; returns the acks.
std::vector<crtp::Packet> stream(SimulatedCrazyflie &cf, double t0, double t1, std::uint16_t thrust)
{
    std::vector<crtp::Packet> acks;
    for (double t = t0; t < t1 - 1e-9; t += 0.01) {
        acks.push_back(cf.receive(rpyt(0, 0, 0, thrust), t));
        run(cf, t, t + 0.01);
    }
    return acks;
}

/// The latest supervisor.info of log block 7 in what came back, or -1.
int latestInfo(const std::vector<crtp::Packet> &packets)
{
    int info = -1;
    for (const crtp::Packet &p : packets) {
        const auto decoded = crtp::decodeDownlink(p);
        if (!decoded.ok())
            continue;
        if (const auto *data = std::get_if<crtp::LogData>(&decoded.value()); data && data->blockId == 7)
            info = data->size == 1 ? data->values[0] : data->values[0] | (data->values[1] << 8);
    }
    return info;
}

constexpr std::uint16_t kSupervisorInfoId = 11; // OnboardLogging's TOC order

void startInfoBlock(SimulatedCrazyflie &cf, double t, std::uint8_t type = 0x22)
{
    crtp::LogCreateBlock create;
    create.blockId = 7;
    create.items.push_back({type, kSupervisorInfoId});
    cf.receive(crtp::encode(crtp::UplinkMessage{create}), t);
    cf.receive(crtp::encode(crtp::UplinkMessage{crtp::LogStartBlock{7, 20, false}}), t);
}

} // namespace

class TestSimulatedCrazyflie : public QObject
{
    Q_OBJECT

private slots:
    void thrustLockThroughCrtpBytes()
    {
        SimulatedCrazyflie cf(setupFor(vehicle::FirmwareVersion::Fw2026_04), {}, 1);
        // RPYT thrust 30000 (crtp_commander_rpyt.c) before any zero-thrust packet: motors stay off.
        cf.receive(bytes({0x3C, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0x30, 0x75}), 0.0);
        run(cf, 0.0, 0.1);
        QCOMPARE(cf.firmware().motorCommands(), (vehicle::MotorCommands{0, 0, 0, 0}));
        QVERIFY(cf.firmware().commander().thrustLocked());
        // An all-zero RPYT packet unlocks; thrust 30000 then spins the motors.
        cf.receive(bytes({0x3C, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}), 0.1);
        cf.receive(bytes({0x3C, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0x30, 0x75}), 0.11);
        run(cf, 0.11, 0.2);
        for (std::uint16_t m : cf.firmware().motorCommands())
            QVERIFY(m > 25000 && m < 35000);
        QCOMPARE(cf.packetsRejected(), 0u);
    }

    void takesOffOnHoverThrust()
    {
        SimulatedCrazyflie cf(DroneSetup{}, {}, 1);
        cf.receive(rpyt(0, 0, 0, 0), 0.0);
        double t = 0.0;
        for (; t < 1.0; t += 0.01) {
            cf.receive(rpyt(0, 0, 0, 44000), t);
            run(cf, t, t + 0.01);
        }
        QVERIFY(cf.state().body.position.z() > 0.1);
        QVERIFY(std::abs(cf.state().body.euler.x()) < 0.02);
    }

    void emergencyStopByFirmwareVersion_data()
    {
        QTest::addColumn<int>("version");
        QTest::addColumn<QByteArray>("packet");
        QTest::addColumn<bool>("locks");
        // Emergency stop: supervisor port (protocol >= 12) and the legacy localization form.
        QTest::newRow("2026.04 supervisor") << int(vehicle::FirmwareVersion::Fw2026_04) << QByteArray("\x9D\x03", 2) << true;
        QTest::newRow("2026.04 legacy") << int(vehicle::FirmwareVersion::Fw2026_04) << QByteArray("\x6D\x03", 2) << true;
        QTest::newRow("2023.06 supervisor ignored") << int(vehicle::FirmwareVersion::Fw2023_06) << QByteArray("\x9D\x03", 2) << false;
        QTest::newRow("2023.06 legacy") << int(vehicle::FirmwareVersion::Fw2023_06) << QByteArray("\x6D\x03", 2) << true;
    }

    void emergencyStopByFirmwareVersion()
    {
        QFETCH(int, version);
        QFETCH(QByteArray, packet);
        QFETCH(bool, locks);
        SimulatedCrazyflie cf(setupFor(static_cast<vehicle::FirmwareVersion>(version)), {}, 1);
        cf.receive(rpyt(0, 0, 0, 0), 0.0);
        cf.receive(rpyt(0, 0, 0, 40000), 0.01);
        run(cf, 0.01, 0.05);
        const auto *data = reinterpret_cast<const std::uint8_t *>(packet.constData());
        cf.receive(crtp::Packet::fromBytes({data, static_cast<std::size_t>(packet.size())}).value(), 0.05);
        cf.receive(rpyt(0, 0, 0, 40000), 0.06);
        run(cf, 0.06, 0.2); // the supervisor acts on its 25 Hz ticks: ExceptFreeFall, then Locked
        QCOMPARE(cf.firmware().supervisor().state() == vehicle::SupervisorState::Locked, locks);
        QCOMPARE(cf.firmware().motorCommands()[0] == 0, locks);
    }

    void malformedPacketsChangeNothing_data()
    {
        QTest::addColumn<QByteArray>("packet");
        QTest::newRow("short rpyt") << QByteArray("\x3C\x00\x00\x00\x00\x00\x00", 7);
        QTest::newRow("long rpyt") << QByteArray(16, '\0').replace(0, 1, "\x3C");
        QByteArray nanRoll("\x3C\x00\x00\xC0\x7F\x00\x00\x00\x00\x00\x00\x00\x00\x30\x75", 15);
        QTest::newRow("NaN roll") << nanRoll;
        QByteArray infPitch("\x3C\x00\x00\x00\x00\x00\x00\x80\x7F\x00\x00\x00\x00\x30\x75", 15);
        QTest::newRow("Inf pitch") << infPitch;
        QTest::newRow("unused port 1") << QByteArray("\x1C\x01\x02", 3);
        QTest::newRow("unknown generic type") << QByteArray("\x7C\xEE\x00", 3);
        QTest::newRow("unknown supervisor command") << QByteArray("\x9D\x7F", 2);
    }

    void malformedPacketsChangeNothing()
    {
        QFETCH(QByteArray, packet);
        SimulatedCrazyflie cf(DroneSetup{}, {}, 1);
        cf.receive(rpyt(0, 0, 0, 0), 0.0);
        cf.receive(rpyt(2.0f, 1.0f, 5.0f, 40000), 0.01);
        run(cf, 0.01, 0.03);
        const vehicle::AttitudeSetpoint before = cf.firmware().lastSetpoint();
        const auto *data = reinterpret_cast<const std::uint8_t *>(packet.constData());
        cf.receive(crtp::Packet::fromBytes({data, static_cast<std::size_t>(packet.size())}).value(), 0.03);
        run(cf, 0.03, 0.05);
        QCOMPARE(cf.packetsRejected(), 1u);
        QVERIFY(!cf.lastRejection().toString().isEmpty());
        const vehicle::AttitudeSetpoint after = cf.firmware().lastSetpoint();
        QCOMPARE(after.rollDeg, before.rollDeg);
        QCOMPARE(after.pitchDeg, before.pitchDeg);
        QCOMPARE(after.yawRateDegPerS, before.yawRateDegPerS);
        QCOMPARE(after.thrust, before.thrust);
        QVERIFY(!cf.firmware().emergencyStopRequested());
    }

    void repliesRideOnLaterAcks()
    {
        SimulatedCrazyflie cf(DroneSetup{}, {}, 1);
        crtp::EchoRequest echo;
        echo.size = 3;
        echo.data[0] = 0xAB;
        echo.data[1] = 0xCD;
        echo.data[2] = 0xEF;
        // The ack of the echo itself carries what was queued before: the empty ack 0xF3.
        const crtp::Packet first = cf.receive(crtp::encode(crtp::UplinkMessage{echo}), 0.0);
        QCOMPARE(first.header(), std::uint8_t{0xF3});
        QCOMPARE(first.payload().size(), 0u);
        const crtp::Packet second = cf.receive(crtp::Packet{}, 0.01); // poll with a null packet
        const auto decoded = crtp::decodeDownlink(second);
        QVERIFY(decoded.ok());
        const auto *reply = std::get_if<crtp::EchoReply>(&decoded.value());
        QVERIFY(reply);
        QCOMPARE(reply->size, std::uint8_t{3});
        QCOMPARE(reply->data[1], std::uint8_t{0xCD});
    }

    void parameterWritesReachTheFirmware()
    {
        SimulatedCrazyflie cf(DroneSetup{}, {}, 1);
        cf.receive(rpyt(0, 0, 0, 0), 0.0);
        cf.receive(rpyt(0, 0, 0, 40000), 0.01);
        // Unknown parameter: ENOENT in the set-by-name reply.
        crtp::ParamSetByNameRequest unknown{"stabilizer", "nonexistent", crtp::paramValueU8(1)};
        cf.receive(crtp::encode(crtp::UplinkMessage{unknown}), 0.02);
        const auto reply = crtp::decodeDownlink(cf.receive(crtp::Packet{}, 0.03));
        QVERIFY(reply.ok());
        QCOMPARE(std::get<crtp::ParamSetByNameReply>(reply.value()).errorCode, std::uint8_t{2});
        QVERIFY(!cf.firmware().emergencyStopRequested());
        // stabilizer.stop = 1 is an emergency stop (supervisor.c).
        crtp::ParamSetByNameRequest stop{"stabilizer", "stop", crtp::paramValueU8(1)};
        cf.receive(crtp::encode(crtp::UplinkMessage{stop}), 0.04);
        QVERIFY(cf.firmware().emergencyStopRequested());
        const auto ok = crtp::decodeDownlink(cf.receive(crtp::Packet{}, 0.05));
        QCOMPARE(std::get<crtp::ParamSetByNameReply>(ok.value()).errorCode, std::uint8_t{0});
    }

    void batteryTelemetryThroughLogBlock()
    {
        SimulatedCrazyflie cf(DroneSetup{}, {}, 1);
        crtp::LogCreateBlock create;
        create.blockId = 3;
        create.items.push_back({0x77, 0}); // pm.vbat, TOC id 0
        cf.receive(crtp::encode(crtp::UplinkMessage{create}), 0.0);
        cf.receive(crtp::encode(crtp::UplinkMessage{crtp::LogStartBlock{3, 100, true}}), 0.01);
        cf.receive(rpyt(0, 0, 0, 0), 0.02);
        std::vector<float> voltages;
        for (double t = 0.02; t < 120.0; t += 0.01) {
            cf.receive(rpyt(0, 0, 0, 38000), t); // spins the motors: load, sag, discharge
            run(cf, t, t + 0.01);
            const auto reply = crtp::decodeDownlink(cf.receive(crtp::Packet{}, t + 0.005));
            QVERIFY(reply.ok());
            if (const auto *data = std::get_if<crtp::LogData>(&reply.value())) {
                QCOMPARE(data->blockId, std::uint8_t{3});
                float v = 0;
                std::memcpy(&v, data->values.data(), 4);
                voltages.push_back(v);
            }
        }
        // One sample every 100 ms for two minutes (the first reply is the create/start acks).
        QVERIFY2(voltages.size() > 1150 && voltages.size() <= 1200, qPrintable(QString::number(voltages.size())));
        QVERIFY(voltages.front() > 3.7f && voltages.front() < 4.2f);
        QVERIFY(voltages.back() < voltages[20] - 0.03f); // discharges over minutes
    }

    // A platform that requires arming (the Crazyflie 2.1 Brushless, cf21bl_defconfig): thrust
    // setpoints leave the motors at 0 until an arming request, sent as cflib sends it; the reply
    // bytes are the firmware's.
    void armingRequiredThroughCrtpBytes_data()
    {
        QTest::addColumn<int>("version");
        QTest::addColumn<QByteArray>("request");
        QTest::addColumn<QByteArray>("reply");
        QTest::newRow("2026.04 supervisor port") << int(vehicle::FirmwareVersion::Fw2026_04)
                                                 << QByteArray("\x9D\x01\x01", 3) << QByteArray("\x9D\x81\x01\x01", 4);
        QTest::newRow("2026.04 platform port") << int(vehicle::FirmwareVersion::Fw2026_04)
                                               << QByteArray("\xDC\x01\x01", 3) << QByteArray("\xDC\x01\x01\x01", 4);
        QTest::newRow("2023.06 platform port") << int(vehicle::FirmwareVersion::Fw2023_06)
                                               << QByteArray("\xDC\x01\x01", 3) << QByteArray("\xDC\x01\x01", 3);
    }

    void armingRequiredThroughCrtpBytes()
    {
        QFETCH(int, version);
        QFETCH(QByteArray, request);
        QFETCH(QByteArray, reply);
        DroneSetup setup = setupFor(static_cast<vehicle::FirmwareVersion>(version));
        setup.vehicle.armingRequired = true;
        setup.vehicle.idleThrust = 7000;
        SimulatedCrazyflie cf(setup, {}, 1);
        cf.receive(rpyt(0, 0, 0, 0), 0.0);
        stream(cf, 0.0, 1.0, 44000);
        QVERIFY(motorsStopped(cf));
        QCOMPARE(cf.state().body.position.z(), 0.0);

        cf.receive(fromBytes(request), 1.0);
        const std::vector<crtp::Packet> answers = drain(cf, 1.0);
        QCOMPARE(answers.size(), std::size_t{1});
        QCOMPARE(toBytes(answers.front()), reply);
        stream(cf, 1.0, 1.5, 44000);
        for (std::uint16_t m : cf.firmware().motorCommands())
            QVERIFY(m > 30000);
        QVERIFY(cf.state().body.position.z() > 0.01);
    }

    // An emergency stop locks the drone (supervisor.info bit 6 in its log) and thrust setpoints
    // give 0 motor commands until the restart cflib's PowerSwitch.reboot_to_fw sends; then the
    // drone boots afresh where it is (thrust lock re-armed, log blocks gone) and flies again.
    void emergencyStopLocksUntilRestart()
    {
        SimulatedCrazyflie cf(DroneSetup{}, {}, 1);
        startInfoBlock(cf, 0.0);
        cf.receive(rpyt(0, 0, 0, 0), 0.0);
        stream(cf, 0.0, 0.5, 40000);
        QVERIFY(!motorsStopped(cf));
        drain(cf, 0.5);

        cf.receive(fromBytes(QByteArray("\x9D\x03", 2)), 0.5); // e-stop, supervisor port
        const int locked = latestInfo(stream(cf, 0.5, 1.5, 40000));
        QVERIFY(motorsStopped(cf));
        QVERIFY2(locked >= 0 && (locked & vehicle::supervisor_info::kLocked), qPrintable(QString::number(locked, 16)));
        cf.receive(rpyt(0, 0, 0, 0), 1.5);
        stream(cf, 1.5, 2.0, 40000);
        QVERIFY(motorsStopped(cf));

        const Eigen::Vector3d where = cf.state().body.position;
        cf.receive(fromBytes(QByteArray("\xFF\xFE\xFF", 3)), 2.0); // reset init
        const std::vector<crtp::Packet> init = drain(cf, 2.0);
        QCOMPARE(init.size(), std::size_t{1});
        QCOMPARE(toBytes(init.front()).left(3), QByteArray("\xFF\xFE\xFF", 3));
        cf.receive(fromBytes(QByteArray("\xFF\xFE\xF0\x01", 4)), 2.0); // reset to firmware
        run(cf, 2.0, 2.09);
        QCOMPARE(cf.boots(), 1); // the nRF waits 100 ms first
        run(cf, 2.09, 2.11);
        QCOMPARE(cf.boots(), 2);
        QCOMPARE(cf.state().body.position, where);
        QVERIFY(!cf.firmware().supervisor().locked());
        QVERIFY(cf.firmware().commander().thrustLocked());

        // The old log block is gone: starting it again is ENOENT.
        cf.receive(crtp::encode(crtp::UplinkMessage{crtp::LogStartBlock{7, 20, false}}), 2.2);
        const auto start = crtp::decodeDownlink(cf.receive(crtp::Packet{}, 2.2));
        QVERIFY(start.ok());
        QCOMPARE(std::get<crtp::LogControlReply>(start.value()).errorCode, std::uint8_t{2});

        stream(cf, 2.2, 2.6, 40000); // thrust lock: still 0
        QVERIFY(motorsStopped(cf));
        cf.receive(rpyt(0, 0, 0, 0), 2.6);
        stream(cf, 2.6, 3.0, 40000);
        QVERIFY(!motorsStopped(cf));
    }

    // cflib's stm_power_cycle: STM32 off (the firmware stops, the nRF stays up), then on.
    void stmPowerCycleReboots()
    {
        SimulatedCrazyflie cf(DroneSetup{}, {}, 1);
        cf.receive(rpyt(0, 0, 0, 0), 0.0);
        stream(cf, 0.0, 0.5, 40000);
        cf.receive(fromBytes(QByteArray("\xFF\xFE\x02", 3)), 0.5);
        QVERIFY(!cf.firmwareRunning());
        stream(cf, 0.5, 1.0, 40000);
        QVERIFY(motorsStopped(cf));
        cf.receive(fromBytes(QByteArray("\xFF\xFE\x03", 3)), 1.0);
        QVERIFY(cf.firmwareRunning());
        QCOMPARE(cf.boots(), 2);
        QCOMPARE(cf.firmware().supervisor().state(), vehicle::SupervisorState::NotInitialized); // a fresh boot
        stream(cf, 1.0, 1.2, 40000);
        QVERIFY(motorsStopped(cf)); // the thrust lock is armed again
        cf.receive(rpyt(0, 0, 0, 0), 1.2);
        stream(cf, 1.2, 1.5, 40000);
        QVERIFY(!motorsStopped(cf));
    }

    // supervisor.info is u16 from 2023.06; the older releases are modelled with a u8, which
    // carries the low byte only.
    void supervisorInfoWidth_data()
    {
        QTest::addColumn<int>("version");
        QTest::addColumn<int>("tocType");
        QTest::addColumn<int>("expected");
        QTest::newRow("2026.04 u16") << int(vehicle::FirmwareVersion::Fw2026_04) << 2
                                     << int(vehicle::supervisor_info::kArmed | vehicle::supervisor_info::kAutoArm
                                            | vehicle::supervisor_info::kCanFly | vehicle::supervisor_info::kHighLevelFinished);
        QTest::newRow("2021.06 u8") << int(vehicle::FirmwareVersion::Fw2021_06) << 1
                                    << int(vehicle::supervisor_info::kCanFly);
    }

    void supervisorInfoWidth()
    {
        QFETCH(int, version);
        QFETCH(int, tocType);
        QFETCH(int, expected);
        SimulatedCrazyflie cf(setupFor(static_cast<vehicle::FirmwareVersion>(version)), {}, 1);
        cf.receive(crtp::encode(crtp::UplinkMessage{crtp::TocItemRequest{crtp::Port::Log, kSupervisorInfoId}}), 0.0);
        const auto item = crtp::decodeDownlink(cf.receive(crtp::Packet{}, 0.0));
        QVERIFY(item.ok());
        const auto &toc = std::get<crtp::TocItemReply>(item.value());
        QCOMPARE(QString::fromStdString(toc.group + "." + toc.name), QStringLiteral("supervisor.info"));
        QCOMPARE(int(toc.type), tocType);
        startInfoBlock(cf, 0.0, static_cast<std::uint8_t>(tocType << 4 | tocType));
        run(cf, 0.0, 0.5);
        const std::vector<crtp::Packet> packets = drain(cf, 0.5);
        std::size_t valueBytes = 0;
        for (const crtp::Packet &p : packets) {
            const auto decoded = crtp::decodeDownlink(p);
            if (const auto *data = decoded.ok() ? std::get_if<crtp::LogData>(&decoded.value()) : nullptr)
                valueBytes = data->size;
        }
        QCOMPARE(valueBytes, std::size_t(tocType == 2 ? 2 : 1));
        QCOMPARE(latestInfo(packets), expected);
    }
};

QTEST_GUILESS_MAIN(TestSimulatedCrazyflie)
#include "tst_simulatedcrazyflie.moc"
