// SPDX-License-Identifier: MIT
// How many random cases a property test runs: all of them, or a quarter when CSPACE_QUICK is
// set (`scripts/test --quick`, the everyday loop). CI and `scripts/test` run them all.
#pragma once

#include <cstdlib>

namespace cspace::test {

/// `n` random cases, or n / 4 (at least 1) under CSPACE_QUICK.
inline int trials(int n) {
  const char* quick = std::getenv("CSPACE_QUICK");
  if (quick == nullptr || *quick == '\0' || *quick == '0') return n;
  return n / 4 > 0 ? n / 4 : 1;
}

}  // namespace cspace::test
