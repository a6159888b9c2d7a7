// TelemetryBlock::decode: every value of the telemetry log block is checked before it is used
// (TelemetryBlock.h, docs/radio.md "Telemetry"). A TOC may type a variable as anything log.h
// defines and the bytes may be anything: a bad value is never used, its field says "unknown", the
// reason names the variable, the TOC type, the value and the block, and the sample is counted.
// supervisor.info keeps all 16 bits of current firmware (supervisor.c logs it as u16) and says
// when a TOC gave only 8 (older firmware's u8).

#include "radio/CrtpMessages.h"
#include "radio/LogVariableType.h"
#include "radio/TelemetryBlock.h"
#include "radio/TelemetryClient.h"

#include <QByteArray>
#include <QRandomGenerator>
#include <QTest>

#include <bit>
#include <cmath>
#include <cstring>
#include <limits>

using swarm::crtp::Port;
using swarm::crtp::TocItemReply;
using swarm::radio::Telemetry;
using swarm::radio::TelemetryBlock;

namespace {

// log.h types.
constexpr int kU8 = 1, kU16 = 2, kU32 = 3, kI8 = 4, kI16 = 5, kI32 = 6, kFloat = 7, kFp16 = 8;
constexpr int kAbsent = 0; // the TOC has no such variable (pm.state is optional)

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

/// One value as a LogData payload carries it under a log type: little-endian, two's complement
/// for the signed types, IEEE 754 single for float. fp16 rows give their bits with half().
QByteArray wire(int type, double v)
{
    std::uint32_t bits = 0;
    if (type == kFloat)
        bits = std::bit_cast<std::uint32_t>(static_cast<float>(v));
    else if (type == kI8 || type == kI16 || type == kI32)
        bits = static_cast<std::uint32_t>(static_cast<std::int64_t>(v));
    else
        bits = static_cast<std::uint32_t>(static_cast<std::uint64_t>(v));
    const std::size_t size = swarm::radio::logTypeSize(static_cast<std::uint8_t>(type));
    QByteArray out;
    for (std::size_t i = 0; i < size; ++i)
        out.append(static_cast<char>(bits >> (8 * i)));
    return out;
}

QByteArray half(std::uint16_t bits)
{
    QByteArray out;
    out.append(static_cast<char>(bits & 0xFF));
    out.append(static_cast<char>(bits >> 8));
    return out;
}

/// The block a TOC with these types gives: pm.vbat, supervisor.info, pm.state (unless kAbsent),
/// offered in TOC order with ids 0, 1, 2.
TelemetryBlock blockOf(int vbatType, int supervisorType, int powerStateType)
{
    TelemetryBlock block;
    const auto offer = [&](std::uint16_t id, int type, const char *group, const char *name) {
        const swarm::Status offered = block.offer(TocItemReply{Port::Log, id, static_cast<std::uint8_t>(type), group, name});
        QVERIFY2(offered.ok(), qPrintable(offered.ok() ? QString() : offered.error().toString()));
    };
    offer(0, vbatType, "pm", "vbat");
    offer(1, supervisorType, "supervisor", "info");
    if (powerStateType != kAbsent)
        offer(2, powerStateType, "pm", "state");
    return block;
}

/// Decodes one LogData payload of block 1 into `out`; false, without decoding, when its length
/// does not fit the block (decode() asserts that only in debug builds).
bool decodeInto(const TelemetryBlock &block, const QByteArray &values, Telemetry &out, std::uint8_t blockId = 1)
{
    if (static_cast<std::size_t>(values.size()) != block.valueBytes()) {
        qWarning("%lld value bytes for a block of %zu (%s)", static_cast<long long>(values.size()), block.valueBytes(),
            qPrintable(block.layout()));
        return false;
    }
    block.decode(blockId, {reinterpret_cast<const std::uint8_t *>(values.constData()), static_cast<std::size_t>(values.size())}, out);
    return true;
}

// The good values the other variables of a row carry.
constexpr float kGoodVoltage = 3.75f;    // exact in float
constexpr std::uint16_t kGoodInfo = 0x0819; // can be armed, can fly, flying, deck fault (bit 11)
constexpr int kGoodPowerState = 0;

} // namespace

class TestTelemetryBlock : public QObject
{
    Q_OBJECT

private slots:
    void supervisorInfo_data()
    {
        QTest::addColumn<int>("type");
        QTest::addColumn<QByteArray>("bytes");
        QTest::addColumn<int>("expected"); // -1: rejected
        QTest::addColumn<int>("bits");
        QTest::addColumn<QString>("problem");

        const auto bad = [](const char *what) {
            return QStringLiteral("supervisor.info: %1 in LogData of block 1 is not a 16-bit integer (0..65535)")
                .arg(QLatin1String(what));
        };
        // Current firmware: u16, every bit kept.
        QTest::newRow("u16 0x0A5B: bits 9 and 11 above the low byte survive")
            << kU16 << wire(kU16, 0x0A5B) << 0x0A5B << 16 << QString();
        QTest::newRow("u16 0x0700: high-level commander bits 8-10 only") << kU16 << wire(kU16, 0x0700) << 0x0700 << 16 << QString();
        QTest::newRow("u16 0xFFFF") << kU16 << wire(kU16, 0xFFFF) << 0xFFFF << 16 << QString();
        QTest::newRow("u16 0") << kU16 << wire(kU16, 0) << 0 << 16 << QString();
        // Older firmware: u8, the high bits are unknown and read 0.
        QTest::newRow("u8 0x12 (older firmware)") << kU8 << wire(kU8, 0x12) << 0x12 << 8 << QString();
        QTest::newRow("u8 0xFF") << kU8 << wire(kU8, 0xFF) << 0xFF << 8 << QString();
        QTest::newRow("i8 0x7F") << kI8 << wire(kI8, 0x7F) << 0x7F << 8 << QString();
        QTest::newRow("i8 -1") << kI8 << wire(kI8, -1) << -1 << 0 << bad("i8 -1");
        // Wider integer types: the value must fit 16 bits.
        QTest::newRow("u32 65535") << kU32 << wire(kU32, 65535) << 65535 << 16 << QString();
        QTest::newRow("u32 65536") << kU32 << wire(kU32, 65536) << -1 << 0 << bad("u32 65536");
        QTest::newRow("u32 4294967295") << kU32 << wire(kU32, 4294967295.0) << -1 << 0 << bad("u32 4294967295");
        QTest::newRow("i16 -32768") << kI16 << wire(kI16, -32768) << -1 << 0 << bad("i16 -32768");
        QTest::newRow("i32 -2147483648") << kI32 << wire(kI32, -2147483648.0) << -1 << 0 << bad("i32 -2147483648");
        QTest::newRow("i32 1234") << kI32 << wire(kI32, 1234) << 1234 << 16 << QString();
        // A TOC typing it as a float: only a finite integer in range is a bitfield. 1e30 made the
        // old lowByte() cast a double beyond int64 (undefined behaviour).
        QTest::newRow("float 1e30") << kFloat << wire(kFloat, 1e30) << -1 << 0 << bad("float 1e+30");
        QTest::newRow("float -1e30") << kFloat << wire(kFloat, -1e30) << -1 << 0 << bad("float -1e+30");
        QTest::newRow("float NaN") << kFloat << wire(kFloat, kNaN) << -1 << 0 << bad("float NaN");
        QTest::newRow("float +inf") << kFloat << wire(kFloat, kInf) << -1 << 0 << bad("float inf");
        QTest::newRow("float -inf") << kFloat << wire(kFloat, -kInf) << -1 << 0 << bad("float -inf");
        QTest::newRow("float -1") << kFloat << wire(kFloat, -1.0) << -1 << 0 << bad("float -1");
        QTest::newRow("float 65536") << kFloat << wire(kFloat, 65536.0) << -1 << 0 << bad("float 65536");
        QTest::newRow("float 3.5") << kFloat << wire(kFloat, 3.5) << -1 << 0 << bad("float 3.5");
        QTest::newRow("float 65535.5") << kFloat << wire(kFloat, 65535.5) << -1 << 0 << bad("float 65535.5");
        QTest::newRow("float 2059 (integral, in range)") << kFloat << wire(kFloat, 2059.0) << 2059 << 16 << QString();
        QTest::newRow("float 65535") << kFloat << wire(kFloat, 65535.0) << 65535 << 16 << QString();
        QTest::newRow("float -0") << kFloat << wire(kFloat, -0.0) << 0 << 16 << QString();
        QTest::newRow("fp16 2048") << kFp16 << half(0x6800) << 2048 << 16 << QString();
        QTest::newRow("fp16 NaN") << kFp16 << half(0x7E00) << -1 << 0 << bad("fp16 NaN");
        QTest::newRow("fp16 inf") << kFp16 << half(0x7C00) << -1 << 0 << bad("fp16 inf");
        QTest::newRow("fp16 0.5") << kFp16 << half(0x3800) << -1 << 0 << bad("fp16 0.5");
    }

    void supervisorInfo()
    {
        QFETCH(int, type);
        QFETCH(QByteArray, bytes);
        QFETCH(int, expected);
        QFETCH(int, bits);
        QFETCH(QString, problem);

        const TelemetryBlock block = blockOf(kFloat, type, kI8);
        Telemetry t;
        QVERIFY(decodeInto(block, wire(kFloat, kGoodVoltage) + bytes + wire(kI8, kGoodPowerState), t));

        const bool rejected = expected < 0;
        QCOMPARE(t.supervisorRejected, rejected);
        QCOMPARE(int(t.supervisorState), rejected ? 0 : expected);
        QCOMPARE(int(t.supervisorBits), bits);
        QCOMPARE(t.problem, problem);
        QCOMPARE(t.rejectedSamples, std::uint64_t(rejected ? 1 : 0));
        // The other values of the sample are used all the same.
        QVERIFY(!t.batteryVoltageRejected && !t.powerStateRejected);
        QCOMPARE(t.batteryVoltage, kGoodVoltage);
        QCOMPARE(int(t.powerState), kGoodPowerState);
    }

    void batteryVoltage_data()
    {
        QTest::addColumn<int>("type");
        QTest::addColumn<QByteArray>("bytes");
        QTest::addColumn<double>("expected"); // NaN: rejected
        QTest::addColumn<QString>("problem");

        const auto bad = [](const char *what) {
            return QStringLiteral("pm.vbat: %1 in LogData of block 1 is not a voltage in 0..6 V").arg(QLatin1String(what));
        };
        QTest::newRow("float 3.7") << kFloat << wire(kFloat, 3.7) << double(3.7f) << QString();
        QTest::newRow("float 4.2 (full)") << kFloat << wire(kFloat, 4.2) << double(4.2f) << QString();
        QTest::newRow("float 0 (lower bound)") << kFloat << wire(kFloat, 0.0) << 0.0 << QString();
        QTest::newRow("float 6 (upper bound)") << kFloat << wire(kFloat, 6.0) << 6.0 << QString();
        // NaN used to pass through, and a NaN voltage switches a "v < threshold" rule off.
        QTest::newRow("float NaN") << kFloat << wire(kFloat, kNaN) << kNaN << bad("float NaN");
        QTest::newRow("float +inf") << kFloat << wire(kFloat, kInf) << kNaN << bad("float inf");
        QTest::newRow("float -inf") << kFloat << wire(kFloat, -kInf) << kNaN << bad("float -inf");
        QTest::newRow("float -0.5 (negative)") << kFloat << wire(kFloat, -0.5) << kNaN << bad("float -0.5");
        QTest::newRow("float 100") << kFloat << wire(kFloat, 100.0) << kNaN << bad("float 100");
        QTest::newRow("float just above 6") << kFloat << wire(kFloat, std::nextafter(6.0f, 7.0f)) << kNaN << bad("float 6.0000005");
        QTest::newRow("float 1e30") << kFloat << wire(kFloat, 1e30) << kNaN << bad("float 1e+30");
        QTest::newRow("fp16 4") << kFp16 << half(0x4400) << 4.0 << QString();
        QTest::newRow("fp16 NaN") << kFp16 << half(0x7E00) << kNaN << bad("fp16 NaN");
        QTest::newRow("fp16 -inf") << kFp16 << half(0xFC00) << kNaN << bad("fp16 -inf");
        QTest::newRow("u8 4") << kU8 << wire(kU8, 4) << 4.0 << QString();
        QTest::newRow("u16 100") << kU16 << wire(kU16, 100) << kNaN << bad("u16 100");
        QTest::newRow("i8 -1") << kI8 << wire(kI8, -1) << kNaN << bad("i8 -1");
    }

    void batteryVoltage()
    {
        QFETCH(int, type);
        QFETCH(QByteArray, bytes);
        QFETCH(double, expected);
        QFETCH(QString, problem);

        const TelemetryBlock block = blockOf(type, kU16, kI8);
        Telemetry t;
        QVERIFY(decodeInto(block, bytes + wire(kU16, kGoodInfo) + wire(kI8, kGoodPowerState), t));

        const bool rejected = std::isnan(expected);
        QCOMPARE(t.batteryVoltageRejected, rejected);
        QCOMPARE(t.batteryVoltageKnown(), !rejected);
        if (rejected)
            QVERIFY2(std::isnan(t.batteryVoltage), qPrintable(QString::number(t.batteryVoltage)));
        else
            QCOMPARE(double(t.batteryVoltage), expected);
        QCOMPARE(t.problem, problem);
        QCOMPARE(t.rejectedSamples, std::uint64_t(rejected ? 1 : 0));
        QVERIFY(!t.supervisorRejected && !t.powerStateRejected);
        QCOMPARE(t.supervisorState, kGoodInfo);
        QCOMPARE(int(t.supervisorBits), 16);
        QCOMPARE(int(t.powerState), kGoodPowerState);
    }

    void powerState_data()
    {
        QTest::addColumn<int>("type");
        QTest::addColumn<QByteArray>("bytes");
        QTest::addColumn<int>("expected"); // -2: rejected
        QTest::addColumn<QString>("problem");

        const auto bad = [](const char *what) {
            return QStringLiteral("pm.state: %1 in LogData of block 1 is not a power state (0..4, pm.h)").arg(QLatin1String(what));
        };
        QTest::newRow("i8 0 battery") << kI8 << wire(kI8, 0) << 0 << QString();
        QTest::newRow("i8 3 low power") << kI8 << wire(kI8, 3) << 3 << QString();
        QTest::newRow("i8 4 shutdown") << kI8 << wire(kI8, 4) << 4 << QString();
        QTest::newRow("i8 5") << kI8 << wire(kI8, 5) << -2 << bad("i8 5");
        QTest::newRow("i8 -1") << kI8 << wire(kI8, -1) << -2 << bad("i8 -1");
        QTest::newRow("u8 255") << kU8 << wire(kU8, 255) << -2 << bad("u8 255");
        QTest::newRow("float 2") << kFloat << wire(kFloat, 2.0) << 2 << QString();
        QTest::newRow("float 2.5") << kFloat << wire(kFloat, 2.5) << -2 << bad("float 2.5");
        QTest::newRow("float NaN") << kFloat << wire(kFloat, kNaN) << -2 << bad("float NaN");
        QTest::newRow("float 1e30") << kFloat << wire(kFloat, 1e30) << -2 << bad("float 1e+30");
        QTest::newRow("absent from the TOC: unknown, not rejected") << kAbsent << QByteArray() << -1 << QString();
    }

    void powerState()
    {
        QFETCH(int, type);
        QFETCH(QByteArray, bytes);
        QFETCH(int, expected);
        QFETCH(QString, problem);

        const TelemetryBlock block = blockOf(kFloat, kU16, type);
        Telemetry t;
        QVERIFY(decodeInto(block, wire(kFloat, kGoodVoltage) + wire(kU16, kGoodInfo) + bytes, t));

        const bool rejected = expected == -2;
        QCOMPARE(t.powerStateRejected, rejected);
        QCOMPARE(int(t.powerState), rejected ? -1 : expected);
        QCOMPARE(t.problem, problem);
        QCOMPARE(t.rejectedSamples, std::uint64_t(rejected ? 1 : 0));
        QCOMPARE(t.batteryVoltage, kGoodVoltage);
        QCOMPARE(t.supervisorState, kGoodInfo);
    }

    /// Every bad value of a sample is reported, the sample counts once, a good sample after it
    /// clears the flags and the reason but not the count, and nothing of a bad sample survives
    /// into the next or is kept from the previous.
    void rejectionsPerSample()
    {
        const TelemetryBlock block = blockOf(kFloat, kFloat, kI8);
        Telemetry t;
        QVERIFY(decodeInto(block, wire(kFloat, kGoodVoltage) + wire(kFloat, 17.0) + wire(kI8, 3), t, 7));
        QCOMPARE(t.problem, QString());
        QCOMPARE(t.batteryVoltage, kGoodVoltage);
        QCOMPARE(t.supervisorState, std::uint16_t{17});

        QVERIFY(decodeInto(block, wire(kFloat, kNaN) + wire(kFloat, 1e30) + wire(kI8, 9), t, 7));
        QVERIFY(t.batteryVoltageRejected && t.supervisorRejected && t.powerStateRejected);
        QCOMPARE(t.problem, QStringLiteral("pm.vbat: float NaN in LogData of block 7 is not a voltage in 0..6 V; "
                                           "supervisor.info: float 1e+30 in LogData of block 7 is not a 16-bit integer (0..65535); "
                                           "pm.state: i8 9 in LogData of block 7 is not a power state (0..4, pm.h)"));
        QCOMPARE(t.rejectedSamples, std::uint64_t{1});
        QVERIFY(std::isnan(t.batteryVoltage)); // not the previous 3.75 V
        QCOMPARE(t.supervisorState, std::uint16_t{0});
        QCOMPARE(int(t.supervisorBits), 0);
        QCOMPARE(int(t.powerState), -1);

        QVERIFY(decodeInto(block, wire(kFloat, 3.5) + wire(kFloat, 16.0) + wire(kI8, 0), t, 7));
        QVERIFY(!t.batteryVoltageRejected && !t.supervisorRejected && !t.powerStateRejected);
        QCOMPARE(t.problem, QString());
        QCOMPARE(t.rejectedSamples, std::uint64_t{1});
        QCOMPARE(t.batteryVoltage, 3.5f);
        QCOMPARE(t.supervisorState, std::uint16_t{16});

        QVERIFY(decodeInto(block, wire(kFloat, 100.0) + wire(kFloat, 16.0) + wire(kI8, 0), t, 7));
        QCOMPARE(t.problem, QStringLiteral("pm.vbat: float 100 in LogData of block 7 is not a voltage in 0..6 V"));
        QCOMPARE(t.rejectedSamples, std::uint64_t{2});
        QVERIFY(t.batteryVoltageRejected && !t.supervisorRejected && !t.powerStateRejected);
        QCOMPARE(t.supervisorState, std::uint16_t{16});
    }

    void layoutNamesTheTocTypes()
    {
        QCOMPARE(blockOf(kFloat, kU16, kI8).layout(), QStringLiteral("pm.vbat float, supervisor.info u16, pm.state i8"));
        QCOMPARE(blockOf(kFloat, kU16, kI8).valueBytes(), std::size_t{7});
        QCOMPARE(blockOf(kFloat, kU8, kAbsent).layout(), QStringLiteral("pm.vbat float, supervisor.info u8"));
    }

    /// Whatever the TOC type of a variable and whatever its bytes: a value is either used (and
    /// then within its range) or rejected with a reason, never both, never neither. Every
    /// pattern of the 1- and 2-byte types, the special and random patterns of the 4-byte ones.
    void anyBytesUnderAnyType()
    {
        QRandomGenerator random(20240611);
        std::vector<std::uint32_t> patterns{0x00000000, 0x80000000, 0x7F800000, 0xFF800000, 0x7FC00000, 0xFFC00001,
            0x7F7FFFFF, 0xFF7FFFFF, 0x00000001, 0x477FFF00, 0x47800000, 0x40C00000, 0x40C00001, 0xFFFFFFFF};
        for (int i = 0; i < 20000; ++i)
            patterns.push_back(random.generate());
        std::uint64_t decoded = 0, rejected = 0;
        for (int variable = 0; variable < 3; ++variable) {
            for (int type = kU8; type <= kFp16; ++type) {
                const int types[3] = {variable == 0 ? type : kFloat, variable == 1 ? type : kU16, variable == 2 ? type : kI8};
                const TelemetryBlock block = blockOf(types[0], types[1], types[2]);
                const std::size_t size = swarm::radio::logTypeSize(static_cast<std::uint8_t>(type));
                const std::size_t count = size == 4 ? patterns.size() : std::size_t{1} << (8 * size);
                Telemetry t;
                std::uint64_t typeRejected = 0;
                for (std::size_t n = 0; n < count; ++n) {
                    const std::uint32_t bits = size == 4 ? patterns[n] : static_cast<std::uint32_t>(n);
                    QByteArray bytes;
                    for (int v = 0; v < 3; ++v) {
                        if (v == variable) {
                            for (std::size_t i = 0; i < size; ++i)
                                bytes.append(static_cast<char>(bits >> (8 * i)));
                        } else {
                            bytes += v == 0 ? wire(kFloat, kGoodVoltage) : v == 1 ? wire(kU16, kGoodInfo) : wire(kI8, 1);
                        }
                    }
                    QVERIFY(decodeInto(block, bytes, t));
                    const bool flagged[3] = {t.batteryVoltageRejected, t.supervisorRejected, t.powerStateRejected};
                    for (int v = 0; v < 3; ++v) {
                        if (v != variable)
                            QVERIFY(!flagged[v]);
                    }
                    QCOMPARE(t.problem.isEmpty(), !flagged[variable]);
                    if (flagged[variable])
                        QVERIFY2(t.problem.startsWith(QLatin1String(variable == 0 ? "pm.vbat: " : variable == 1 ? "supervisor.info: " : "pm.state: ")),
                            qPrintable(t.problem));
                    switch (variable) {
                    case 0:
                        QCOMPARE(t.batteryVoltageKnown(), !flagged[0]);
                        if (!flagged[0])
                            QVERIFY(t.batteryVoltage >= TelemetryBlock::kMinBatteryVoltage && t.batteryVoltage <= TelemetryBlock::kMaxBatteryVoltage);
                        break;
                    case 1:
                        QCOMPARE(t.supervisorBits == 0, flagged[1]);
                        if (flagged[1])
                            QCOMPARE(t.supervisorState, std::uint16_t{0});
                        break;
                    default:
                        QCOMPARE(t.powerState == -1, flagged[2]);
                        QVERIFY(t.powerState >= -1 && t.powerState <= TelemetryBlock::kMaxPowerState);
                        break;
                    }
                    ++decoded;
                    rejected += flagged[variable] ? 1 : 0;
                    typeRejected += flagged[variable] ? 1 : 0;
                }
                QCOMPARE(t.rejectedSamples, typeRejected); // one count per rejected sample
            }
        }
        qInfo("%llu samples decoded, %llu rejected", static_cast<unsigned long long>(decoded), static_cast<unsigned long long>(rejected));
        QVERIFY(rejected > 0 && rejected < decoded);
    }

    // fuzz_telemetry's finding with TelemetryBlock's old cast restored (static_cast<std::int64_t>
    // of any finite value): a drone whose TOC declares pm.vbat u8 and supervisor.info float, then
    // logs 9.94e34 (bits 0x79992B9A), the fuzzer's bytes replayed through the client. UBSan
    // stopped the old code here; the value must be rejected, the stream go on.
    void floatSupervisorInfoFromTheFuzzer()
    {
        using namespace swarm::crtp;
        swarm::radio::TelemetryClient client(0);
        const auto reply = [&](const DownlinkMessage &message) {
            QVERIFY(client.nextRequest(0.0).has_value());
            client.handleReply(encode(message), 0.0);
        };
        reply(LogControlReply{.command = 0x05, .blockId = 1}); // RESET
        reply(TocInfoReply{.port = Port::Log, .count = 2, .crc = 0x8F1A22C3, .maxBlocks = 16, .maxOps = 128});
        reply(TocItemReply{.port = Port::Log, .id = 0, .type = kU8, .group = "pm", .name = "vbat"});
        reply(TocItemReply{.port = Port::Log, .id = 1, .type = kFloat, .group = "supervisor", .name = "info"});
        reply(LogControlReply{.command = 0x06, .blockId = 1}); // CREATE_BLOCK_V2
        reply(LogControlReply{.command = 0x03, .blockId = 1}); // START
        QVERIFY2(client.isStreaming(), qPrintable(client.lastError().toString()));
        client.handleReply(
            encode(LogData{.blockId = 1, .timestampMs = 0x3210, .values = {0x00, 0x9A, 0x2B, 0x99, 0x79}, .size = 5}),
            0.1);

        const Telemetry &t = client.telemetry();
        QCOMPARE(t.updates, std::uint64_t{1});
        QVERIFY(t.supervisorRejected);
        QCOMPARE(t.supervisorState, std::uint16_t{0});
        QCOMPARE(int(t.supervisorBits), 0);
        QVERIFY2(t.problem.contains(QLatin1String(
                     "supervisor.info: float 9.941322e+34 in LogData of block 1 is not a 16-bit integer")),
                 qPrintable(t.problem));
        QVERIFY(client.isStreaming());
    }
};

QTEST_GUILESS_MAIN(TestTelemetryBlock)
#include "tst_telemetryblock.moc"
