#pragma once

#include "plan/RandomisedPlanner.h"

#include <QWidget>

class QCheckBox;
class QDoubleSpinBox;

namespace patrol::studio {

// The randomised planner's controls as the Evaluation, Audit and Patrol Count docks show them: a
// check box and the target coverage (0.50–1.00, step 0.05, default 0.95) on one flowing row that
// wraps rather than widens a narrow dock. Object names are `<prefix>Randomised` and `<prefix>Target`.
class RandomisedPlannerControls : public QWidget
{
    Q_OBJECT
public:
    RandomisedPlannerControls(const QString &objectPrefix, const QString &checkToolTip, const QString &targetLabel, QWidget *parent = nullptr);

    QCheckBox *checkBox() const { return m_check; }
    QDoubleSpinBox *targetSpin() const { return m_target; }

    // The planner's settings in the studio: a modest pool (20 s), so that the mix is ready in
    // seconds, not the CLI's minute.
    static RandomisedPlanConfig studioConfig();

private:
    QCheckBox *m_check = nullptr;
    QDoubleSpinBox *m_target = nullptr;
};

} // namespace patrol::studio
