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

} // namespace

class TestSimulatedCrazyflie : public QObject
{
    Q_OBJECT

private slots:
    void thrustLockThroughCrtpBytes()
    {
        SimulatedCrazyflie cf(setupFor(vehicle::FirmwareVersion::Fw2026_04), {}, 1);
        // §9 vector 5: RPYT thrust 30000 before any zero-thrust packet: motors stay off.
        cf.receive(bytes({0x3C, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0x30, 0x75}), 0.0);
        run(cf, 0.0, 0.1);
        QCOMPARE(cf.firmware().motorCommands(), (vehicle::MotorCommands{0, 0, 0, 0}));
        QVERIFY(cf.firmware().commander().thrustLocked());
        // §9 vector 4 (all zero) unlocks; vector 5 then spins the motors.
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
        // §9 vector 21: supervisor port (protocol >= 12) and the legacy localization form.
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
        run(cf, 0.06, 0.1);
        QCOMPARE(cf.firmware().commander().state() == vehicle::SupervisorState::Locked, locks);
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
        QCOMPARE(cf.firmware().commander().state(), vehicle::SupervisorState::Flying);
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
        QVERIFY(cf.firmware().commander().state() != vehicle::SupervisorState::Locked);
        // stabilizer.stop = 1 is an emergency stop (supervisor.c).
        crtp::ParamSetByNameRequest stop{"stabilizer", "stop", crtp::paramValueU8(1)};
        cf.receive(crtp::encode(crtp::UplinkMessage{stop}), 0.04);
        QCOMPARE(cf.firmware().commander().state(), vehicle::SupervisorState::Locked);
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
};

QTEST_GUILESS_MAIN(TestSimulatedCrazyflie)
#include "tst_simulatedcrazyflie.moc"
