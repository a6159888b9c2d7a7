#include "NatNetArguments.h"

namespace swarm::cli {

namespace {

Result<std::uint16_t> portValue(const QCommandLineParser &parser, const QString &name)
{
    bool ok = false;
    const uint port = parser.value(name).toUInt(&ok);
    if (!ok || port > 65535) // 0 reaches validate(): a unicast data port of 0 means "do not bind one"
        return makeError(QLatin1String("--") + name, QStringLiteral("expected a port 1-65535, got \"%1\"").arg(parser.value(name)));
    return static_cast<std::uint16_t>(port);
}

} // namespace

QList<QCommandLineOption> natNetOptions()
{
    return {
        {QStringLiteral("server"), QStringLiteral("Address or host name of the Motive PC."), QStringLiteral("HOST")},
        {QStringLiteral("local"), QStringLiteral("This machine's IPv4 address on the mocap network (multicast joins there). Default: the kernel's choice."), QStringLiteral("ADDR")},
        {QStringLiteral("multicast"), QStringLiteral("Multicast transport (Motive's default; the server's advertised choice wins).")},
        {QStringLiteral("unicast"), QStringLiteral("Unicast transport: frames come back to this client, keep-alives are sent.")},
        {QStringLiteral("command-port"), QStringLiteral("Motive's command port. Default: 1510."), QStringLiteral("N")},
        {QStringLiteral("data-port"), QStringLiteral("The data port. Default: 1511. In unicast, 0 = do not listen on it (frames come to the command socket)."), QStringLiteral("N")},
        {QStringLiteral("timeout"), QStringLiteral("How long to wait for the server's reply. Default: 2000."), QStringLiteral("MS")},
    };
}

Result<mocap::NatNetSettings> readNatNetSettings(const QCommandLineParser &parser)
{
    mocap::NatNetSettings s;
    if (!parser.isSet(QStringLiteral("server")))
        return makeError(QStringLiteral("--server"), QStringLiteral("missing; give the Motive PC's address"));
    s.serverAddress = parser.value(QStringLiteral("server"));
    s.localAddress = parser.value(QStringLiteral("local"));
    if (parser.isSet(QStringLiteral("multicast")) && parser.isSet(QStringLiteral("unicast")))
        return makeError(QStringLiteral("--multicast/--unicast"), QStringLiteral("give one of them, not both"));
    s.transport = parser.isSet(QStringLiteral("unicast")) ? mocap::NatNetTransport::Unicast : mocap::NatNetTransport::Multicast;
    for (const QString &name : {QStringLiteral("command-port"), QStringLiteral("data-port")}) {
        if (!parser.isSet(name))
            continue;
        Result<std::uint16_t> port = portValue(parser, name);
        if (!port)
            return port.error();
        (name == QStringLiteral("command-port") ? s.commandPort : s.dataPort) = *port;
    }
    if (parser.isSet(QStringLiteral("timeout"))) {
        bool ok = false;
        const int ms = parser.value(QStringLiteral("timeout")).toInt(&ok);
        if (!ok || ms <= 0)
            return makeError(QStringLiteral("--timeout"), QStringLiteral("expected milliseconds > 0, got \"%1\"").arg(parser.value(QStringLiteral("timeout"))));
        s.serverInfoTimeout = std::chrono::milliseconds(ms);
    }
    if (Status valid = s.validate(); !valid)
        return valid.error();
    return s;
}

} // namespace swarm::cli
