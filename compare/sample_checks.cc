#include "compare/sample_checks.h"

namespace swellcheck::compare
{
  std::vector<Check> sample_checks(const double solid_fraction, const double coordination)
  {
    std::vector<Check> checks;
    checks.push_back(make_check(
      "sample.coordination", coordination, paper::coordination, 0.2, ToleranceKind::absolute,
      "Bonds per disk times 2 (2 N_bonds / N). The paper gives ~3.8, one decimal; 0.2 spans "
      "the coordination of frictional 2D packings between compaction friction 0.05 and 0.1 "
      "(3.83 and 3.69 measured on 1133 disks)."));
    Check fraction = make_check(
      "sample.solid_fraction", solid_fraction, paper::solid_fraction, 0.02, ToleranceKind::absolute,
      "Advisory, not in the verdict: the paper's 0.89 cannot be reached with its own diameters "
      "(uniform in [D_min, 1.2 D_min]). Measured on 1133 disks: a disordered packing jams at "
      "0.84 (compaction friction 0.1) to 0.856 (frictionless); an annealed, nearly single "
      "hexagonal crystal reaches 0.865-0.868 and no more (the same procedure gives 0.9067 for "
      "equal disks, 0.884 for D_max/D_min = 1.1); 0.89 needs D_max/D_min <= 1.05. A crystal "
      "would also make cracks follow lattice planes, so the disordered sample is kept.");
    fraction.advisory = true;
    checks.push_back(fraction);
    return checks;
  }
} // namespace swellcheck::compare
