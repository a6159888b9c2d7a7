#include "UdpSocket.h"

#include <arpa/inet.h>
#include <netdb.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <utility>

namespace swarm::mocap {

namespace {

QString errnoText(int error)
{
    return QString::fromLocal8Bit(std::strerror(error));
}

sockaddr_in toSockaddr(const Ipv4Endpoint &e)
{
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr = e.address;
    a.sin_port = htons(e.port);
    return a;
}

QString addressText(in_addr address)
{
    char text[INET_ADDRSTRLEN] = {};
    inet_ntop(AF_INET, &address, text, sizeof text);
    return QString::fromLatin1(text);
}

} // namespace

QString Ipv4Endpoint::toString() const
{
    return QStringLiteral("%1:%2").arg(addressText(address)).arg(port);
}

Result<in_addr> parseIpv4Literal(const QString &text, const QString &setting)
{
    in_addr address{};
    if (inet_pton(AF_INET, text.toLatin1().constData(), &address) != 1)
        return makeError(setting, QStringLiteral("expected an IPv4 address (a.b.c.d), got \"%1\"").arg(text));
    return address;
}

Result<in_addr> resolveIpv4(const QString &host)
{
    in_addr address{};
    if (inet_pton(AF_INET, host.toLatin1().constData(), &address) == 1)
        return address;
    addrinfo hints{};
    hints.ai_family = AF_INET;
    hints.ai_socktype = SOCK_DGRAM;
    addrinfo *found = nullptr;
    const int status = getaddrinfo(host.toUtf8().constData(), nullptr, &hints, &found);
    if (status != 0 || found == nullptr)
        return makeError(host, QStringLiteral("cannot resolve the server's IPv4 address: %1").arg(QString::fromLocal8Bit(gai_strerror(status))));
    sockaddr_in resolved{};
    std::memcpy(&resolved, found->ai_addr, sizeof resolved);
    freeaddrinfo(found);
    return resolved.sin_addr;
}

UdpSocket::~UdpSocket()
{
    if (m_fd >= 0)
        ::close(m_fd);
}

UdpSocket::UdpSocket(UdpSocket &&other) noexcept : m_fd(std::exchange(other.m_fd, -1)) {}

UdpSocket &UdpSocket::operator=(UdpSocket &&other) noexcept
{
    if (this != &other) {
        if (m_fd >= 0)
            ::close(m_fd);
        m_fd = std::exchange(other.m_fd, -1);
    }
    return *this;
}

Result<UdpSocket> UdpSocket::bound(in_addr address, std::uint16_t port, bool reuseAddress)
{
    const Ipv4Endpoint local{address, port};
    UdpSocket socket(::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0));
    if (!socket.isOpen())
        return makeError(QStringLiteral("UDP socket"), QStringLiteral("cannot create: %1").arg(errnoText(errno)));
    const int on = 1;
    if (reuseAddress)
        ::setsockopt(socket.m_fd, SOL_SOCKET, SO_REUSEADDR, &on, sizeof on);
    // Large frames arrive in bursts (the SDK samples ask for 64 KiB to 1 MiB); the kernel may cap it.
    const int receiveBuffer = 1 << 20;
    ::setsockopt(socket.m_fd, SOL_SOCKET, SO_RCVBUF, &receiveBuffer, sizeof receiveBuffer);
    const sockaddr_in a = toSockaddr(local);
    if (::bind(socket.m_fd, reinterpret_cast<const sockaddr *>(&a), sizeof a) != 0)
        return makeError(QStringLiteral("UDP bind %1").arg(local.toString()), errnoText(errno));
    return socket;
}

Status UdpSocket::joinMulticast(in_addr group, in_addr interfaceAddress)
{
    ip_mreq request{};
    request.imr_multiaddr = group;
    request.imr_interface = interfaceAddress;
    if (::setsockopt(m_fd, IPPROTO_IP, IP_ADD_MEMBERSHIP, &request, sizeof request) != 0)
        return makeError(QStringLiteral("multicast group %1 on interface %2").arg(addressText(group), addressText(interfaceAddress)),
                         QStringLiteral("cannot join: %1").arg(errnoText(errno)));
    return Done{};
}

Status UdpSocket::sendTo(const QByteArray &datagram, const Ipv4Endpoint &to)
{
    const sockaddr_in a = toSockaddr(to);
    const ssize_t sent = ::sendto(m_fd, datagram.constData(), static_cast<std::size_t>(datagram.size()), 0,
                                  reinterpret_cast<const sockaddr *>(&a), sizeof a);
    if (sent != datagram.size())
        return makeError(QStringLiteral("UDP send to %1").arg(to.toString()), errnoText(errno));
    return Done{};
}

Result<std::size_t> UdpSocket::receive(std::span<std::uint8_t> buffer, Ipv4Endpoint &from)
{
    sockaddr_in a{};
    socklen_t length = sizeof a;
    const ssize_t received = ::recvfrom(m_fd, buffer.data(), buffer.size(), MSG_DONTWAIT, reinterpret_cast<sockaddr *>(&a), &length);
    if (received < 0) {
        if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR)
            return std::size_t{0};
        return makeError(QStringLiteral("UDP receive on port %1").arg(localPort()), errnoText(errno));
    }
    from.address = a.sin_addr;
    from.port = ntohs(a.sin_port);
    return static_cast<std::size_t>(received);
}

std::uint16_t UdpSocket::localPort() const
{
    sockaddr_in a{};
    socklen_t length = sizeof a;
    if (m_fd < 0 || ::getsockname(m_fd, reinterpret_cast<sockaddr *>(&a), &length) != 0)
        return 0;
    return ntohs(a.sin_port);
}

bool waitReadable(std::span<const UdpSocket *const> sockets, std::chrono::milliseconds timeout)
{
    pollfd fds[4] = {};
    nfds_t count = 0;
    for (const UdpSocket *s : sockets) {
        if (s != nullptr && s->isOpen() && count < std::size(fds))
            fds[count++] = pollfd{s->descriptor(), POLLIN, 0};
    }
    if (count == 0)
        return false;
    return ::poll(fds, count, static_cast<int>(timeout.count())) > 0;
}

} // namespace swarm::mocap
