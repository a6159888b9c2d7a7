#pragma once

#include "mocap/NatNetProbe.h"
#include "mocap/NatNetSettings.h"
#include "util/Result.h"

#include <QGroupBox>

#include <chrono>
#include <thread>
#include <vector>

class QComboBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QSpinBox;

namespace swarm::ui {

/// Where the OptiTrack Motive server is (NatNet: address, local interface, transport, ports) and
/// a "Test server" that connects, listens a second and says what it saw: the server and NatNet
/// versions, the frame rate and the rigid-body ids (mocap::probeNatNetServer, docs/mocap.md).
/// The probe runs on its own thread; the window never waits on the network.
class MocapServerPanel : public QGroupBox
{
    Q_OBJECT

public:
    explicit MocapServerPanel(QWidget *parent = nullptr);
    ~MocapServerPanel() override; ///< waits for a running probe (bounded by its timeouts)

    mocap::NatNetSettings settings() const;
    void setSettings(const mocap::NatNetSettings &settings);
    /// How long a test listens for frames (1 s by default).
    void setListenTime(std::chrono::milliseconds listen) { m_listen = listen; }
    /// The rigid-body ids the last test saw; empty before a test or when it failed.
    const std::vector<int> &seenBodies() const { return m_seen; }
    bool testPassed() const { return m_tested; }

public slots:
    void testServer();

signals:
    /// A test finished (its result is in the panel, and in seenBodies()).
    void testFinished(bool ok);

private:
    void showResult(const Result<mocap::NatNetProbe> &probe);

    QLineEdit *m_server, *m_local;
    QComboBox *m_transport;
    QSpinBox *m_commandPort, *m_dataPort;
    QPushButton *m_test;
    QLabel *m_result;
    std::thread m_probe;
    std::chrono::milliseconds m_listen{1000};
    std::vector<int> m_seen;
    bool m_tested = false;
};

} // namespace swarm::ui
