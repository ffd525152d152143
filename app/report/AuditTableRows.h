#pragma once

#include "audit/PolicyAudit.h"

#include <QCoreApplication>
#include <QString>

#include <functional>
#include <optional>
#include <vector>

namespace patrol {

// The rows of the audit's table in the studio and the report: a plain-language label, one
// sentence that explains it (docs/audit.md), and the value printed for a policy.
class AuditTableRows
{
    Q_DECLARE_TR_FUNCTIONS(patrol::AuditTableRows)
public:
    struct Row
    {
        QString label;
        QString tooltip;
        std::function<QString(const PolicyAudit &)> value;
    };

    // The feedback loop's two rows only when asked for; four rows per area of `areas` (the first
    // policy's, in file order) and the areas of highest and lowest exposure ratio.
    static std::vector<Row> rows(bool withFeedback, const std::vector<AreaShare> &areas = {});
    // Three decimals; "n/a" for none.
    static QString value(double v);
    static QString value(const std::optional<double> &v);
};

} // namespace patrol
