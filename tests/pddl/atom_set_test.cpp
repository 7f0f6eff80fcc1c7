// The grounder's set of reached atoms: each of its three layouts (a bit per atom, packed
// arguments, argument lists) keeps exactly the atoms inserted, and tells new ones apart.
#include <gtest/gtest.h>

#include <random>
#include <set>
#include <vector>

#include "ff_task/atom_set.h"

namespace refinery::pddl::ff_detail {
namespace {

// Inserts random atoms of every predicate and checks membership against std::set.
void checkAgainstStdSet(std::size_t objects, const std::vector<std::size_t>& arities) {
  AtomSet atoms(objects, arities);
  std::set<std::vector<int>> expected;
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> object(0, static_cast<int>(objects) - 1);
  for (int round = 0; round < 4000; ++round) {
    const int pred = round % static_cast<int>(arities.size());
    std::vector<int> key{pred};
    for (std::size_t i = 0; i < arities[pred]; ++i) key.push_back(object(rng));
    const bool fresh = expected.insert(key).second;
    if (round % 2 == 0) {
      EXPECT_EQ(atoms.insert(pred, key.data() + 1), fresh);
    } else {
      EXPECT_EQ(atoms.contains(pred, key.data() + 1), !fresh);
      if (fresh) expected.erase(key);
    }
  }
  for (const auto& key : expected) EXPECT_TRUE(atoms.contains(key[0], key.data() + 1));
  // The largest object ids are kept apart from the smallest ones.
  for (std::size_t p = 0; p < arities.size(); ++p) {
    std::vector<int> high(arities[p], static_cast<int>(objects) - 1);
    std::vector<int> key{static_cast<int>(p)};
    key.insert(key.end(), high.begin(), high.end());
    EXPECT_EQ(atoms.contains(static_cast<int>(p), high.data()), expected.count(key) != 0);
  }
}

TEST(AtomSet, ABitPerAtomForFewObjects) {
  checkAgainstStdSet(40, {0, 1, 2, 3});
}

TEST(AtomSet, PackedArgumentsWhenTheBitsWouldBeTooMany) {
  checkAgainstStdSet(3000, {1, 4});  // 3000^4 atoms: too many bits; 4 x 12 bits pack
}

TEST(AtomSet, ArgumentListsWhenNotEvenPackingFits) {
  checkAgainstStdSet(70000, {2, 5});  // 5 x 17 bits > 64
}

TEST(AtomSet, ANullaryPredicateIsOneAtom) {
  AtomSet atoms(10, {0});
  EXPECT_FALSE(atoms.contains(0, nullptr));
  EXPECT_TRUE(atoms.insert(0, nullptr));
  EXPECT_FALSE(atoms.insert(0, nullptr));
  EXPECT_TRUE(atoms.contains(0, nullptr));
}

}  // namespace
}  // namespace refinery::pddl::ff_detail
