#pragma once

#include "Trainer.h"

#include <QStringList>

namespace patrol {

// The training flags of `patrol train` (--cells, --out, --algo, --preset, --agents, --los, --init,
// --nu, --alpha, --eta, --env-steps, --episodes, --epochs, --lr, --eval-every, --checkpoint-every,
// --set KEY=JSON, --seed, --threads, --thread-split, --resume) read into TrainerSettings. The one
// reader of those flags: `patrol train`, `patrol bench train` and the sweeps' runs all call it.
// Throws PatrolError naming the flag. `requireOut` = false lets a caller go without --out.
TrainerSettings trainerSettingsFromArguments(const QStringList &arguments, bool requireOut);

} // namespace patrol
