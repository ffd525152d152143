#pragma once

#include "CliCommand.h"

#include "audit/PolicyAudit.h"

#include <vector>

namespace patrol::cli {

// `patrol audit`: over-policing and predictability of recorded patrols (`patrol evaluate --runs`
// files), one column per policy, with optional areas and the feedback loop.
class AuditCommand : public CliCommand
{
public:
    QString name() const override { return QStringLiteral("audit"); }
    QString summary() const override { return QStringLiteral("Audit recorded patrols: concentration, mismatch with crime, predictability, areas"); }
    int run(const QStringList &arguments) override;

    static QString usage();
    // The printed table: one row per number, one column per policy; format md, csv or latex.
    static QString formatTable(const std::vector<PolicyAudit> &audits, const QString &format);
};

} // namespace patrol::cli
