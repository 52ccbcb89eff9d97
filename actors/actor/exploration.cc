#include "actors/actor/exploration.h"

#include <cmath>

namespace lsnav::actors {

double LadderEpsilon(double epsilon, double alpha, int index, int count) {
  if (count <= 1) return epsilon;
  return std::pow(epsilon, 1.0 + alpha * index / (count - 1));
}

}  // namespace lsnav::actors
