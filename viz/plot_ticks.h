#pragma once
// Round axis ticks for the SVG plots (viz/fitness_plot.h, viz/robustness_plot.h).

namespace swarmbt::viz {

/// A round tick spacing for about `target` intervals over `span`: 1, 2 or 5 times 10^k, the
/// one nearest to span / target (on a log scale); 1 for an empty span.
double niceStep(double span, double target);

/// Decimals needed to print multiples of `step` exactly (0 for whole numbers), at most 8.
int decimalsFor(double step);

}  // namespace swarmbt::viz
