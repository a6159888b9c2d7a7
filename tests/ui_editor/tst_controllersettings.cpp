// The controller settings dialog: a valid change typed into the fields round-trips through
// settings(), every other value untouched; each invalid value is refused with the mission
// validator's reason, OK stays disabled and the dialog does not accept.

#include "mission/Mission.h"
#include "settings/ControllerSettingsDialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QJsonObject>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTest>

#include <memory>
#include <numbers>

using namespace swarm;
using namespace swarm::ui;

Q_DECLARE_METATYPE(const char *)

namespace {

/// The controller as a mission file writes it: compares every field at once.
QJsonObject controllerJson(const mission::ControllerSettings &settings)
{
    mission::Mission m = mission::Mission::builtInDefault();
    m.controller = settings;
    return m.toJsonObject().value(QStringLiteral("controller")).toObject();
}

} // namespace

class TestControllerSettings : public QObject
{
    Q_OBJECT

private:
    std::unique_ptr<ControllerSettingsDialog> m_dialog;

    template <typename T>
    T *child(const QString &name)
    {
        T *widget = m_dialog->findChild<T *>(name);
        if (!widget)
            qFatal("no child %s", qPrintable(name));
        return widget;
    }
    void typeInto(const QString &field, const QString &text)
    {
        auto *edit = child<QLineEdit>(field);
        edit->setFocus();
        edit->selectAll();
        QTest::keyClick(edit, Qt::Key_Backspace);
        QTest::keyClicks(edit, text);
    }
    QPushButton *ok() { return child<QPushButton>(QStringLiteral("okButton")); }

private slots:
    void initTestCase() { QLocale::setDefault(QLocale::c()); }
    void init()
    {
        m_dialog = std::make_unique<ControllerSettingsDialog>();
        m_dialog->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_dialog.get()));
    }
    void cleanup() { m_dialog.reset(); }

    void showsTheSettingsAndSaysWhenTheyApply()
    {
        mission::ControllerSettings s;
        s.cgmres.kmax = 7;
        s.problem.collisionRadius = 0.35;
        m_dialog->setSettings(s);
        QCOMPARE(child<QLineEdit>(QStringLiteral("kmax"))->text(), QStringLiteral("7"));
        QCOMPARE(child<QLineEdit>(QStringLiteral("collisionRadius"))->text(), QStringLiteral("0.35"));
        // Tilt in degrees in the UI, radians inside.
        QVERIFY(std::abs(child<QLineEdit>(QStringLiteral("maxTilt"))->text().toDouble() - 0.35 * 180.0 / std::numbers::pi) < 1e-4); // 6 digits shown
        QVERIFY(child<QLabel>(QStringLiteral("applyNote"))->text().contains(QStringLiteral("applied at the next go-to-formation")));
        QVERIFY(child<QLabel>(QStringLiteral("applyNote"))->text().contains(QStringLiteral("apply at once")));
        QVERIFY(child<QLineEdit>(QStringLiteral("zeta"))->toolTip().contains(QStringLiteral("continuation gain")));
        QVERIFY(ok()->isEnabled());
        QVERIFY(m_dialog->errorText().isEmpty());
        // Untouched fields keep their exact values, not their rounded display.
        QCOMPARE(controllerJson(m_dialog->settings()), controllerJson(s));
    }

    void aValidChangeRoundTrips()
    {
        mission::ControllerSettings original;
        original.cgmres.kmax = 4;
        m_dialog->setSettings(original);
        m_dialog->setTaxonomy(formation::Taxonomy::LeaderReferenced);

        typeInto(QStringLiteral("finalHorizon"), QStringLiteral("0.8"));
        typeInto(QStringLiteral("horizonSteps"), QStringLiteral("30"));
        typeInto(QStringLiteral("maxTilt"), QStringLiteral("25"));
        typeInto(QStringLiteral("collisionWeight"), QStringLiteral("2e3"));
        QTest::mouseClick(child<QCheckBox>(QStringLiteral("speedReference")), Qt::LeftButton);
        QVERIFY2(ok()->isEnabled(), qPrintable(m_dialog->errorText()));
        QTest::mouseClick(ok(), Qt::LeftButton);
        QCOMPARE(m_dialog->result(), int(QDialog::Accepted));

        mission::ControllerSettings expected = original;
        expected.cgmres.finalHorizon = 0.8;
        expected.cgmres.horizonSteps = 30;
        expected.problem.maxTilt = 25.0 * std::numbers::pi / 180.0;
        expected.problem.collisionWeight = 2000.0;
        expected.problem.speedReference = !original.problem.speedReference;
        const mission::ControllerSettings got = m_dialog->settings();
        QVERIFY(std::abs(got.problem.maxTilt - expected.problem.maxTilt) < 1e-12);
        expected.problem.maxTilt = got.problem.maxTilt; // compare the rest exactly
        QCOMPARE(controllerJson(got), controllerJson(expected));
        QCOMPARE(m_dialog->taxonomy(), formation::Taxonomy::LeaderReferenced);
        QVERIFY(ControllerSettingsDialog::validate(got).ok());
    }

    void invalidValuesAreRefusedWithTheirReason_data()
    {
        QTest::addColumn<QString>("field");
        QTest::addColumn<QString>("text");
        QTest::addColumn<QString>("reason");
        QTest::newRow("N zero") << "horizonSteps" << "0" << "N  horizon grid points: expected an integer in [1, 100000]";
        QTest::newRow("N fraction") << "horizonSteps" << "2.5" << "expected an integer, got '2.5'";
        QTest::newRow("Tf negative") << "finalHorizon" << "-1" << "T_f  final horizon: expected a positive, finite horizon in seconds";
        QTest::newRow("dt zero") << "samplingTime" << "0" << "expected a positive, finite period in seconds";
        QTest::newRow("zeta too stiff") << "zeta" << "250" << "expected zeta * samplingTime < 2";
        QTest::newRow("zeta zero") << "zeta" << "0" << "expected a positive, finite gain";
        QTest::newRow("kmax zero") << "kmax" << "0" << "k_max  GMRES iterations: expected an integer in [1, 1000]";
        QTest::newRow("h one") << "finiteDifferenceStep" << "1" << "expected a step in (0, 1)";
        QTest::newRow("trusted above max") << "trustedResidual" << "1e7" << "expected a positive bound not above maxResidual";
        QTest::newRow("Q_p negative") << "positionWeight" << "-1" << "Q_p  position: expected a finite weight >= 0";
        QTest::newRow("R_a zero") << "accelerationWeight" << "0" << "F_U must be nonsingular";
        QTest::newRow("R_r zero") << "collisionRadius" << "0" << "R_r  collision radius: expected a positive, finite radius in m";
        QTest::newRow("gamma_r negative") << "collisionWeight" << "-5" << "γ_r  collision weight: expected a finite weight >= 0";
        QTest::newRow("alpha_max 95 deg") << "maxTilt" << "95" << "α_max  maximum tilt: expected an angle in (0, pi/2) rad";
        QTest::newRow("gamma_u text") << "tiltWeight" << "abc" << "γ_u  tilt weight: not a number: 'abc'";
        QTest::newRow("culling horizon") << "cullingHorizon" << "0" << "expected a positive, finite horizon in s";
        QTest::newRow("mass") << "mass" << "0" << "expected a positive, finite mass in kg";
        QTest::newRow("bias gain") << "biasGainZ" << "-1" << "expected gains >= 0";
        QTest::newRow("bias radius") << "biasRadius" << "2" << "expected a finite number in (0, 1";
    }
    void invalidValuesAreRefusedWithTheirReason()
    {
        QFETCH(QString, field);
        QFETCH(QString, text);
        QFETCH(QString, reason);
        const mission::ControllerSettings original;
        m_dialog->setSettings(original);
        typeInto(field, text);

        QVERIFY2(m_dialog->errorText().contains(reason), qPrintable(m_dialog->errorText()));
        QVERIFY(child<QLabel>(QStringLiteral("errorLabel"))->text().contains(reason));
        QVERIFY(!ok()->isEnabled());
        QVERIFY(ok()->toolTip().contains(reason));
        QVERIFY(child<QLineEdit>(field)->styleSheet().contains(QStringLiteral("#c53030"))); // the field is marked
        // Enter does not accept either, and the refused value never reaches settings().
        QTest::keyClick(child<QLineEdit>(field), Qt::Key_Return);
        QVERIFY(m_dialog->isVisible());
        QCOMPARE(m_dialog->result(), int(QDialog::Rejected));
        QCOMPARE(controllerJson(m_dialog->settings()), controllerJson(original));

        // Showing valid settings again clears the refusal.
        m_dialog->setSettings(original);
        QVERIFY(m_dialog->errorText().isEmpty());
        QVERIFY(ok()->isEnabled());
    }

    void offersEveryKindWithItsFieldsOnly()
    {
        auto *kind = child<QComboBox>(QStringLiteral("controllerKind"));
        QCOMPARE(kind->count(), 5);
        struct Expected
        {
            mission::ControllerKind kind;
            const char *label;
            QStringList shown, hidden;
        };
        const QStringList mpc{QStringLiteral("zeta"), QStringLiteral("positionWeight"), QStringLiteral("mass")};
        const std::vector<Expected> expected{
            {mission::ControllerKind::CentralizedMpc,
             "§4.4",
             mpc + QStringList{QStringLiteral("biasRadius")},
             {QStringLiteral("sensingRadius")}},
            {mission::ControllerKind::HoverPid,
             "PID",
             {QStringLiteral("collisionRadius"), QStringLiteral("maxTilt")},
             mpc + QStringList{QStringLiteral("sensingRadius"), QStringLiteral("biasRadius")}},
            {mission::ControllerKind::DecentralizedMpc,
             "§4.2",
             mpc
                 + QStringList{QStringLiteral("sensingRadius"), QStringLiteral("shareDelay"),
                               QStringLiteral("shareLoss")},
             {}},
            {mission::ControllerKind::PotentialField,
             "§4.3",
             {QStringLiteral("collisionRadius"), QStringLiteral("biasRadius")},
             mpc + QStringList{QStringLiteral("sensingRadius")}},
            {mission::ControllerKind::Consensus,
             "§4.3",
             {QStringLiteral("collisionRadius"), QStringLiteral("biasRadius")},
             mpc + QStringList{QStringLiteral("sensingRadius")}},
        };
        for (const Expected &e : expected) {
            const int index = kind->findData(static_cast<int>(e.kind));
            QVERIFY(index >= 0);
            QVERIFY2(kind->itemText(index).contains(QString::fromUtf8(e.label)), qPrintable(kind->itemText(index)));
            kind->setCurrentIndex(index);
            for (const QString &name : e.shown)
                QVERIFY2(child<QLineEdit>(name)->isVisible(),
                         qPrintable(kind->itemText(index) + QStringLiteral(": ") + name));
            for (const QString &name : e.hidden)
                QVERIFY2(!child<QLineEdit>(name)->isVisible(),
                         qPrintable(kind->itemText(index) + QStringLiteral(": ") + name));
        }
    }

    void decentralizedSettingsRoundTripAndAreChecked()
    {
        auto *kind = child<QComboBox>(QStringLiteral("controllerKind"));
        kind->setCurrentIndex(kind->findData(static_cast<int>(mission::ControllerKind::DecentralizedMpc)));
        typeInto(QStringLiteral("shareLoss"), QStringLiteral("1.5"));
        QVERIFY2(m_dialog->errorText().contains(QStringLiteral("expected a probability in [0, 1]")),
                 qPrintable(m_dialog->errorText()));
        QVERIFY(!ok()->isEnabled());

        typeInto(QStringLiteral("shareLoss"), QStringLiteral("0.25"));
        typeInto(QStringLiteral("sensingRadius"), QStringLiteral("1.5"));
        typeInto(QStringLiteral("shareDelay"), QStringLiteral("2"));
        QVERIFY2(ok()->isEnabled(), qPrintable(m_dialog->errorText()));
        QTest::mouseClick(ok(), Qt::LeftButton);
        mission::ControllerSettings expected;
        expected.kind = mission::ControllerKind::DecentralizedMpc;
        expected.decentralized.shareLoss = 0.25;
        expected.decentralized.sensingRadius = 1.5;
        expected.decentralized.shareDelay = 2;
        QCOMPARE(controllerJson(m_dialog->settings()), controllerJson(expected));
    }

    void restoreDefaultsGivesTheMissionDefaults()
    {
        mission::ControllerSettings s;
        s.cgmres.zeta = 50.0;
        m_dialog->setSettings(s);
        QTest::mouseClick(child<QPushButton>(QStringLiteral("defaultsButton")), Qt::LeftButton);
        QCOMPARE(child<QLineEdit>(QStringLiteral("zeta"))->text(), QStringLiteral("100"));
        QCOMPARE(m_dialog->settings().cgmres.zeta, 50.0); // not taken before OK
        QTest::mouseClick(ok(), Qt::LeftButton);
        QCOMPARE(controllerJson(m_dialog->settings()), controllerJson(mission::ControllerSettings{}));
    }

    void screenshot()
    {
        typeInto(QStringLiteral("zeta"), QStringLiteral("250"));
        const QImage image = m_dialog->grab().toImage();
        QVERIFY(!image.isNull());
        QVERIFY(image.save(QDir(qEnvironmentVariable("SWARM_SCREENSHOT_DIR", QDir::tempPath()))
                               .filePath(QStringLiteral("controller-settings.png"))));
    }
};

QTEST_MAIN(TestControllerSettings)
#include "tst_controllersettings.moc"
