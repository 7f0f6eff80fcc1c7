// Applies an SRDF to a loaded kinematic tree: groups (chains, joints, links, subgroups),
// group states, end effectors, default positions, adjacent and disabled link pairs.
#include <algorithm>
#include <cmath>
#include <set>

#include "refinery/error.h"
#include "robot_model_impl.h"

namespace refinery::detail {

namespace {

class SrdfApplier {
 public:
  SrdfApplier(RobotModel::Impl& impl, const SrdfDocument& srdf) : impl_(impl), srdf_(srdf) {}

  void groups() {
    for (const auto& g : srdf_.groups) {
      for (const auto& other : impl_.groups)
        if (other.name == g.name) fail(g.line, "group '" + g.name + "' is defined twice");
      impl_.groups.push_back(resolve(g, {}));
    }
  }

  void endEffectors() {
    for (std::size_t i = 0; i < srdf_.end_effectors.size(); ++i) {
      const EndEffector& ee = srdf_.end_effectors[i];
      const int line = i < srdf_.end_effector_lines.size() ? srdf_.end_effector_lines[i] : 0;
      const std::string at = "end_effector '" + ee.name + "'";
      if (impl_.link_index.count(ee.parent_link) == 0)
        fail(line, at + ": parent_link '" + ee.parent_link + "' is not a link");
      if (!hasGroup(ee.group)) fail(line, at + ": group '" + ee.group + "' is not defined");
      if (!ee.parent_group.empty() && !hasGroup(ee.parent_group))
        fail(line, at + ": parent_group '" + ee.parent_group + "' is not defined");
      impl_.end_effectors.push_back(ee);
    }
  }

  void groupStates() {
    for (const auto& s : srdf_.group_states) {
      const std::string at = "group_state '" + s.name + "'";
      if (!hasGroup(s.group)) fail(s.line, at + ": group '" + s.group + "' is not defined");
      for (const auto& [joint_name, values] : s.joint_values) {
        const auto it = impl_.joint_index.find(joint_name);
        if (it == impl_.joint_index.end())
          fail(s.line, at + ": joint '" + joint_name + "' is not a joint of the robot");
        const RobotJoint& joint = impl_.joints[static_cast<std::size_t>(it->second)];
        if (joint.first_variable < 0) continue;  // fixed or mimic: nothing to set
        if (static_cast<int>(values.size()) != joint.variable_count)
          fail(s.line, at + ": joint '" + joint_name + "' needs " +
                           std::to_string(joint.variable_count) + " value(s), got " +
                           std::to_string(values.size()));
      }
    }
  }

  void defaults() {
    const auto n = impl_.variable_names.size();
    impl_.default_positions = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(n));
    for (std::size_t v = 0; v < n; ++v) {
      const VariableLimits& l = impl_.limits[v];
      if (l.bounded)
        impl_.default_positions[static_cast<Eigen::Index>(v)] = std::clamp(0.0, l.lower, l.upper);
    }
    for (const auto& joint : impl_.joints)  // identity rotation for floating joints
      if (joint.type == JointType::Floating)
        impl_.default_positions[joint.first_variable + 6] = 1.0;
    for (const auto& s : srdf_.group_states) {
      if (s.name != "default") continue;
      for (const auto& [joint_name, values] : s.joint_values) {
        const RobotJoint& joint =
            impl_.joints[static_cast<std::size_t>(impl_.joint_index.at(joint_name))];
        for (int i = 0; i < joint.variable_count; ++i)
          impl_.default_positions[joint.first_variable + i] = values[static_cast<std::size_t>(i)];
      }
    }
  }

  void collisions(bool use_disabled) {
    const std::size_t n = impl_.links.size();
    impl_.adjacent.assign(n * n, 0);
    impl_.checked.assign(n * n, 1);
    std::vector<std::set<int>> graph(n);
    auto connect = [&](int a, int b) {
      if (a == b) return false;
      const bool added = graph[static_cast<std::size_t>(a)].insert(b).second;
      graph[static_cast<std::size_t>(b)].insert(a);
      return added;
    };
    for (const auto& j : impl_.joints) connect(j.parent_link, j.child_link);
    // Links rigidly joined by fixed joints move as one body.
    std::vector<int> rigid(n);
    for (std::size_t l = 0; l < n; ++l) {
      int r = static_cast<int>(l);
      while (impl_.links[static_cast<std::size_t>(r)].parent_joint >= 0 &&
             impl_.joints[static_cast<std::size_t>(
                              impl_.links[static_cast<std::size_t>(r)].parent_joint)]
                     .type == JointType::Fixed)
        r = impl_
                .joints[static_cast<std::size_t>(
                    impl_.links[static_cast<std::size_t>(r)].parent_joint)]
                .parent_link;
      rigid[l] = r;
    }
    for (std::size_t a = 0; a < n; ++a)
      for (std::size_t b = a + 1; b < n; ++b)
        if (rigid[a] == rigid[b]) connect(static_cast<int>(a), static_cast<int>(b));
    // A link without geometry cannot collide, so its neighbours count as adjacent to each
    // other (repeated, for chains of such links), as MoveIt's setup assistant does.
    for (bool changed = true; changed;) {
      changed = false;
      for (std::size_t l = 0; l < n; ++l) {
        if (!impl_.links[l].collision.empty()) continue;
        const std::vector<int> around(graph[l].begin(), graph[l].end());
        for (std::size_t i = 0; i < around.size(); ++i)
          for (std::size_t k = i + 1; k < around.size(); ++k)
            changed = connect(around[i], around[k]) || changed;
      }
    }
    for (std::size_t a = 0; a < n; ++a) {
      impl_.checked[impl_.pairIndex(static_cast<int>(a), static_cast<int>(a))] = 0;
      for (int b : graph[a]) {
        impl_.adjacent[impl_.pairIndex(static_cast<int>(a), b)] = 1;
        impl_.checked[impl_.pairIndex(static_cast<int>(a), b)] = 0;
      }
    }
    std::set<std::pair<int, int>> disabled;
    for (const auto& p : srdf_.disabled_pairs) {
      const auto a = impl_.link_index.find(p.link1);
      const auto b = impl_.link_index.find(p.link2);
      if (a == impl_.link_index.end() || b == impl_.link_index.end())
        fail(p.line, "disable_collisions " + p.link1 + " / " + p.link2 + ": '" +
                         (a == impl_.link_index.end() ? p.link1 : p.link2) + "' is not a link");
      if (a->second == b->second) continue;
      disabled.insert(std::minmax(a->second, b->second));
    }
    impl_.disabled_pairs = disabled.size();
    if (!use_disabled) return;
    for (const auto& [a, b] : disabled) {
      impl_.checked[impl_.pairIndex(a, b)] = 0;
      impl_.checked[impl_.pairIndex(b, a)] = 0;
    }
  }

 private:
  [[noreturn]] void fail(int line, const std::string& what) const {
    throw ModelError(formatLocation(srdf_.source, line) + ": " + what);
  }

  bool hasGroup(const std::string& name) const {
    return std::any_of(srdf_.groups.begin(), srdf_.groups.end(),
                       [&](const SrdfGroup& g) { return g.name == name; });
  }

  const SrdfGroup* find(const std::string& name) const {
    for (const auto& g : srdf_.groups)
      if (g.name == name) return &g;
    return nullptr;
  }

  int link(const SrdfGroup& g, const std::string& name) const {
    const auto it = impl_.link_index.find(name);
    if (it == impl_.link_index.end())
      fail(g.line, "group '" + g.name + "': '" + name + "' is not a link of the robot");
    return it->second;
  }

  void addJointVariables(int joint, std::vector<int>& out) const {
    const RobotJoint& j = impl_.joints[static_cast<std::size_t>(joint)];
    for (int v = 0; v < j.variable_count; ++v) out.push_back(j.first_variable + v);
  }

  JointGroup resolve(const SrdfGroup& g, std::vector<std::string> stack) const {
    if (std::find(stack.begin(), stack.end(), g.name) != stack.end())
      fail(g.line, "group '" + g.name + "' contains itself through its subgroups");
    stack.push_back(g.name);
    JointGroup out;
    out.name = g.name;
    std::vector<int> vars;
    for (const auto& [base_name, tip_name] : g.chains) {
      const int base = link(g, base_name);
      const int tip = link(g, tip_name);
      std::vector<int> chain;
      int l = tip;
      while (l != base) {
        const int j = impl_.links[static_cast<std::size_t>(l)].parent_joint;
        if (j < 0)
          fail(g.line, "group '" + g.name + "': chain tip_link '" + tip_name +
                           "' is not below base_link '" + base_name + "'");
        chain.push_back(j);
        l = impl_.joints[static_cast<std::size_t>(j)].parent_link;
      }
      for (auto it = chain.rbegin(); it != chain.rend(); ++it) addJointVariables(*it, vars);
      if (out.tip_link.empty()) {
        out.base_link = base_name;
        out.tip_link = tip_name;
      }
    }
    for (const auto& name : g.joints) {
      const auto it = impl_.joint_index.find(name);
      if (it == impl_.joint_index.end())
        fail(g.line, "group '" + g.name + "': '" + name + "' is not a joint of the robot");
      addJointVariables(it->second, vars);
    }
    for (const auto& name : g.links) {
      const int j = impl_.links[static_cast<std::size_t>(link(g, name))].parent_joint;
      if (j >= 0) addJointVariables(j, vars);
    }
    for (const auto& name : g.subgroups) {
      const SrdfGroup* sub = find(name);
      if (sub == nullptr)
        fail(g.line, "group '" + g.name + "': subgroup '" + name + "' is not defined");
      const JointGroup resolved = resolve(*sub, stack);
      vars.insert(vars.end(), resolved.variables.begin(), resolved.variables.end());
    }
    for (int v : vars)
      if (std::find(out.variables.begin(), out.variables.end(), v) == out.variables.end())
        out.variables.push_back(v);
    return out;
  }

  RobotModel::Impl& impl_;
  const SrdfDocument& srdf_;
};

}  // namespace

void applySrdf(RobotModel::Impl& impl, SrdfDocument srdf, const RobotLoadOptions& options) {
  impl.srdf = std::move(srdf);
  SrdfApplier applier(impl, impl.srdf);
  applier.groups();
  applier.endEffectors();
  applier.groupStates();
  applier.defaults();
  applier.collisions(options.use_srdf_disabled_collisions);
}

}  // namespace refinery::detail
