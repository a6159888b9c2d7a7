#pragma once

#include "mocap/MocapFrame.h"
#include "mocap/NatNetSettings.h"
#include "mocap/NatNetStatistics.h"
#include "util/Clock.h"
#include "util/Result.h"

#include <memory>
#include <thread>

namespace swarm::mocap {

/// The NatNet (OptiTrack Motive) client (docs/mocap.md): start()
/// connects and reads NAT_SERVERINFO; a receive thread then decodes every NAT_FRAMEOFDATA, converts
/// it to the z-up world frame and leaves only the newest in a keep-latest slot for takeLatest().
/// Bad datagrams are counted and logged once per kind (category swarm.mocap), never fatal.
class NatNetClient final : public MocapSource
{
public:
    /// `clock` stamps each frame's arrival (the receive thread reads it); without one, steady time
    /// since construction.
    explicit NatNetClient(NatNetSettings settings, std::shared_ptr<const Clock> clock = {});
    ~NatNetClient() override;
    NatNetClient(const NatNetClient &) = delete;
    NatNetClient &operator=(const NatNetClient &) = delete;

    /// Validates the settings, sends NAT_CONNECT to the command port and waits for
    /// NAT_SERVERINFO (an error naming server and port after settings.serverInfoTimeout), opens
    /// the data socket and starts the receive thread. An error leaves the client stopped.
    Status start();
    /// Stops the receive thread within settings.stopTimeout (atomic flag, bounded join); sends
    /// NAT_DISCONNECT in unicast. Safe to call twice.
    void stop();
    bool isRunning() const;

    bool takeLatest(MocapFrame &out) override;

    /// A consistent copy, safe from any thread.
    NatNetStatistics statistics() const;
    const NatNetSettings &settings() const { return m_settings; }

private:
    struct Shared;

    NatNetSettings m_settings;
    std::shared_ptr<const Clock> m_clock;
    std::shared_ptr<Shared> m_shared; // owned jointly with the receive thread (see stop())
    std::thread m_thread;
};

} // namespace swarm::mocap
