// CRTP message codec against byte vectors written out from the firmware's packet layouts
// (bitcraze/crazyflie-firmware crtp_commander_rpyt.c, crtp_commander_generic.c,
// crtp_localization_service.c, crtp_commander_high_level.c, param_logic.c, log.c; rows v1-v30):
// every vector encodes byte-exact and decodes back to the same fields; malformed packets are
// rejected with an error that names the port, the field and what was expected; the compressed
// quaternion (cflib utils/encoding.py) round-trips.

#include "radio/CrtpMessages.h"

#include <QByteArray>
#include <QRandomGenerator>
#include <QTest>

#include <cmath>
#include <numbers>

using namespace swarm::crtp;

Q_DECLARE_METATYPE(swarm::crtp::UplinkMessage)
Q_DECLARE_METATYPE(swarm::crtp::DownlinkMessage)

namespace {

QByteArray toByteArray(std::span<const std::uint8_t> bytes)
{
    return QByteArray(reinterpret_cast<const char *>(bytes.data()), static_cast<qsizetype>(bytes.size()));
}

Packet packetFromBytes(const QByteArray &bytes)
{
    const auto packet = Packet::fromBytes(
        {reinterpret_cast<const std::uint8_t *>(bytes.constData()), static_cast<std::size_t>(bytes.size())});
    return packet.value();
}

QByteArray hex(const char *text)
{
    return QByteArray::fromHex(text);
}

QByteArray withZeros(const char *text, int zeros)
{
    return hex(text) + QByteArray(zeros, '\0');
}

QByteArray cString(const char *text)
{
    return QByteArray(text) + '\0';
}

EchoRequest latencyProbe()
{
    EchoRequest echo; // cflib link_statistics: [0x00, double timestamp 0.0]
    echo.size = 9;
    return echo;
}

PackedPositions vector14Positions()
{
    PackedPositions m;
    m.items = {{{1, {1000, 2000, 3000}}, {2, {-500, 250, 1000}}, {3, {0, 0, 0}}, {4, {1234, -2500, 800}}}};
    m.count = 4;
    return m;
}

PackedPoses vector15Poses()
{
    PackedPoses m;
    m.items = {{{1, {1000, 2000, 3000}, 0xC0000000u}, {2, {-500, 250, 1000}, 0xC0000000u}}};
    m.count = 2;
    return m;
}

ParamValue paramValueU16(std::uint16_t v)
{
    ParamValue value;
    value.type = 0x09;
    value.bytes = {static_cast<std::uint8_t>(v & 0xFF), static_cast<std::uint8_t>(v >> 8)};
    value.size = 2;
    return value;
}

LogData vector26LogData()
{
    return LogData{.blockId = 1, .timestampMs = 0x012345, .values = {0xCD, 0xCC, 0x6C, 0x40}, .size = 4};
}

float angleBetween(const std::array<float, 4> &a, const std::array<float, 4> &b)
{
    double dot = 0;
    for (std::size_t i = 0; i < 4; ++i)
        dot += double{a[i]} * double{b[i]};
    return static_cast<float>(2.0 * std::acos(std::min(1.0, std::fabs(dot))));
}

std::array<float, 4> normalised(std::array<float, 4> q)
{
    float norm = 0;
    for (float c : q)
        norm += c * c;
    norm = std::sqrt(norm);
    for (float &c : q)
        c /= norm;
    return q;
}

void checkErrorNames(const QString &text, const QStringList &fragments)
{
    for (const QString &fragment : fragments)
        QVERIFY2(text.contains(fragment), qPrintable(QStringLiteral("'%1' not in: %2").arg(fragment, text)));
}

} // namespace

class TestCrtpCodec : public QObject
{
    Q_OBJECT

private slots:
    void uplinkVectors_data()
    {
        QTest::addColumn<QByteArray>("bytes");
        QTest::addColumn<UplinkMessage>("message");

        QTest::newRow("v1 null") << hex("FF") << UplinkMessage{NullPacket{}};
        QTest::newRow("v4 RPYT thrust unlock") << withZeros("3C", 14) << UplinkMessage{RpytSetpoint{}};
        QTest::newRow("v5 RPYT thrust 30000") << hex("3C 00 00 00 00 00 00 00 00 00 00 00 00 30 75")
                                             << UplinkMessage{RpytSetpoint{.thrust = 30000}};
        QTest::newRow("v6 RPYT pitch -10") << hex("3C 00 00 00 00 00 00 20 C1 00 00 00 00 30 75")
                                          << UplinkMessage{RpytSetpoint{.pitch = -10.0f, .thrust = 30000}};
        QTest::newRow("v7 generic stop") << hex("7C 00") << UplinkMessage{StopSetpoint{}};
        QTest::newRow("v8 notify-setpoint-stop") << hex("7D 00 00 00 00 00") << UplinkMessage{NotifySetpointStop{}};
        QTest::newRow("v9 hover z 0.5") << hex("7C 0A 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 3F")
                                       << UplinkMessage{HoverSetpoint{.z = 0.5f}};
        QTest::newRow("v10 position 1,2,3 yaw 90")
            << hex("7C 07 00 00 80 3F 00 00 00 40 00 00 40 40 00 00 B4 42")
            << UplinkMessage{PositionSetpoint{.x = 1, .y = 2, .z = 3, .yawDeg = 90}};
        QTest::newRow("v11 full state")
            << hex("7C 06 E8 03 D0 07 B8 0B 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 C0 00 00 00 00 00 00")
            << UplinkMessage{FullStateSetpoint{.position = {1, 2, 3}}};
        QTest::newRow("v12 external position") << hex("6C 00 00 80 3F 00 00 00 40 00 00 40 40")
                                              << UplinkMessage{ExternalPosition{.x = 1, .y = 2, .z = 3}};
        QTest::newRow("v13 external pose")
            << hex("6D 08 00 00 80 3F 00 00 00 40 00 00 40 40 00 00 00 00 00 00 00 00 00 00 00 00 00 00 80 3F")
            << UplinkMessage{ExternalPose{.position = {1, 2, 3}, .quaternion = {0, 0, 0, 1}}};
        QTest::newRow("v14 packed positions")
            << hex("6E 01 E8 03 D0 07 B8 0B 02 0C FE FA 00 E8 03 03 00 00 00 00 00 00 04 D2 04 3C F6 20 03")
            << UplinkMessage{vector14Positions()};
        QTest::newRow("v15 packed poses")
            << hex("6D 09 01 E8 03 D0 07 B8 0B 00 00 00 C0 02 0C FE FA 00 E8 03 00 00 00 C0")
            << UplinkMessage{vector15Poses()};
        QTest::newRow("v16 HL takeoff") << hex("8C 07 00 00 00 80 3F 00 00 00 00 00 00 00 00 40")
                                       << UplinkMessage{HighLevelTakeoffLand{.height = 1, .duration = 2}};
        QTest::newRow("v17 HL land") << hex("8C 08 00 00 00 00 00 00 00 00 00 00 00 00 00 40")
                                    << UplinkMessage{HighLevelTakeoffLand{.land = true, .duration = 2}};
        QTest::newRow("v18 HL stop") << hex("8C 03 00") << UplinkMessage{HighLevelStop{}};
        QTest::newRow("v19 HL go to")
            << hex("8C 0C 00 00 00 00 00 80 3F 00 00 00 40 00 00 80 3F 00 00 00 00 00 00 40 40")
            << UplinkMessage{HighLevelGoTo{.x = 1, .y = 2, .z = 1, .duration = 3}};
        QTest::newRow("v20 HL define trajectory")
            << hex("8C 06 01 01 00 00 00 00 00 0A")
            << UplinkMessage{HighLevelDefineTrajectory{.trajectoryId = 1, .pieceCount = 10}};
        QTest::newRow("v20 HL start trajectory")
            << hex("8C 0D 00 00 00 00 01 00 00 80 3F")
            << UplinkMessage{HighLevelStartTrajectory{.trajectoryId = 1, .timescale = 1.0f}};
        QTest::newRow("v21 e-stop supervisor") << hex("9D 03") << UplinkMessage{EmergencyStop{}};
        QTest::newRow("v21 e-stop legacy") << hex("6D 03") << UplinkMessage{EmergencyStop{.legacy = true}};
        // Supervisor layouts (firmware crtp_supervisor.md): the watchdog sits next to the stop command.
        QTest::newRow("e-stop watchdog supervisor") << hex("9D 04") << UplinkMessage{EmergencyStopWatchdog{}};
        QTest::newRow("e-stop watchdog legacy") << hex("6D 04")
                                                << UplinkMessage{EmergencyStopWatchdog{.legacy = true}};
        QTest::newRow("v22 set stabilizer.controller")
            << hex("2F 00 73 74 61 62 69 6C 69 7A 65 72 00 63 6F 6E 74 72 6F 6C 6C 65 72 00 08 02")
            << UplinkMessage{ParamSetByNameRequest{
                   .group = "stabilizer", .name = "controller", .value = paramValueU8(2)}};
        QTest::newRow("v23 set kalman.resetEstimation")
            << hex("2F 00 6B 61 6C 6D 61 6E 00 72 65 73 65 74 45 73 74 69 6D 61 74 69 6F 6E 00 08 01")
            << UplinkMessage{ParamSetByNameRequest{
                   .group = "kalman", .name = "resetEstimation", .value = paramValueU8(1)}};
        QTest::newRow("set-by-name float") // param_logic.c layout with a 4-byte value
            << hex("2F 00 61 00 62 00 06 00 00 80 3F")
            << UplinkMessage{ParamSetByNameRequest{.group = "a", .name = "b", .value = paramValueFloat(1.0f)}};
        QTest::newRow("v24 param TOC info") << hex("2C 03") << UplinkMessage{TocInfoRequest{.port = Port::Param}};
        QTest::newRow("v24 param TOC item 5") << hex("2C 02 05 00")
                                             << UplinkMessage{TocItemRequest{.port = Port::Param, .id = 5}};
        QTest::newRow("v24 param write 0x0123 = 1")
            << hex("2E 23 01 01") << UplinkMessage{ParamWriteRequest{.id = 0x0123, .value = paramValueU8(1)}};
        QTest::newRow("v24 param read 0x0123") << hex("2D 23 01") << UplinkMessage{ParamReadRequest{.id = 0x0123}};
        QTest::newRow("v25 log TOC info") << hex("5C 03") << UplinkMessage{TocInfoRequest{.port = Port::Log}};
        QTest::newRow("log TOC item 0x0102") << hex("5C 02 02 01")
                                            << UplinkMessage{TocItemRequest{.port = Port::Log, .id = 0x0102}};
        QTest::newRow("v25 log create block")
            << hex("5D 06 01 77 50 00")
            << UplinkMessage{LogCreateBlock{.blockId = 1, .items = {{.type = 0x77, .variableId = 0x0050}}}};
        QTest::newRow("log append block, two items")
            << hex("5D 07 02 77 50 00 22 01 01")
            << UplinkMessage{LogCreateBlock{.append = true, .blockId = 2, .items = {{0x77, 0x0050}, {0x22, 0x0101}}}};
        QTest::newRow("v25 log start legacy 100 ms")
            << hex("5D 03 01 0A") << UplinkMessage{LogStartBlock{.blockId = 1, .periodMs = 100, .legacyUnits = true}};
        QTest::newRow("v25 log start v2 100 ms")
            << hex("5D 08 01 64 00") << UplinkMessage{LogStartBlock{.blockId = 1, .periodMs = 100, .legacyUnits = false}};
        QTest::newRow("v25 log reset") << hex("5D 05") << UplinkMessage{LogReset{}};
        QTest::newRow("log stop") << hex("5D 04 01") << UplinkMessage{LogStopBlock{.blockId = 1}};
        QTest::newRow("log delete") << hex("5D 02 01") << UplinkMessage{LogDeleteBlock{.blockId = 1}};
        QTest::newRow("v27 protocol version") << hex("DD 00") << UplinkMessage{GetProtocolVersion{}};
        // crtp_supervisor.c CMD_ARM_SYSTEM on port 9 channel 1; platformservice.c armSystem on
        // port 13 channel 0; the byte after the command is doArm.
        QTest::newRow("arm, supervisor port") << hex("9D 01 01") << UplinkMessage{ArmingRequest{.arm = true}};
        QTest::newRow("disarm, supervisor port") << hex("9D 01 00") << UplinkMessage{ArmingRequest{.arm = false}};
        QTest::newRow("arm, platform port") << hex("DC 01 01")
                                            << UplinkMessage{ArmingRequest{.arm = true, .legacy = true}};
        QTest::newRow("disarm, platform port") << hex("DC 01 00")
                                               << UplinkMessage{ArmingRequest{.arm = false, .legacy = true}};
        // cflib power_switch.py: CRTPPacket(0xFF, [0xFE, cmd] + data); nrf main.c handleBootloaderCmd.
        QTest::newRow("nRF reset init") << hex("FF FE FF")
                                        << UplinkMessage{NrfBootloaderCommand{.command = NrfCommand::ResetInit}};
        QTest::newRow("nRF reset to firmware") << hex("FF FE F0 01")
                                               << UplinkMessage{NrfBootloaderCommand{.command = NrfCommand::Reset}};
        QTest::newRow("nRF reset to bootloader")
            << hex("FF FE F0 00") << UplinkMessage{NrfBootloaderCommand{.command = NrfCommand::Reset, .toFirmware = false}};
        QTest::newRow("nRF STM32 off") << hex("FF FE 02") << UplinkMessage{NrfBootloaderCommand{.command = NrfCommand::SysOff}};
        QTest::newRow("nRF STM32 on") << hex("FF FE 03") << UplinkMessage{NrfBootloaderCommand{.command = NrfCommand::SysOn}};
        QTest::newRow("nRF all off") << hex("FF FE 01") << UplinkMessage{NrfBootloaderCommand{.command = NrfCommand::AllOff}};
        QTest::newRow("v27 echo latency probe") << withZeros("FC 00", 8) << UplinkMessage{latencyProbe()};
    }

    void uplinkVectors()
    {
        QFETCH(QByteArray, bytes);
        QFETCH(UplinkMessage, message);

        QCOMPARE(toByteArray(encode(message).bytes()), bytes);

        const auto decoded = decodeUplink(packetFromBytes(bytes));
        QVERIFY2(decoded.ok(), qPrintable(decoded.ok() ? QString() : decoded.error().toString()));
        QVERIFY2(*decoded == message,
            qPrintable(QStringLiteral("decoded message encodes as %1")
                           .arg(QString::fromLatin1(toByteArray(encode(*decoded).bytes()).toHex(' ')))));
    }

    // Packets that decode but are not what encode() produces: link-layer forms of the null port and
    // headers whose safelink bits differ from cflib's 0x0C.
    void uplinkDecodeOnly_data()
    {
        QTest::addColumn<QByteArray>("bytes");
        QTest::addColumn<UplinkMessage>("message");
        QTest::newRow("v2 safelink enable") << hex("FF 05 01") << UplinkMessage{NullPacket{}};
        QTest::newRow("v3 scan probe") << hex("FF FF FF") << UplinkMessage{NullPacket{}};
        QTest::newRow("bootloader packet, unknown command") << hex("FF FE 10") << UplinkMessage{NullPacket{}};
        // The nRF ignores a RESET that is not exactly 4 bytes (packet->size == 4).
        QTest::newRow("nRF reset without its byte") << hex("FF FE F0") << UplinkMessage{NullPacket{}};
        QTest::newRow("nRF reset with a byte too many") << hex("FF FE F0 01 00") << UplinkMessage{NullPacket{}};
        // cflib's legacy PowerSwitch path sends the raw header 0xF3 (link bits clear).
        QTest::newRow("nRF reset, link bits clear") << hex("F3 FE F0 01")
                                                    << UplinkMessage{NrfBootloaderCommand{.command = NrfCommand::Reset}};
        QTest::newRow("null with safelink bits clear") << hex("F3") << UplinkMessage{NullPacket{}};
        QTest::newRow("RPYT, safelink up bit clear")
            << hex("34 00 00 00 00 00 00 00 00 00 00 00 00 30 75") << UplinkMessage{RpytSetpoint{.thrust = 30000}};
        QTest::newRow("e-stop, both link bits clear") << hex("91 03") << UplinkMessage{EmergencyStop{}};
        QTest::newRow("legacy start, odd period byte")
            << hex("5D 03 01 FF") << UplinkMessage{LogStartBlock{.blockId = 1, .periodMs = 2550, .legacyUnits = true}};
    }

    void uplinkDecodeOnly()
    {
        QFETCH(QByteArray, bytes);
        QFETCH(UplinkMessage, message);
        const auto decoded = decodeUplink(packetFromBytes(bytes));
        QVERIFY2(decoded.ok(), qPrintable(decoded.ok() ? QString() : decoded.error().toString()));
        QVERIFY(*decoded == message);
    }

    void downlinkVectors_data()
    {
        QTest::addColumn<QByteArray>("bytes");
        QTest::addColumn<DownlinkMessage>("message");
        QTest::newRow("v1 null") << hex("FF") << DownlinkMessage{NullPacket{}};
        QTest::newRow("v26 log data pm.vbat 3.7") << hex("5E 01 45 23 01 CD CC 6C 40")
                                                 << DownlinkMessage{vector26LogData()};
        QTest::newRow("log data, no values") << hex("5E 07 FF FF FF")
                                            << DownlinkMessage{LogData{.blockId = 7, .timestampMs = 0xFFFFFF}};
        EchoReply echo;
        echo.size = 9;
        QTest::newRow("v27 echo reply") << withZeros("FC 00", 8) << DownlinkMessage{echo};
        // The replies below follow the layouts of param_logic.c and log.c.
        QTest::newRow("param TOC info")
            << hex("2C 03 50 01 EF BE AD DE")
            << DownlinkMessage{TocInfoReply{.port = Port::Param, .count = 0x0150, .crc = 0xDEADBEEF}};
        QTest::newRow("log TOC info")
            << hex("5C 03 50 01 EF BE AD DE 10 80")
            << DownlinkMessage{TocInfoReply{
                   .port = Port::Log, .count = 0x0150, .crc = 0xDEADBEEF, .maxBlocks = 16, .maxOps = 128}};
        QTest::newRow("param TOC item")
            << hex("2C 02 05 00 08") + cString("stabilizer") + cString("controller")
            << DownlinkMessage{TocItemReply{
                   .port = Port::Param, .id = 5, .type = 0x08, .group = "stabilizer", .name = "controller"}};
        QTest::newRow("log TOC item")
            << hex("5C 02 50 00 07") + cString("pm") + cString("vbat")
            << DownlinkMessage{TocItemReply{.port = Port::Log, .id = 0x50, .type = 0x07, .group = "pm", .name = "vbat"}};
        ParamValue u16 = paramValueU16(0x1234);
        u16.type = ParamValue{}.type; // decoding cannot know the type (CrtpMessages.h)
        QTest::newRow("param read reply") << hex("2D 23 01 00 34 12")
                                         << DownlinkMessage{ParamReadReply{.id = 0x0123, .value = u16}};
        QTest::newRow("param read reply, ENOENT") << hex("2D 23 01 02")
                                                 << DownlinkMessage{ParamReadReply{.id = 0x0123, .status = 2}};
        QTest::newRow("param write reply") << hex("2E 23 01 01")
                                          << DownlinkMessage{ParamWriteReply{.id = 0x0123, .value = paramValueU8(1)}};
        QTest::newRow("set-by-name reply")
            << hex("2F 00") + cString("stabilizer") + cString("controller") + hex("00")
            << DownlinkMessage{ParamSetByNameReply{.group = "stabilizer", .name = "controller"}};
        QTest::newRow("log control reply ENOMEM")
            << hex("5D 06 01 0C") << DownlinkMessage{LogControlReply{.command = 6, .blockId = 1, .errorCode = 12}};
        QTest::newRow("protocol version 12") << hex("DD 00 0C") << DownlinkMessage{ProtocolVersionReply{.version = 12}};
        QTest::newRow("console text") << hex("0C") + QByteArray("ok\n") << DownlinkMessage{ConsoleText{.text = "ok\n"}};
        // crtp_supervisor.c sendSupervisorResponse: [CMD_RESPONSE | cmd, success, isArmed].
        QTest::newRow("arming reply, supervisor port")
            << hex("9D 81 01 01") << DownlinkMessage{ArmingReply{.success = true, .armed = true}};
        QTest::newRow("arming refused, supervisor port")
            << hex("9D 81 00 00") << DownlinkMessage{ArmingReply{.success = false, .armed = false}};
        // platformservice.c echoes [armSystem, success, isArmed] (2026.04), or only
        // [armSystem, success] before (p->size = 2).
        QTest::newRow("arming reply, platform port 2026.04")
            << hex("DC 01 01 01") << DownlinkMessage{ArmingReply{.legacy = true, .success = true, .armed = true}};
        QTest::newRow("arming reply, platform port 2023.06")
            << hex("DC 01 00") << DownlinkMessage{ArmingReply{.legacy = true, .success = false, .armedKnown = false}};
    }

    void downlinkVectors()
    {
        QFETCH(QByteArray, bytes);
        QFETCH(DownlinkMessage, message);

        QCOMPARE(toByteArray(encode(message).bytes()), bytes);

        const auto decoded = decodeDownlink(packetFromBytes(bytes));
        QVERIFY2(decoded.ok(), qPrintable(decoded.ok() ? QString() : decoded.error().toString()));
        QVERIFY2(*decoded == message,
            qPrintable(QStringLiteral("decoded message encodes as %1")
                           .arg(QString::fromLatin1(toByteArray(encode(*decoded).bytes()).toHex(' ')))));
    }

    // The nRF's empty ack byte (crazyflie2-nrf-firmware src/esb.c) is a null-port header with the
    // safelink down bit.
    void downlinkNullForms_data()
    {
        QTest::addColumn<QByteArray>("bytes");
        QTest::newRow("v30 empty ack, down bit 0") << hex("F3");
        QTest::newRow("v30 empty ack, down bit 1") << hex("F7");
        QTest::newRow("RSSI ack") << hex("F3 01 2D");
    }

    void downlinkNullForms()
    {
        QFETCH(QByteArray, bytes);
        const auto decoded = decodeDownlink(packetFromBytes(bytes));
        QVERIFY(decoded.ok());
        QVERIFY(std::holds_alternative<NullPacket>(*decoded));
    }

    void malformedUplink_data()
    {
        QTest::addColumn<QByteArray>("bytes");
        QTest::addColumn<QStringList>("fragments");
        const auto f = [](std::initializer_list<const char *> list) {
            QStringList out;
            for (const char *s : list)
                out << QString::fromUtf8(s);
            return out;
        };

        QTest::newRow("RPYT empty") << hex("3C") << f({"port 3", "payload is 0 bytes, expected 14 bytes"});
        QTest::newRow("arming flag 2") << hex("9D 01 02") << f({"arming request", "'arm'"});
        QTest::newRow("arming without flag") << hex("DC 01") << f({"arming request", "'arm'", "runs past"});
        QTest::newRow("platform continuous wave") << hex("DC 00 01") << f({"port 13", "'command'", "unknown value 0"});
        QTest::newRow("RPYT short") << withZeros("3C", 13) << f({"RPYT", "payload is 13 bytes, expected 14 bytes"});
        QTest::newRow("RPYT long") << withZeros("3C", 15) << f({"payload is 15 bytes, expected 14 bytes"});
        QTest::newRow("RPYT NaN roll") << withZeros("3C 00 00 C0 7F", 10) << f({"'roll'", "offset 0", "NaN"});
        QTest::newRow("RPYT infinite yaw rate")
            << hex("3C 00 00 00 00 00 00 00 00 00 00 80 7F 00 00") << f({"'yawRate'", "offset 8", "infinite"});
        QTest::newRow("position -Inf x") << hex("7C 07 00 00 80 FF 00 00 00 40 00 00 40 40 00 00 B4 42")
                                         << f({"position setpoint", "'x'", "offset 1", "infinite"});
        QTest::newRow("hover NaN z") << hex("7C 0A 00 00 00 00 00 00 00 00 00 00 00 00 00 00 C0 7F")
                                     << f({"hover", "'z'", "offset 13", "NaN"});
        QTest::newRow("hover short") << withZeros("7C 0A", 15) << f({"hover", "expected 17 bytes"});
        QTest::newRow("generic empty") << hex("7C") << f({"port 7", "'type'", "runs past the end"});
        QTest::newRow("generic unknown type 99") << hex("7C 63") << f({"port 7", "'type'", "unknown value 99"});
        QTest::newRow("generic legacy velocity type 1") << withZeros("7C 01", 16) << f({"'type'", "unknown value 1"});
        QTest::newRow("stop with trailing byte") << hex("7C 00 00") << f({"stop", "payload is 2 bytes, expected 1 byte"});
        QTest::newRow("notify-stop without its field")
            << hex("7D 00") << f({"port 7", "channel 1", "notify-setpoint-stop", "payload is 1 byte, expected 5 bytes"});
        QTest::newRow("meta-command unknown type") << hex("7D 01 00 00 00 00") << f({"'type'", "unknown value 1"});
        QTest::newRow("full state short") << withZeros("7C 06", 27) << f({"full-state", "expected 29 bytes"});
        QTest::newRow("full state impossible quaternion")
            << withZeros("7C 06", 18) + hex("FF FD 7F 1F") + QByteArray(6, '\0')
            << f({"'quaternion'", "offset 19", "unit quaternion"});
        QTest::newRow("external position short") << withZeros("6C", 11) << f({"port 6", "expected 12 bytes"});
        QTest::newRow("external position NaN y") << hex("6C 00 00 80 3F 00 00 C0 FF 00 00 40 40")
                                                 << f({"'y'", "offset 4", "NaN"});
        QTest::newRow("external pose NaN qw") << withZeros("6D 08", 24) + hex("00 00 C0 7F")
                                              << f({"external pose", "'quaternion'", "offset 25", "NaN"});
        QTest::newRow("localization LPP type") << hex("6D 02") << f({"port 6", "channel 1", "'type'", "unknown value 2"});
        QTest::newRow("packed positions, partial item") << withZeros("6E", 8)
                                                        << f({"packed external positions", "payload is 8 bytes"});
        QTest::newRow("packed positions, none") << hex("6E") << f({"packed external positions", "payload is 0 bytes"});
        QTest::newRow("packed poses, partial item") << withZeros("6D 09", 12) << f({"packed external poses"});
        QTest::newRow("packed poses, impossible quaternion in item 1")
            << hex("6D 09 01 E8 03 D0 07 B8 0B 00 00 00 C0 02 00 00 00 00 00 00 FF FD 7F 1F")
            << f({"item 1", "'quaternion'", "offset 19"});
        QTest::newRow("takeoff useCurrentYaw 2") << hex("8C 07 00 00 00 80 3F 00 00 00 00 02 00 00 00 40")
                                                 << f({"TAKEOFF_2", "'useCurrentYaw'", "offset 10", "expected 0 or 1"});
        QTest::newRow("takeoff NaN height") << hex("8C 07 00 00 00 C0 7F 00 00 00 00 00 00 00 00 40")
                                            << f({"'height'", "offset 2", "NaN"});
        QTest::newRow("deprecated takeoff v1") << hex("8C 01 00 00 00 80 3F 00 00 00 40")
                                               << f({"port 8", "'command'", "unknown value 1"});
        QTest::newRow("go to short") << withZeros("8C 0C", 22) << f({"GO_TO_2", "expected 24 bytes"});
        QTest::newRow("define trajectory, location 0") << hex("8C 06 01 00 00 00 00 00 00 0A")
                                                       << f({"'location'", "offset 2", "unknown value 0"});
        QTest::newRow("define trajectory, type 2") << hex("8C 06 01 01 02 00 00 00 00 0A")
                                                   << f({"'type'", "offset 3", "unknown value 2"});
        QTest::newRow("start trajectory reversed 5") << hex("8C 0D 00 00 00 05 01 00 00 80 3F")
                                                     << f({"'reversed'", "offset 4"});
        QTest::newRow("e-stop trailing byte") << hex("9D 03 00") << f({"emergency stop", "payload is 2 bytes, expected 1 byte"});
        QTest::newRow("supervisor channel 0") << hex("9C 00") << f({"port 9 (supervisor) channel 0", "no uplink message"});
        QTest::newRow("memory port") << hex("4C 00") << f({"port 4 (memory)", "no uplink message"});
        QTest::newRow("unassigned port 1") << hex("1C 00") << f({"port 1 (unassigned)"});
        QTest::newRow("link source channel") << hex("FD 00") << f({"port 15 (link control) channel 1"});
        QTest::newRow("console on uplink") << hex("0C 41") << f({"port 0 (console)", "no uplink message"});
        QTest::newRow("set-by-name group not terminated")
            << hex("2F 00") + QByteArray("stabilizer") << f({"SET_BY_NAME", "'group'", "offset 1", "NUL-terminated"});
        QTest::newRow("set-by-name name not terminated")
            << hex("2F 00") + cString("stabilizer") + QByteArray("controller") << f({"'name'", "offset 12", "NUL-terminated"});
        QTest::newRow("set-by-name empty group") << hex("2F 00 00 62 00 08 01") << f({"'group'", "offset 1", "empty"});
        QTest::newRow("set-by-name without type") << hex("2F 00 61 00 62 00") << f({"'type'", "offset 5", "runs past"});
        QTest::newRow("set-by-name without value") << hex("2F 00 61 00 62 00 08") << f({"'value'", "has 0 bytes"});
        QTest::newRow("set-by-name u8 with 2 bytes") << hex("2F 00 61 00 62 00 08 02 00")
                                                     << f({"'value'", "offset 6", "type 0x08 takes 1 byte"});
        QTest::newRow("param misc persistent store") << hex("2F 03 61 00 62 00") << f({"port 2", "channel 3", "unknown value 3"});
        QTest::newRow("param write without value") << hex("2E 23 01") << f({"param write", "'value'", "offset 2"});
        QTest::newRow("param write 9-byte value") << withZeros("2E 23 01", 9) << f({"'value'", "has 9 bytes, expected 1..8"});
        QTest::newRow("param read long") << hex("2D 23 01 00") << f({"param read", "expected 2 bytes"});
        QTest::newRow("param TOC v1 command") << hex("2C 00 05") << f({"port 2", "channel 0", "'command'", "unknown value 0"});
        QTest::newRow("log TOC item short") << hex("5C 02 05") << f({"port 5", "GET_ITEM_V2", "expected 3 bytes"});
        QTest::newRow("log create, partial item") << hex("5D 06 01 77 50")
                                                  << f({"CREATE_BLOCK_V2", "2 bytes of items", "multiple of 3"});
        QTest::newRow("log create, fetch type 9") << hex("5D 06 01 99 50 00") << f({"item 0", "'type'", "offset 2", "0x99"});
        QTest::newRow("log create, no storage type") << hex("5D 06 01 77 50 00 07 51 00")
                                                     << f({"item 1", "'type'", "offset 5", "0x07"});
        QTest::newRow("log control unknown") << hex("5D 09 01") << f({"'command'", "unknown value 9"});
        QTest::newRow("log start legacy short") << hex("5D 03 01") << f({"log START", "expected 3 bytes"});
        QTest::newRow("log data on uplink") << hex("5E 01 00 00 00") << f({"port 5 (log) channel 2", "no uplink message"});
        QTest::newRow("platform firmware version") << hex("DD 01") << f({"port 13", "'command'", "unknown value 1"});
        QTest::newRow("platform app channel") << hex("DE 00") << f({"port 13 (platform) channel 2", "no uplink message"});
        QTest::newRow("protocol version trailing") << hex("DD 00 00") << f({"protocol version", "expected 1 byte"});
    }

    void malformedUplink()
    {
        QFETCH(QByteArray, bytes);
        QFETCH(QStringList, fragments);
        const auto decoded = decodeUplink(packetFromBytes(bytes));
        QVERIFY2(!decoded.ok(), "malformed packet was accepted");
        checkErrorNames(decoded.error().toString(), fragments);
    }

    void malformedDownlink_data()
    {
        QTest::addColumn<QByteArray>("bytes");
        QTest::addColumn<QStringList>("fragments");
        const auto f = [](std::initializer_list<const char *> list) {
            QStringList out;
            for (const char *s : list)
                out << QString::fromUtf8(s);
            return out;
        };
        QTest::newRow("log data empty") << hex("5E") << f({"log data", "'blockId'", "runs past"});
        QTest::newRow("supervisor arming reply without armed") << hex("9D 81 01") << f({"arming reply", "'armed'"});
        QTest::newRow("log data short timestamp") << hex("5E 01 45 23") << f({"'timestampMs'", "offset 1"});
        QTest::newRow("TOC item past the end") << hex("2C 02") << f({"port 2", "past the end of the TOC"});
        QTest::newRow("TOC item name not terminated") << hex("2C 02 05 00 08 61 00 62") << f({"'name'", "offset 6", "NUL"});
        QTest::newRow("TOC item missing name") << hex("2C 02 05 00 08 61 00") << f({"'name'", "NUL"});
        QTest::newRow("param TOC info short") << hex("2C 03 00 00") << f({"GET_INFO_V2 reply", "expected 7 bytes"});
        QTest::newRow("log TOC info in param size") << hex("5C 03 50 01 EF BE AD DE") << f({"port 5", "expected 9 bytes"});
        QTest::newRow("TOC unknown command") << hex("5C 01") << f({"'command'", "unknown value 1"});
        QTest::newRow("param read ok without value") << hex("2D 23 01 00") << f({"param read reply", "'value'", "has 0 bytes"});
        QTest::newRow("param read error with value") << hex("2D 23 01 02 05") << f({"payload is 4 bytes, expected 3 bytes"});
        QTest::newRow("param write reply without value") << hex("2E 23 01") << f({"param write reply", "'value'"});
        QTest::newRow("set-by-name reply without errno") << hex("2F 00 61 00 62 00") << f({"'errorCode'", "runs past"});
        QTest::newRow("param value-updated push") << hex("2F 01 23 01 05") << f({"'command'", "unknown value 1"});
        QTest::newRow("log control reply long") << hex("5D 06 01 00 00") << f({"log control reply", "expected 3 bytes"});
        QTest::newRow("log control reply unknown command") << hex("5D 01 01 00") << f({"'command'", "unknown value 1"});
        QTest::newRow("high-level reply") << hex("8C 07 00 00 00") << f({"port 8", "no downlink message"});
        QTest::newRow("protocol version reply short") << hex("DD 00") << f({"protocol version reply", "expected 2 bytes"});
        QTest::newRow("link source") << hex("FD 42") << f({"port 15", "channel 1", "no downlink message"});
        QTest::newRow("setpoint on downlink") << hex("7C 00") << f({"port 7", "no downlink message"});
    }

    void malformedDownlink()
    {
        QFETCH(QByteArray, bytes);
        QFETCH(QStringList, fragments);
        const auto decoded = decodeDownlink(packetFromBytes(bytes));
        QVERIFY2(!decoded.ok(), "malformed packet was accepted");
        checkErrorNames(decoded.error().toString(), fragments);
    }

    // Full state is quantised to int16 milli-units: round to nearest, saturate at the int16 range.
    void fullStateQuantisation_data()
    {
        QTest::addColumn<float>("value");
        QTest::addColumn<int>("milli");
        QTest::newRow("1.2344 m") << 1.2344f << 1234;
        QTest::newRow("1.2346 m") << 1.2346f << 1235;
        QTest::newRow("-0.0004 m") << -0.0004f << 0;
        QTest::newRow("-2.5 m") << -2.5f << -2500;
        QTest::newRow("40 m saturates") << 40.0f << 32767;
        QTest::newRow("-40 m saturates") << -40.0f << -32768;
    }

    void fullStateQuantisation()
    {
        QFETCH(float, value);
        QFETCH(int, milli);
        FullStateSetpoint m;
        m.position = {value, 0, 0};
        m.bodyRate = {0, 0, value};
        const Packet packet = encode(UplinkMessage{m});
        const auto payload = packet.payload();
        const auto readI16 = [&](std::size_t at) {
            return static_cast<std::int16_t>(payload[at] | (payload[at + 1] << 8));
        };
        QCOMPARE(int{readI16(1)}, milli);  // x, right after the type byte
        QCOMPARE(int{readI16(27)}, milli); // yaw rate, the last field

        const auto decoded = decodeUplink(packet);
        QVERIFY(decoded.ok());
        const auto &back = std::get<FullStateSetpoint>(*decoded);
        QCOMPARE(back.position[0], static_cast<float>(milli) / 1000.0f);
        QCOMPARE(back.bodyRate[2], static_cast<float>(milli) / 1000.0f);
    }

    void quaternionIdentity()
    {
        QCOMPARE(compressQuaternion({0, 0, 0, 1}), 0xC0000000u);
        QCOMPARE(compressQuaternion({0, 0, 0, -1}), 0xC0000000u); // -q is the same rotation
        const std::array<float, 4> identity{0, 0, 0, 1};
        QVERIFY(decompressQuaternion(0xC0000000u) == identity);
    }

    void quaternionRoundTrip_data()
    {
        QTest::addColumn<float>("x");
        QTest::addColumn<float>("y");
        QTest::addColumn<float>("z");
        QTest::addColumn<float>("w");
        const float h = std::numbers::sqrt2_v<float> / 2;
        QTest::newRow("identity") << 0.f << 0.f << 0.f << 1.f;
        QTest::newRow("90 deg about x") << h << 0.f << 0.f << h;
        QTest::newRow("180 deg about y") << 0.f << 1.f << 0.f << 0.f;
        QTest::newRow("90 deg yaw") << 0.f << 0.f << h << h;
        QTest::newRow("largest negative") << 0.1f << 0.2f << -0.9f << 0.3f;
        QTest::newRow("mixed signs") << -0.5f << 0.5f << -0.5f << 0.5f;
        QTest::newRow("small tilt") << 0.01f << -0.02f << 0.3f << 0.95f;
    }

    void quaternionRoundTrip()
    {
        QFETCH(float, x);
        QFETCH(float, y);
        QFETCH(float, z);
        QFETCH(float, w);
        const auto q = normalised({x, y, z, w});
        const auto back = decompressQuaternion(compressQuaternion(q));
        QVERIFY2(angleBetween(q, back) < kMaxQuaternionAngleError,
            qPrintable(QStringLiteral("angle error %1 rad").arg(angleBetween(q, back))));
        QVERIFY(std::fabs(sumOfSquaresOf(back) - 1.0f) < 1e-5f);
    }

    // Worst case over many random rotations: 9-bit components give about 0.22 degrees.
    void quaternionRandomRoundTrip()
    {
        QRandomGenerator random(20240917);
        float worst = 0;
        for (int i = 0; i < 20000; ++i) {
            std::array<float, 4> q{};
            for (float &c : q)
                c = static_cast<float>(random.bounded(2.0) - 1.0);
            if (sumOfSquaresOf(q) < 1e-3f)
                continue;
            q = normalised(q);
            worst = std::max(worst, angleBetween(q, decompressQuaternion(compressQuaternion(q))));
        }
        QVERIFY2(worst < kMaxQuaternionAngleError, qPrintable(QStringLiteral("worst angle error %1 rad").arg(worst)));
    }

    void paramValueHelpers()
    {
        const ParamValue u8 = paramValueU8(0xAB);
        QCOMPARE(int{u8.type}, 0x08);
        QCOMPARE(int{u8.size}, 1);
        QCOMPARE(int{u8.bytes[0]}, 0xAB);
        const ParamValue f = paramValueFloat(3.7f);
        QCOMPARE(int{f.type}, 0x06);
        QCOMPARE(int{f.size}, 4);
        QCOMPARE(toByteArray({f.bytes.data(), f.size}), hex("CD CC 6C 40"));
    }

    // Decoders must handle any byte string: truncate every vector at every length, and feed random
    // packets on the known headers. Whatever decodes must encode back to the very same bytes.
    void truncatedVectorsAreHandled()
    {
        const QList<QByteArray> vectors{hex("3C 00 00 00 00 00 00 20 C1 00 00 00 00 30 75"),
            hex("7C 06 E8 03 D0 07 B8 0B 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 C0 00 00 00 00 00 00"),
            hex("6D 09 01 E8 03 D0 07 B8 0B 00 00 00 C0 02 0C FE FA 00 E8 03 00 00 00 C0"),
            hex("6E 01 E8 03 D0 07 B8 0B 02 0C FE FA 00 E8 03 03 00 00 00 00 00 00 04 D2 04 3C F6 20 03"),
            hex("8C 0C 00 00 00 00 00 80 3F 00 00 00 40 00 00 80 3F 00 00 00 00 00 00 40 40"),
            hex("2F 00 6B 61 6C 6D 61 6E 00 72 65 73 65 74 45 73 74 69 6D 61 74 69 6F 6E 00 08 01"),
            hex("5D 06 01 77 50 00"), hex("2C 02 05 00 08") + cString("pm") + cString("vbat"),
            hex("5C 03 50 01 EF BE AD DE 10 80"), hex("2D 23 01 00 34 12")};
        for (const QByteArray &full : vectors) {
            for (qsizetype n = 1; n < full.size(); ++n)
                checkDecodeThenEncode(full.left(n));
        }
    }

    void randomPacketsAreHandled()
    {
        static constexpr std::array<std::uint8_t, 20> headers{0x0C, 0x2C, 0x2D, 0x2E, 0x2F, 0x3C, 0x5C, 0x5D,
            0x5E, 0x6C, 0x6D, 0x6E, 0x7C, 0x7D, 0x8C, 0x9D, 0xDD, 0xFC, 0xFF, 0x4C};
        QRandomGenerator random(7);
        for (int i = 0; i < 50000; ++i) {
            QByteArray bytes(1 + random.bounded(31), '\0');
            bytes[0] = static_cast<char>(headers[random.bounded(static_cast<int>(headers.size()))]);
            for (qsizetype k = 1; k < bytes.size(); ++k)
                bytes[k] = static_cast<char>(random.bounded(256));
            // Small selector bytes reach the message decoders rather than the unknown-type branch.
            if (bytes.size() > 1 && random.bounded(2) == 0)
                bytes[1] = static_cast<char>(random.bounded(14));
            checkDecodeThenEncode(bytes);
        }
    }

private:
    static constexpr float kMaxQuaternionAngleError = 0.005f; // rad

    static float sumOfSquaresOf(const std::array<float, 4> &q)
    {
        float sum = 0;
        for (float c : q)
            sum += c * c;
        return sum;
    }

    // A decoded full-state quaternion is not canonical (a zero component may carry a sign bit), so
    // full state is only required to decode again; every other message must re-encode exactly.
    static void checkDecodeThenEncode(const QByteArray &bytes)
    {
        const Packet packet = packetFromBytes(bytes);
        if (packet.isNull())
            return;
        if (const auto up = decodeUplink(packet); up.ok()) {
            if (std::holds_alternative<FullStateSetpoint>(*up))
                QVERIFY(decodeUplink(encode(*up)).ok());
            else
                QCOMPARE(toByteArray(encode(*up).bytes()), bytes);
        } else {
            QVERIFY(!up.error().what.isEmpty());
        }
        if (const auto down = decodeDownlink(packet); down.ok())
            QCOMPARE(toByteArray(encode(*down).bytes()), bytes);
        else
            QVERIFY(!down.error().what.isEmpty());
    }
};

QTEST_GUILESS_MAIN(TestCrtpCodec)
#include "tst_crtpcodec.moc"
