#include "NatNetClient.h"

#include "MotiveToWorld.h"
#include "NatNetPacket.h"
#include "UdpSocket.h"

#include <QLoggingCategory>
#include <QRegularExpression>
#include <QSet>

#include <arpa/inet.h>

#include <array>
#include <atomic>
#include <condition_variable>
#include <mutex>
#include <set>

namespace swarm::mocap {

Q_LOGGING_CATEGORY(lcMocap, "swarm.mocap")

namespace {

constexpr std::size_t kReceiveBufferSize = 65536;             // above NatNetTypes.h MAX_PACKETSIZE 65503
constexpr auto kPollInterval = std::chrono::milliseconds(20); // bounds how long stop() waits
constexpr auto kConnectRetry = std::chrono::milliseconds(500); // NAT_CONNECT again if the reply is lost
constexpr std::size_t kArrivalRing = 4096; // arrivals kept for the one-second rate
constexpr int kDrainLimit = 256; // datagrams per socket per wake-up, so the stop flag is seen

/// "NAT_FRAMEOFDATA offset # (rigid body # position)": one log line per kind, not per packet.
QString errorKind(const Error &e)
{
    static const QRegularExpression digits(QStringLiteral("\\d+"));
    QString kind = e.where;
    kind.replace(digits, QStringLiteral("#"));
    return kind;
}

bool isKnownMessage(std::uint16_t id)
{
    return id <= static_cast<std::uint16_t>(natnet::MessageId::Discovery) || id == static_cast<std::uint16_t>(natnet::MessageId::UnrecognizedRequest);
}

} // namespace

struct NatNetClient::Shared
{
    std::shared_ptr<const Clock> clock;
    UdpSocket commandSocket;
    UdpSocket dataSocket;
    Ipv4Endpoint server;
    natnet::Version version;
    std::uint64_t clockFrequency = 0;
    bool unicast = false;
    std::chrono::milliseconds keepAliveInterval{1000};

    std::atomic<bool> stopRequested{false};
    std::mutex finishedMutex;
    std::condition_variable finished;
    bool running = false;

    // The keep-latest slot (docs/architecture.md, Threads): one frame, overwritten, never a backlog.
    std::mutex slotMutex;
    MocapFrame latest;
    bool fresh = false;

    mutable std::mutex statsMutex;
    NatNetStatistics stats;
    std::array<double, kArrivalRing> arrivals{};
    std::size_t arrivalCount = 0; // total pushed; the ring index is arrivalCount % kArrivalRing
    std::set<int> idsSeen;
    QSet<QString> loggedKinds;

    // Receive-thread scratch, reused datagram after datagram.
    std::vector<std::uint8_t> buffer = std::vector<std::uint8_t>(kReceiveBufferSize);
    natnet::FrameOfData decoded;
    MocapFrame scratch;

    Result<natnet::ServerInfo> handshake(std::chrono::milliseconds timeout);
    void run();
    void drain(UdpSocket &socket);
    void handle(std::span<const std::uint8_t> datagram, double arrival);
    void onFrame(double arrival);
    void countError(const Error &e);
};

Result<natnet::ServerInfo> NatNetClient::Shared::handshake(std::chrono::milliseconds timeout)
{
    // NAT_CONNECT to the command port (PacketClient.cpp); the reply comes back to our ephemeral source port.
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    auto nextConnect = std::chrono::steady_clock::now();
    const UdpSocket *sockets[] = {&commandSocket};
    for (;;) {
        const auto now = std::chrono::steady_clock::now();
        if (now >= deadline)
            break;
        if (now >= nextConnect) {
            if (Status sent = commandSocket.sendTo(natnet::encodeConnect(), server); !sent)
                return sent.error();
            nextConnect = now + kConnectRetry;
        }
        const auto wait = std::min(deadline, nextConnect) - now;
        if (!waitReadable(sockets, std::chrono::ceil<std::chrono::milliseconds>(wait)))
            continue;
        Ipv4Endpoint from;
        Result<std::size_t> received = commandSocket.receive(buffer, from);
        if (!received)
            return received.error();
        const std::span<const std::uint8_t> datagram(buffer.data(), *received);
        Result<natnet::Header> header = natnet::decodeHeader(datagram);
        if (*received == 0 || !header || header->messageId != static_cast<std::uint16_t>(natnet::MessageId::ServerInfo))
            continue; // frames or stray traffic before the reply: not ours to judge yet
        return natnet::decodeServerInfo(datagram);
    }
    return makeError(QStringLiteral("NatNet server %1").arg(server.toString()),
                     QStringLiteral("no NAT_SERVERINFO reply to NAT_CONNECT within %1 ms (is streaming enabled in Motive, on a "
                                    "local interface this machine can reach? see docs/mocap.md)")
                         .arg(timeout.count()));
}

void NatNetClient::Shared::run()
{
    const UdpSocket *sockets[] = {&commandSocket, &dataSocket};
    auto lastKeepAlive = std::chrono::steady_clock::now();
    while (!stopRequested.load(std::memory_order_acquire)) {
        if (waitReadable(sockets, kPollInterval)) {
            drain(commandSocket); // unicast frames arrive here (PacketClient.cpp)
            drain(dataSocket); // multicast frames (and unicast on servers that use the data port)
        }
        // PacketClient.cpp: a unicast server forgets a client that has not sent a keep-alive for a while.
        if (unicast && std::chrono::steady_clock::now() - lastKeepAlive >= keepAliveInterval) {
            lastKeepAlive = std::chrono::steady_clock::now();
            if (Status sent = commandSocket.sendTo(natnet::encodeKeepAlive(), server); !sent) {
                countError(sent.error());
            } else {
                const std::lock_guard lock(statsMutex);
                ++stats.keepAlivesSent;
            }
        }
    }
    {
        const std::lock_guard lock(finishedMutex);
        running = false;
    }
    finished.notify_all();
}

void NatNetClient::Shared::drain(UdpSocket &socket)
{
    if (!socket.isOpen())
        return;
    for (int i = 0; i < kDrainLimit; ++i) {
        Ipv4Endpoint from;
        Result<std::size_t> received = socket.receive(buffer, from);
        if (!received) {
            countError(received.error());
            return;
        }
        if (*received == 0)
            return;
        handle(std::span<const std::uint8_t>(buffer.data(), *received), clock->now());
    }
}

void NatNetClient::Shared::handle(std::span<const std::uint8_t> datagram, double arrival)
{
    Result<natnet::Header> header = natnet::decodeHeader(datagram);
    if (!header) {
        countError(header.error());
        return;
    }
    switch (static_cast<natnet::MessageId>(header->messageId)) {
    case natnet::MessageId::FrameOfData:
        if (Status decodedOk = natnet::decodeFrameOfData(datagram, version, decoded); !decodedOk) {
            countError(decodedOk.error());
            return;
        }
        onFrame(arrival);
        return;
    case natnet::MessageId::ServerInfo:
        // A second reply (another client's connect, or Motive's settings changed): keep it.
        if (Result<natnet::ServerInfo> info = natnet::decodeServerInfo(datagram); !info) {
            countError(info.error());
        } else {
            version = info->natNetVersion;
            clockFrequency = info->highResClockFrequency;
            const std::lock_guard lock(statsMutex);
            stats.serverInfo = *info;
        }
        return;
    default:
        break;
    }
    if (!isKnownMessage(header->messageId)) {
        countError(makeError(QStringLiteral("NatNet header offset 0 (message id)"),
                             QStringLiteral("unknown message id %1 (%2 bytes)").arg(header->messageId).arg(datagram.size())));
        return;
    }
    const std::lock_guard lock(statsMutex);
    ++stats.otherMessages;
}

void NatNetClient::Shared::onFrame(double arrival)
{
    toMocapFrame(decoded, arrival, clockFrequency, scratch);
    {
        const std::lock_guard lock(slotMutex);
        std::swap(latest, scratch); // both keep their capacity
        fresh = true;
    }
    const std::lock_guard lock(statsMutex);
    ++stats.framesReceived;
    if (stats.firstArrival < 0.0)
        stats.firstArrival = arrival;
    stats.lastArrival = arrival;
    arrivals[arrivalCount % kArrivalRing] = arrival;
    ++arrivalCount;
    if (stats.lastFrameNumber && decoded.frameNumber > *stats.lastFrameNumber + 1)
        stats.missedFrames += static_cast<std::uint64_t>(decoded.frameNumber - *stats.lastFrameNumber - 1);
    stats.lastFrameNumber = decoded.frameNumber;
    for (const natnet::RigidBodyRecord &b : decoded.rigidBodies)
        idsSeen.insert(b.id);
}

void NatNetClient::Shared::countError(const Error &e)
{
    const QString kind = errorKind(e);
    bool first = false;
    {
        const std::lock_guard lock(statsMutex);
        ++stats.decodeErrors;
        ++stats.decodeErrorsByKind[kind];
        stats.lastDecodeError = e.toString();
        if (!loggedKinds.contains(kind)) {
            loggedKinds.insert(kind);
            first = true;
        }
    }
    if (first)
        qCWarning(lcMocap).noquote() << "dropped a datagram:" << e.toString() << "(further errors of this kind are only counted)";
}

NatNetClient::NatNetClient(NatNetSettings settings, std::shared_ptr<const Clock> clock)
    : m_settings(std::move(settings)), m_clock(clock ? std::move(clock) : std::make_shared<const SteadyClock>())
{}

NatNetClient::~NatNetClient()
{
    stop();
}

Status NatNetClient::start()
{
    if (isRunning())
        return makeError(QStringLiteral("NatNet client"), QStringLiteral("already running"));
    if (Status valid = m_settings.validate(); !valid)
        return valid.error();
    Result<in_addr> serverAddress = resolveIpv4(m_settings.serverAddress);
    if (!serverAddress)
        return serverAddress.error();
    in_addr local{};
    local.s_addr = htonl(INADDR_ANY);
    if (!m_settings.localAddress.isEmpty()) {
        Result<in_addr> parsed = parseIpv4Literal(m_settings.localAddress, QStringLiteral("local interface address"));
        if (!parsed)
            return parsed.error();
        local = *parsed;
    }

    auto shared = std::make_shared<Shared>();
    shared->clock = m_clock;
    shared->server = Ipv4Endpoint{*serverAddress, m_settings.commandPort};
    shared->keepAliveInterval = m_settings.keepAliveInterval;
    Result<UdpSocket> command = UdpSocket::bound(local, 0, false);
    if (!command)
        return command.error();
    shared->commandSocket = std::move(command).value();

    Result<natnet::ServerInfo> info = shared->handshake(m_settings.serverInfoTimeout);
    if (!info)
        return info.error();
    const natnet::Version version = info->natNetVersion;
    if (version.major() != 0 && !version.atLeast(3, 0))
        return makeError(QStringLiteral("NatNet server %1").arg(shared->server.toString()),
                         QStringLiteral("speaks NatNet %1; this client needs 3.0 or newer (Motive 2.0 or newer)").arg(version.toString()));
    if (version.major() == 0)
        qCWarning(lcMocap) << "server reports NatNet 0.0.0.0; decoding as the newest layout (4.1+)";
    shared->version = version;
    shared->clockFrequency = info->highResClockFrequency;

    // The server's advertised transport (NAT_SERVERINFO, docs/mocap.md) wins over ours: otherwise
    // nothing arrives.
    bool unicast = m_settings.transport == NatNetTransport::Unicast;
    if (info->hasConnectionInfo && info->multicast == unicast) {
        qCWarning(lcMocap).noquote() << QStringLiteral("Motive streams %1 but the settings ask for %2; following the server")
                                            .arg(QLatin1String(info->multicast ? "multicast" : "unicast"), QLatin1String(unicast ? "unicast" : "multicast"));
        unicast = !info->multicast;
    }
    shared->unicast = unicast;
    if (!unicast) {
        const std::uint16_t port = info->hasConnectionInfo && info->dataPort != 0 ? info->dataPort : m_settings.dataPort;
        QString group = info->hasConnectionInfo ? info->multicastGroupString() : m_settings.multicastGroup;
        if (port != m_settings.dataPort || group != m_settings.multicastGroup)
            qCInfo(lcMocap).noquote() << QStringLiteral("server advertises data on %1 port %2; using that").arg(group).arg(port);
        Result<in_addr> groupAddress = parseIpv4Literal(group, QStringLiteral("multicast group"));
        if (!groupAddress)
            return groupAddress.error();
        in_addr any{};
        any.s_addr = htonl(INADDR_ANY);
        Result<UdpSocket> data = UdpSocket::bound(any, port, true); // the group's datagrams reach a wildcard bind
        if (!data)
            return data.error();
        if (Status joined = data.value().joinMulticast(*groupAddress, local); !joined)
            return joined.error();
        shared->dataSocket = std::move(data).value();
    } else if (m_settings.dataPort != 0) {
        // Unicast frames normally come on the command socket (PacketClient.cpp); some servers use the data
        // port instead, so listen there too when it is free.
        if (Result<UdpSocket> data = UdpSocket::bound(local, m_settings.dataPort, true); data)
            shared->dataSocket = std::move(data).value();
        else
            qCInfo(lcMocap).noquote() << "unicast: not listening on the data port too:" << data.error().toString();
    }
    {
        const std::lock_guard lock(shared->statsMutex);
        shared->stats.serverInfo = *info;
        shared->stats.multicast = !unicast;
    }
    qCInfo(lcMocap).noquote() << "connected to" << info->applicationName << info->applicationVersion.toString() << "NatNet"
                              << version.toString() << "at" << shared->server.toString() << (unicast ? "(unicast)" : "(multicast)");

    shared->running = true;
    m_shared = shared;
    m_thread = std::thread([shared] { shared->run(); });
    return Done{};
}

void NatNetClient::stop()
{
    if (!m_thread.joinable())
        return;
    m_shared->stopRequested.store(true, std::memory_order_release);
    std::unique_lock lock(m_shared->finishedMutex);
    const bool done = m_shared->finished.wait_for(lock, m_settings.stopTimeout, [this] { return !m_shared->running; });
    lock.unlock();
    if (!done) {
        // The thread owns its share of the state, so detaching is safe; it exits at its next poll.
        qCWarning(lcMocap) << "receive thread did not stop within" << m_settings.stopTimeout.count() << "ms; detaching it";
        m_thread.detach();
        return;
    }
    m_thread.join();
    if (m_shared->unicast)
        (void)m_shared->commandSocket.sendTo(natnet::encodeDisconnect(), m_shared->server);
}

bool NatNetClient::isRunning() const
{
    return m_thread.joinable();
}

bool NatNetClient::takeLatest(MocapFrame &out)
{
    if (!m_shared)
        return false;
    const std::lock_guard lock(m_shared->slotMutex);
    if (!m_shared->fresh)
        return false;
    const MocapFrame &latest = m_shared->latest;
    out.frameNumber = latest.frameNumber;
    out.captureTime = latest.captureTime;
    out.arrivalTime = latest.arrivalTime;
    out.bodies.assign(latest.bodies.begin(), latest.bodies.end()); // reuses out's capacity
    m_shared->fresh = false;
    return true;
}

NatNetStatistics NatNetClient::statistics() const
{
    if (!m_shared)
        return {};
    const double now = m_clock->now();
    const std::lock_guard lock(m_shared->statsMutex);
    NatNetStatistics s = m_shared->stats;
    s.rigidBodyIdsSeen.assign(m_shared->idsSeen.begin(), m_shared->idsSeen.end());
    // Rate over the arrivals of the last second: (n - 1) / span, 0 when fewer than two.
    const std::size_t kept = std::min(m_shared->arrivalCount, kArrivalRing);
    double oldest = now;
    double newest = -1.0;
    std::size_t inWindow = 0;
    for (std::size_t i = 0; i < kept; ++i) {
        const double t = m_shared->arrivals[i];
        if (t > now - 1.0) {
            ++inWindow;
            oldest = std::min(oldest, t);
            newest = std::max(newest, t);
        }
    }
    s.frameRate = inWindow >= 2 && newest > oldest ? static_cast<double>(inWindow - 1) / (newest - oldest) : 0.0;
    return s;
}

} // namespace swarm::mocap
