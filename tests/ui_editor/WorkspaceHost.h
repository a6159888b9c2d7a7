#pragma once

#include <QFrame>
#include <QScrollArea>
#include <QSize>
#include <QTest>

namespace swarm::testing {

/// A widget held as the main window's workspace holds a tab (ui/main/Workspace: a resizable
/// scroll area without a frame), shown at `size`: the target sizes of docs/gui.md are checked
/// inside it.
struct WorkspaceHost
{
    QScrollArea area;

    WorkspaceHost(QWidget *tab, QSize size)
    {
        area.setFrameShape(QFrame::NoFrame);
        area.setWidgetResizable(true);
        area.setWidget(tab);
        area.resize(size);
        area.show();
    }
    bool exposed() { return QTest::qWaitForWindowExposed(&area); }
};

} // namespace swarm::testing
