// TelemetryClient against the simulated firmware: directly against its log subsystem for the
// protocol edge cases (hand-built replies, lost replies, give-up timing), and through the
// simulated radio with a swarm for the figures the engine relies on (time to streaming, exact
// values, update period).

#include "SimFixture.h"
#include "radio/CrtpMessages.h"
#include "radio/TelemetryClient.h"
#include "sim/OnboardLogging.h"

#include <QtTest>

#include <atomic>
#include <cmath>
#include <limits>

// ---------------------------------------------------------------- allocation counter
// The client must not allocate once streaming (design: no allocation on the engine's hot path).
// Qt allocates with malloc and libstdc++'s operator new calls malloc, so defining malloc & co. in
// the executable (glibc lets a program interpose them) counts every allocation, in Qt too, while
// counting is on; it is switched on only around calls into the client.

#include "../support/AddressSanitizer.h"

#include <cstdlib> // glibc's declarations, which the definitions below must match
#if defined(__GLIBC__) && !SWARM_ADDRESS_SANITIZER
#define SWARM_COUNT_ALLOCATIONS 1
namespace {
std::atomic<bool> g_counting{false};
std::atomic<std::uint64_t> g_allocations{0};

void countAllocation()
{
    if (g_counting.load(std::memory_order_relaxed))
        g_allocations.fetch_add(1, std::memory_order_relaxed);
}
} // namespace

extern "C" {
void *__libc_malloc(std::size_t size);
void *__libc_calloc(std::size_t count, std::size_t size);
void *__libc_realloc(void *pointer, std::size_t size);
void __libc_free(void *pointer);

void *malloc(std::size_t size) noexcept
{
    countAllocation();
    return __libc_malloc(size);
}
void *calloc(std::size_t count, std::size_t size) noexcept
{
    countAllocation();
    return __libc_calloc(count, size);
}
void *realloc(void *pointer, std::size_t size) noexcept
{
    countAllocation();
    return __libc_realloc(pointer, size);
}
void free(void *pointer) noexcept
{
    __libc_free(pointer);
}
}
#else
#define SWARM_COUNT_ALLOCATIONS 0
#endif

using namespace swarm;
using State = radio::TelemetryClient::State;

Q_DECLARE_METATYPE(State)
Q_DECLARE_METATYPE(swarm::vehicle::FirmwareVersion)


namespace {

// QCOMPARE on a State itself would find radio::toString by argument-dependent lookup and
// delete[] its string literal on a mismatch: compare the names.
QString name(State state)
{
    return QString::fromLatin1(radio::toString(state));
}

#if SWARM_COUNT_ALLOCATIONS
struct CountAllocations
{
    CountAllocations() { g_counting = true; }
    ~CountAllocations() { g_counting = false; }
};
#else
struct CountAllocations
{
};
#endif

crtp::Packet packetOf(const QByteArray &bytes)
{
    return crtp::Packet::fromBytes({reinterpret_cast<const std::uint8_t *>(bytes.constData()),
                                       static_cast<std::size_t>(bytes.size())})
        .value();
}

QByteArray bytesOf(const crtp::Packet &packet)
{
    return QByteArray(reinterpret_cast<const char *>(packet.bytes().data()), static_cast<qsizetype>(packet.size()));
}

QByteArray reply(const crtp::DownlinkMessage &message)
{
    return bytesOf(crtp::encode(message));
}

/// The simulated firmware's log subsystem answering each request at once, without a radio:
/// 'dropEvery' > 0 loses every n-th reply (an ack payload lost in the air).
struct DirectFirmware
{
    sim::OnboardLogging logging;
    double t = 0.0;
    int dropEvery = 0;
    int replies = 0;
    bool silent = false;

    void answer(radio::TelemetryClient &client, const crtp::Packet &request)
    {
        if (silent)
            return;
        const Result<crtp::UplinkMessage> decoded = crtp::decodeUplink(request);
        QVERIFY2(decoded.ok(), qPrintable(decoded.ok() ? QString() : decoded.error().toString()));
        const std::optional<crtp::DownlinkMessage> answer = logging.handle(decoded.value(), t);
        if (!answer)
            return;
        ++replies;
        if (dropEvery > 0 && replies % dropEvery == 0)
            return;
        client.handleReply(crtp::encode(*answer), t);
    }

    /// Ticks at 100 Hz until the client is in 'stage' (with that stage's request out, which is
    /// returned and not answered) or 'until' [s] has passed.
    std::optional<crtp::Packet> driveTo(radio::TelemetryClient &client, State stage, double until = 10.0)
    {
        for (; t < until; t += 0.01) {
            std::optional<crtp::Packet> request = client.nextRequest(t);
            if (client.state() == stage || client.isFailed())
                return request;
            if (request)
                answer(client, *request);
        }
        return std::nullopt;
    }
};

/// One history entry per firmware step: what the drone's log block reports at that step.
struct Reported
{
    float voltage = 0.0f;
    std::uint16_t before = 0; ///< supervisor state before the step (packets up to its time)
    std::uint16_t after = 0;  ///< after the step and the packets of the next millisecond
    bool set = false;
};

/// A swarm in the simulated lab with one TelemetryClient per drone, ticked like the engine does:
/// every 10 ms, replies to the clients first, then per drone the client's request (if any)
/// followed by the tick's setpoint (HoverStation) or a null packet.
struct Station
{
    Station(std::vector<sim::DroneSetup> setups, const sim::SimulationSettings &settings,
        const radio::TelemetrySettings &telemetry)
        : loop(std::move(setups), settings)
    {
        loop.controlling = false;
        for (std::size_t i = 0; i < loop.world.droneCount(); ++i)
            clients.emplace_back(static_cast<int>(i), telemetry);
        history.resize(clients.size());
    }

    sim::SimulatedWorld &world() { return loop.world; }

    /// Advances the world by one 10 ms tick in 2 ms steps, recording what each drone's firmware
    /// step at the start of every 2 ms put into its log data.
    void advanceTick()
    {
        for (int step = 0; step < 5; ++step) {
            world().advanceBy(0.002);
            const long now = std::lround(world().time() * 1000.0);
            for (std::size_t i = 0; i < clients.size(); ++i) {
                std::vector<Reported> &h = history[i];
                const auto key = static_cast<std::size_t>(now - 2); // the last firmware step
                if (h.size() <= key + 2)
                    h.resize(key + 64);
                const sim::SimulatedCrazyflie &cf = world().drone(i);
                h[key].voltage = static_cast<float>(cf.firmware().filteredBatteryVoltage());
                h[key].after = cf.firmware().supervisorInfo();
                h[key + 2].before = h[key].after;
                h[key].set = true;
            }
        }
    }

    void receive(double t, bool countAllocations)
    {
        radio::LinkReply r;
        while (world().radio().poll(r)) {
            if (!r.hasPayload)
                continue;
            radio::TelemetryClient &client = clients[static_cast<std::size_t>(r.drone)];
            if (countAllocations && client.isStreaming()) {
                CountAllocations counting;
                client.handleReply(r.payload, t);
            } else {
                client.handleReply(r.payload, t);
            }
        }
    }

    void send(double t, bool countAllocations)
    {
        for (std::size_t i = 0; i < clients.size(); ++i) {
            std::optional<crtp::Packet> request;
            if (countAllocations && clients[i].isStreaming()) {
                CountAllocations counting;
                request = clients[i].nextRequest(t);
            } else {
                request = clients[i].nextRequest(t);
            }
            if (request)
                world().radio().send(static_cast<int>(i), *request);
        }
        if (loop.controlling) {
            loop.controller.tick(t, world().mocap(), world().radio());
        } else {
            for (std::size_t i = 0; i < clients.size(); ++i)
                world().radio().send(static_cast<int>(i), crtp::Packet());
        }
    }

    /// The entry for a LogData timestamp: firmware steps fall on even milliseconds; the
    /// simulated firmware truncates t * 1000, which may land one below.
    const Reported &reportedAt(std::size_t drone, std::uint32_t timestampMs) const
    {
        static const Reported none;
        const std::size_t key = timestampMs + (timestampMs & 1u);
        const std::vector<Reported> &h = history[drone];
        return key < h.size() ? h[key] : none;
    }

    testsupport::ClosedLoop loop;
    std::vector<radio::TelemetryClient> clients;
    std::vector<std::vector<Reported>> history;
};

} // namespace

class TestTelemetryClient : public QObject
{
    Q_OBJECT

private slots:
    // ------------------------------------------------------------ directly against the firmware

    void decodesTheFirmwareBlock_data()
    {
        QTest::addColumn<vehicle::FirmwareVersion>("firmware");
        QTest::addColumn<QString>("layout");
        QTest::addColumn<int>("supervisor"); // decoded from an onboard 0x0A12
        QTest::addColumn<int>("supervisorBits");
        // Current firmware logs supervisor.info as u16 (supervisor.c): bits 9 and 11 arrive. The
        // older width is u8: only the low byte is on the wire, and the client says so.
        QTest::newRow("2026.04: supervisor.info u16")
            << vehicle::FirmwareVersion::Fw2026_04 << "pm.vbat float, supervisor.info u16, pm.state i8" << 0x0A12 << 16;
        QTest::newRow("2017: supervisor.info u8")
            << vehicle::FirmwareVersion::Fw2017 << "pm.vbat float, supervisor.info u8, pm.state i8" << 0x12 << 8;
    }

    void decodesTheFirmwareBlock()
    {
        QFETCH(vehicle::FirmwareVersion, firmware);
        QFETCH(QString, layout);
        QFETCH(int, supervisor);
        QFETCH(int, supervisorBits);

        radio::TelemetryClient client(0);
        DirectFirmware fw{sim::OnboardLogging(firmware)};
        QVERIFY(!fw.driveTo(client, State::Streaming));
        QCOMPARE(name(client.state()), name(State::Streaming));
        QCOMPARE(client.tocSize(), std::uint16_t(fw.logging.variableCount()));
        QCOMPARE(client.block().layout(), layout);
        QVERIFY(!client.telemetry().valid);

        sim::OnboardTelemetry onboard;
        onboard.batteryVoltage = 3.8125f;
        onboard.supervisorInfo = 0x0A12;
        onboard.powerState = 3;
        sim::DownlinkQueue queue;
        fw.logging.emitDue(fw.t, onboard, queue);
        QCOMPARE(queue.size(), std::size_t{1});
        client.handleReply(queue.popForAck(), fw.t);

        const radio::Telemetry &telemetry = client.telemetry();
        QVERIFY(telemetry.valid);
        QCOMPARE(telemetry.batteryVoltage, 3.8125f);
        QCOMPARE(int(telemetry.supervisorState), supervisor);
        QCOMPARE(int(telemetry.supervisorBits), supervisorBits);
        QCOMPARE(telemetry.powerState, std::int8_t{3});
        QCOMPARE(telemetry.lastUpdate, fw.t);
        QCOMPARE(telemetry.updates, std::uint64_t{1});
        QCOMPARE(telemetry.rejectedSamples, std::uint64_t{0});
        QVERIFY(telemetry.problem.isEmpty());
        QVERIFY(client.lastError().what.isEmpty());
    }

    /// A bad value the firmware logs reaches the engine as "unknown" with its reason, sample by
    /// sample; it is no stray packet (lastError and ignoredReplies stay clean) and the stream goes on.
    void rejectsBadValues_data()
    {
        QTest::addColumn<float>("voltage");
        QTest::addColumn<int>("powerState");
        QTest::addColumn<QString>("problem");
        QTest::newRow("NaN pm.vbat") << std::numeric_limits<float>::quiet_NaN() << 0
                                     << "pm.vbat: float NaN in LogData of block 1 is not a voltage in 0..6 V";
        QTest::newRow("+inf pm.vbat") << std::numeric_limits<float>::infinity() << 0
                                      << "pm.vbat: float inf in LogData of block 1 is not a voltage in 0..6 V";
        QTest::newRow("negative pm.vbat") << -3.5f << 0 << "pm.vbat: float -3.5 in LogData of block 1 is not a voltage in 0..6 V";
        QTest::newRow("100 V pm.vbat") << 100.0f << 0 << "pm.vbat: float 100 in LogData of block 1 is not a voltage in 0..6 V";
        QTest::newRow("pm.state 9") << 3.9f << 9 << "pm.state: i8 9 in LogData of block 1 is not a power state (0..4, pm.h)";
    }

    void rejectsBadValues()
    {
        QFETCH(float, voltage);
        QFETCH(int, powerState);
        QFETCH(QString, problem);

        radio::TelemetryClient client(0);
        DirectFirmware fw;
        QVERIFY(!fw.driveTo(client, State::Streaming));
        const std::uint64_t ignored = client.ignoredReplies();
        sim::OnboardTelemetry onboard;
        onboard.batteryVoltage = voltage;
        onboard.supervisorInfo = 0x0110;
        onboard.powerState = static_cast<std::int8_t>(powerState);
        sim::DownlinkQueue queue;
        fw.logging.emitDue(fw.t, onboard, queue);
        client.handleReply(queue.popForAck(), fw.t);

        const radio::Telemetry &telemetry = client.telemetry();
        const bool badVoltage = !(voltage >= 0.0f && voltage <= 6.0f);
        QVERIFY(telemetry.valid);
        QCOMPARE(telemetry.updates, std::uint64_t{1});
        QCOMPARE(telemetry.problem, problem);
        QCOMPARE(telemetry.rejectedSamples, std::uint64_t{1});
        QCOMPARE(telemetry.batteryVoltageRejected, badVoltage);
        QCOMPARE(telemetry.batteryVoltageKnown(), !badVoltage);
        if (badVoltage)
            QVERIFY(std::isnan(telemetry.batteryVoltage));
        else
            QCOMPARE(telemetry.batteryVoltage, voltage);
        QCOMPARE(telemetry.powerStateRejected, powerState != 0);
        QCOMPARE(int(telemetry.powerState), powerState != 0 ? -1 : 0);
        QVERIFY(!telemetry.supervisorRejected);
        QCOMPARE(telemetry.supervisorState, std::uint16_t{0x0110});
        QCOMPARE(name(client.state()), name(State::Streaming));
        QVERIFY2(client.lastError().what.isEmpty(), qPrintable(client.lastError().toString()));
        QCOMPARE(client.ignoredReplies(), ignored);

        // The next good sample is used again; the count stays.
        onboard.batteryVoltage = 3.9f;
        onboard.powerState = 0;
        fw.t += 0.1;
        fw.logging.emitDue(fw.t, onboard, queue);
        client.handleReply(queue.popForAck(), fw.t);
        QCOMPARE(telemetry.updates, std::uint64_t{2});
        QCOMPARE(telemetry.batteryVoltage, 3.9f);
        QVERIFY(telemetry.problem.isEmpty());
        QVERIFY(!telemetry.batteryVoltageRejected && !telemetry.powerStateRejected);
        QCOMPARE(telemetry.rejectedSamples, std::uint64_t{1});
    }

    void recoversFromLostReplies_data()
    {
        QTest::addColumn<int>("dropEvery");
        QTest::newRow("every 2nd reply lost (EEXIST on the re-sent create)") << 2;
        QTest::newRow("every 3rd reply lost") << 3;
        QTest::newRow("every 5th reply lost") << 5;
    }

    void recoversFromLostReplies()
    {
        QFETCH(int, dropEvery);
        radio::TelemetryClient client(3);
        DirectFirmware fw;
        fw.dropEvery = dropEvery;
        QVERIFY(!fw.driveTo(client, State::Streaming));
        QCOMPARE(name(client.state()), name(State::Streaming));
        QVERIFY2(client.lastError().what.isEmpty(), qPrintable(client.lastError().toString()));
        // reset, info, 12 items, create, start, plus one resend per lost reply.
        QCOMPARE(client.requestsSent(), std::uint64_t(16 + fw.replies / dropEvery));
    }

    void givesUpAfterRetries_data()
    {
        QTest::addColumn<int>("retries");
        QTest::addColumn<double>("timeout");
        QTest::newRow("no retry, 0.2 s") << 0 << 0.2;
        QTest::newRow("3 retries, 0.2 s (default)") << 3 << 0.2;
        QTest::newRow("5 retries, 0.1 s") << 5 << 0.1;
    }

    void givesUpAfterRetries()
    {
        QFETCH(int, retries);
        QFETCH(double, timeout);
        radio::TelemetrySettings settings;
        settings.retries = retries;
        settings.timeout = timeout;
        radio::TelemetryClient client(2, settings);
        DirectFirmware fw;
        fw.silent = true;
        double failedAt = -1.0;
        for (; fw.t < 5.0 && failedAt < 0.0; fw.t += 0.01) {
            if (!client.nextRequest(fw.t) && client.isFailed())
                failedAt = fw.t;
        }
        QCOMPARE(name(client.state()), name(State::Failed));
        QCOMPARE(client.requestsSent(), std::uint64_t(retries + 1));
        QVERIFY(std::abs(failedAt - (retries + 1) * timeout) < 1e-6);
        QCOMPARE(client.lastError().where, QStringLiteral("drone 2, log reset"));
        QVERIFY2(client.lastError().what.startsWith(QStringLiteral("no answer to %1 sent %2 s apart: expected a log control reply (port 5 channel 1) to RESET (0x05)")
                                                        .arg(retries == 0 ? QStringLiteral("1 request") : QStringLiteral("%1 requests").arg(retries + 1))
                                                        .arg(timeout)),
            qPrintable(client.lastError().what));
        QVERIFY(!client.nextRequest(fw.t + 1.0));

        client.restart();
        QCOMPARE(name(client.state()), name(State::Idle));
        QVERIFY(client.lastError().what.isEmpty());
        fw.silent = false;
        QVERIFY(!fw.driveTo(client, State::Streaming, fw.t + 10.0));
        QCOMPARE(name(client.state()), name(State::Streaming));
    }

    void malformedReply_data()
    {
        QTest::addColumn<State>("stage");
        QTest::addColumn<bool>("delivered"); // the pending request reached the drone, its reply is lost
        QTest::addColumn<QByteArray>("packet");
        QTest::addColumn<State>("expectedState");
        QTest::addColumn<QString>("where");
        QTest::addColumn<QString>("what");

        using crtp::DownlinkMessage;
        using crtp::LogControlReply;
        const auto hex = [](const char *text) { return QByteArray::fromHex(text); };
        crtp::LogData data;
        data.blockId = 7;
        data.timestampMs = 1234;
        data.size = 6;
        crtp::LogData shortData = data;
        shortData.blockId = 1;
        shortData.size = 2;

        QTest::newRow("truncated TOC item") << State::FetchingTocItems << false << hex("5C0200") << State::Failed
                                            << "drone 0, log TOC item 0 of 12" << "runs past the end";
        QTest::newRow("TOC item reply of 1 byte (id past the end)")
            << State::FetchingTocItems << false << hex("5C02") << State::Failed << "drone 0, log TOC item 0"
            << "past the end of the TOC";
        QTest::newRow("TOC item with an unknown log type")
            << State::FetchingTocItems << false << reply(DownlinkMessage{crtp::TocItemReply{crtp::Port::Log, 0, 9, "pm", "vbat"}})
            << State::Failed << "drone 0, log TOC item 0" << "pm.vbat: has log type 9";
        QTest::newRow("TOC info too short") << State::FetchingTocInfo << false << hex("5C030C00") << State::Failed
                                            << "drone 0, log TOC info" << "malformed reply";
        QTest::newRow("empty TOC")
            << State::FetchingTocInfo << false << reply(DownlinkMessage{crtp::TocInfoReply{crtp::Port::Log, 0, 0, 16, 128}})
            << State::Failed << "drone 0, log TOC info" << "the log TOC is empty";
        QTest::newRow("reset refused (EINVAL)") << State::ResettingLog << false << reply(DownlinkMessage{LogControlReply{5, 0, 22}})
                                                << State::Failed << "drone 0, log reset" << "error 22 (EINVAL";
        QTest::newRow("create refused (ENOMEM)")
            << State::CreatingBlock << false << reply(DownlinkMessage{LogControlReply{6, 1, 12}}) << State::Failed
            << "drone 0, log block 1 create" << "refused CREATE_BLOCK_V2 (0x06) with error 12 (ENOMEM";
        QTest::newRow("create refused (E2BIG)") << State::CreatingBlock << false << reply(DownlinkMessage{LogControlReply{6, 1, 7}})
                                                << State::Failed << "drone 0, log block 1 create" << "E2BIG";
        QTest::newRow("start refused (ENOENT)") << State::StartingBlock << false << reply(DownlinkMessage{LogControlReply{3, 1, 2}})
                                                << State::Failed << "drone 0, log block 1 start" << "ENOENT";
        QTest::newRow("control reply of 2 bytes") << State::CreatingBlock << false << hex("5D0601") << State::Failed
                                                  << "drone 0, log block 1 create" << "malformed reply";
        QTest::newRow("control reply for another block")
            << State::CreatingBlock << false << reply(DownlinkMessage{LogControlReply{6, 2, 0}}) << State::CreatingBlock
            << "drone 0, log block 1 create" << "unknown block 2";
        QTest::newRow("late duplicate of the reset reply")
            << State::CreatingBlock << true << reply(DownlinkMessage{LogControlReply{5, 0, 0}}) << State::CreatingBlock << "" << "";
        QTest::newRow("EEXIST to a re-sent create is success")
            << State::CreatingBlock << true << reply(DownlinkMessage{LogControlReply{6, 1, 17}}) << State::StartingBlock << "" << "";
        QTest::newRow("log data for an unknown block") << State::Streaming << false << reply(DownlinkMessage{data}) << State::Streaming
                                                       << "drone 0, log data" << "log data for unknown block 7";
        QTest::newRow("log data of the wrong length")
            << State::Streaming << false << reply(DownlinkMessage{shortData}) << State::Streaming << "drone 0, log data"
            << "has 2 value bytes: expected 7 (pm.vbat float, supervisor.info u16, pm.state i8)";
        QTest::newRow("log data without a timestamp") << State::Streaming << false << hex("5E0100") << State::Streaming
                                                      << "drone 0, log data" << "timestampMs";
        QTest::newRow("log packet on channel 3") << State::Streaming << false << hex("5F00") << State::Streaming
                                                 << "drone 0, log data" << "channel 3";
        QTest::newRow("other ports are not the client's business")
            << State::FetchingTocInfo << false << hex("0C6869") << State::FetchingTocInfo << "" << "";
    }

    void malformedReply()
    {
        QFETCH(State, stage);
        QFETCH(bool, delivered);
        QFETCH(QByteArray, packet);
        QFETCH(State, expectedState);
        QFETCH(QString, where);
        QFETCH(QString, what);

        radio::TelemetryClient client(0);
        DirectFirmware fw;
        const std::optional<crtp::Packet> pending = fw.driveTo(client, stage);
        QCOMPARE(name(client.state()), name(stage));
        if (delivered) {
            QVERIFY(pending);
            fw.logging.handle(crtp::decodeUplink(*pending).value(), fw.t);
        }
        const std::uint64_t updates = client.telemetry().updates;
        client.handleReply(packetOf(packet), fw.t);

        QCOMPARE(name(client.state()), name(expectedState));
        QCOMPARE(client.telemetry().updates, updates);
        const Error &error = client.lastError();
        if (where.isEmpty()) {
            QVERIFY2(error.what.isEmpty(), qPrintable(error.toString()));
        } else {
            QVERIFY2(error.where.startsWith(where), qPrintable(error.where));
            QVERIFY2(error.what.contains(what), qPrintable(error.what));
        }
        // A stray packet leaves the client working: it still reaches (or stays in) Streaming.
        if (expectedState != State::Failed) {
            fw.driveTo(client, State::Streaming, fw.t + 5.0);
            QCOMPARE(name(client.state()), name(State::Streaming));
        }
    }

    // ------------------------------------------------------------ a swarm through the radio

    void streamsThroughTheRadio_data()
    {
        QTest::addColumn<int>("drones");
        QTest::addColumn<int>("periodMs");
        QTest::addColumn<bool>("flying");
        QTest::addColumn<double>("loss");

        QTest::newRow("2 hovering, 100 ms") << 2 << 100 << true << 0.01;
        QTest::newRow("4 on the floor, 100 ms, lossless") << 4 << 100 << false << 0.0;
        QTest::newRow("3 hovering, 50 ms, lossless") << 3 << 50 << true << 0.0;
        QTest::newRow("4 hovering, 100 ms") << 4 << 100 << true << 0.01;
        QTest::newRow("2 on the floor, 25 ms (START_BLOCK_V2)") << 2 << 25 << false << 0.01;
    }

    void streamsThroughTheRadio()
    {
        QFETCH(int, drones);
        QFETCH(int, periodMs);
        QFETCH(bool, flying);
        QFETCH(double, loss);

#if SWARM_COUNT_ALLOCATIONS
        { // the counter counts
            CountAllocations counting;
            QVERIFY(!QString::number(123456789).isEmpty());
        }
        QVERIFY(g_allocations.exchange(0) > 0);
#endif
        sim::SimulationSettings settings;
        settings.radio.lossProbability = loss;
        radio::TelemetrySettings telemetry;
        telemetry.periodMs = static_cast<std::uint16_t>(periodMs);
        Station station(testsupport::lineOfDrones(drones), settings, telemetry);
        station.loop.controlling = flying;

        const auto n = static_cast<std::size_t>(drones);
        const double period = periodMs / 1000.0;
        constexpr double kTick = 0.01;
        std::vector<double> streamingAt(n, -1.0);
        std::vector<std::vector<double>> arrivals(n);
        std::vector<std::vector<std::uint32_t>> onboard(n);
        std::vector<std::uint64_t> seen(n, 0);
        bool sawFlying = false;

        for (int tick = 0; tick < 400; ++tick) {
            station.advanceTick();
            const double t = station.world().time();
            const bool allStreaming = std::all_of(station.clients.begin(), station.clients.end(),
                [](const radio::TelemetryClient &c) { return c.isStreaming(); });
            station.receive(t, allStreaming);
            for (std::size_t i = 0; i < n; ++i) {
                const radio::TelemetryClient &client = station.clients[i];
                QVERIFY2(!client.isFailed(), qPrintable(client.lastError().toString()));
                if (client.isStreaming() && streamingAt[i] < 0.0)
                    streamingAt[i] = t;
                const radio::Telemetry &sample = client.telemetry();
                if (sample.updates == seen[i])
                    continue;
                seen[i] = sample.updates;
                arrivals[i].push_back(t);
                onboard[i].push_back(sample.onboardTimeMs);
                const Reported &reported = station.reportedAt(i, sample.onboardTimeMs);
                QVERIFY2(reported.set, qPrintable(QStringLiteral("no firmware step at %1 ms").arg(sample.onboardTimeMs)));
                // pm.vbat as the simulated firmware reported it at that step: bit for bit.
                QVERIFY2(sample.batteryVoltage == reported.voltage,
                    qPrintable(QStringLiteral("drone %1 at %2 ms: %3 V decoded, %4 V reported")
                                   .arg(i).arg(sample.onboardTimeMs).arg(double(sample.batteryVoltage), 0, 'g', 9)
                                   .arg(double(reported.voltage), 0, 'g', 9)));
                // The supervisor state logged at that step; a setpoint arriving in the same
                // millisecond may change it right after, hence before or after.
                QVERIFY2(sample.supervisorState == reported.before || sample.supervisorState == reported.after,
                    qPrintable(QStringLiteral("drone %1 at %2 ms: state %3 decoded, %4/%5 onboard").arg(i)
                                   .arg(sample.onboardTimeMs).arg(sample.supervisorState).arg(reported.before).arg(reported.after)));
                QCOMPARE(sample.powerState, std::int8_t{0});
                sawFlying = sawFlying || (sample.supervisorState & vehicle::supervisor_info::kFlying) != 0;
            }
            station.send(t, allStreaming);
        }

        double slowest = 0.0;
        double worstJitter = 0.0;
        std::size_t intervals = 0, missed = 0;
        for (std::size_t i = 0; i < n; ++i) {
            const radio::TelemetryClient &client = station.clients[i];
            QCOMPARE(name(client.state()), name(State::Streaming));
            QVERIFY2(client.lastError().what.isEmpty(), qPrintable(client.lastError().toString()));
            slowest = std::max(slowest, streamingAt[i]);
            for (std::size_t k = 1; k < arrivals[i].size(); ++k) {
                // A sample lost with its ack shows as a gap of whole periods.
                const double gap = arrivals[i][k] - arrivals[i][k - 1];
                const double periods = std::max(1.0, std::round(gap / period));
                const double jitter = std::abs(gap - periods * period);
                worstJitter = std::max(worstJitter, jitter);
                QVERIFY2(jitter <= kTick + 1e-9, qPrintable(QStringLiteral("drone %1: %2 s between updates").arg(i).arg(gap)));
                const double onboardGap = (onboard[i][k] - onboard[i][k - 1]) / 1000.0;
                QVERIFY2(std::abs(onboardGap - periods * period) <= 0.003 + 1e-9,
                    qPrintable(QStringLiteral("drone %1: onboard %2 s apart").arg(i).arg(onboardGap)));
                ++intervals;
                missed += static_cast<std::size_t>(periods) - 1;
            }
        }
        qInfo("%d drones, %d ms: all streaming after %.2f s; %zu intervals, worst jitter %.1f ms, %zu samples lost",
            drones, periodMs, slowest, intervals, 1000.0 * worstJitter, missed);
        QVERIFY2(slowest < 0.5, qPrintable(QStringLiteral("%1 s to streaming").arg(slowest)));
        const double expected = static_cast<double>(n) * (station.world().time() - slowest) / period;
        QVERIFY2(double(intervals) > 0.9 * expected, qPrintable(QStringLiteral("%1 of %2").arg(intervals).arg(expected)));
        if (loss == 0.0)
            QCOMPARE(missed, std::size_t{0});
        else
            QVERIFY(double(missed) < 0.05 * double(intervals));
        QCOMPARE(sawFlying, flying);
#if SWARM_COUNT_ALLOCATIONS
        QCOMPARE(g_allocations.load(), std::uint64_t{0});
#endif
    }

    void unansweredDroneFails_data()
    {
        QTest::addColumn<State>("blackoutAt");
        QTest::addColumn<QString>("where");
        QTest::addColumn<QString>("expected");

        QTest::newRow("dongle dark from the start") << State::Idle << "drone 1, log reset"
                                                    << "expected a log control reply (port 5 channel 1) to RESET (0x05)";
        QTest::newRow("dongle dark during the TOC") << State::FetchingTocItems << "drone 1, log TOC item 0 of 12"
                                                    << "expected a log TOC GET_ITEM_V2 reply for id 0";
        QTest::newRow("dongle dark before the start") << State::StartingBlock << "drone 1, log block 1 start"
                                                      << "to START (0x03) for block 1";
    }

    void unansweredDroneFails()
    {
        QFETCH(State, blackoutAt);
        QFETCH(QString, where);
        QFETCH(QString, expected);

        // Drone 1 alone on the second dongle, which goes dark (out of range, unplugged).
        std::vector<sim::DroneSetup> setups = testsupport::lineOfDrones(2);
        setups[1].dongle = 1;
        Station station(setups, {}, {});
        double darkAt = -1.0, failedAt = -1.0;
        if (blackoutAt == State::Idle) {
            station.world().radio().setBlackout(1, true);
            darkAt = 0.0;
        }
        for (int tick = 0; tick < 300 && failedAt < 0.0; ++tick) {
            station.advanceTick();
            const double t = station.world().time();
            station.receive(t, false);
            if (darkAt < 0.0 && station.clients[1].state() == blackoutAt) {
                station.world().radio().setBlackout(1, true);
                darkAt = t;
            }
            station.send(t, false);
            if (station.clients[1].isFailed())
                failedAt = t;
        }
        const radio::TelemetryClient &client = station.clients[1];
        QCOMPARE(name(client.state()), name(State::Failed));
        QCOMPARE(client.lastError().where, where);
        QVERIFY2(client.lastError().what.startsWith(QStringLiteral("no answer to 4 requests sent 0.2 s apart")),
            qPrintable(client.lastError().what));
        QVERIFY2(client.lastError().what.contains(expected), qPrintable(client.lastError().what));
        // Four requests 0.2 s apart, the first sent in the tick the dongle went dark (or the
        // next one when it was dark from the start).
        const double firstRequest = blackoutAt == State::Idle ? 0.01 : darkAt;
        qInfo("dark at %.2f s, failed at %.2f s: %s", darkAt, failedAt, qPrintable(client.lastError().toString()));
        QVERIFY2(std::abs(failedAt - firstRequest - 0.8) < 1e-6, qPrintable(QString::number(failedAt)));
        // The other dongle's drone is unaffected.
        for (int tick = 0; tick < 50; ++tick) {
            station.advanceTick();
            station.receive(station.world().time(), false);
            station.send(station.world().time(), false);
        }
        QCOMPARE(name(station.clients[0].state()), name(State::Streaming));
        QVERIFY(station.clients[0].telemetry().valid);
    }
};

QTEST_GUILESS_MAIN(TestTelemetryClient)
#include "tst_telemetryclient.moc"
