#include "pair_algorithms.h"

#include <btBulletCollisionCommon.h>

namespace refinery::detail {

void PairAlgorithms::clear(std::size_t bodies) {
  for (btCollisionAlgorithm*& algorithm : slots_) release(algorithm);
  bodies_ = bodies;
  slots_.assign(bodies * bodies, nullptr);
}

void PairAlgorithms::clearBody(std::size_t id) {
  if (id >= bodies_) return;
  for (std::size_t other = 0; other < bodies_; ++other) {
    release(slots_[id * bodies_ + other]);
    release(slots_[other * bodies_ + id]);
  }
}

void PairAlgorithms::release(btCollisionAlgorithm*& algorithm) {
  if (algorithm == nullptr) return;
  // As btHashedOverlappingPairCache::cleanOverlappingPair frees a pair's algorithm: the
  // dispatcher's pool allocated it, so it is destroyed in place and handed back.
  algorithm->~btCollisionAlgorithm();
  dispatcher_->freeCollisionAlgorithm(algorithm);
  algorithm = nullptr;
}

}  // namespace refinery::detail
