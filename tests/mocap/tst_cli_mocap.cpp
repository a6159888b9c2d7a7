// swarmstation-cli mocap listen as a user runs it (the real binary through QProcess) against
// FakeMotiveServer on loopback: --help, bad usage (exit 2), a silent server (exit 1, one line),
// the per-second text and the JSON summary with the measured rate and z-up poses.

#include "FakeMotiveServer.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTest>

#include <cmath>

using namespace swarm::mocap::test;

namespace {

struct Run
{
    int exitCode = -1;
    QString out;
    QString err;
};

Run runCli(const QStringList &arguments, int timeoutMs = 15000)
{
    QProcess process;
    process.start(QStringLiteral(SWARM_CLI), arguments);
    Run run;
    if (!process.waitForFinished(timeoutMs)) {
        process.kill();
        process.waitForFinished();
        run.err = QStringLiteral("timed out");
        return run;
    }
    run.exitCode = process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -1;
    run.out = QString::fromUtf8(process.readAllStandardOutput());
    run.err = QString::fromUtf8(process.readAllStandardError());
    return run;
}

QStringList listenArguments(const FakeMotiveServer &server)
{
    return {QStringLiteral("mocap"), QStringLiteral("listen"), QStringLiteral("--server"), QStringLiteral("127.0.0.1"),
            QStringLiteral("--local"), QStringLiteral("127.0.0.1"), QStringLiteral("--unicast"), QStringLiteral("--command-port"),
            QString::number(server.commandPort()), QStringLiteral("--data-port"), QStringLiteral("0")};
}

} // namespace

class TestCliMocap : public QObject
{
    Q_OBJECT

private slots:
    void help()
    {
        const Run run = runCli({QStringLiteral("mocap"), QStringLiteral("--help")});
        QCOMPARE(run.exitCode, 0);
        QVERIFY(run.out.contains(QStringLiteral("swarmstation-cli mocap")));
        for (const char *option : {"--server", "--local", "--multicast", "--unicast", "--command-port", "--data-port", "--seconds", "--json"})
            QVERIFY2(run.out.contains(QLatin1String(option)), option);
        const Run top = runCli({QStringLiteral("--help")});
        QVERIFY(top.out.contains(QStringLiteral("mocap")));
    }

    void badUsage_data()
    {
        QTest::addColumn<QStringList>("arguments");
        QTest::addColumn<QString>("reason");
        const QString m = QStringLiteral("mocap");
        const QString l = QStringLiteral("listen");
        QTest::newRow("no action") << QStringList{m} << QStringLiteral("missing action");
        QTest::newRow("unknown action") << QStringList{m, QStringLiteral("record")} << QStringLiteral("unknown action \"record\"");
        QTest::newRow("no server") << QStringList{m, l} << QStringLiteral("--server: missing");
        QTest::newRow("unknown option") << QStringList{m, l, QStringLiteral("--frobnicate")} << QStringLiteral("frobnicate");
        QTest::newRow("bad port") << QStringList{m, l, QStringLiteral("--server"), QStringLiteral("x"), QStringLiteral("--command-port"), QStringLiteral("99999")}
                                  << QStringLiteral("--command-port: expected a port");
        QTest::newRow("both transports") << QStringList{m, l, QStringLiteral("--server"), QStringLiteral("x"), QStringLiteral("--multicast"), QStringLiteral("--unicast")}
                                         << QStringLiteral("give one of them");
        QTest::newRow("bad seconds") << QStringList{m, l, QStringLiteral("--server"), QStringLiteral("x"), QStringLiteral("--seconds"), QStringLiteral("-1")}
                                     << QStringLiteral("--seconds");
        QTest::newRow("bad local") << QStringList{m, l, QStringLiteral("--server"), QStringLiteral("x"), QStringLiteral("--local"), QStringLiteral("eth0")}
                                   << QStringLiteral("local interface address");
    }
    void badUsage()
    {
        QFETCH(QStringList, arguments);
        QFETCH(QString, reason);
        const Run run = runCli(arguments);
        QCOMPARE(run.exitCode, 2);
        QVERIFY2(run.err.startsWith(QStringLiteral("swarmstation-cli: ")) && run.err.count(QLatin1Char('\n')) == 1, qPrintable(run.err));
        QVERIFY2(run.err.contains(reason), qPrintable(run.err));
    }

    void silentServer()
    {
        FakeMotiveServer::Options options;
        options.answerConnect = false;
        FakeMotiveServer server(options);
        const Run run = runCli(listenArguments(server) << QStringLiteral("--timeout") << QStringLiteral("300"));
        QCOMPARE(run.exitCode, 1);
        QVERIFY2(run.err.count(QLatin1Char('\n')) == 1, qPrintable(run.err));
        QVERIFY2(run.err.contains(QStringLiteral("127.0.0.1:%1: no NAT_SERVERINFO").arg(server.commandPort())), qPrintable(run.err));
    }

    void answersButNoFrames()
    {
        FakeMotiveServer::Options options;
        options.frameCount = -1; // never streams
        FakeMotiveServer server(options);
        const Run run = runCli(listenArguments(server) << QStringLiteral("--seconds") << QStringLiteral("0.5"));
        QCOMPARE(run.exitCode, 1);
        QVERIFY2(run.err.contains(QStringLiteral("sent no frames")), qPrintable(run.err));
    }

    void listenText()
    {
        FakeMotiveServer server(FakeMotiveServer::Options{});
        const Run run = runCli(listenArguments(server) << QStringLiteral("--seconds") << QStringLiteral("1.5"));
        QCOMPARE(run.exitCode, 0);
        QVERIFY2(run.out.startsWith(QStringLiteral("Motive 2.1.0.0, NatNet 3.0.0.0 at 127.0.0.1:%1 (unicast), clock 3312787 Hz\n").arg(server.commandPort())),
                 qPrintable(run.out));
        QVERIFY2(run.out.contains(QStringLiteral("t = 1.0 s: ")), qPrintable(run.out));
        QVERIFY2(run.out.contains(QStringLiteral("t = 1.5 s: ")), qPrintable(run.out));
        QVERIFY2(run.out.contains(QStringLiteral("  body   3: x ")) && run.out.contains(QStringLiteral(" y  -3.000 z   1.000 m")), qPrintable(run.out));
    }

    void listenJson()
    {
        FakeMotiveServer server(FakeMotiveServer::Options{});
        const Run run = runCli(listenArguments(server) << QStringLiteral("--seconds") << QStringLiteral("1") << QStringLiteral("--json"));
        QCOMPARE(run.exitCode, 0);
        QJsonParseError error;
        const QJsonObject o = QJsonDocument::fromJson(run.out.toUtf8(), &error).object();
        QVERIFY2(error.error == QJsonParseError::NoError, qPrintable(run.out));
        const QJsonObject s = o.value(QStringLiteral("server")).toObject();
        QCOMPARE(s.value(QStringLiteral("application")).toString(), QStringLiteral("Motive"));
        QCOMPARE(s.value(QStringLiteral("natnet_version")).toString(), QStringLiteral("3.0.0.0"));
        QCOMPARE(s.value(QStringLiteral("clock_frequency_hz")).toInteger(), 3312787);
        QCOMPARE(o.value(QStringLiteral("transport")).toString(), QStringLiteral("unicast"));
        const double rate = o.value(QStringLiteral("frame_rate_hz")).toDouble();
        qInfo("swarmstation-cli mocap listen --json: %.2f Hz over %lld frames", rate, o.value(QStringLiteral("frames")).toInteger());
        QVERIFY2(std::abs(rate - 120.0) < 12.0, qPrintable(QString::number(rate)));
        QCOMPARE(o.value(QStringLiteral("decode_errors")).toInteger(), 0);
        QList<int> ids;
        for (const QJsonValue &id : o.value(QStringLiteral("rigid_body_ids")).toArray())
            ids << id.toInt();
        QCOMPARE(ids, (QList<int>{1, 2, 3}));
        const QJsonArray bodies = o.value(QStringLiteral("bodies")).toArray();
        QCOMPARE(bodies.size(), 3);
        const QJsonObject body3 = bodies.at(2).toObject();
        QCOMPARE(body3.value(QStringLiteral("id")).toInt(), 3);
        const QJsonArray p = body3.value(QStringLiteral("position_m")).toArray();
        // Motive (0.001 n, 1, 3) -> world (0.001 n, -3, 1), n the last frame number.
        const double n = o.value(QStringLiteral("last_frame_number")).toDouble();
        QVERIFY(std::abs(p.at(0).toDouble() - 0.001 * n) < 1e-6);
        QVERIFY(std::abs(p.at(1).toDouble() + 3.0) < 1e-6);
        QVERIFY(std::abs(p.at(2).toDouble() - 1.0) < 1e-6);
        QVERIFY(body3.value(QStringLiteral("tracked")).toBool());
    }
};

QTEST_GUILESS_MAIN(TestCliMocap)
#include "tst_cli_mocap.moc"
