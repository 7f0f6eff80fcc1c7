// RobotModel::load: the URDF's kinematic tree (urdfdom), its collision geometry (meshes via
// mesh_io), then the SRDF (srdf_apply.cpp).
#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <mutex>
#include <sstream>

#include <console_bridge/console.h>
#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>

#include "refinery/error.h"
#include "refinery/mesh_io.h"
#include "refinery/srdf.h"
#include "robot_model_impl.h"

namespace refinery::detail {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kInf = std::numeric_limits<double>::infinity();

// urdfdom reports what is wrong only through console_bridge, whose output handler is
// process-wide; the capture is therefore serialised by a mutex shared by all loads.
class ConsoleCapture : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) errors_.push_back(text);
  }
  std::string joined() const {
    std::string out;
    for (const auto& e : errors_) out += (out.empty() ? "" : "; ") + e;
    // One-line messages: urdfdom sometimes ends or splits its text with newlines.
    std::replace(out.begin(), out.end(), '\n', ' ');
    return out.empty() ? std::string("urdfdom could not parse it") : out;
  }

 private:
  std::vector<std::string> errors_;
};

/// A `<limit velocity=...>`: 0 (urdfdom's value when the attribute is absent) means none.
double readVelocity(const std::string& at, double velocity) {
  if (std::isnan(velocity) || velocity < 0.0)
    throw ModelError(at + ": limit velocity must be a number >= 0 (got " +
                     std::to_string(velocity) + ")");
  return velocity > 0.0 ? velocity : kInf;
}

urdf::ModelInterfaceSharedPtr parseUrdf(const std::string& xml, std::string& error) {
  static std::mutex console_mutex;
  std::lock_guard<std::mutex> lock(console_mutex);
  ConsoleCapture capture;
  console_bridge::useOutputHandler(&capture);
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(xml);
  } catch (const std::exception& e) {
    console_bridge::restorePreviousOutputHandler();
    error = e.what();
    return nullptr;
  }
  console_bridge::restorePreviousOutputHandler();
  if (!model) error = capture.joined();
  return model;
}

Pose toPose(const urdf::Pose& p) {
  Pose pose = Pose::Identity();
  pose.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  Eigen::Quaterniond q(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z);
  pose.linear() = q.normalized().toRotationMatrix();
  return pose;
}

class UrdfLoader {
 public:
  UrdfLoader(const std::filesystem::path& urdf, const RobotLoadOptions& options)
      : file_(urdf.string()), options_(options) {
    const std::filesystem::path dir = std::filesystem::absolute(urdf).parent_path();
    for (std::filesystem::path p = dir;; p = p.parent_path()) {
      bases_.push_back(p);
      if (p == p.parent_path()) break;
    }
    for (const auto& p : options.mesh_search_path) bases_.push_back(p);
  }

  std::unique_ptr<RobotModel::Impl> load(const SrdfDocument& srdf) {
    std::ifstream in(file_, std::ios::binary);
    if (!in) throw ModelError(file_ + ": cannot open URDF file");
    std::ostringstream text;
    text << in.rdbuf();
    readLines(text.str());
    std::string error;
    model_ = parseUrdf(text.str(), error);
    if (!model_) throw ModelError(file_ + ": " + error);
    if (!model_->getRoot()) throw ModelError(file_ + ": URDF has no root link");

    impl_ = std::make_unique<RobotModel::Impl>();
    impl_->name = model_->getName();
    // An SRDF written for another robot would be applied to whatever names happen to match.
    if (!srdf.robot_name.empty() && srdf.robot_name != impl_->name)
      throw ModelError(formatLocation(srdf.source, srdf.robot_line) + ": the SRDF is for robot '" +
                       srdf.robot_name + "' but " + file_ + " describes robot '" + impl_->name +
                       "'");
    const SrdfVirtualJoint* virtual_joint = nullptr;
    if (srdf.virtual_joints.size() > 1)
      throw ModelError(formatLocation(srdf.source, srdf.virtual_joints[1].line) +
                       ": only one virtual_joint is supported");
    if (!srdf.virtual_joints.empty()) virtual_joint = &srdf.virtual_joints.front();
    if (virtual_joint != nullptr) addVirtualJoint(*virtual_joint, srdf.source);
    addLink(*model_->getRoot(), virtual_joint != nullptr ? 0 : -1);
    resolveMimics();
    assignVariables();
    return std::move(impl_);
  }

 private:
  // urdfdom keeps no line numbers; tinyxml2 finds them for messages (best effort).
  void readLines(const std::string& xml) {
    tinyxml2::XMLDocument doc;
    if (doc.Parse(xml.data(), xml.size()) != tinyxml2::XML_SUCCESS) return;
    const tinyxml2::XMLElement* robot = doc.RootElement();
    if (robot == nullptr) return;
    for (const auto* e = robot->FirstChildElement(); e; e = e->NextSiblingElement()) {
      const char* name = e->Attribute("name");
      if (name == nullptr) continue;
      const std::string tag = e->Name();
      if (tag == "link") link_lines_[name] = e->GetLineNum();
      if (tag == "joint") joint_lines_[name] = e->GetLineNum();
    }
  }

  std::string where(const char* kind, const std::string& name) const {
    const auto& lines = std::string(kind) == "link" ? link_lines_ : joint_lines_;
    const auto it = lines.find(name);
    return formatLocation(file_, it == lines.end() ? 0 : it->second) + ": " + kind + " '" + name +
           "'";
  }

  void addVirtualJoint(const SrdfVirtualJoint& vj, const std::string& srdf_file) {
    const std::string at = formatLocation(srdf_file, vj.line) + ": virtual_joint '" + vj.name + "'";
    if (vj.child_link != model_->getRoot()->name)
      throw ModelError(at + ": child_link '" + vj.child_link + "' is not the URDF's root link '" +
                       model_->getRoot()->name + "'");
    if (model_->getLink(vj.parent_frame))
      throw ModelError(at + ": parent_frame '" + vj.parent_frame + "' is already a link");
    if (model_->getJoint(vj.name))
      throw ModelError(at + ": name '" + vj.name + "' is already a URDF joint");
    RobotLink root;
    root.name = vj.parent_frame;
    root.child_joints.push_back(0);
    impl_->link_index[root.name] = 0;
    impl_->links.push_back(root);
    RobotJoint joint;
    joint.name = vj.name;
    joint.type = vj.type == "planar"     ? JointType::Planar
                 : vj.type == "floating" ? JointType::Floating
                                         : JointType::Fixed;
    joint.parent_link = 0;
    impl_->joint_index[joint.name] = 0;
    impl_->joints.push_back(joint);
    mimic_names_.emplace_back();
  }

  void addLink(const urdf::Link& link, int parent_joint) {
    const int index = static_cast<int>(impl_->links.size());
    RobotLink out;
    out.name = link.name;
    out.parent_joint = parent_joint;
    for (const auto& collision : link.collision_array)
      if (collision && collision->geometry) out.collision.push_back(toShape(link.name, *collision));
    impl_->link_index[out.name] = index;
    impl_->links.push_back(std::move(out));
    if (parent_joint >= 0) impl_->joints[static_cast<std::size_t>(parent_joint)].child_link = index;
    for (const auto& child : link.child_joints) {
      const int j = addJoint(*child, index);
      impl_->links[static_cast<std::size_t>(index)].child_joints.push_back(j);
      const auto child_link = model_->getLink(child->child_link_name);
      if (!child_link)
        throw ModelError(where("joint", child->name) + ": child link '" + child->child_link_name +
                         "' does not exist");
      addLink(*child_link, j);
    }
  }

  int addJoint(const urdf::Joint& in, int parent_link) {
    const std::string at = where("joint", in.name);
    RobotJoint j;
    j.name = in.name;
    j.parent_link = parent_link;
    j.origin = toPose(in.parent_to_joint_origin_transform);
    if (!j.origin.matrix().allFinite()) throw ModelError(at + ": origin is not finite");
    switch (in.type) {
      case urdf::Joint::REVOLUTE: j.type = JointType::Revolute; break;
      case urdf::Joint::CONTINUOUS: j.type = JointType::Continuous; break;
      case urdf::Joint::PRISMATIC: j.type = JointType::Prismatic; break;
      case urdf::Joint::PLANAR: j.type = JointType::Planar; break;
      case urdf::Joint::FLOATING: j.type = JointType::Floating; break;
      case urdf::Joint::FIXED: j.type = JointType::Fixed; break;
      default: throw ModelError(at + ": unknown joint type");
    }
    if (j.type != JointType::Fixed && j.type != JointType::Floating) {
      j.axis = Eigen::Vector3d(in.axis.x, in.axis.y, in.axis.z);
      if (!j.axis.allFinite() || j.axis.norm() < 1e-12)
        throw ModelError(at + ": axis must be a non-zero finite vector");
      j.axis.normalize();
    }
    // A fixed joint does not move, so a <mimic> on it (Drake's PR2 has some) means nothing.
    const bool mimics = in.mimic && j.type != JointType::Fixed;
    if (mimics) {
      if (j.type != JointType::Revolute && j.type != JointType::Continuous &&
          j.type != JointType::Prismatic)
        throw ModelError(at + ": only revolute, continuous and prismatic joints can mimic");
      if (!std::isfinite(in.mimic->multiplier) || !std::isfinite(in.mimic->offset))
        throw ModelError(at + ": mimic multiplier and offset must be numbers");
      j.mimic = MimicSpec{-1, in.mimic->multiplier, in.mimic->offset};
    }
    mimic_names_.push_back(mimics ? in.mimic->joint_name : std::string());
    if (j.type == JointType::Revolute || j.type == JointType::Prismatic) {
      if (!in.limits) throw ModelError(at + ": a revolute or prismatic joint needs <limit>");
      const double lo = in.limits->lower;
      const double hi = in.limits->upper;
      if (!std::isfinite(lo) || !std::isfinite(hi))
        throw ModelError(at + ": limit lower/upper must be finite numbers (got " +
                         std::to_string(lo) + ", " + std::to_string(hi) + ")");
      if (lo > hi)
        throw ModelError(at + ": limit lower " + std::to_string(lo) + " exceeds upper " +
                         std::to_string(hi));
      limits_[in.name] = {lo, hi, true};
    }
    if (in.limits) velocities_[in.name] = readVelocity(at, in.limits->velocity);
    const int index = static_cast<int>(impl_->joints.size());
    if (impl_->joint_index.count(j.name) != 0)
      throw ModelError(at + ": name is used twice (the SRDF's virtual_joint has it)");
    impl_->joint_index[j.name] = index;
    impl_->joints.push_back(std::move(j));
    return index;
  }

  PlacedShape toShape(const std::string& link, const urdf::Collision& collision) {
    PlacedShape placed;
    placed.origin = toPose(collision.origin);
    const std::string at = where("link", link);
    const urdf::Geometry& g = *collision.geometry;
    auto positive = [&](double v, const char* what) {
      if (!std::isfinite(v) || v < 0.0)
        throw ModelError(at + ": collision " + what + " must be a non-negative number");
      return v;
    };
    switch (g.type) {
      case urdf::Geometry::SPHERE:
        placed.shape =
            Shape::sphere(positive(static_cast<const urdf::Sphere&>(g).radius, "radius"));
        break;
      case urdf::Geometry::BOX: {
        const auto& d = static_cast<const urdf::Box&>(g).dim;
        placed.shape = Shape::box(positive(d.x, "box size"), positive(d.y, "box size"),
                                  positive(d.z, "box size"));
        break;
      }
      case urdf::Geometry::CYLINDER: {
        const auto& c = static_cast<const urdf::Cylinder&>(g);
        placed.shape = Shape::cylinder(positive(c.radius, "radius"), positive(c.length, "length"));
        break;
      }
      case urdf::Geometry::MESH: {
        const auto& m = static_cast<const urdf::Mesh&>(g);
        const Eigen::Vector3d scale(m.scale.x, m.scale.y, m.scale.z);
        if (!scale.allFinite()) throw ModelError(at + ": mesh scale must be finite");
        placed.shape = Shape::fromMesh(mesh(at, m.filename, scale));
        break;
      }
    }
    return placed;
  }

  std::shared_ptr<const TriangleMesh> mesh(const std::string& at, const std::string& uri,
                                           const Eigen::Vector3d& scale) {
    if (!options_.load_meshes) {
      auto empty = std::make_shared<TriangleMesh>();
      empty->source = uri;
      return empty;
    }
    const MeshResolution found = resolveMeshUri(uri, bases_);
    if (found.file.empty()) {
      std::string folders;
      for (const auto& b : bases_) folders += (folders.empty() ? "" : ", ") + b.string();
      throw ModelError(at + ": mesh '" + uri + "' not found (tried folders: " + folders + ")");
    }
    const std::string key = found.file.string() + "|" + std::to_string(scale.x()) + "," +
                            std::to_string(scale.y()) + "," + std::to_string(scale.z());
    auto& cached = meshes_[key];
    if (!cached) {
      try {
        cached = loadMesh(found.file, scale);
      } catch (const ModelError& e) {
        throw ModelError(at + ": mesh '" + uri + "': " + e.what());
      }
    }
    return cached;
  }

  void resolveMimics() {
    auto& joints = impl_->joints;
    for (std::size_t j = 0; j < joints.size(); ++j) {
      if (!joints[j].mimic) continue;
      const auto it = impl_->joint_index.find(mimic_names_[j]);
      if (it == impl_->joint_index.end())
        throw ModelError(where("joint", joints[j].name) + ": mimics unknown joint '" +
                         mimic_names_[j] + "'");
      const RobotJoint& source = joints[static_cast<std::size_t>(it->second)];
      if (source.type != JointType::Revolute && source.type != JointType::Continuous &&
          source.type != JointType::Prismatic)
        throw ModelError(where("joint", joints[j].name) + ": mimics joint '" + source.name +
                         "', which is not revolute, continuous or prismatic");
      joints[j].mimic->joint = it->second;
    }
  }

  VariableLimits withVelocity(VariableLimits limits, const std::string& joint) const {
    const auto it = velocities_.find(joint);
    if (it != velocities_.end()) limits.max_velocity = it->second;
    return limits;
  }

  void assignVariables() {
    auto& impl = *impl_;
    impl.mimic.assign(impl.joints.size(), {});
    impl.plane_frame.assign(impl.joints.size(), Eigen::Matrix3d::Identity());
    auto addVariable = [&](int joint, const std::string& name, VariableLimits limits) {
      impl.variable_index[name] = static_cast<int>(impl.variable_names.size());
      impl.variable_names.push_back(name);
      impl.limits.push_back(limits);
      impl.variable_joint.push_back(joint);
    };
    for (std::size_t j = 0; j < impl.joints.size(); ++j) {
      RobotJoint& joint = impl.joints[j];
      if (joint.type == JointType::Fixed || joint.mimic) continue;
      const int ji = static_cast<int>(j);
      joint.first_variable = static_cast<int>(impl.variable_names.size());
      switch (joint.type) {
        case JointType::Revolute:
        case JointType::Prismatic:
          joint.variable_count = 1;
          addVariable(ji, joint.name, withVelocity(limits_.at(joint.name), joint.name));
          break;
        case JointType::Continuous:
          joint.variable_count = 1;
          addVariable(ji, joint.name, withVelocity({-kPi, kPi, false}, joint.name));
          break;
        case JointType::Planar: {
          joint.variable_count = 3;
          addVariable(ji, joint.name + "/x", {-kInf, kInf, false});
          addVariable(ji, joint.name + "/y", {-kInf, kInf, false});
          addVariable(ji, joint.name + "/theta", {-kPi, kPi, false});
          impl.plane_frame[j] =
              Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), joint.axis)
                  .toRotationMatrix();
          break;
        }
        case JointType::Floating:
          joint.variable_count = 7;
          for (const char* v : {"trans_x", "trans_y", "trans_z"})
            addVariable(ji, joint.name + "/" + v, {-kInf, kInf, false});
          for (const char* v : {"rot_x", "rot_y", "rot_z", "rot_w"})
            addVariable(ji, joint.name + "/" + v, {-1.0, 1.0, true});
          break;
        case JointType::Fixed: break;
      }
    }
    // Fold chains of mimics onto the variable they finally follow.
    for (std::size_t j = 0; j < impl.joints.size(); ++j) {
      if (!impl.joints[j].mimic) continue;
      RobotModel::Impl::ResolvedMimic r;
      std::size_t at = j;
      for (std::size_t steps = 0; impl.joints[at].mimic; ++steps) {
        if (steps > impl.joints.size())
          throw ModelError(where("joint", impl.joints[j].name) + ": mimic joints form a cycle");
        r.offset = r.multiplier * impl.joints[at].mimic->offset + r.offset;
        r.multiplier *= impl.joints[at].mimic->multiplier;
        at = static_cast<std::size_t>(impl.joints[at].mimic->joint);
      }
      r.variable = impl.joints[at].first_variable;
      impl.mimic[j] = r;
    }
  }

  std::string file_;
  RobotLoadOptions options_;
  std::vector<std::filesystem::path> bases_;
  urdf::ModelInterfaceSharedPtr model_;
  std::unique_ptr<RobotModel::Impl> impl_;
  std::map<std::string, int> link_lines_;
  std::map<std::string, int> joint_lines_;
  std::vector<std::string> mimic_names_;  // per joint, "" when it mimics nothing
  std::map<std::string, VariableLimits> limits_;
  std::map<std::string, double> velocities_;  ///< joint -> URDF velocity limit (+inf: none)
  std::map<std::string, std::shared_ptr<const TriangleMesh>> meshes_;
};

}  // namespace

std::unique_ptr<RobotModel::Impl> loadRobotImpl(const std::filesystem::path& urdf,
                                                const RobotLoadOptions& options) {
  if (std::filesystem::is_directory(urdf))
    throw ModelError(urdf.string() + ": is a folder, not a URDF file");
  if (!std::filesystem::is_regular_file(urdf))
    throw ModelError(urdf.string() + ": URDF file not found");
  SrdfDocument srdf;
  std::filesystem::path srdf_path = options.srdf;
  if (srdf_path.empty()) {
    std::filesystem::path beside = urdf;
    beside.replace_extension(".srdf");
    if (std::filesystem::is_regular_file(beside)) srdf_path = beside;
  } else if (!std::filesystem::is_regular_file(srdf_path)) {
    throw ModelError(srdf_path.string() + ": SRDF file not found (given for " + urdf.string() +
                     ")");
  }
  if (!srdf_path.empty()) srdf = readSrdf(srdf_path);
  auto impl = UrdfLoader(urdf, options).load(srdf);
  impl->urdf_path = urdf;
  impl->srdf_path = srdf_path;
  applySrdf(*impl, std::move(srdf), options);
  return impl;
}

}  // namespace refinery::detail
