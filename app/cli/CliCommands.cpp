#include "CliCommands.h"

#include "AuditCommand.h"
#include "BenchCommand.h"
#include "EvaluateCommand.h"
#include "GridCommand.h"
#include "PlanCommand.h"
#include "ReportCommand.h"
#include "StudyCommand.h"
#include "SynthCommand.h"
#include "TraceCommand.h"
#include "TrainCommand.h"

namespace patrol::cli {

// One line per sub-command; keep the order of `patrol --help`.
std::vector<CommandFactory> commandFactories()
{
    return {
        [] { return std::make_unique<GridCommand>(); },
        [] { return std::make_unique<TrainCommand>(); },
        [] { return std::make_unique<EvaluateCommand>(); },
        [] { return std::make_unique<PlanCommand>(); },
        [] { return std::make_unique<TraceCommand>(); },
        [] { return std::make_unique<StudyCommand>(); },
        [] { return std::make_unique<AuditCommand>(); },
        [] { return std::make_unique<SynthCommand>(); },
        [] { return std::make_unique<ReportCommand>(); },
        [] { return std::make_unique<BenchCommand>(); },
    };
}

} // namespace patrol::cli
