#pragma once

// A small RAII wrapper over a POSIX IPv4 UDP socket: what the NatNet client needs (bind, join a
// multicast group on a chosen NIC, send, wait, receive) and nothing else. Used from the client's
// own thread, so no event loop is involved. Errors name the operation, address and errno text.

#include "util/Result.h"

#include <QByteArray>

#include <netinet/in.h>

#include <chrono>
#include <cstdint>
#include <span>

namespace swarm::mocap {

/// An IPv4 address and port, host byte order for the port.
struct Ipv4Endpoint
{
    in_addr address{};
    std::uint16_t port = 0;

    QString toString() const;
};

/// Resolves an IPv4 literal or a host name (getaddrinfo, IPv4 only).
Result<in_addr> resolveIpv4(const QString &host);
/// An IPv4 literal only (local interface, multicast group).
Result<in_addr> parseIpv4Literal(const QString &text, const QString &setting);

class UdpSocket
{
public:
    UdpSocket() = default;
    ~UdpSocket();
    UdpSocket(UdpSocket &&other) noexcept;
    UdpSocket &operator=(UdpSocket &&other) noexcept;
    UdpSocket(const UdpSocket &) = delete;
    UdpSocket &operator=(const UdpSocket &) = delete;

    /// A socket bound to address:port (port 0 = ephemeral). reuseAddress lets several
    /// listeners share a multicast data port (Motive's own clients do the same).
    static Result<UdpSocket> bound(in_addr address, std::uint16_t port, bool reuseAddress);

    /// IP_ADD_MEMBERSHIP on the given interface (PacketClient.cpp CreateDataSocket: join on a specific NIC).
    Status joinMulticast(in_addr group, in_addr interfaceAddress);
    Status sendTo(const QByteArray &datagram, const Ipv4Endpoint &to);
    /// One datagram if one is waiting (never blocks); 0 bytes when none. `from` gets the sender.
    Result<std::size_t> receive(std::span<std::uint8_t> buffer, Ipv4Endpoint &from);

    bool isOpen() const { return m_fd >= 0; }
    int descriptor() const { return m_fd; }
    std::uint16_t localPort() const;

private:
    explicit UdpSocket(int fd) : m_fd(fd) {}
    int m_fd = -1;
};

/// Waits until one of the sockets (closed ones are ignored) has a datagram or the timeout
/// passes; true when one is readable.
bool waitReadable(std::span<const UdpSocket *const> sockets, std::chrono::milliseconds timeout);

} // namespace swarm::mocap
