#include "settings/ControllerSettingsDialog.h"

#include "mission/Mission.h"
#include "mission/MissionNames.h"
#include "settings/ControllerFields.h"
#include "settings/SettingsLogging.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QGridLayout>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QPushButton>
#include <QScrollArea>
#include <QVBoxLayout>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>

namespace swarm::ui {

using formation::Taxonomy;
using Group = ControllerField::Group;

namespace {

constexpr std::array kTaxonomies{Taxonomy::VirtualStructure, Taxonomy::UnitCentred, Taxonomy::LeaderReferenced,
                                 Taxonomy::NeighbourReferenced, Taxonomy::FormationLeader};
const QString kValidatorSource = QStringLiteral("settings");

QString shownText(const ControllerField &field, const mission::ControllerSettings &s)
{
    const double value = field.get(s) * field.displayScale;
    // A scaled value (degrees) is shown rounded; untouched fields keep their exact SI value.
    return field.integer ? QString::number(static_cast<qint64>(std::llround(value)))
                         : QString::number(value, 'g', field.displayScale == 1.0 ? 10 : 6);
}

/// The number typed, in the operator's locale or with a '.' decimal point.
std::optional<double> parseNumber(const QString &text)
{
    bool ok = false;
    double value = QLocale().toDouble(text.trimmed(), &ok);
    if (!ok)
        value = QLocale::c().toDouble(text.trimmed(), &ok);
    return ok ? std::optional<double>(value) : std::nullopt;
}

QString fieldTip(const ControllerField &field)
{
    QString tip = QStringLiteral("<b>%1</b><br>%2<br>Range: %3").arg(field.label.toHtmlEscaped(), field.help.toHtmlEscaped(),
                                                                   field.range.toHtmlEscaped());
    if (!field.unit.isEmpty())
        tip += QStringLiteral(" ") + field.unit.toHtmlEscaped();
    return tip + QStringLiteral("<br><i>Applied at the next take-off.</i>");
}

} // namespace

ControllerSettingsDialog::ControllerSettingsDialog(QWidget *parent) : QDialog(parent)
{
    setWindowTitle(tr("Controller settings"));
    setObjectName(QStringLiteral("controllerSettingsDialog"));

    auto *note = new QLabel(tr("On the ground or hovering, the settings are <b>applied at the next go-to-formation</b>. "
                               "While the formation flies they <b>apply at once</b>: the engine rebuilds the formation "
                               "controller from where the drones are, as when a drone leaves the formation. Values are "
                               "checked as you type, with the rules of mission files (docs/missions.md, controller)."));
    note->setObjectName(QStringLiteral("applyNote"));
    note->setWordWrap(true);

    auto *scroll = new QScrollArea;
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setWidget(buildGroups());

    m_errorLabel = new QLabel;
    m_errorLabel->setObjectName(QStringLiteral("errorLabel"));
    m_errorLabel->setWordWrap(true);
    m_errorLabel->setStyleSheet(QStringLiteral("color: #9b1c1c; font-weight: bold;"));

    m_buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel | QDialogButtonBox::RestoreDefaults);
    m_buttons->setObjectName(QStringLiteral("buttons"));
    m_buttons->button(QDialogButtonBox::Ok)->setObjectName(QStringLiteral("okButton"));
    m_buttons->button(QDialogButtonBox::RestoreDefaults)->setObjectName(QStringLiteral("defaultsButton"));
    m_buttons->button(QDialogButtonBox::RestoreDefaults)->setToolTip(tr("The mission defaults (docs/missions.md)."));
    connect(m_buttons, &QDialogButtonBox::accepted, this, &ControllerSettingsDialog::accept);
    connect(m_buttons, &QDialogButtonBox::rejected, this, &ControllerSettingsDialog::reject);
    connect(m_buttons->button(QDialogButtonBox::RestoreDefaults), &QPushButton::clicked, this,
            [this] { fill(mission::ControllerSettings{}); });

    auto *layout = new QVBoxLayout(this);
    layout->addWidget(note);
    layout->addWidget(scroll, 1);
    layout->addWidget(m_errorLabel);
    layout->addWidget(m_buttons);

    setSettings(mission::ControllerSettings{});
    resize(1040, 860);
}

QWidget *ControllerSettingsDialog::buildGroups()
{
    m_kind = new QComboBox;
    m_kind->setObjectName(QStringLiteral("controllerKind"));
    using Kind = mission::ControllerKind;
    m_kind->addItem(tr("Centralized MPC (C/GMRES, §4.4)"), static_cast<int>(Kind::CentralizedMpc));
    m_kind->addItem(tr("Hover PID (per drone, no coupling)"), static_cast<int>(Kind::HoverPid));
    m_kind->addItem(tr("Decentralized MPC (one per drone, local perception, §4.2)"),
                    static_cast<int>(Kind::DecentralizedMpc));
    m_kind->addItem(tr("Potential field (attraction and repulsion, §4.3)"), static_cast<int>(Kind::PotentialField));
    m_kind->addItem(tr("Laplacian consensus (interaction graph, §4.3)"), static_cast<int>(Kind::Consensus));
    m_kind->setToolTip(tr("The formation controller (docs/controller.md). Only the parameters it uses are shown."));
    m_taxonomy = new QComboBox;
    m_taxonomy->setObjectName(QStringLiteral("taxonomyCombo"));
    for (const Taxonomy t : kTaxonomies)
        m_taxonomy->addItem(formation::taxonomyName(t), static_cast<int>(t));
    m_taxonomy->setToolTip(tr("How the slot references are formed (thesis §4.1). Leader, anchors and the neighbour graph "
                              "are edited in the formation editor."));
    m_speedReference = new QCheckBox(tr("Speed reference (track the trajectory's velocity, §6.9)"));
    m_speedReference->setObjectName(QStringLiteral("speedReference"));
    m_speedReference->setToolTip(tr("On: the velocity reference is tracked and the position reference moves along it over "
                                    "the horizon (§6.9). Off: position and yaw only, velocity driven to 0 (§6.8)."));
    m_warmStart = new QComboBox;
    m_warmStart->setObjectName(QStringLiteral("warmStart"));
    m_warmStart->addItems(mission::warmStartNames());
    m_warmStart->setToolTip(tr("Initial guess of each GMRES solve (control/CgmresSettings.h)."));
    m_culling = new QCheckBox(tr("Skip pairs that cannot meet within the horizon"));
    m_culling->setObjectName(QStringLiteral("neighbourCulling"));
    m_culling->setToolTip(tr("Off: every pair of drones every tick (O(n²))."));

    std::map<Group, QGridLayout *> grids;
    std::map<Group, QGroupBox *> boxes;
    for (const Group g : {Group::Horizon, Group::Initialisation, Group::Weights, Group::Constraints, Group::Culling,
                          Group::Model, Group::Decentralized}) {
        boxes[g] = new QGroupBox(groupTitle(g));
        grids[g] = new QGridLayout(boxes[g]);
        grids[g]->setColumnStretch(0, 1);
        grids[g]->setVerticalSpacing(3);
    }
    // Columns: name, value(s), unit, accepted range (grey).
    // Every row remembers its widgets and the kinds that use it (updateShownFields).
    using Kind = mission::ControllerKind;
    const std::vector<Kind> mpcs{Kind::CentralizedMpc, Kind::DecentralizedMpc};
    auto addRow = [&](Group g, QWidget *label, QWidget *field, const QString &unit, const QString &range,
                      const std::vector<Kind> &kinds) {
        QGridLayout *grid = grids[g];
        const int row = grid->rowCount();
        if (!label) {
            grid->addWidget(field, row, 0, 1, 4);
            m_rows.push_back({g, kinds, {field}});
            return;
        }
        auto *unitLabel = new QLabel(unit);
        auto *rangeLabel = new QLabel(range);
        rangeLabel->setStyleSheet(QStringLiteral("color: #5a6470;"));
        grid->addWidget(label, row, 0);
        grid->addWidget(field, row, 1);
        grid->addWidget(unitLabel, row, 2);
        grid->addWidget(rangeLabel, row, 3);
        m_rows.push_back({g, kinds, {label, field, unitLabel, rangeLabel}});
    };
    addRow(Group::Horizon, new QLabel(tr("Warm start")), m_warmStart, {}, {}, mpcs);
    QHBoxLayout *holder = nullptr; // the value cell of the current row
    for (const ControllerField &field : controllerFields()) {
        auto *edit = new QLineEdit;
        edit->setObjectName(field.objectName);
        edit->setToolTip(fieldTip(field));
        m_edits.push_back(edit);
        connect(edit, &QLineEdit::textEdited, this, [this] { revalidate(); });
        if (field.continuesRow && holder) {
            holder->addWidget(edit);
            continue;
        }
        auto *cell = new QWidget;
        holder = new QHBoxLayout(cell);
        holder->setContentsMargins(0, 0, 0, 0);
        holder->addWidget(edit);
        edit->setMinimumWidth(60);
        edit->setMaximumWidth(110);
        auto *label = new QLabel(field.label);
        label->setToolTip(edit->toolTip());
        label->setBuddy(edit);
        addRow(field.group, label, cell, field.unit, field.range, field.kinds);
    }
    addRow(Group::Culling, nullptr, m_culling, {}, {}, mpcs);
    connect(m_speedReference, &QCheckBox::toggled, this, [this] { revalidate(); });
    connect(m_culling, &QCheckBox::toggled, this, [this] { revalidate(); });
    connect(m_warmStart, &QComboBox::currentIndexChanged, this, [this] { revalidate(); });
    connect(m_kind, &QComboBox::currentIndexChanged, this, [this] {
        updateShownFields();
        revalidate();
    });

    auto *controllerBox = new QGroupBox(tr("Controller"));
    auto *controllerGrid = new QGridLayout(controllerBox);
    controllerGrid->addWidget(new QLabel(tr("Kind")), 0, 0);
    controllerGrid->addWidget(m_kind, 0, 1);
    controllerGrid->addWidget(new QLabel(tr("Formation taxonomy")), 1, 0);
    controllerGrid->addWidget(m_taxonomy, 1, 1);
    controllerGrid->addWidget(m_speedReference, 2, 0, 1, 2);
    controllerGrid->setColumnStretch(0, 1);

    m_groups = boxes;
    auto *left = new QVBoxLayout;
    left->addWidget(controllerBox);
    left->addWidget(boxes[Group::Horizon]);
    left->addWidget(boxes[Group::Initialisation]);
    left->addWidget(boxes[Group::Culling]);
    left->addWidget(boxes[Group::Decentralized]);
    left->addStretch(1);
    auto *right = new QVBoxLayout;
    right->addWidget(boxes[Group::Weights]);
    right->addWidget(boxes[Group::Constraints]);
    right->addWidget(boxes[Group::Model]);
    right->addStretch(1);
    auto *page = new QWidget;
    auto *columns = new QHBoxLayout(page);
    columns->addLayout(left, 1);
    columns->addLayout(right, 1);
    return page;
}

void ControllerSettingsDialog::setSettings(const mission::ControllerSettings &settings)
{
    m_settings = settings;
    fill(settings);
}

void ControllerSettingsDialog::fill(const mission::ControllerSettings &settings)
{
    m_shown = settings;
    m_shownTexts.clear();
    const auto &fields = controllerFields();
    for (std::size_t i = 0; i < fields.size(); ++i) {
        m_shownTexts << shownText(fields[i], settings);
        m_edits[i]->setText(m_shownTexts.back());
    }
    const QSignalBlocker b1(m_kind), b2(m_speedReference), b3(m_culling), b4(m_warmStart);
    m_kind->setCurrentIndex(m_kind->findData(static_cast<int>(settings.kind)));
    m_speedReference->setChecked(settings.problem.speedReference);
    m_culling->setChecked(settings.problem.neighbourCulling);
    m_warmStart->setCurrentText(mission::warmStartName(settings.cgmres.warmStart));
    updateShownFields();
    revalidate();
}

void ControllerSettingsDialog::updateShownFields()
{
    const auto kind = static_cast<mission::ControllerKind>(m_kind->currentData().toInt());
    std::map<Group, bool> groupShown;
    for (const Row &row : m_rows) {
        const bool shown = std::find(row.kinds.begin(), row.kinds.end(), kind) != row.kinds.end();
        for (QWidget *w : row.widgets)
            w->setVisible(shown);
        groupShown[row.group] = groupShown[row.group] || shown;
    }
    for (const auto &[group, box] : m_groups)
        box->setVisible(groupShown[group]);
    // The speed reference is a term of the MPCs' problem (§6.9).
    m_speedReference->setVisible(kind == mission::ControllerKind::CentralizedMpc
                                 || kind == mission::ControllerKind::DecentralizedMpc);
}

void ControllerSettingsDialog::setTaxonomy(Taxonomy taxonomy)
{
    m_taxonomy->setCurrentIndex(m_taxonomy->findData(static_cast<int>(taxonomy)));
}

Taxonomy ControllerSettingsDialog::taxonomy() const
{
    return static_cast<Taxonomy>(m_taxonomy->currentData().toInt());
}

Status ControllerSettingsDialog::validate(const mission::ControllerSettings &settings)
{
    // The built-in mission is valid, so whatever Mission::validate refuses is the controller.
    mission::Mission probe = mission::Mission::builtInDefault();
    probe.controller = settings;
    // The built-in formation is not the one these settings will fly: whether the kind fits the
    // formations (docs/missions.md, Controller) is checked where those are known, at mission load.
    // Every field, of every kind, is still checked.
    probe.controller.kind = mission::ControllerKind::CentralizedMpc;
    Status status = probe.validate(kValidatorSource);
    if (status)
        return status;
    QString field = status.error().where;
    const QString prefix = kValidatorSource + QStringLiteral(": controller.");
    if (field.startsWith(prefix))
        field = field.mid(prefix.size());
    return makeError(field, status.error().what);
}

bool ControllerSettingsDialog::revalidate()
{
    mission::ControllerSettings candidate = m_shown;
    QString error;
    QStringList errorFields; ///< objectNames of the fields to highlight
    const auto &fields = controllerFields();
    for (std::size_t i = 0; i < fields.size() && error.isEmpty(); ++i) {
        const QString text = m_edits[i]->text();
        if (text == m_shownTexts[static_cast<qsizetype>(i)])
            continue; // untouched: keep the exact value, not its rounded display
        const std::optional<double> value = parseNumber(text);
        const double si = value ? *value / fields[i].displayScale : 0.0;
        if (!value) {
            error = tr("%1: not a number: '%2'").arg(fields[i].label, text);
        } else if (fields[i].integer && (std::round(*value) != *value || std::abs(*value) > std::numeric_limits<int>::max())) {
            error = tr("%1: expected an integer, got '%2'").arg(fields[i].label, text);
        } else {
            fields[i].set(candidate, si);
            continue;
        }
        errorFields << fields[i].objectName;
    }
    candidate.kind = static_cast<mission::ControllerKind>(m_kind->currentData().toInt());
    candidate.problem.speedReference = m_speedReference->isChecked();
    candidate.problem.neighbourCulling = m_culling->isChecked();
    if (const auto warm = mission::warmStartFromName(m_warmStart->currentText()))
        candidate.cgmres.warmStart = *warm;

    if (error.isEmpty()) {
        if (Status status = validate(candidate); !status) {
            // Name the field by its label, the reason in the validator's words.
            QString label = status.error().where;
            for (const ControllerField &f : fields) {
                if (f.key != status.error().where)
                    continue;
                if (errorFields.isEmpty())
                    label = f.label;
                errorFields << f.objectName; // all three bias gains share one field
            }
            error = QStringLiteral("%1: %2").arg(label, status.error().what);
        }
    }
    m_error = error;
    m_candidate = candidate;
    markFields(errorFields);
    m_errorLabel->setText(error.isEmpty() ? QString() : tr("Refused: %1").arg(error));
    QPushButton *ok = m_buttons->button(QDialogButtonBox::Ok);
    ok->setEnabled(error.isEmpty());
    ok->setToolTip(error.isEmpty() ? tr("Keep these settings for the next take-off") : tr("Refused: %1").arg(error));
    return error.isEmpty();
}

void ControllerSettingsDialog::markFields(const QStringList &objectNames)
{
    for (QLineEdit *edit : m_edits)
        edit->setStyleSheet(objectNames.contains(edit->objectName()) ? QStringLiteral("QLineEdit { border: 2px solid #c53030; }")
                                                                     : QString());
}

void ControllerSettingsDialog::accept()
{
    if (!revalidate()) {
        qCInfo(lcSettings) << "settings refused:" << m_error;
        return; // the error line says why; the dialog stays open
    }
    m_settings = m_candidate;
    QDialog::accept();
}

} // namespace swarm::ui
