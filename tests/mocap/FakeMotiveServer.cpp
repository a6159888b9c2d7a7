#include "FakeMotiveServer.h"

#include <QNetworkInterface>
#include <QUdpSocket>
#include <QVariant>

#include <cmath>

namespace swarm::mocap::test {

TestFrame FakeMotiveServer::defaultFrame(std::int32_t frameNumber)
{
    TestFrame f;
    f.frameNumber = frameNumber;
    f.markerSets = {{"all", 3}};
    f.labeledMarkers = 3;
    for (int id = 1; id <= 3; ++id) {
        TestRigidBody b = fixtureRigidBody();
        b.id = id;
        b.position = {0.001f * static_cast<float>(frameNumber), 1.0f, static_cast<float>(id)};
        f.bodies.push_back(b);
    }
    f.timestamp = frameNumber / 120.0;
    f.midExposure = 1000000;
    f.dataReceived = 1015290;
    f.transmit = 1018204;
    return f;
}

FakeMotiveServer::FakeMotiveServer(Options options) : m_options(std::move(options))
{
    m_thread = std::thread([this] { run(); });
    while (!m_ready.load())
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
}

FakeMotiveServer::~FakeMotiveServer()
{
    m_quit.store(true);
    m_thread.join();
}

void FakeMotiveServer::inject(const QByteArray &datagram)
{
    const std::lock_guard lock(m_queueMutex);
    m_queue.push_back(datagram);
}

void FakeMotiveServer::burst(int count)
{
    const std::lock_guard lock(m_queueMutex);
    for (int n = 1; n <= count; ++n)
        m_queue.push_back(frameMessage(m_options.makeFrame(n), m_options.v41));
}

void FakeMotiveServer::run()
{
    QUdpSocket socket; // lives and dies on this thread
    socket.bind(QHostAddress::LocalHost, 0);
    m_port = socket.localPort();
    QUdpSocket multicastOut;
    const QHostAddress group(QStringLiteral("%1.%2.%3.%4").arg(m_options.info.group[0]).arg(m_options.info.group[1]).arg(m_options.info.group[2]).arg(m_options.info.group[3]));
    if (m_options.multicastFrames) {
        multicastOut.bind(QHostAddress::LocalHost, 0);
        for (const QNetworkInterface &nic : QNetworkInterface::allInterfaces()) {
            if (nic.flags().testFlag(QNetworkInterface::IsLoopBack))
                multicastOut.setMulticastInterface(nic);
        }
        multicastOut.setSocketOption(QAbstractSocket::MulticastLoopbackOption, QVariant(1));
    }
    m_ready.store(true);

    QHostAddress client;
    quint16 clientPort = 0;
    using Clock = std::chrono::steady_clock;
    Clock::time_point streamStart;
    std::int32_t nextFrame = 1;
    const auto period = std::chrono::duration<double>(1.0 / m_options.frameRate);
    while (!m_quit.load()) {
        // Wait until the next frame is due (or 2 ms when idle), then answer what came in.
        int waitMs = 2;
        if (clientPort != 0 && m_streaming.load()) {
            const auto due = streamStart + std::chrono::duration_cast<Clock::duration>(period * (nextFrame - 1));
            waitMs = static_cast<int>(std::max<long long>(0, std::chrono::duration_cast<std::chrono::milliseconds>(due - Clock::now()).count()));
        }
        if (socket.waitForReadyRead(waitMs)) {
            while (socket.hasPendingDatagrams()) {
                QByteArray datagram(static_cast<qsizetype>(socket.pendingDatagramSize()), '\0');
                QHostAddress from;
                quint16 fromPort = 0;
                socket.readDatagram(datagram.data(), datagram.size(), &from, &fromPort);
                if (datagram.size() < 4)
                    continue;
                const auto id = static_cast<std::uint16_t>(static_cast<std::uint8_t>(datagram[0]) | (static_cast<std::uint8_t>(datagram[1]) << 8));
                if (id == 0) { // NAT_CONNECT
                    ++m_connects;
                    if (!m_options.answerConnect)
                        continue;
                    socket.writeDatagram(serverInfoMessage(m_options.info), from, fromPort);
                    if (clientPort == 0)
                        streamStart = Clock::now();
                    client = from;
                    clientPort = fromPort;
                    m_clientKnown.store(true);
                } else if (id == 10) {
                    ++m_keepAlives;
                } else if (id == 9) {
                    ++m_disconnects;
                }
            }
        }
        if (clientPort == 0)
            continue;
        {
            const std::lock_guard lock(m_queueMutex);
            while (!m_queue.empty()) {
                socket.writeDatagram(m_queue.front(), client, clientPort);
                m_queue.pop_front();
            }
        }
        // Frames on a fixed schedule from the connect (no drift from late wake-ups).
        while (m_streaming.load() && (m_options.frameCount == 0 || nextFrame <= m_options.frameCount)
               && Clock::now() >= streamStart + std::chrono::duration_cast<Clock::duration>(period * (nextFrame - 1))) {
            const QByteArray frame = frameMessage(m_options.makeFrame(nextFrame), m_options.v41);
            if (m_options.multicastFrames)
                multicastOut.writeDatagram(frame, group, m_options.info.dataPort);
            else
                socket.writeDatagram(frame, client, clientPort);
            ++nextFrame;
            ++m_framesSent;
        }
        if (m_options.frameCount != 0 && nextFrame > m_options.frameCount)
            m_streaming.store(false);
    }
}

} // namespace swarm::mocap::test
