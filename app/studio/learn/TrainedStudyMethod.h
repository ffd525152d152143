#pragma once

#include "eval/PatrolCountStudy.h"

namespace patrol {
struct RunSummary;
}

namespace patrol::studio {

// A trained run of the project as a method of the patrol count study (the Patrol Count dock).
// It runs only at the N it was trained for: the network's input is D = N + 2·(2L+1)² and
// TrainedPolicy checks N, L, D and T against the checkpoint, so a shared VDPPO/IPPO actor cannot
// be fed another N (the MAPPO/VDPPO critics are not needed to evaluate). The study's start mode is
// used; actions are sampled, as patrol evaluate and patrol study --policy do, and the routes are
// the 50 post-step nodes (model-spec §6.1). Name: "VDPPO L=1 N=3 (20261217-101500)".
// Kept under app/studio/learn/: it pulls in libtorch's headers.
StudyMethod trainedStudyMethod(const RunSummary &run);

} // namespace patrol::studio
