// scanCrazyradios() on this machine, for real: it must succeed whether or not a dongle or a USB
// bus is present (CI has neither: an empty list). What the firmware version says (CrazyradioFirmware.h) is
// checked on fixed bcdDevice values.

#include "radio/CrazyradioFirmware.h"
#include "radio/CrazyradioScanner.h"

#include <QFileInfo>
#include <QTest>

using namespace swarm::radio;

class TestCrazyradioScanner : public QObject
{
    Q_OBJECT

private slots:
    void scanSucceeds()
    {
        auto scan = scanCrazyradiosWithNote();
        QVERIFY2(scan.ok(), qPrintable(scan.ok() ? QString() : scan.error().toString()));
        const bool hasBus = QFileInfo::exists(QStringLiteral("/dev/bus/usb"));
        if (!hasBus) {
            QVERIFY(scan->radios.empty());
            QVERIFY(scan->note.contains(QStringLiteral("/dev/bus/usb")));
        }
        for (const CrazyradioInfo &r : scan->radios) {
            qInfo() << "found" << r.bus << r.address << r.serial << r.firmwareDetails << r.accessible << r.problem;
            QVERIFY(r.bus > 0 && r.address > 0);
            QVERIFY(!r.firmware.isEmpty());
            if (!r.accessible)
                QVERIFY(!r.problem.isEmpty());
        }
        auto plain = scanCrazyradios();
        QVERIFY(plain.ok());
        QCOMPARE(plain->size(), scan->radios.size());
    }

    void udevRulesShipped()
    {
        // The scan's advice points at this file.
        const QString rules = QStringLiteral(SWARM_SOURCE_DIR "/") + QLatin1String(kUdevRulesSource);
        QFile file(rules);
        QVERIFY2(file.open(QIODevice::ReadOnly), qPrintable(rules));
        const QByteArray text = file.readAll();
        QVERIFY(text.contains(R"(ATTRS{idVendor}=="1915", ATTRS{idProduct}=="7777", MODE="0664", GROUP="plugdev")"));
        QVERIFY(text.contains(R"(ATTRS{idProduct}=="0101")"));
    }

    void firmwareVersion_data()
    {
        QTest::addColumn<int>("bcdDevice");
        QTest::addColumn<QString>("text");
        QTest::addColumn<bool>("pa");
        QTest::addColumn<bool>("usable");
        QTest::addColumn<bool>("configurable");
        QTest::addColumn<bool>("broadcasts");
        QTest::addColumn<bool>("supports250K");
        QTest::newRow("0.2 refused") << 0x0002 << QStringLiteral("0.2") << true << false << false << false << true;
        QTest::newRow("0.3 no ARC/power") << 0x0003 << QStringLiteral("0.3") << true << true << false << false << true;
        QTest::newRow("0.4") << 0x0004 << QStringLiteral("0.4") << true << true << true << false << true;
        QTest::newRow("0.53 last release") << 0x0053 << QStringLiteral("0.53") << true << true << true << false << true;
        QTest::newRow("99.54 broadcast fix") << 0x9954 << QStringLiteral("99.54") << true << true << true << true << true;
        QTest::newRow("99.55 Crazyswarm") << 0x9955 << QStringLiteral("99.55") << true << true << true << true << true;
        QTest::newRow("CR2 5.4") << 0x0504 << QStringLiteral("5.4") << false << true << true << true << false;
        QTest::newRow("CR2 pre-5.0 kernel 3.1") << 0x0301 << QStringLiteral("3.1") << false << true << true << false << false;
    }
    void firmwareVersion()
    {
        QFETCH(int, bcdDevice);
        QFETCH(QString, text);
        QFETCH(bool, pa);
        QFETCH(bool, usable);
        QFETCH(bool, configurable);
        QFETCH(bool, broadcasts);
        QFETCH(bool, supports250K);
        const auto firmware = CrazyradioFirmware::fromBcdDevice(static_cast<std::uint16_t>(bcdDevice));
        QCOMPARE(firmware.text, text);
        QCOMPARE(firmware.model == CrazyradioModel::CrazyradioPA, pa);
        QCOMPARE(firmware.usable(), usable);
        QCOMPARE(firmware.configurable(), configurable);
        QCOMPARE(firmware.broadcasts(), broadcasts);
        QCOMPARE(firmware.supports250K(), supports250K);
        QVERIFY(firmware.describe().startsWith(text + QStringLiteral(" (")));
        QCOMPARE(firmware.describe().contains(QStringLiteral("no broadcast")), !broadcasts);
    }
};

QTEST_GUILESS_MAIN(TestCrazyradioScanner)
#include "tst_crazyradioscanner.moc"
