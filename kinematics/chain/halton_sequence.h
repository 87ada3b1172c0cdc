// The Halton low-discrepancy sequence: deterministic, evenly spread samples of [0, 1)^d (the seeds of
// the numerical IK, the placement search's global stage).
#pragma once

namespace surfcap {

/// Coordinate `base` (a prime; one per dimension) of the i-th Halton point: the radical inverse of i.
inline double Halton(int i, int base) {
  double f = 1, r = 0;
  for (int n = i; n > 0; n /= base) {
    f /= base;
    r += f * (n % base);
  }
  return r;
}

}  // namespace surfcap
