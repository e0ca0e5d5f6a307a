// `skid-sim tune SCENARIO_FILE... --controller C [--mode paper|firmware] [--evals N] [--seed S] [--box KEY=LO:HI]...
// [--joint mean|max|ratio] [--threads T] [--global-share F] [--no-gain-checks] [--w-saturation W] [--w-effort W]
// [--w-margin W] [--out FILE] [--quiet]`: the gains of one
// controller searched over the scenarios (sim_host/tune/tune.hpp, docs/tuning.md), written as a gains file that
// `skid-sim run SCENARIO --gains FILE` reads.
#pragma once

namespace skid::sim {

/// Returns the process exit code: 0, 1 (cannot write), 2 (usage or a bad scenario).
int tune_command(int argc, char** argv);

}  // namespace skid::sim
