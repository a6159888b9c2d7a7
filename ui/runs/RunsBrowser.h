#pragma once

#include "log/FormationMetrics.h"
#include "log/RunReader.h"
#include "log/StudyStore.h"
#include "runs/ReportLine.h"
#include "runs/RunComparison.h"
#include "util/Result.h"

#include <QWidget>

#include <functional>
#include <map>
#include <optional>
#include <vector>

class QComboBox;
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
 *
 * Layout (docs/gui.md, "Runs"): the runs table and the metrics of the selected runs side by side,
 * the metrics pane as tall as its rows (never scrolled); the table's columns fit its width. A run
 * being recorded shows its duration so far, ticking once a second. Reports go to the "reports"
 * folder beside the store (session::reportDirectoryFor) and their path stays on the report line.
 *
 * Studies (docs/study.md): the study selector above the table lists the store's comparison
 * studies; choosing one lists only its runs, with the cell each flew (controller, seed, faults;
 * mission and drones are the run's own columns), compared like any runs, and its study report
 * (ui/report/StudyReport.h) opens from the Study report button.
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

    /// Where reports are written: the "reports" folder beside the open store.
    QString reportDirectory() const;
    /// How reports and their folder are opened (default QDesktopServices::openUrl).
    void setUrlOpener(ReportLine::UrlOpener opener) { m_reportLine->setUrlOpener(std::move(opener)); }
    /// Asks for the CSV export directory (default: a directory dialog); empty cancels.
    void setExportDirectoryChooser(std::function<QString()> chooser) { m_chooseExportDirectory = std::move(chooser); }

    /// The studies of the open store, newest first (none for a store older than schema 5).
    const std::vector<log::StudyInfo> &studies() const { return m_studies; }
    /// Lists only the runs of study `studyId`, with their cells; 0 lists every run again.
    void showStudy(qint64 studyId);
    qint64 currentStudy() const { return m_study; }
    /// Writes the report of study `studyId` beside the store and returns its path.
    Result<QString> writeStudyReport(qint64 studyId);

    std::vector<qint64> selectedRuns() const;
    void selectRuns(const std::vector<qint64> &runIds);
    /// The metrics of a run once computed, or none (not yet, or not computable: see the row).
    std::optional<log::RunMetrics> metrics(qint64 runId) const;
    bool metricsPending() const;

    Result<QStringList> exportRun(qint64 runId, const QString &directory);
    /// Writes the report of `runId` (compared with `compare` if not empty) and returns its path.
    Result<QString> writeReport(qint64 runId, const std::vector<qint64> &compare);

protected:
    void resizeEvent(QResizeEvent *event) override;
    bool eventFilter(QObject *watched, QEvent *event) override;

signals:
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
    void onStudyReport();
    /// Reads the studies and the cells of the current one; the selector follows.
    void readStudies();
    void setColumns();
    void onCompareReport();
    void onExport();
    void onDelete();
    void openReport(const Result<QString> &written);
    /// The Duration cells of runs being recorded: wall-clock time since they started.
    void showLiveDurations();
    void fitRunColumns();
    /// The metrics pane as tall as its rows, so it never scrolls.
    void fitComparison();

    QString m_path;
    std::optional<log::RunReader> m_reader;
    std::vector<log::RunSummary> m_runs;
    std::vector<log::StudyInfo> m_studies;
    qint64 m_study = 0;                       ///< the study listed; 0 for every run
    std::map<qint64, log::StudyCell> m_cells; ///< run id -> its cell, for the study listed
    std::map<qint64, CachedMetrics> m_cache;
    std::vector<qint64> m_pending; ///< runs waiting for their metrics, in table order
    std::function<QString()> m_chooseExportDirectory;

    QLabel *m_status = nullptr;
    QComboBox *m_studySelector = nullptr;
    QPushButton *m_studyReport = nullptr;
    QStandardItemModel *m_model = nullptr;
    QSortFilterProxyModel *m_sorted = nullptr;
    QTableView *m_table = nullptr;
    QTableWidget *m_compare = nullptr;
    QTimer *m_computeTimer = nullptr;
    QTimer *m_clock = nullptr;
    ReportLine *m_reportLine = nullptr;
    QPushButton *m_report = nullptr;
    QPushButton *m_compareReport = nullptr;
    QPushButton *m_export = nullptr;
    QPushButton *m_delete = nullptr;
};

} // namespace swarm::ui
