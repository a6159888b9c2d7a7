#pragma once

#include "engine/EngineSnapshot.h"

#include <QStringList>
#include <QWidget>

class QAction;
class QBoxLayout;
class QLabel;
class QTreeWidget;
class QTreeWidgetItem;

namespace swarm::ui {

/// The pre-flight checklist per drone (docs/gui.md, "Pre-flight checklist"): each drone a row
/// with its verdict, each line of its check under it, green or red, with the measured value and
/// the limit (engine::PreflightReport, published a few times a second for the drones on the
/// ground), and the Authorise button. A drone that is not on the ground has no checklist: its
/// row says why and shows its supervisor line, so "locked: restart the drone" is visible after an
/// emergency stop before it is connected again. Under it, the metrics of the last sortie.
class PreflightChecklist : public QWidget
{
    Q_OBJECT

public:
    enum Column { Check, Result, Detail };

    /// `authorise` is FlightActions' action: the button shares its enabled state and its "why not".
    explicit PreflightChecklist(QAction *authorise, QWidget *parent = nullptr);

    void setDrones(const QStringList &names);
    void setSnapshot(const engine::EngineSnapshot &snapshot);

    /// The last sortie's metrics (SortieReport), under the checklist; empty hides it.
    void setSortieSummary(const QString &text);

    QTreeWidget *tree() const { return m_tree; }

protected:
    void resizeEvent(QResizeEvent *event) override;

private:
    /// Rebuilds the tree only when its shape changed (rows per drone); otherwise updates the texts
    /// in place, so the measured values refresh without resetting the operator's collapsed rows.
    void show(const std::vector<QStringList> &rows);

    QTreeWidget *m_tree;
    QLabel *m_sortie;
    QBoxLayout *m_layout;
    QWidget *m_side; ///< the button, the hint and the sortie's summary
    QStringList m_names;
    std::vector<QStringList> m_shown;
    std::vector<QTreeWidgetItem *> m_items; ///< one per row of m_shown, owned by the tree
};

} // namespace swarm::ui
