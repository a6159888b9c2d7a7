#include "main/MocapServerPanel.h"

#include <QComboBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QStringList>

namespace swarm::ui {

namespace {

QString errorText(const QString &text)
{
    return QStringLiteral("<span style=\"color:#c62828\">%1</span>").arg(text.toHtmlEscaped());
}

QString idList(const std::vector<int> &ids)
{
    QStringList list;
    for (int id : ids)
        list << QString::number(id);
    return list.join(QStringLiteral(", "));
}

QSpinBox *portBox(int value, const QString &objectName)
{
    auto *box = new QSpinBox;
    box->setRange(1, 65535);
    box->setValue(value);
    box->setObjectName(objectName);
    return box;
}

} // namespace

MocapServerPanel::MocapServerPanel(QWidget *parent) : QGroupBox(QStringLiteral("Motion capture (OptiTrack Motive, NatNet)"), parent)
{
    setObjectName(QStringLiteral("mocapServerPanel"));
    m_server = new QLineEdit;
    m_server->setObjectName(QStringLiteral("mocapServerEdit"));
    m_server->setToolTip(QStringLiteral("IPv4 address or host name of the PC running Motive."));
    m_local = new QLineEdit;
    m_local->setObjectName(QStringLiteral("mocapLocalEdit"));
    m_local->setPlaceholderText(QStringLiteral("any (the kernel chooses)"));
    m_local->setToolTip(QStringLiteral("This PC's address on the mocap network. Set it on a PC with several network "
                                       "cards: multicast otherwise joins on the default route's card (docs/mocap.md)."));
    m_transport = new QComboBox;
    m_transport->setObjectName(QStringLiteral("mocapTransportCombo"));
    m_transport->addItem(QStringLiteral("Multicast"));
    m_transport->addItem(QStringLiteral("Unicast"));
    m_transport->setToolTip(QStringLiteral("As Motive's streaming pane sets it (Transmission Type)."));
    m_commandPort = portBox(1510, QStringLiteral("mocapCommandPort"));
    m_dataPort = portBox(1511, QStringLiteral("mocapDataPort"));
    // Unicast frames come back on the command socket (NatNet SDK PacketClient.cpp): no data port.
    m_dataPort->setMinimum(0);
    m_dataPort->setSpecialValueText(QStringLiteral("none (unicast)"));
    m_test = new QPushButton(QStringLiteral("Test server"));
    m_test->setObjectName(QStringLiteral("mocapTestButton"));
    m_test->setToolTip(QStringLiteral("Connect, listen for a second, and show the server, the frame rate and the rigid bodies."));
    m_result = new QLabel(QStringLiteral("Not tested."));
    m_result->setObjectName(QStringLiteral("mocapProbeResult"));
    m_result->setWordWrap(true);
    m_result->setTextFormat(Qt::RichText);
    m_result->setTextInteractionFlags(Qt::TextSelectableByMouse);

    auto *form = new QFormLayout(this);
    form->addRow(QStringLiteral("Server"), m_server);
    form->addRow(QStringLiteral("Local interface"), m_local);
    form->addRow(QStringLiteral("Transport"), m_transport);
    form->addRow(QStringLiteral("Command port"), m_commandPort);
    form->addRow(QStringLiteral("Data port"), m_dataPort);
    form->addRow(m_test, m_result);
    setSettings(mocap::NatNetSettings{});
    connect(m_test, &QPushButton::clicked, this, &MocapServerPanel::testServer);
}

MocapServerPanel::~MocapServerPanel()
{
    if (m_probe.joinable())
        m_probe.join();
}

mocap::NatNetSettings MocapServerPanel::settings() const
{
    mocap::NatNetSettings s;
    s.serverAddress = m_server->text().trimmed();
    s.localAddress = m_local->text().trimmed();
    s.transport = m_transport->currentIndex() == 1 ? mocap::NatNetTransport::Unicast : mocap::NatNetTransport::Multicast;
    s.commandPort = static_cast<std::uint16_t>(m_commandPort->value());
    s.dataPort = static_cast<std::uint16_t>(m_dataPort->value());
    return s;
}

void MocapServerPanel::setSettings(const mocap::NatNetSettings &settings)
{
    m_server->setText(settings.serverAddress);
    m_local->setText(settings.localAddress);
    m_transport->setCurrentIndex(settings.transport == mocap::NatNetTransport::Unicast ? 1 : 0);
    m_commandPort->setValue(settings.commandPort);
    m_dataPort->setValue(settings.dataPort);
}

void MocapServerPanel::testServer()
{
    const mocap::NatNetSettings s = settings();
    if (Status valid = s.validate(); !valid) {
        m_seen.clear();
        m_tested = false;
        m_result->setText(errorText(valid.error().toString()));
        emit testFinished(false);
        return;
    }
    if (m_probe.joinable())
        m_probe.join(); // the previous test has delivered its result (the button was off meanwhile)
    m_test->setEnabled(false);
    m_result->setText(QStringLiteral("Connecting to %1:%2…").arg(s.serverAddress).arg(s.commandPort));
    m_probe = std::thread([this, s, listen = m_listen] {
        const Result<mocap::NatNetProbe> probe = mocap::probeNatNetServer(s, listen);
        // Back on the GUI thread; dropped if the panel is gone (the destructor joins first).
        QMetaObject::invokeMethod(this, [this, probe] { showResult(probe); }, Qt::QueuedConnection);
    });
}

void MocapServerPanel::showResult(const Result<mocap::NatNetProbe> &probe)
{
    m_test->setEnabled(true);
    m_tested = probe.ok();
    if (!probe) {
        m_seen.clear();
        m_result->setText(errorText(probe.error().toString()));
        emit testFinished(false);
        return;
    }
    const mocap::NatNetProbe &p = probe.value();
    m_seen = p.rigidBodyIds;
    const QString server = QStringLiteral("%1 %2 · NatNet %3 · %4")
                               .arg(p.serverInfo.applicationName.toHtmlEscaped(), p.serverInfo.applicationVersion.toString(),
                                   p.serverInfo.natNetVersion.toString(),
                                   p.multicast ? QStringLiteral("multicast") : QStringLiteral("unicast"));
    if (p.framesReceived == 0) {
        m_result->setText(server + QStringLiteral("<br>") +
            errorText(QStringLiteral("The server answers but streams no frames: enable streaming in Motive and check its "
                                     "local interface (docs/mocap.md).")));
    } else {
        m_result->setText(QStringLiteral("%1<br>%2 fps · rigid bodies %3%4")
                              .arg(server)
                              .arg(p.frameRate, 0, 'f', 0)
                              .arg(m_seen.empty() ? QStringLiteral("none") : idList(m_seen))
                              .arg(p.decodeErrors > 0 ? QStringLiteral(" · %1 undecodable datagrams").arg(p.decodeErrors) : QString()));
    }
    emit testFinished(true);
}

} // namespace swarm::ui
