#pragma once

#include "formation/Taxonomy.h"
#include "mission/ControllerSettings.h"
#include "settings/ControllerFields.h"
#include "util/Result.h"

#include <QDialog>
#include <QStringList>

#include <map>
#include <vector>

class QCheckBox;
class QComboBox;
class QDialogButtonBox;
class QGroupBox;
class QLabel;
class QLineEdit;

namespace swarm::ui {

/**
 * Every parameter of the formation controller (mission "controller", thesis §4.4) and the
 * formation taxonomy, with units, ranges and what each does. Values are typed freely and checked
 * on every edit by the mission validator itself (Mission::validate on the built-in mission with
 * these settings), so the dialog refuses exactly what a mission file would, with the same
 * reason; OK stays disabled while a value is refused. Everything applies at the next take-off
 * (the main window decides; the dialog says so).
 */
class ControllerSettingsDialog : public QDialog
{
    Q_OBJECT

public:
    explicit ControllerSettingsDialog(QWidget *parent = nullptr);

    void setSettings(const mission::ControllerSettings &settings);
    /// The settings set, or the ones accepted with OK (only values the validator accepted).
    mission::ControllerSettings settings() const { return m_settings; }
    void setTaxonomy(formation::Taxonomy taxonomy);
    formation::Taxonomy taxonomy() const;

    /// The reason the current values are refused, empty when they are accepted.
    QString errorText() const { return m_error; }

    /// The mission validator's verdict on `settings`; Error.where is the field under
    /// "controller." ("cgmres.zeta").
    static Status validate(const mission::ControllerSettings &settings);

    void accept() override;

private:
    QWidget *buildGroups();
    /// Shows `settings` in the fields (not yet accepted).
    void fill(const mission::ControllerSettings &settings);
    /// Parses the fields into candidate settings and validates them; updates the error line,
    /// the highlighted field and the OK button. True when accepted.
    bool revalidate();
    void markFields(const QStringList &objectNames);
    /// Shows the rows and groups of the selected kind only.
    void updateShownFields();

    /// One row of a group: its widgets and the controllers that use it.
    struct Row
    {
        ControllerField::Group group;
        std::vector<mission::ControllerKind> kinds;
        std::vector<QWidget *> widgets;
    };

    mission::ControllerSettings m_settings;  ///< set, or accepted with OK
    mission::ControllerSettings m_candidate; ///< the fields as parsed, valid when m_error is empty
    mission::ControllerSettings m_shown;    ///< what the fields were filled from
    QString m_error;
    std::vector<QLineEdit *> m_edits;       ///< one per controllerFields() entry
    QStringList m_shownTexts;               ///< the text each field was filled with
    QComboBox *m_kind = nullptr;
    QComboBox *m_taxonomy = nullptr;
    QComboBox *m_warmStart = nullptr;
    QCheckBox *m_speedReference = nullptr;
    QCheckBox *m_culling = nullptr;
    std::vector<Row> m_rows;
    std::map<ControllerField::Group, QGroupBox *> m_groups;
    QLabel *m_errorLabel = nullptr;
    QDialogButtonBox *m_buttons = nullptr;
};

} // namespace swarm::ui
