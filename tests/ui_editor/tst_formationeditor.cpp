// The formation editor driven as a user would: slots added, dragged on the canvas (snapped),
// presets, validation messages and the Apply button, save and reload, undo and redo by keyboard,
// the edge tool on a neighbour graph, and applyRequested; the layout at the target sizes of
// docs/gui.md, the mission's collision radius R_r and its drone names.

#include "editor/FormationCanvas.h"
#include "editor/FormationEditor.h"
#include "editor/FormationFile.h"

#include "WorkspaceHost.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QJsonDocument>
#include <QListWidget>
#include <QLabel>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QTest>
#include <QToolButton>
#include <QUndoStack>

#include <memory>

using namespace swarm;
using namespace swarm::ui;
using formation::ShapeKind;
using formation::Taxonomy;

namespace {

QJsonObject json(const formation::FormationSpec &spec, int count)
{
    return FormationFile::toJson(FormationDraft{spec, count}, {});
}

QStringList messages(const FormationEditor &editor)
{
    QStringList texts;
    const auto *list = editor.findChild<QListWidget *>(QStringLiteral("messages"));
    for (int i = 0; list && i < list->count(); ++i)
        texts << list->item(i)->text();
    return texts;
}

bool anyContains(const QStringList &texts, const QString &part)
{
    return std::any_of(texts.begin(), texts.end(), [&](const QString &t) { return t.contains(part); });
}

} // namespace

class TestFormationEditor : public QObject
{
    Q_OBJECT

private:
    std::unique_ptr<FormationEditor> m_editor;

    template <typename T>
    T *child(const char *name)
    {
        T *widget = m_editor->findChild<T *>(QLatin1String(name));
        if (!widget)
            qFatal("no child %s", name);
        return widget;
    }
    FormationCanvas *top() { return child<FormationCanvas>("topView"); }
    FormationCanvas *side() { return child<FormationCanvas>("sideView"); }

    /// Picks a combo entry by its data with the keyboard (Home, then Down), as a user can.
    void choose(const char *comboName, int data)
    {
        auto *combo = child<QComboBox>(comboName);
        const int target = combo->findData(data);
        QVERIFY(target >= 0);
        combo->setFocus();
        QTest::keyClick(combo, Qt::Key_Home);
        for (int i = 0; i < target; ++i)
            QTest::keyClick(combo, Qt::Key_Down);
        QCOMPARE(combo->currentIndex(), target);
    }
    /// Picks entry `index` of a combo with the keyboard.
    void chooseIndex(const char *comboName, int index)
    {
        auto *combo = child<QComboBox>(comboName);
        combo->setFocus();
        QTest::keyClick(combo, Qt::Key_Home);
        for (int i = 0; i < index; ++i)
            QTest::keyClick(combo, Qt::Key_Down);
        QCOMPARE(combo->currentIndex(), index);
    }
    void typeInto(const char *spinName, const QString &text)
    {
        auto *spin = child<QAbstractSpinBox>(spinName);
        spin->setFocus();
        spin->selectAll();
        QTest::keyClicks(spin, text);
        QTest::keyClick(spin, Qt::Key_Enter);
    }
    std::vector<Eigen::Vector3d> positions() const
    {
        auto p = m_editor->formation().shape.slotPositions(m_editor->droneCount());
        return p ? p.value() : std::vector<Eigen::Vector3d>{};
    }
    /// Press on `from`, move in steps, release on `to` (world points as the canvas draws them).
    void drag(FormationCanvas *canvas, const Eigen::Vector3d &from, const Eigen::Vector3d &to)
    {
        const QPoint start = canvas->pixelOf(from).toPoint();
        const QPoint end = canvas->pixelOf(to).toPoint();
        QTest::mousePress(canvas, Qt::LeftButton, {}, start);
        for (int k = 1; k <= 4; ++k)
            QTest::mouseMove(canvas, start + (end - start) * k / 4);
        QTest::mouseRelease(canvas, Qt::LeftButton, {}, end);
    }
    void clickSlot(FormationCanvas *canvas, int index)
    {
        QTest::mouseClick(canvas, Qt::LeftButton, {}, canvas->pixelOf(positions()[static_cast<std::size_t>(index)]).toPoint());
    }

private slots:
    void initTestCase() { QLocale::setDefault(QLocale::c()); }

    void init()
    {
        m_editor = std::make_unique<FormationEditor>();
        m_editor->resize(1200, 820);
        m_editor->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_editor.get()));
        m_editor->activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(m_editor.get()));
    }
    void cleanup() { m_editor.reset(); }

    void startsOnTheValidThesisDiamond()
    {
        QCOMPARE(m_editor->formation().shape.kind, ShapeKind::Diamond);
        QCOMPARE(m_editor->droneCount(), 4);
        QVERIFY(m_editor->check().valid);
        QVERIFY(child<QPushButton>("applyButton")->isEnabled());
        QVERIFY(anyContains(messages(*m_editor), QStringLiteral("Valid: 4 slots")));
    }

    void theSwarmSizeSetsUpAFreshDocument()
    {
        formation::FormationSpec line;
        line.shape = formation::Shape::builtIn(ShapeKind::Line, 0.6);
        m_editor->setFormation(line);
        m_editor->setDroneCount(6);
        QCOMPARE(m_editor->droneCount(), 6);
        QCOMPARE(positions().size(), std::size_t{6});
        QVERIFY(!m_editor->undoStack()->canUndo()); // set-up, not an edit
        typeInto("spacing", QStringLiteral("0.7"));
        m_editor->setDroneCount(5); // with a history it is an edit like any other
        QCOMPARE(m_editor->undoStack()->count(), 2);
        m_editor->undoStack()->undo();
        QCOMPARE(m_editor->droneCount(), 6);
    }

    /// The main window sets the session's formation, then the swarm's size: a mission's neighbour
    /// graph for three drones survives both.
    void aMissionsGraphSurvivesTheSetUp()
    {
        formation::FormationSpec chain;
        chain.shape = formation::Shape::builtIn(ShapeKind::Column, 0.5);
        chain.taxonomy = Taxonomy::NeighbourReferenced;
        chain.graph = formation::InteractionGraph(3, true, {{1, 0, 1.0}, {2, 1, 1.0}});
        chain.anchors = {0};
        m_editor->setFormation(chain);
        m_editor->setDroneCount(3);
        QCOMPARE(m_editor->formation().graph.edgeCount(), 2);
        QVERIFY2(m_editor->check().valid, qPrintable(messages(*m_editor).join(u'\n')));
    }

    void addSlotAppendsACustomSlotAndKeepsTheOthers()
    {
        const auto before = positions();
        QTest::mouseClick(child<QPushButton>("addSlotButton"), Qt::LeftButton);
        QCOMPARE(m_editor->droneCount(), 5);
        QCOMPARE(m_editor->formation().shape.kind, ShapeKind::Custom);
        QCOMPARE(child<QSpinBox>("droneCount")->value(), 5);
        const auto after = positions();
        QCOMPARE(after.size(), std::size_t{5});
        for (std::size_t i = 0; i < before.size(); ++i)
            QVERIFY((after[i] - before[i]).norm() < 1e-9);
        // In front of the front-most slot (diamond apex at x = 0.5 / sqrt 2), clear of it.
        QVERIFY(after[4].x() > before[0].x() + 0.25);
        QVERIFY(m_editor->check().valid);
    }

    void dragMovesTheSlotByTheDraggedMetresSnapped()
    {
        choose("presetCombo", static_cast<int>(ShapeKind::Line));
        QCOMPARE(m_editor->formation().shape.kind, ShapeKind::Line);
        const auto line = positions();
        QVERIFY((line[0] - Eigen::Vector3d(0.0, 0.75, 1.0)).norm() < 1e-9); // slot 0 leftmost (+y)

        // 0.52 m forward, 0.13 m right on the top view: snapped to the 0.1 m grid.
        drag(top(), line[0], line[0] + Eigen::Vector3d(0.52, -0.13, 0.0));
        QCOMPARE(m_editor->formation().shape.kind, ShapeKind::Custom);
        QCOMPARE(child<QComboBox>("presetCombo")->currentData().toInt(), static_cast<int>(ShapeKind::Custom));
        auto moved = positions();
        QVERIFY2((moved[0] - Eigen::Vector3d(0.5, 0.6, 1.0)).norm() < 1e-9,
                 qPrintable(QStringLiteral("slot 0 at %1 %2 %3").arg(moved[0].x()).arg(moved[0].y()).arg(moved[0].z())));
        for (std::size_t i = 1; i < line.size(); ++i)
            QVERIFY((moved[i] - line[i]).norm() < 1e-9);

        // The side view moves x and z and keeps y: 0.28 m up snaps to +0.3 m.
        drag(side(), moved[0], moved[0] + Eigen::Vector3d(0.0, 0.0, 0.28));
        moved = positions();
        QVERIFY((moved[0] - Eigen::Vector3d(0.5, 0.6, 1.3)).norm() < 1e-9);

        // Without snapping the slot lands where it was dropped (within a pixel).
        QTest::mouseClick(child<QCheckBox>("snapToGrid"), Qt::LeftButton);
        const double metresPerPixel = 1.0 / (top()->pixelOf(Eigen::Vector3d(1, 0, 0)).x() - top()->pixelOf(Eigen::Vector3d::Zero()).x());
        drag(top(), moved[1], moved[1] + Eigen::Vector3d(-0.33, 0.0, 0.0));
        QVERIFY(std::abs(positions()[1].x() - (moved[1].x() - 0.33)) <= 1.5 * metresPerPixel);
    }

    void presetsLayOutEveryShape()
    {
        choose("presetCombo", static_cast<int>(ShapeKind::Circle));
        QCOMPARE(m_editor->formation().shape.kind, ShapeKind::Circle);
        for (const Eigen::Vector3d &p : positions()) // radius s / (2 sin(pi/4)) around the centre
            QVERIFY(std::abs((p - Eigen::Vector3d(0, 0, 1)).norm() - 0.5 / std::sqrt(2.0)) < 1e-9);
        choose("presetCombo", static_cast<int>(ShapeKind::Wedge));
        QCOMPARE(m_editor->formation().shape.kind, ShapeKind::Wedge);
        QVERIFY(m_editor->check().valid);
        typeInto("droneCount", QStringLiteral("5"));
        QCOMPARE(m_editor->droneCount(), 5);
        // A diamond needs a perfect square: five drones do not fit, which is said and blocks Apply.
        choose("presetCombo", static_cast<int>(ShapeKind::Diamond));
        QVERIFY(!m_editor->check().valid);
        QVERIFY(anyContains(messages(*m_editor), QStringLiteral("a diamond admits")));
        QVERIFY(!child<QPushButton>("applyButton")->isEnabled());
    }

    void tooCloseSlotsAreReportedAndDisableApply()
    {
        auto *apply = child<QPushButton>("applyButton");
        QVERIFY(apply->isEnabled());
        m_editor->setCollisionRadius(0.6); // the diamond's slots are 0.5 m apart
        QCOMPARE(m_editor->formation().collisionRadius, 0.6);
        const QStringList texts = messages(*m_editor);
        QVERIFY2(anyContains(texts, QStringLiteral("slot 2 (cf2) is 0.500 m from slot 1 (cf1), closer than the collision "
                                                   "radius R_r 0.60 m")),
                 qPrintable(texts.join(u'\n')));
        QVERIFY(!apply->isEnabled());
        QVERIFY(apply->toolTip().startsWith(QStringLiteral("Cannot apply: slot ")));
        QVERIFY(m_editor->check().badSlots.contains(0));

        // Dragging one slot onto another: the same message for that pair.
        m_editor->setCollisionRadius(0.3);
        QVERIFY(apply->isEnabled());
        const auto p = positions();
        drag(top(), p[1], p[0] + Eigen::Vector3d(0.1, 0.0, 0.0));
        QVERIFY(anyContains(messages(*m_editor), QStringLiteral("from slot 1 (cf1), closer than the collision radius R_r 0.30 m")));
        QVERIFY(!apply->isEnabled());
    }

    /// One collision radius per mission: the editor checks with, shows and sends the controller's
    /// R_r; a formation file has no radius of its own.
    void usesTheMissionsCollisionRadius()
    {
        // The built-in mission's R_r before a mission says otherwise (FormationProblemSettings).
        QCOMPARE(m_editor->formation().collisionRadius, 0.3);
        m_editor->setCollisionRadius(0.35);
        QVERIFY(child<QLabel>("collisionRadius")->text().startsWith(QStringLiteral("0.35 m")));

        // A square of 0.33 m sides: farther apart than the old 0.25 m, closer than R_r.
        choose("presetCombo", static_cast<int>(ShapeKind::Square));
        typeInto("spacing", QStringLiteral("0.33"));
        QVERIFY(!m_editor->check().valid);
        QVERIFY(!child<QPushButton>("applyButton")->isEnabled());
        typeInto("spacing", QStringLiteral("0.4"));
        QVERIFY(m_editor->check().valid);

        QTemporaryDir dir;
        QFile file(dir.filePath(QStringLiteral("own-radius.json")));
        QVERIFY(file.open(QIODevice::WriteOnly));
        // A file's radius of its own is refused by name: the mission has one, the controller's.
        file.write(R"({"shape": "line", "spacing": 0.6, "collisionRadius": 0.25})");
        file.close();
        const Status ownRadius = m_editor->load(file.fileName());
        QVERIFY(!ownRadius.ok());
        QVERIFY2(ownRadius.error().toString().contains(QStringLiteral("controller.problem.collisionRadius")), qPrintable(ownRadius.error().toString()));
        QVERIFY(file.open(QIODevice::WriteOnly | QIODevice::Truncate));
        file.write(R"({"shape": "line", "spacing": 0.6})");
        file.close();
        QVERIFY(m_editor->load(file.fileName()).ok());
        std::vector<formation::FormationSpec> sent;
        connect(m_editor.get(), &FormationEditor::applyRequested, this,
                [&sent](const formation::FormationSpec &spec) { sent.push_back(spec); });
        QTest::mouseClick(child<QPushButton>("applyButton"), Qt::LeftButton);
        QCOMPARE(sent.size(), std::size_t{1});
        QCOMPARE(sent.front().collisionRadius, 0.35);
        QVERIFY(m_editor->save(file.fileName()).ok());
        QVERIFY(file.open(QIODevice::ReadOnly));
        // The saved file carries no radius: loaded into another mission, that mission's R_r holds.
        QVERIFY(!QJsonDocument::fromJson(file.readAll()).object().contains(QStringLiteral("collisionRadius")));
    }

    /// Slots, the leader and the messages speak of the mission's drones.
    void namesTheMissionsDrones()
    {
        m_editor->setDroneNames({QStringLiteral("alpha"), QStringLiteral("bravo"), QStringLiteral("charlie"),
                                 QStringLiteral("delta")});
        QCOMPARE(top()->scene().names.value(2), QStringLiteral("charlie"));
        choose("taxonomyCombo", static_cast<int>(Taxonomy::LeaderReferenced));
        auto *leader = child<QComboBox>("leaderCombo");
        QCOMPARE(leader->count(), 4);
        QCOMPARE(leader->currentText(), QStringLiteral("alpha"));
        chooseIndex("leaderCombo", 2);
        QCOMPARE(m_editor->formation().leader, 2);
        m_editor->setCollisionRadius(0.6);
        QVERIFY(anyContains(messages(*m_editor), QStringLiteral("slot 2 (bravo) is 0.500 m from slot 1 (alpha)")));
    }

    /// docs/gui.md, target sizes: Apply, Load, Save, Undo, Redo, the tools and the validation box
    /// in sight and at their full width in a tab of 680 x 420 and 1100 x 650 px, with no scroll
    /// bar around the editor (as the main window's workspace holds it) and none sideways inside.
    void fitsTheTargetSizes_data()
    {
        QTest::addColumn<QSize>("size");
        QTest::newRow("680x420") << QSize(680, 420);
        QTest::newRow("1100x650") << QSize(1100, 650);
    }
    void fitsTheTargetSizes()
    {
        QFETCH(QSize, size);
        m_editor.reset();
        auto *editor = new FormationEditor;
        testing::WorkspaceHost workspace(editor, size);
        QVERIFY(workspace.exposed());
        QScrollArea &host = workspace.area;
        QVERIFY2(!host.horizontalScrollBar()->isVisible(), "the editor scrolls sideways");
        QVERIFY2(!host.verticalScrollBar()->isVisible(), "the editor scrolls");
        const QRect visible = host.viewport()->rect();
        for (const char *name : {"applyButton", "loadButton", "saveButton", "undoButton", "redoButton", "addSlotButton",
                                 "removeSlotButton", "messages", "moveTool", "leaderTool", "edgeTool", "snapToGrid",
                                 "gridSize", "wholeGeofence", "topView", "sideView", "formScroll"}) {
            auto *widget = editor->findChild<QWidget *>(QLatin1String(name));
            QVERIFY2(widget && widget->isVisible(), name);
            const QRect where(widget->mapTo(host.viewport(), QPoint(0, 0)), widget->size());
            QVERIFY2(visible.contains(where), qPrintable(QStringLiteral("%1 at %2,%3 %4x%5 outside %6x%7").arg(QLatin1String(name))
                .arg(where.x()).arg(where.y()).arg(where.width()).arg(where.height()).arg(visible.width()).arg(visible.height())));
            // Nothing scrolls it out of sight: no scroll area inside the editor holds it.
            for (QWidget *above = widget->parentWidget(); above && above != editor; above = above->parentWidget())
                QVERIFY2(!qobject_cast<QAbstractScrollArea *>(above), qPrintable(QStringLiteral("%1 is in a scroll area").arg(QLatin1String(name))));
            // Buttons show their whole text at their size hint; other widgets need their minimum,
            // the one the editor sets (a fixed height) where it sets one.
            const QSize least = qobject_cast<QAbstractButton *>(widget) ? widget->sizeHint()
                                : widget->minimumSize().isNull()    ? widget->minimumSizeHint()
                                                                    : widget->minimumSize();
            QVERIFY2(widget->width() >= least.width() && widget->height() >= least.height(),
                     qPrintable(QStringLiteral("%1 is %2x%3, needs %4x%5").arg(QLatin1String(name)).arg(widget->width())
                         .arg(widget->height()).arg(least.width()).arg(least.height())));
        }
        // The form column scrolls vertically only, and its fields are not squeezed.
        auto *formScroll = editor->findChild<QScrollArea *>(QStringLiteral("formScroll"));
        QVERIFY(formScroll->widget()->width() <= formScroll->viewport()->width());
        auto *form = editor->findChild<QWidget *>(QStringLiteral("formationForm"));
        QVERIFY2(form->width() >= form->minimumSizeHint().width(), qPrintable(QString::number(form->width())));
        // For docs/images and a look by eye (SWARM_SCREENSHOT_DIR).
        const QString shot = QStringLiteral("%1-%2x%3.png").arg(QLatin1String("formation-editor")).arg(size.width()).arg(size.height());
        QVERIFY(host.grab().save(QDir(qEnvironmentVariable("SWARM_SCREENSHOT_DIR", QDir::tempPath())).filePath(shot)));
    }

    void slotsOutsideTheGeofenceAreReported()
    {
        m_editor->setGeofence(Eigen::AlignedBox3d(Eigen::Vector3d(-0.3, -3.0, 0.0), Eigen::Vector3d(3.0, 3.0, 2.0)));
        QVERIFY(anyContains(messages(*m_editor), QStringLiteral("slot 4 (cf4) at (-0.35, 0.00, 1.00) m is outside the geofence")));
        QVERIFY(m_editor->check().badSlots.contains(3));
        QVERIFY(!child<QPushButton>("applyButton")->isEnabled());
    }

    void edgeToolEditsTheNeighbourGraph()
    {
        choose("taxonomyCombo", static_cast<int>(Taxonomy::NeighbourReferenced));
        // The default chain: 1 follows 0, 2 follows 1, 3 follows 2; drone 0 is the anchor.
        QCOMPARE(m_editor->formation().graph.edgeCount(), 3);
        QVERIFY(m_editor->check().valid);
        m_editor->setTool(FormationEditor::Tool::Edges);
        clickSlot(top(), 3); // remove "3 follows 2": drone 3 is cut off
        clickSlot(top(), 2);
        QCOMPARE(m_editor->formation().graph.edgeCount(), 2);
        QVERIFY(anyContains(messages(*m_editor), QStringLiteral("cf4 follows nobody")));
        QVERIFY(m_editor->check().badSlots.contains(3));
        clickSlot(top(), 3); // "3 follows 0": connected again
        clickSlot(top(), 0);
        QCOMPARE(m_editor->formation().graph.edgeCount(), 3);
        QVERIFY(m_editor->check().valid);
        // Removing "2 follows 1" leaves 3 -> 0 fine but cuts 2; its dangling edge is red too.
        clickSlot(top(), 2);
        clickSlot(top(), 1);
        QVERIFY(anyContains(messages(*m_editor), QStringLiteral("cf3 follows nobody")));

        // The leader tool toggles anchors here: drone 2 anchored tracks the mission itself.
        m_editor->setTool(FormationEditor::Tool::Leader);
        clickSlot(top(), 2);
        QCOMPARE(m_editor->formation().anchors, (std::vector<int>{0, 2}));
        QVERIFY(m_editor->check().valid);
    }

    void saveThenLoadGivesTheSameSpec()
    {
        QTemporaryDir dir;
        choose("taxonomyCombo", static_cast<int>(Taxonomy::LeaderReferenced));
        chooseIndex("leaderCombo", 2);
        typeInto("rotation", QStringLiteral("30"));
        const auto p = positions();
        drag(top(), p[0], p[0] + Eigen::Vector3d(0.3, 0.2, 0.0));
        const formation::FormationSpec saved = m_editor->formation();
        QCOMPARE(saved.leader, 2);
        QVERIFY(std::abs(saved.shape.rotation - std::numbers::pi / 6.0) < 1e-12);

        const QString path = dir.filePath(QStringLiteral("formation.json"));
        Status written = m_editor->save(path);
        QVERIFY2(written.ok(), written.ok() ? "" : qPrintable(written.error().toString()));
        choose("presetCombo", static_cast<int>(ShapeKind::Grid));
        QVERIFY(json(m_editor->formation(), 4) != json(saved, 4));
        Status loaded = m_editor->load(path);
        QVERIFY2(loaded.ok(), loaded.ok() ? "" : qPrintable(loaded.error().toString()));
        QCOMPARE(json(m_editor->formation(), 4), json(saved, 4));
        QCOMPARE(m_editor->droneCount(), 4);

        // A neighbour graph survives the file too, and a broken file names itself.
        choose("taxonomyCombo", static_cast<int>(Taxonomy::NeighbourReferenced));
        const formation::FormationSpec graphSpec = m_editor->formation();
        QVERIFY(m_editor->save(path).ok());
        QVERIFY(m_editor->load(path).ok());
        QCOMPARE(json(m_editor->formation(), 4), json(graphSpec, 4));
        QFile broken(dir.filePath(QStringLiteral("broken.json")));
        QVERIFY(broken.open(QIODevice::WriteOnly));
        broken.write(R"({"shape": "hexagon"})");
        broken.close();
        Status bad = m_editor->load(broken.fileName());
        QVERIFY(!bad.ok());
        QVERIFY(bad.error().toString().contains(QStringLiteral("broken.json")));
        QVERIFY(bad.error().toString().contains(QStringLiteral("unknown shape 'hexagon'")));
    }

    void loadsTheFormationOfAMissionFile()
    {
        const QString mission = QStringLiteral(SWARM_RESOURCE_DIR "/missions/neighbour-line-custom.json");
        Status loaded = m_editor->load(mission);
        QVERIFY2(loaded.ok(), loaded.ok() ? "" : qPrintable(loaded.error().toString()));
        QCOMPARE(m_editor->formation().taxonomy, Taxonomy::NeighbourReferenced);
        QCOMPARE(m_editor->droneCount(), 3);
        QCOMPARE(m_editor->formation().graph.edgeCount(), 2);
        QVERIFY(m_editor->check().valid);
    }

    void undoAndRedoRestoreThePreviousStates()
    {
        const QJsonObject diamond = json(m_editor->formation(), 4);
        choose("presetCombo", static_cast<int>(ShapeKind::Line));
        const QJsonObject line = json(m_editor->formation(), 4);
        const auto p = positions();
        drag(top(), p[2], p[2] + Eigen::Vector3d(-0.4, 0.0, 0.0));
        const QJsonObject dragged = json(m_editor->formation(), 4);
        QTest::mouseClick(child<QPushButton>("addSlotButton"), Qt::LeftButton);
        QCOMPARE(m_editor->droneCount(), 5);

        top()->setFocus();
        QTest::keyClick(top(), Qt::Key_Z, Qt::ControlModifier);
        QCOMPARE(m_editor->droneCount(), 4);
        QCOMPARE(json(m_editor->formation(), 4), dragged);
        QTest::keyClick(top(), Qt::Key_Z, Qt::ControlModifier);
        QCOMPARE(json(m_editor->formation(), 4), line);
        QTest::keyClick(top(), Qt::Key_Z, Qt::ControlModifier);
        QCOMPARE(json(m_editor->formation(), 4), diamond);
        QCOMPARE(child<QComboBox>("presetCombo")->currentData().toInt(), static_cast<int>(ShapeKind::Diamond));
        QVERIFY(!m_editor->undoStack()->canUndo());

        QTest::keyClick(top(), Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
        QCOMPARE(json(m_editor->formation(), 4), line);
        QTest::mouseClick(child<QToolButton>("redoButton"), Qt::LeftButton);
        QCOMPARE(json(m_editor->formation(), 4), dragged);
        QTest::mouseClick(child<QToolButton>("undoButton"), Qt::LeftButton);
        QCOMPARE(json(m_editor->formation(), 4), line);
    }

    void applySendsTheSpec()
    {
        std::vector<formation::FormationSpec> sent;
        connect(m_editor.get(), &FormationEditor::applyRequested, this,
                [&sent](const formation::FormationSpec &spec) { sent.push_back(spec); });
        choose("presetCombo", static_cast<int>(ShapeKind::Square));
        typeInto("altitude", QStringLiteral("1.5"));
        QTest::mouseClick(child<QPushButton>("applyButton"), Qt::LeftButton);
        QCOMPARE(sent.size(), std::size_t{1});
        QCOMPARE(json(sent.front(), 4), json(m_editor->formation(), 4));
        QCOMPARE(sent.front().shape.kind, ShapeKind::Square);
        QCOMPARE(sent.front().shape.altitude, 1.5);

        // The main window's own condition blocks it with its reason.
        m_editor->setApplyAllowed(false, QStringLiteral("the swarm is not in formation"));
        QVERIFY(!child<QPushButton>("applyButton")->isEnabled());
        QCOMPARE(child<QPushButton>("applyButton")->toolTip(), QStringLiteral("Cannot apply: the swarm is not in formation"));
        QTest::mouseClick(child<QPushButton>("applyButton"), Qt::LeftButton);
        QCOMPARE(sent.size(), std::size_t{1});
    }

    /// Renders the editor for docs/images (SWARM_SCREENSHOT_DIR) and checks it is not blank.
    void screenshot()
    {
        choose("presetCombo", static_cast<int>(ShapeKind::Wedge));
        typeInto("droneCount", QStringLiteral("5"));
        choose("taxonomyCombo", static_cast<int>(Taxonomy::FormationLeader));
        typeInto("rotation", QStringLiteral("90"));
        m_editor->setTool(FormationEditor::Tool::Edges);
        clickSlot(top(), 4); // 4 follows 1 instead of 3
        clickSlot(top(), 3);
        clickSlot(top(), 4);
        clickSlot(top(), 2);
        const QImage image = m_editor->grab().toImage();
        QVERIFY(!image.isNull());
        const QString dir = qEnvironmentVariable("SWARM_SCREENSHOT_DIR", QDir::tempPath());
        QVERIFY(image.save(QDir(dir).filePath(QStringLiteral("formation-editor.png"))));
    }
};

QTEST_MAIN(TestFormationEditor)
#include "tst_formationeditor.moc"
