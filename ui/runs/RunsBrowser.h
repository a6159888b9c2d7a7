#pragma once

#include "log/FormationMetrics.h"
#include "log/RunReader.h"
#include "runs/RunComparison.h"
#include "util/Result.h"

#include <QWidget>

#include <functional>
#include <map>
#include <optional>
#include <vector>

class QLabel;
class QPushButton;
class QSortFilterProxyModel;
class QStandardItemModel;
class QTableView;
class QTableWidget;
class QTimer;

namespace swarm::ui {

/**
 * The runs of a run store (docs/run-store.md) with their formation metrics (docs/metrics.md):
 * one row per run, metrics computed from the store lazily, one run per event-loop turn, and
 * cached per run id (not for a run still being recorded). Several selected runs are compared
 * side by side; one run can be exported as CSV, opened as a report (ui/report) or deleted after
 * a confirmation. Comparison reports take the selected runs.
 */
class RunsBrowser : public QWidget
{
    Q_OBJECT

public:
    explicit RunsBrowser(QWidget *parent = nullptr);

    /// Opens the store (read-only) and lists its runs; the metrics cache is cleared.
    void setDatabase(const QString &path);
    QString database() const { return m_path; }
    /// Lists the runs again (a finished flight, a deleted run); cached metrics are kept.
    void refresh();

    /// Where reports are written (default: a "swarmstation-reports" folder in the temp dir).
    void setReportDirectory(const QString &directory) { m_reportDirectory = directory; }
    /// Whether a written report is opened in the desktop's viewer (default on).
    void setOpenReports(bool open) { m_openReports = open; }
    /// Asks for the CSV export directory (default: a directory dialog); empty cancels.
    void setExportDirectoryChooser(std::function<QString()> chooser) { m_chooseExportDirectory = std::move(chooser); }

    std::vector<qint64> selectedRuns() const;
    void selectRuns(const std::vector<qint64> &runIds);
    /// The metrics of a run once computed, or none (not yet, or not computable: see the row).
    std::optional<log::RunMetrics> metrics(qint64 runId) const;
    bool metricsPending() const;

    Result<QStringList> exportRun(qint64 runId, const QString &directory);
    /// Writes the report of `runId` (compared with `compare` if not empty) and returns its path.
    Result<QString> writeReport(qint64 runId, const std::vector<qint64> &compare);

signals:
    void reportWritten(const QString &path);
    void runDeleted(qint64 runId);
    void metricsComputed(qint64 runId);

private:
    struct CachedMetrics
    {
        std::optional<log::RunMetrics> metrics;
        QString error;
    };

    QWidget *buildButtons();
    void fillRow(int row, const log::RunSummary &run);
    void showMetrics(qint64 runId);
    int rowOf(qint64 runId) const;
    void computeNext();
    void updateSelection();
    const log::RunSummary *summary(qint64 runId) const;
    void onReport();
    void onCompareReport();
    void onExport();
    void onDelete();
    void openReport(const Result<QString> &written);

    QString m_path;
    std::optional<log::RunReader> m_reader;
    std::vector<log::RunSummary> m_runs;
    std::map<qint64, CachedMetrics> m_cache;
    std::vector<qint64> m_pending; ///< runs waiting for their metrics, in table order
    QString m_reportDirectory;
    bool m_openReports = true;
    std::function<QString()> m_chooseExportDirectory;

    QLabel *m_status = nullptr;
    QStandardItemModel *m_model = nullptr;
    QSortFilterProxyModel *m_sorted = nullptr;
    QTableView *m_table = nullptr;
    QTableWidget *m_compare = nullptr;
    QLabel *m_compareHint = nullptr;
    QTimer *m_computeTimer = nullptr;
    QPushButton *m_report = nullptr;
    QPushButton *m_compareReport = nullptr;
    QPushButton *m_export = nullptr;
    QPushButton *m_delete = nullptr;
};

} // namespace swarm::ui
