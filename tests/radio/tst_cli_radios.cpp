// `swarmstation-cli radios` run as a user would: the real binary through QProcess, on this
// machine (no dongle on CI: "no Crazyradio found", exit 0, an empty "radios" array).

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTest>

namespace {

struct Run
{
    int exitCode = -1;
    QByteArray out, err;
};

Run runCli(const QStringList &arguments)
{
    QProcess process;
    process.start(QStringLiteral(SWARM_CLI), arguments);
    Run run;
    if (!process.waitForFinished(30000))
        return run;
    run.exitCode = process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -1;
    run.out = process.readAllStandardOutput();
    run.err = process.readAllStandardError();
    return run;
}

} // namespace

class TestCliRadios : public QObject
{
    Q_OBJECT

private slots:
    void json()
    {
        const Run run = runCli({QStringLiteral("radios"), QStringLiteral("--json")});
        QCOMPARE(run.exitCode, 0);
        QJsonParseError error{};
        const QJsonDocument doc = QJsonDocument::fromJson(run.out, &error);
        QVERIFY2(error.error == QJsonParseError::NoError, qPrintable(error.errorString() + QString::fromUtf8(run.out)));
        QVERIFY(doc.isObject());
        const QJsonObject root = doc.object();
        QVERIFY(root.value(QStringLiteral("radios")).isArray());
        QVERIFY(root.contains(QStringLiteral("note")));
        for (const QJsonValue &v : root.value(QStringLiteral("radios")).toArray()) {
            const QJsonObject r = v.toObject();
            QVERIFY(r.value(QStringLiteral("bus")).isDouble());
            QVERIFY(r.value(QStringLiteral("address")).isDouble());
            QVERIFY(r.value(QStringLiteral("serial")).isString());
            QVERIFY(r.value(QStringLiteral("firmware")).isString());
            QVERIFY(r.value(QStringLiteral("bootloader")).isBool());
            QVERIFY(r.value(QStringLiteral("accessible")).isBool());
            QVERIFY(r.contains(QStringLiteral("problem")));
        }
    }

    void table()
    {
        const Run run = runCli({QStringLiteral("radios")});
        QCOMPARE(run.exitCode, 0);
        const Run json = runCli({QStringLiteral("radios"), QStringLiteral("--json")});
        const bool none = QJsonDocument::fromJson(json.out).object().value(QStringLiteral("radios")).toArray().isEmpty();
        QCOMPARE(run.out.startsWith("no Crazyradio found"), none);
        if (!none)
            QVERIFY(run.out.startsWith("index"));
    }

    void arguments_data()
    {
        QTest::addColumn<QStringList>("arguments");
        QTest::addColumn<bool>("ok");
        QTest::addColumn<QByteArray>("expect"); // in stdout when ok, else in the one stderr line
        QTest::newRow("--help") << QStringList{QStringLiteral("radios"), QStringLiteral("--help")} << true << QByteArray("--json");
        QTest::newRow("unknown option") << QStringList{QStringLiteral("radios"), QStringLiteral("--bogus")} << false << QByteArray("bogus");
        QTest::newRow("stray argument") << QStringList{QStringLiteral("radios"), QStringLiteral("extra")} << false << QByteArray("extra");
        QTest::newRow("listed in the usage") << QStringList{QStringLiteral("--help")} << true << QByteArray("radios");
    }
    void arguments()
    {
        QFETCH(QStringList, arguments);
        QFETCH(bool, ok);
        QFETCH(QByteArray, expect);
        const Run run = runCli(arguments);
        if (ok) {
            QCOMPARE(run.exitCode, 0);
            QVERIFY2(run.out.contains(expect), run.out.constData());
        } else {
            QVERIFY(run.exitCode > 0);
            QCOMPARE(run.err.count('\n'), 1);
            QVERIFY2(run.err.startsWith("swarmstation-cli: ") && run.err.contains(expect), run.err.constData());
        }
    }
};

QTEST_GUILESS_MAIN(TestCliRadios)
#include "tst_cli_radios.moc"
