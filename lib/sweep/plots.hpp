#pragma once
// Box plots of a sweep (docs/contracts.md#sweep-outputs): per axis that is not a seed, one PNG
// with a panel per figure, a box per axis value (random axes: 8 equal bins) and base scenario;
// and runs.png, a box per base scenario over all its runs. Internal to lib/sweep.

#include <filesystem>
#include <vector>

#include "sweep/sweep_file.hpp"
#include "sweep/table.hpp"

namespace tss::sweep {

std::vector<std::filesystem::path> write_box_plots(const SweepSpec& spec, const std::vector<Table::Kept>& runs,
                                                   const std::filesystem::path& dir);

}  // namespace tss::sweep
