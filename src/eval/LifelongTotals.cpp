#include <algorithm>

#include "cndt_octomap/eval/Experiments.h"

namespace cndt::eval {

LifelongTotals lifelongTotals(const LifelongRun& run) {
  LifelongTotals t;
  for (const DepartedObject& d : run.departed) {
    if (d.initial_cells == 0) continue;
    ++t.departed_mapped;
    t.residual_initial += d.initial_cells;
    t.residual_final += d.finalResidual();
    if (d.first_seen_scan < 0) continue;
    ++t.departed_seen;
    if (d.removed_scan < 0) continue;
    ++t.departed_removed;
    t.scans_to_remove.push_back(static_cast<double>(d.scansToRemove()));
  }
  for (const StayingObject& s : run.staying) {
    t.staying_cells += s.initial_cells;
    t.staying_objects += s.initial_cells > 0;
  }
  for (const LifelongScan& c : run.curve) t.false_removed_max = std::max(t.false_removed_max, c.false_removed_cells);
  t.false_removed_final = run.curve.empty() ? 0 : run.curve.back().false_removed_cells;
  for (const ArrivedObject& a : run.arrived) t.arrived_cells += a.cells;
  return t;
}

}  // namespace cndt::eval
