#pragma once

// What the NatNet client counts while it runs (docs/mocap.md, "What the client counts").

#include "mocap/NatNetMessages.h"

#include <QMap>
#include <QString>

#include <cstdint>
#include <optional>
#include <vector>

namespace swarm::mocap {

struct NatNetStatistics
{
    std::uint64_t framesReceived = 0; ///< NAT_FRAMEOFDATA decoded
    std::uint64_t decodeErrors = 0; ///< datagrams that did not decode (each kind is logged once)
    QMap<QString, std::uint64_t> decodeErrorsByKind; ///< kind = message and field, numbers as '#'
    QString lastDecodeError; ///< the full text of the newest one
    std::uint64_t otherMessages = 0; ///< well-formed datagrams that are not frames (responses, text)
    std::uint64_t missedFrames = 0; ///< gaps in the frame numbers
    std::uint64_t keepAlivesSent = 0;
    double frameRate = 0.0; ///< Hz, over the frames that arrived in the last second
    double firstArrival = -1.0; ///< s on the client clock, -1 before the first frame
    double lastArrival = -1.0;
    std::optional<std::int32_t> lastFrameNumber;
    std::optional<natnet::ServerInfo> serverInfo;
    std::vector<int> rigidBodyIdsSeen; ///< sorted, every id seen in any frame
    bool multicast = false; ///< the transport in use (the server's advertised one wins)

    /// Mean rate over the whole run: (frames - 1) / (last - first arrival); 0 before two frames.
    double meanFrameRate() const
    {
        return framesReceived >= 2 && lastArrival > firstArrival ? static_cast<double>(framesReceived - 1) / (lastArrival - firstArrival) : 0.0;
    }
};

} // namespace swarm::mocap
