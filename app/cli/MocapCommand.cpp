// swarmstation-cli mocap listen: the NatNet client (core/mocap, docs/mocap.md) from a terminal, to
// check a Motive setup before a flight: does the server answer, at what rate, which rigid bodies
// are tracked and where are they in the world frame.

#include "MocapCommand.h"

#include "CliSupport.h"
#include "NatNetArguments.h"

#include "mocap/NatNetClient.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLoggingCategory>
#include <QTextStream>

#include <atomic>
#include <chrono>
#include <csignal>
#include <thread>

namespace swarm::cli {

namespace {

constexpr int kExitNoData = 1; // ran, but the server did not answer or sent nothing

std::atomic<bool> g_listenInterrupted{false};
static_assert(std::atomic<bool>::is_always_lock_free, "the signal handler needs a lock-free flag");

void onListenInterrupt(int)
{
    g_listenInterrupted.store(true);
}

/// Ctrl-C ends the listening (exit 0 with what was seen); the previous handler comes back after.
class ListenInterruptGuard
{
public:
    ListenInterruptGuard()
    {
        g_listenInterrupted.store(false);
        struct sigaction action = {};
        action.sa_handler = onListenInterrupt;
        sigemptyset(&action.sa_mask);
        sigaction(SIGINT, &action, &m_previous);
    }
    ~ListenInterruptGuard() { sigaction(SIGINT, &m_previous, nullptr); }
    ListenInterruptGuard(const ListenInterruptGuard &) = delete;
    ListenInterruptGuard &operator=(const ListenInterruptGuard &) = delete;

private:
    struct sigaction m_previous = {};
};

struct ListenRequest
{
    mocap::NatNetSettings settings;
    double seconds = 0.0; // 0 = until Ctrl-C
    bool json = false;
};

Result<ListenRequest> readRequest(const QCommandLineParser &parser)
{
    ListenRequest r;
    Result<mocap::NatNetSettings> settings = readNatNetSettings(parser);
    if (!settings)
        return settings.error();
    r.settings = std::move(settings).value();
    if (parser.isSet(QStringLiteral("seconds"))) {
        bool ok = false;
        r.seconds = parser.value(QStringLiteral("seconds")).toDouble(&ok);
        if (!ok || !(r.seconds > 0.0) || r.seconds > 86400.0)
            return makeError(QStringLiteral("--seconds"), QStringLiteral("expected a duration in seconds > 0, got \"%1\"").arg(parser.value(QStringLiteral("seconds"))));
    }
    r.json = parser.isSet(QStringLiteral("json"));
    return r;
}

QString serverLine(const mocap::NatNetSettings &settings, const mocap::NatNetStatistics &s)
{
    const mocap::natnet::ServerInfo &info = *s.serverInfo;
    return QStringLiteral("%1 %2, NatNet %3 at %4:%5 (%6), clock %7 Hz")
        .arg(info.applicationName, info.applicationVersion.toString(), info.natNetVersion.toString(), settings.serverAddress)
        .arg(settings.commandPort)
        .arg(s.multicast ? QStringLiteral("multicast %1 port %2").arg(info.multicastGroupString()).arg(info.dataPort) : QStringLiteral("unicast"))
        .arg(info.highResClockFrequency);
}

void printSecond(QTextStream &out, double t, const mocap::NatNetStatistics &s, const mocap::MocapFrame *frame)
{
    out << QStringLiteral("t = %1 s: %2 Hz, %3 frames, %4 missed, %5 decode errors\n")
               .arg(t, 0, 'f', 1)
               .arg(s.frameRate, 0, 'f', 1)
               .arg(s.framesReceived)
               .arg(s.missedFrames)
               .arg(s.decodeErrors);
    if (frame == nullptr)
        return;
    for (const mocap::RigidBodyPose &b : frame->bodies) {
        const Eigen::Quaterniond &q = b.orientation;
        out << QStringLiteral("  body %1: x %2 y %3 z %4 m, q (w %5 x %6 y %7 z %8)%9\n")
                   .arg(b.id, 3)
                   .arg(b.position.x(), 7, 'f', 3)
                   .arg(b.position.y(), 7, 'f', 3)
                   .arg(b.position.z(), 7, 'f', 3)
                   .arg(q.w(), 0, 'f', 4)
                   .arg(q.x(), 0, 'f', 4)
                   .arg(q.y(), 0, 'f', 4)
                   .arg(q.z(), 0, 'f', 4)
                   .arg(b.tracked ? QString() : QStringLiteral(", NOT tracked"));
    }
    out.flush();
}

QJsonObject toJson(const mocap::NatNetSettings &settings, const mocap::NatNetStatistics &s, const mocap::MocapFrame *frame, double seconds)
{
    const mocap::natnet::ServerInfo &info = *s.serverInfo;
    QJsonArray ids;
    for (int id : s.rigidBodyIdsSeen)
        ids.append(id);
    QJsonArray bodies;
    if (frame != nullptr) {
        for (const mocap::RigidBodyPose &b : frame->bodies) {
            const Eigen::Quaterniond &q = b.orientation;
            bodies.append(QJsonObject{
                {QStringLiteral("id"), b.id},
                {QStringLiteral("position_m"), QJsonArray{b.position.x(), b.position.y(), b.position.z()}},
                {QStringLiteral("orientation_wxyz"), QJsonArray{q.w(), q.x(), q.y(), q.z()}},
                {QStringLiteral("tracked"), b.tracked},
                {QStringLiteral("mean_marker_error_m"), b.meanMarkerError},
            });
        }
    }
    QJsonObject errors;
    for (auto it = s.decodeErrorsByKind.cbegin(); it != s.decodeErrorsByKind.cend(); ++it)
        errors.insert(it.key(), static_cast<qint64>(it.value()));
    return QJsonObject{
        {QStringLiteral("server"), QJsonObject{
             {QStringLiteral("address"), settings.serverAddress},
             {QStringLiteral("command_port"), settings.commandPort},
             {QStringLiteral("application"), info.applicationName},
             {QStringLiteral("application_version"), info.applicationVersion.toString()},
             {QStringLiteral("natnet_version"), info.natNetVersion.toString()},
             {QStringLiteral("clock_frequency_hz"), static_cast<qint64>(info.highResClockFrequency)},
             {QStringLiteral("data_port"), info.dataPort},
             {QStringLiteral("multicast"), info.multicast},
             {QStringLiteral("multicast_group"), info.multicastGroupString()},
         }},
        {QStringLiteral("transport"), s.multicast ? QStringLiteral("multicast") : QStringLiteral("unicast")},
        {QStringLiteral("seconds"), seconds},
        {QStringLiteral("frames"), static_cast<qint64>(s.framesReceived)},
        {QStringLiteral("frame_rate_hz"), s.meanFrameRate()},
        {QStringLiteral("missed_frames"), static_cast<qint64>(s.missedFrames)},
        {QStringLiteral("decode_errors"), static_cast<qint64>(s.decodeErrors)},
        {QStringLiteral("decode_errors_by_kind"), errors},
        {QStringLiteral("last_frame_number"), frame != nullptr ? QJsonValue(static_cast<qint64>(frame->frameNumber)) : QJsonValue()},
        {QStringLiteral("rigid_body_ids"), ids},
        {QStringLiteral("bodies"), bodies},
    };
}

int listen(const ListenRequest &request)
{
    // The client's own lines (connected, dropped datagrams) stay on stderr as warnings only.
    QLoggingCategory::setFilterRules(QStringLiteral("swarm.mocap.info=false"));
    mocap::NatNetClient client(request.settings);
    const ListenInterruptGuard guard;
    if (Status started = client.start(); !started) {
        QTextStream(stderr) << "swarmstation-cli: " << started.error().toString() << '\n';
        return kExitNoData;
    }
    QTextStream out(stdout);
    if (!request.json)
        out << serverLine(request.settings, client.statistics()) << '\n' << Qt::flush;

    using Clock = std::chrono::steady_clock;
    const auto start = Clock::now();
    auto nextReport = start + std::chrono::seconds(1);
    mocap::MocapFrame frame;
    bool haveFrame = false;
    double elapsed = 0.0;
    while (!g_listenInterrupted.load()) {
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        haveFrame = client.takeLatest(frame) || haveFrame;
        const auto now = Clock::now();
        elapsed = std::chrono::duration<double>(now - start).count();
        const bool done = request.seconds > 0.0 && elapsed >= request.seconds;
        if (!request.json && (now >= nextReport || done)) {
            printSecond(out, elapsed, client.statistics(), haveFrame ? &frame : nullptr);
            nextReport += std::chrono::seconds(1);
        }
        if (done)
            break;
    }
    client.stop();
    const mocap::NatNetStatistics s = client.statistics();
    if (request.json)
        out << QJsonDocument(toJson(request.settings, s, haveFrame ? &frame : nullptr, elapsed)).toJson(QJsonDocument::Compact) << '\n';
    out.flush();
    if (s.framesReceived == 0) {
        QTextStream(stderr) << QStringLiteral("swarmstation-cli: %1:%2 answered but sent no frames in %3 s (is Motive live, or is the %4 data "
                                              "blocked? see docs/mocap.md)\n")
                                   .arg(request.settings.serverAddress)
                                   .arg(request.settings.commandPort)
                                   .arg(elapsed, 0, 'f', 1)
                                   .arg(s.multicast ? QStringLiteral("multicast") : QStringLiteral("unicast"));
        return kExitNoData;
    }
    return 0;
}

} // namespace

int runMocap(const QStringList &arguments)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Listens to an OptiTrack Motive server with the NatNet client (docs/mocap.md): prints the server info, then once a "
        "second the frame rate and every rigid body's pose in the world frame (z up, metres), or with --json one object at "
        "the end. Ctrl-C stops. Exit code 0 when frames arrived, 1 when the server did not answer or sent none, 2 on bad usage."));
    const QCommandLineOption help = parser.addHelpOption();
    parser.addPositionalArgument(QStringLiteral("listen"), QStringLiteral("The action (the only one so far)."));
    parser.addOptions(natNetOptions());
    parser.addOptions({
        {QStringLiteral("seconds"), QStringLiteral("Listen this long, then stop. Default: until Ctrl-C."), QStringLiteral("S")},
        {QStringLiteral("json"), QStringLiteral("Print one JSON object at the end instead of the per-second lines.")},
    });
    if (!parser.parse(arguments))
        return fail(parser.errorText() + QStringLiteral("; try --help"));
    if (parser.isSet(help)) {
        QString text = parser.helpText();
        const QString executable = QCoreApplication::arguments().value(0);
        if (const qsizetype at = executable.isEmpty() ? -1 : text.indexOf(executable); at >= 0)
            text.replace(at, executable.size(), arguments.value(0));
        QTextStream(stdout) << text;
        return 0;
    }
    const QStringList actions = parser.positionalArguments();
    if (actions != QStringList{QStringLiteral("listen")})
        return fail(actions.isEmpty() ? QStringLiteral("mocap: missing action; try `mocap listen --server HOST` or --help")
                                      : QStringLiteral("mocap: unknown action \"%1\"; try --help").arg(actions.join(QLatin1Char(' '))));
    Result<ListenRequest> request = readRequest(parser);
    if (!request)
        return fail(request.error().toString());
    return listen(*request);
}

} // namespace swarm::cli
