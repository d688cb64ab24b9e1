// Linked into the tests and scenes of a build configured with
// -DSPH_TRAP_FP_EXCEPTIONS=ON (tools/dev test --fp-trap): before main(), it
// makes an invalid operation (0/0, sqrt(-1), inf - inf), a division by zero
// or an overflow raise SIGFPE instead of quietly producing NaN or Inf, so the
// first such operation stops the program where it happens. Threads started
// later (OpenMP's pool) inherit the setting.

#include <fenv.h>

#include <cstdio>
#include <cstdlib>

namespace {

struct TrapFloatingPointExceptions {
  TrapFloatingPointExceptions() {
    if (feenableexcept(FE_INVALID | FE_DIVBYZERO | FE_OVERFLOW) == -1) {
      std::fprintf(stderr, "cannot trap floating-point exceptions on this platform\n");
      std::exit(1);
    }
  }
};

const TrapFloatingPointExceptions trap;

}  // namespace
