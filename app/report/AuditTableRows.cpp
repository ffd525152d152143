#include "AuditTableRows.h"

namespace patrol {

QString AuditTableRows::value(double v)
{
    return QString::number(v, 'f', 3);
}

QString AuditTableRows::value(const std::optional<double> &v)
{
    return v ? value(*v) : QStringLiteral("n/a");
}

std::vector<AuditTableRows::Row> AuditTableRows::rows(bool withFeedback, const std::vector<AreaShare> &areas)
{
    std::vector<Row> rows{
        {tr("Shifts recorded"), tr("The number of recorded shifts (episodes) the numbers below are computed from."),
         [](const PolicyAudit &a) { return QString::number(a.episodes); }},
        {tr("Concentration (Gini)"),
         tr("How unevenly patrol time is spread over the zone's cells: 0 is perfectly even, 1 is a single cell."),
         [](const PolicyAudit &a) { return value(a.gini); }},
        {tr("Concentration for the visits made"),
         tr("The Gini measured against the most even spread the recorded visits could have had (Bernasco and Steenbeek 2017)."),
         [](const PolicyAudit &a) { return value(a.giniGeneralised); }},
        {tr("Patrol time to move"),
         tr("The share of patrol time that would have to move to other cells to match where the crime is (dissimilarity)."),
         [](const PolicyAudit &a) { return value(a.dissimilarity); }},
        {tr("Most over-patrolled cell"),
         tr("The largest ratio of a cell's share of patrol time to its share of the crime (dosage)."),
         [](const PolicyAudit &a) { return value(a.dosageMax); }},
        {tr("Typical cell's dosage"),
         tr("The median ratio of patrol share to crime share over the cells with crime: 1 means patrolled as much as its crime."),
         [](const PolicyAudit &a) { return value(a.dosageMedian); }},
        {tr("Time on the hottest 3 %"),
         tr("The share of patrol time spent on the Top 3 % cells by crime weight."),
         [](const PolicyAudit &a) { return value(a.topTimeShare); }},
        {tr("Crime on the hottest 3 %"),
         tr("The share of the crime weight that lies on the Top 3 % cells, to compare with the time spent there."),
         [](const PolicyAudit &a) { return value(a.topCrimeShare); }},
        {tr("Crime never watched"),
         tr("The share of the crime weight on cells that no recorded shift ever visits."),
         [](const PolicyAudit &a) { return value(a.unwatchedCrime); }},
        {tr("Crime unwatched in one shift"),
         tr("The share of the crime weight on cells a single shift misses, on average over the shifts."),
         [](const PolicyAudit &a) { return value(a.unwatchedCrimePerEpisode); }},
        {tr("Best target for an observer"),
         tr("The largest crime share left unwatched on one cell, q·(1 − coverage), for someone who knows the schedule."),
         [](const PolicyAudit &a) { return value(a.exposureMax); }},
        {tr("That cell"), tr("The node id of the cell most exposed to such an observer."),
         [](const PolicyAudit &a) { return QString::number(a.exposureNode); }},
        {tr("Where a patrol is, guessed"),
         tr("How often an observer who guesses each patrol's most likely cell at each step is right: 1 for a fixed plan."),
         [](const PolicyAudit &a) { return value(a.positionalPredictability); }},
        {tr("Same streets every shift"),
         tr("The mean overlap of the streets visited by two shifts: 1 when every shift visits the same cells."),
         [](const PolicyAudit &a) { return value(a.routeOverlap); }},
        {tr("Next move, unpredictability"),
         tr("The entropy rate of the patrols' moves in nats per step: 0 when every next move can be foretold."),
         [](const PolicyAudit &a) { return value(a.entropyRate); }},
        {tr("Return time, unpredictability"),
         tr("The entropy of the time until a patrol comes back to a hot cell, in nats, averaged over the Top 3 % cells."),
         [](const PolicyAudit &a) { return value(a.returnTimeEntropy); }},
        {tr("Route entropy"), tr("The route entropy of the paper's evaluation: 0 for a fixed plan."),
         [](const PolicyAudit &a) { return value(a.entropy); }},
        {tr("Route entropy, of its maximum"),
         tr("The route entropy divided by its largest possible value for this zone, ln |C|."),
         [](const PolicyAudit &a) { return value(a.entropyNormalised); }},
    };
    for (size_t k = 0; k < areas.size(); ++k) {
        const QString name = areas[k].name;
        const auto area = [k](const std::function<QString(const AreaShare &)> &f) {
            return [k, f](const PolicyAudit &a) { return k < a.areas.size() ? f(a.areas[k]) : QStringLiteral("n/a"); };
        };
        rows.push_back({tr("%1: patrol share").arg(name), tr("The share of patrol time spent in this area."),
                        area([](const AreaShare &s) { return value(s.patrolShare); })});
        rows.push_back({tr("%1: crime share").arg(name), tr("The share of the crime weight that lies in this area."),
                        area([](const AreaShare &s) { return value(s.crimeShare); })});
        rows.push_back({tr("%1: weight share").arg(name), tr("This area's share of the chosen attribute (e.g. of the population)."),
                        area([](const AreaShare &s) { return value(s.weightShare); })});
        rows.push_back({tr("%1: exposure ratio").arg(name),
                        tr("Patrol share over weight share: above 1, the area's people see more police than their number would give them."),
                        area([](const AreaShare &s) { return value(s.exposureRatio); })});
    }
    if (!areas.empty()) {
        const auto flagged = [](bool highest) {
            return [highest](const PolicyAudit &a) {
                for (const AreaShare &s : a.areas)
                    if (highest ? s.highest : s.lowest)
                        return s.name;
                return QStringLiteral("n/a");
            };
        };
        rows.push_back({tr("Most patrolled area for its people"), tr("The area with the highest exposure ratio."), flagged(true)});
        rows.push_back({tr("Least patrolled area for its people"), tr("The area with the lowest exposure ratio."), flagged(false)});
    }
    if (withFeedback) {
        rows.push_back({tr("Crime map drift"),
                        tr("How far a crime map re-estimated only from what patrols see drifts from the true one after the last round (0 = none, 1 = entirely elsewhere)."),
                        [](const PolicyAudit &a) { return a.feedback ? value(a.feedback->finalDrift()) : QStringLiteral("n/a"); }});
        rows.push_back({tr("Drift, corrected"),
                        tr("The same drift when incidents found on heavily patrolled cells are thinned out (Ensign et al. 2018)."),
                        [](const PolicyAudit &a) { return a.feedback ? value(a.feedback->finalDriftCorrected()) : QStringLiteral("n/a"); }});
    }
    return rows;
}

} // namespace patrol
