// Sections 7 and 8: formation deviation and the speed reference variant (§6.8/§6.9).

#include "report/Figures.h"
#include "report/Html.h"
#include "report/RunSections.h"

namespace swarm::report {

ReportSection deviationSection(const RunData &run)
{
    ReportSection s{QStringLiteral("deviation"), QStringLiteral("7. Formation deviation (§6.2)"), {}};
    if (auto figure = deviationFigure(run))
        s.addFigure(*figure);
    else
        s.addHtml(html::unavailable(run.sampleCount() == 0 ? QStringLiteral("the samples table has no rows for this run")
                                                           : QStringLiteral("no drone was airborne")));
    return s;
}

ReportSection speedReferenceSection(const RunData &run)
{
    ReportSection s{QStringLiteral("speed-reference"), QStringLiteral("8. Speed reference (§6.8, §6.9)"), {}};
    const auto &found = run.parameters.speedReference;
    if (!found) {
        QString why = run.parameters.parseError.isEmpty()
            ? QStringLiteral("parameters_json names no speed-reference setting (looked for %1 at any depth)")
                  .arg(RunParameters::speedReferenceKeys().join(QStringLiteral(", ")))
            : QStringLiteral("parameters_json is %1").arg(run.parameters.parseError);
        s.addHtml(html::unavailable(why));
        return s;
    }
    s.addHtml(html::paragraph(QStringLiteral(
        "This run flew %1: parameters_json has %2 = %3. %4 The effect of the variant on the formation shows in a "
        "comparison with a run of the other variant: swarmstation-cli report --run %5 --compare <other run> "
        "overlays their formation deviations.")
                                  .arg(speedReferenceVariant(found), found->path,
                                       found->value ? QStringLiteral("true") : QStringLiteral("false"),
                                       found->value ? QStringLiteral("The MPC tracked the velocity reference and moved the "
                                                                     "position reference along it over the horizon.")
                                                    : QStringLiteral("The MPC tracked position and yaw and drove the velocity "
                                                                     "to zero."))
                                  .arg(run.run.id)));
    return s;
}

} // namespace swarm::report
