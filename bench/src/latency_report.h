// SPDX-License-Identifier: BSD-3-Clause
// What the latency benchmarks share: percentiles, and the report of a component against a relay
// that does no work over the same hops.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace rugbot_bench {

/** @brief The p-quantile (0..1) of `v`, NaN when empty. */
inline double percentile(std::vector<double> v, double p) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(p * (v.size() - 1))];
}

/**
 * @brief Prints median and p99 [us] of `component` and `relay` (of `count` sent) and their ratio.
 * @return whether the component's p99 is under `target_p99` [us] with 99 % of its answers back.
 */
inline bool reportAgainstRelay(const char* name, const std::vector<double>& component,
                               const std::vector<double>& relay, int count, double target_p99) {
  const double c50 = percentile(component, 0.5), c99 = percentile(component, 0.99);
  const double r50 = percentile(relay, 0.5), r99 = percentile(relay, 0.99);
  std::printf("  %-10s %zu of %d back  median %7.1f us  p99 %7.1f us  (target p99 %.0f us: %.1fx under)\n", name,
              component.size(), count, c50, c99, target_p99, target_p99 / c99);
  std::printf("  %-10s %zu of %d back  median %7.1f us  p99 %7.1f us  (two hops, no work)\n", "relay", relay.size(),
              count, r50, r99);
  std::printf("  ratio %s / relay: median %.2f  p99 %.2f\n", name, c50 / r50, c99 / r99);
  return c99 < target_p99 && component.size() >= static_cast<std::size_t>(0.99 * count);
}

}  // namespace rugbot_bench
