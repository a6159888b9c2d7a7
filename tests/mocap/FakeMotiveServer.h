#pragma once

// An emulated Motive server on 127.0.0.1 for the client tests: a command socket on an ephemeral
// port that answers NAT_CONNECT with NAT_SERVERINFO and then streams NAT_FRAMEOFDATA to the
// client's source port, as Motive does in unicast (NatNet SDK PacketClient.cpp; the
// mje-nz/python_natnet capture). QUdpSocket from its own thread (waitForReadyRead), so it shares no
// code with the client under test.

#include "NatNetTestWriter.h"

#include <QByteArray>
#include <QHostAddress>

#include <atomic>
#include <chrono>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>

namespace swarm::mocap::test {

class FakeMotiveServer
{
public:
    struct Options
    {
        TestServerInfo info = unicastInfo();
        bool answerConnect = true; ///< false: a silent server (wrong IP, streaming off)
        bool v41 = false; ///< frame layout; info.natNetVersion should agree
        double frameRate = 120.0;
        /// Frames to stream after the connect; 0 = until stopStreaming()/the destructor.
        int frameCount = 0;
        std::function<TestFrame(std::int32_t frameNumber)> makeFrame = defaultFrame;
        /// Frames to info.group:info.dataPort over the loopback interface instead of back to the
        /// client (Motive's multicast mode); set info.multicast to match.
        bool multicastFrames = false;
    };

    static TestServerInfo unicastInfo()
    {
        TestServerInfo info;
        info.multicast = false;
        return info;
    }
    /// Three bodies moving slowly along Motive's x, the fixture's attitude.
    static TestFrame defaultFrame(std::int32_t frameNumber);

    explicit FakeMotiveServer(Options options);
    ~FakeMotiveServer();
    FakeMotiveServer(const FakeMotiveServer &) = delete;
    FakeMotiveServer &operator=(const FakeMotiveServer &) = delete;

    quint16 commandPort() const { return m_port; }
    /// Sends `datagram` to the connected client from the command socket, in order with the frames.
    void inject(const QByteArray &datagram);
    /// Sends frames 1..count back to back (no pacing), after any injected datagrams.
    void burst(int count);
    void stopStreaming() { m_streaming.store(false); }

    int connectsReceived() const { return m_connects.load(); }
    int keepAlivesReceived() const { return m_keepAlives.load(); }
    int disconnectsReceived() const { return m_disconnects.load(); }
    int framesSent() const { return m_framesSent.load(); }
    bool clientKnown() const { return m_clientKnown.load(); }

private:
    void run();

    Options m_options;
    quint16 m_port = 0;
    std::atomic<bool> m_ready{false};
    std::atomic<bool> m_quit{false};
    std::atomic<bool> m_streaming{true};
    std::atomic<int> m_connects{0};
    std::atomic<int> m_keepAlives{0};
    std::atomic<int> m_disconnects{0};
    std::atomic<int> m_framesSent{0};
    std::atomic<bool> m_clientKnown{false};
    std::mutex m_queueMutex;
    std::deque<QByteArray> m_queue;
    std::thread m_thread;
};

} // namespace swarm::mocap::test
