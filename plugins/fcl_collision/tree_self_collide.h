#pragma once
// treeSelfCollide: DynamicAABBTreeCollisionManager::collide(cdata, callback) re-written here,
// visiting the same leaf pairs in the same order, the same way round, and stopping at the
// same point.
//
// Why: FCL's recursion lives in libfcl, so each of the thousands of node pairs a query of
// the real PR2 visits costs a call to AABB::overlap (15 % of an arm check in perf) and the
// recursion itself another 10-12 %. Written as a template here, the box test is inlined and
// the callback is called directly. Only how the recursion is compiled changes: the order of
// the leaf pairs, which FCL object is first (fcl::collide's result depends on it) and which
// pair ends the query are FCL's, so the verdicts, depths and contact points are too.
// AABB::size(), which picks the side to descend, is inlined as well, as FCL's own
// expression, (max_ - min_).squaredNorm(): the same Eigen code and no fast-math, so the same
// rounding and the same side in a near-tie.
//
// Mirrors fcl/broadphase/broadphase_dynamic_AABB_tree-inl.h (FCL 0.6 and 0.7):
// selfCollisionRecurse and the two-node collisionRecurse.

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>

namespace refinery::detail {

using FclTreeNode = fcl::DynamicAABBTreeCollisionManagerd::DynamicAABBNode;

/// fcl::AABB::overlap, inlined: the same six comparisons.
inline bool fclBoxesOverlap(const fcl::AABBd& a, const fcl::AABBd& b) {
  return !(a.min_[0] > b.max_[0] || a.min_[1] > b.max_[1] || a.min_[2] > b.max_[2] ||
           a.max_[0] < b.min_[0] || a.max_[1] < b.min_[1] || a.max_[2] < b.min_[2]);
}

/// fcl::AABB::size, inlined.
inline double fclBoxSize(const fcl::AABBd& box) {
  return (box.max_ - box.min_).squaredNorm();
}

/// collisionRecurse(root1, root2): visit(o1, o2) for the leaf pairs of two subtrees whose
/// boxes overlap; true when visit asked to stop.
template <class Visit>
bool treeCollide(const FclTreeNode* n1, const FclTreeNode* n2, Visit& visit) {
  if (!fclBoxesOverlap(n1->bv, n2->bv)) return false;
  const bool leaf1 = n1->isLeaf();
  const bool leaf2 = n2->isLeaf();
  if (leaf1 && leaf2)
    return visit(static_cast<fcl::CollisionObjectd*>(n1->data),
                 static_cast<fcl::CollisionObjectd*>(n2->data));
  if (leaf2 || (!leaf1 && fclBoxSize(n1->bv) > fclBoxSize(n2->bv)))
    return treeCollide(n1->children[0], n2, visit) || treeCollide(n1->children[1], n2, visit);
  return treeCollide(n1, n2->children[0], visit) || treeCollide(n1, n2->children[1], visit);
}

/// selfCollisionRecurse(root): every pair of leaves under `root` whose boxes overlap.
template <class Visit>
bool treeSelfCollide(const FclTreeNode* root, Visit& visit) {
  if (root == nullptr || root->isLeaf()) return false;
  return treeSelfCollide(root->children[0], visit) || treeSelfCollide(root->children[1], visit) ||
         treeCollide(root->children[0], root->children[1], visit);
}

}  // namespace refinery::detail
