#pragma once

#include "editor/FormationDraft.h"

#include <QUndoCommand>

#include <functional>
#include <utility>

namespace swarm::ui {

/// One edit of the formation editor as a snapshot pair: redo shows `after`, undo `before`.
/// Snapshots rather than inverse operations, because a draft is small and every edit (drag,
/// preset, graph, count) then undoes the same way. Consecutive edits of one field (a spin box
/// stepping) share a merge id and collapse into one step; -1 never merges.
class DraftCommand : public QUndoCommand
{
public:
    using Show = std::function<void(const FormationDraft &)>;

    DraftCommand(const QString &text, FormationDraft before, FormationDraft after, Show show, int mergeId = -1)
        : QUndoCommand(text), m_before(std::move(before)), m_after(std::move(after)), m_show(std::move(show)),
          m_mergeId(mergeId)
    {
    }

    void redo() override { m_show(m_after); }
    void undo() override { m_show(m_before); }
    int id() const override { return m_mergeId; }
    bool mergeWith(const QUndoCommand *other) override
    {
        if (other->id() != m_mergeId || m_mergeId < 0)
            return false;
        m_after = static_cast<const DraftCommand *>(other)->m_after;
        return true;
    }

private:
    FormationDraft m_before;
    FormationDraft m_after;
    Show m_show;
    int m_mergeId;
};

} // namespace swarm::ui
