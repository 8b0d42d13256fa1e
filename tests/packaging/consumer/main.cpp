// A user project built against the installed acyclic package.
#include <acyclic/core/rng.hpp>
#include <cstdio>

int main() {
  acyclic::Rng rng(42);
  const double u = rng.uniform();
  std::printf("acyclic consumer: uniform draw %.6f\n", u);
  return (u >= 0.0 && u < 1.0) ? 0 : 1;
}
