#pragma once

#include <QGroupBox>

class QLabel;
class QPushButton;
class QTableWidget;

namespace swarm::ui {

/// The Crazyradio dongles on this PC: "Scan" enumerates them over libusb and lists index (the
/// N of radio://N/...), USB bus and address, serial, firmware and whether it can be opened, with
/// what to do when not (radio::scanCrazyradios, docs/radio.md).
class RadioScanPanel : public QGroupBox
{
    Q_OBJECT

public:
    explicit RadioScanPanel(QWidget *parent = nullptr);

    bool scanned() const { return m_scanned; }
    /// Dongles found that can be opened, in index order.
    int usableCount() const { return m_usable; }

public slots:
    void scan();

signals:
    void scanFinished();

private:
    QPushButton *m_scan;
    QTableWidget *m_table;
    QLabel *m_result;
    bool m_scanned = false;
    int m_usable = 0;
};

} // namespace swarm::ui
