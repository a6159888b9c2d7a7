// supervisor.info decoded on the ground (radio::SupervisorInfo), fixed values from the bit layout of
// crazyflie-firmware src/modules/src/supervisor.c updateLogData.
#include "radio/SupervisorInfo.h"

#include <QtTest>

using namespace swarm::radio;

class TestSupervisorInfo : public QObject
{
    Q_OBJECT

private slots:
    void summaries_data()
    {
        QTest::addColumn<int>("value");
        QTest::addColumn<int>("validBits");
        QTest::addColumn<int>("knownMask");
        QTest::addColumn<QString>("summary");
        const int all = SupervisorInfo::kDefinedBits;
        // 2026.04, auto-arming, on the ground: armed, auto-arm, can fly, HL trajectory finished.
        QTest::newRow("ready (2026.04)") << 0x020E << 16 << all << "ready to fly";
        QTest::newRow("flying") << 0x021E << 16 << all << "flying";
        // Brushless before its arming request: can be armed, nothing else.
        QTest::newRow("not armed, can arm") << 0x0201 << 16 << all << "not armed";
        // Locked after an emergency stop: auto-arm and locked only.
        QTest::newRow("locked") << 0x0244 << 16 << all << "locked: restart the drone";
        QTest::newRow("crashed") << 0x02A4 << 16 << all << "crashed";
        QTest::newRow("tumbled on the ground") << 0x0224 << 16 << all << "tumbled";
        // Between states (Reset -> PreFlChecksNotPassed): nothing set, every reason known clear.
        QTest::newRow("transient, all known") << 0x0204 << 16 << all << "not armed";
        QTest::newRow("no sample") << 0 << 0 << all << "unknown";
        // A u8 firmware: bits 8-11 unknown, the low byte decodes as usual.
        QTest::newRow("u8 locked") << 0x44 << 8 << all << "locked: restart the drone";
        QTest::newRow("u8 ready") << 0x0E << 8 << all << "ready to fly";
        // 2023.06 had bits 0-5 only: a drone that can neither fly nor be armed may be locked.
        QTest::newRow("2023.06 cannot fly") << 0x04 << 16 << 0x3F << "unknown";
        QTest::newRow("2023.06 ready") << 0x0E << 16 << 0x3F << "ready to fly";
        // The pre-2023.06 model reports can fly, flying, tumbled (bits 3-5) only.
        QTest::newRow("2021.06 cannot fly") << 0x00 << 8 << 0x38 << "unknown";
        QTest::newRow("2021.06 flying") << 0x18 << 8 << 0x38 << "flying";
    }

    void summaries()
    {
        QFETCH(int, value);
        QFETCH(int, validBits);
        QFETCH(int, knownMask);
        QFETCH(QString, summary);
        const SupervisorInfo info(static_cast<std::uint16_t>(value), validBits, static_cast<std::uint16_t>(knownMask));
        QCOMPARE(info.summaryText(), summary);
    }

    void flagsKnownOrUnknown()
    {
        const SupervisorInfo u16(0x0246, 16);
        QCOMPARE(u16.flag(SupervisorFlag::Locked), std::optional<bool>(true));
        QCOMPARE(u16.flag(SupervisorFlag::Armed), std::optional<bool>(true));
        QCOMPARE(u16.flag(SupervisorFlag::Crashed), std::optional<bool>(false));
        QCOMPARE(u16.flag(SupervisorFlag::HighLevelFinished), std::optional<bool>(true));
        QCOMPARE(u16.flag(SupervisorFlag::DeckFault), std::optional<bool>(false));

        // u8: bit 9 is not reported, whatever the value claims.
        const SupervisorInfo u8(0x0246, 8);
        QCOMPARE(u8.flag(SupervisorFlag::Locked), std::optional<bool>(true));
        QCOMPARE(u8.flag(SupervisorFlag::HighLevelFinished), std::nullopt);
        QCOMPARE(u8.value(), std::uint16_t{0x46});

        // Known mask of 2023.06: locked unknown even though the field is 16 bits wide.
        const SupervisorInfo fw2023(0x0040, 16, 0x003F);
        QCOMPARE(fw2023.flag(SupervisorFlag::Locked), std::nullopt);
        QVERIFY(!fw2023.isSet(SupervisorFlag::Locked));

        const SupervisorInfo none(0xFFFF, 0);
        QCOMPARE(none.knownBits(), std::uint16_t{0});
        QCOMPARE(none.flag(SupervisorFlag::Flying), std::nullopt);
        QCOMPARE(none.summary(), SupervisorSummary::Unknown);
    }
};

QTEST_GUILESS_MAIN(TestSupervisorInfo)
#include "tst_supervisorinfo.moc"
