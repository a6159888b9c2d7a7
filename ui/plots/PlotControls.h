#pragma once

#include "plots/PlotSeries.h"

#include <QStringList>
#include <QWidget>

class QListWidget;
class QListWidgetItem;
class QPushButton;
class QSpinBox;

namespace swarm::ui {

/// The live plots' side panel: which drones and series to show, the sliding window, pause and
/// export. It only reports what the operator did; LivePlots acts on it. Children are found by
/// object name: droneList, seriesList, windowSeconds, pauseButton, exportButton.
class PlotControls : public QWidget
{
    Q_OBJECT

public:
    explicit PlotControls(QWidget *parent = nullptr);

    /// One checkable row per drone, with its colour; existing rows keep their check state.
    void setDrones(const QStringList &names);
    void setDroneChecked(int drone, bool checked);
    void setSeriesChecked(PlotSeries series, bool checked);
    void setWindowSeconds(int seconds);
    void setPaused(bool paused);

    QListWidget *droneList() const { return m_drones; }
    QListWidget *seriesList() const { return m_series; }

signals:
    void droneToggled(int drone, bool shown);
    void seriesToggled(swarm::ui::PlotSeries series, bool shown);
    void windowChanged(int seconds);
    void pauseToggled(bool paused);
    void exportRequested();

private:
    void itemChanged(QListWidget *list, QListWidgetItem *item);

    QListWidget *m_drones;
    QListWidget *m_series;
    QSpinBox *m_window;
    QPushButton *m_pause;
    QPushButton *m_export;
};

} // namespace swarm::ui
