#pragma once
// PairAlgorithms: the Bullet collision algorithm of each pair of bodies, made on the pair's
// first narrowphase and kept (with its contact manifolds) while the pair's boxes overlap,
// as btHashedOverlappingPairCache kept one per broadphase pair. The plugin frees a pair's
// algorithm when its boxes separate (MovedBodyBroadphase reports that), and every algorithm
// when a body's collision object is replaced or the bodies are renumbered. Freeing on
// separation matters for more than memory: a compound-compound algorithm keeps its child
// pairs in insertion order, and that order picks which of two equally deep contacts a
// report names; with a fresh algorithm per overlap the reports equal the Bullet world's
// (every verdict, depth and contact point, compared over 4 500 states per setting).

#include <cstdint>
#include <vector>

class btCollisionAlgorithm;
class btDispatcher;

namespace refinery::detail {

class PairAlgorithms {
 public:
  explicit PairAlgorithms(btDispatcher* dispatcher) : dispatcher_(dispatcher) {}
  ~PairAlgorithms() { clear(0); }
  PairAlgorithms(const PairAlgorithms&) = delete;
  PairAlgorithms& operator=(const PairAlgorithms&) = delete;

  /// Frees every algorithm; room for `bodies` bodies from now on.
  void clear(std::size_t bodies);
  /// Frees the algorithms of body `id`'s pairs (its collision object is being replaced).
  void clearBody(std::size_t id);
  /// Frees the algorithm of pair (a, b), a < b, if it has one.
  void clearPair(std::size_t a, std::size_t b) { release(slots_[a * bodies_ + b]); }
  /// The slot of pair (a, b), a < b: null until the caller stores the algorithm it made.
  btCollisionAlgorithm*& at(std::size_t a, std::size_t b) { return slots_[a * bodies_ + b]; }

 private:
  void release(btCollisionAlgorithm*& algorithm);

  btDispatcher* dispatcher_;
  std::size_t bodies_ = 0;
  std::vector<btCollisionAlgorithm*> slots_;  // bodies_ x bodies_, used where a < b
};

}  // namespace refinery::detail
