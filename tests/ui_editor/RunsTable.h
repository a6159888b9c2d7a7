#pragma once

// Reading and clicking the runs table of a RunsBrowser as a user would (the tests of the runs
// browser and of its study view); cells by ui::RunsColumn.

#include "runs/RunsBrowser.h"
#include "runs/RunsColumn.h"

#include <QAbstractItemModel>
#include <QTableView>
#include <QTest>

namespace swarm::ui::test {

/// The child widget `name` of `parent`; a missing one ends the test binary (a renamed widget).
template <typename T>
T *childNamed(QWidget &parent, const char *name)
{
    T *widget = parent.findChild<T *>(QLatin1String(name));
    if (!widget)
        qFatal("no child %s", name);
    return widget;
}

inline QTableView *runsTable(RunsBrowser &browser)
{
    return childNamed<QTableView>(browser, "runsTable");
}

/// The view row that shows run `id`; -1 when it is not listed.
inline int rowOfRun(RunsBrowser &browser, qint64 id)
{
    QAbstractItemModel *model = runsTable(browser)->model();
    for (int row = 0; row < model->rowCount(); ++row) {
        if (model->index(row, RunsColumn::RunId).data().toLongLong() == id)
            return row;
    }
    return -1;
}

inline QString runCell(RunsBrowser &browser, qint64 id, int column)
{
    return runsTable(browser)->model()->index(rowOfRun(browser, id), column).data().toString();
}

/// Clicks run `id`'s mission cell, with `modifiers` (Ctrl adds it to the selection).
inline void clickRun(RunsBrowser &browser, qint64 id, Qt::KeyboardModifiers modifiers = {})
{
    QTableView *table = runsTable(browser);
    const QRect rect = table->visualRect(table->model()->index(rowOfRun(browser, id), RunsColumn::Mission));
    QTest::mouseClick(table->viewport(), Qt::LeftButton, modifiers, rect.center());
}

} // namespace swarm::ui::test
