// What radbias-throughput reports: the table of the steps and the sustained
// rate on stdout, every figure of every step as JSON (--json).
#pragma once

#include <optional>
#include <vector>

#include "../common/plot_batcher.h"
#include "args.h"
#include "radbias/result.h"
#include "steps.h"

namespace radbias::tools::throughput {

// One row per step.
void print_table(const std::vector<StepResult>& results);

// The sustained rate (sustained_rate) and what the marks of the table mean.
void print_sustained(const Args& args, const std::optional<double>& sustained);

// The run's settings and every step to args.json_path.
radbias::Result<bool> write_json(const Args& args, const std::vector<StepResult>& results,
                                 const std::optional<double>& sustained, int ack_every,
                                 const radbias::tools::PlotBatcher& batcher);

}  // namespace radbias::tools::throughput
