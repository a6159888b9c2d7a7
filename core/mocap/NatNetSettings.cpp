#include "NatNetSettings.h"

#include <arpa/inet.h>

namespace swarm::mocap {

namespace {

bool parseIpv4(const QString &text, in_addr &out)
{
    return inet_pton(AF_INET, text.toLatin1().constData(), &out) == 1;
}

} // namespace

Status NatNetSettings::validate() const
{
    if (serverAddress.trimmed().isEmpty())
        return makeError(QStringLiteral("server address"), QStringLiteral("empty; give the Motive PC's IPv4 address or host name"));
    in_addr address{};
    if (!localAddress.isEmpty() && !parseIpv4(localAddress, address))
        return makeError(QStringLiteral("local interface address"),
                         QStringLiteral("expected this machine's IPv4 address on the mocap network (a.b.c.d), got \"%1\"").arg(localAddress));
    if (commandPort == 0)
        return makeError(QStringLiteral("command port"), QStringLiteral("expected 1-65535 (Motive's default is 1510)"));
    if (transport == NatNetTransport::Multicast) {
        if (dataPort == 0)
            return makeError(QStringLiteral("data port"), QStringLiteral("multicast needs the data port Motive streams to (default 1511), got 0"));
        if (!parseIpv4(multicastGroup, address))
            return makeError(QStringLiteral("multicast group"), QStringLiteral("expected an IPv4 address, got \"%1\"").arg(multicastGroup));
        const std::uint32_t host = ntohl(address.s_addr);
        if ((host >> 28) != 0xE) // 224.0.0.0/4
            return makeError(QStringLiteral("multicast group"),
                             QStringLiteral("%1 is not a multicast address (224.0.0.0-239.255.255.255; Motive's default is 239.255.42.99)").arg(multicastGroup));
    }
    if (dataPort != 0 && dataPort == commandPort)
        return makeError(QStringLiteral("data port"), QStringLiteral("must differ from the command port (%1)").arg(commandPort));
    if (serverInfoTimeout.count() <= 0)
        return makeError(QStringLiteral("server info timeout"), QStringLiteral("expected > 0 ms"));
    if (keepAliveInterval.count() <= 0 || keepAliveInterval > std::chrono::milliseconds(2000))
        return makeError(QStringLiteral("keep-alive interval"),
                         QStringLiteral("expected 1-2000 ms (unicast servers drop clients after about 2 s)"));
    if (stopTimeout.count() <= 0)
        return makeError(QStringLiteral("stop timeout"), QStringLiteral("expected > 0 ms"));
    return Done{};
}

} // namespace swarm::mocap
