// SRDF reading and writing with tinyxml2.
#include "refinery/srdf.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include <tinyxml2.h>

#include "refinery/error.h"

namespace refinery {

namespace {

using tinyxml2::XMLElement;

class SrdfReader {
 public:
  explicit SrdfReader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const XMLElement& element, const std::string& what) const {
    throw ModelError(formatLocation(source_, element.GetLineNum()) + ": <" + element.Name() +
                     ">: " + what);
  }

  std::string required(const XMLElement& element, const char* attribute) const {
    const char* value = element.Attribute(attribute);
    if (value == nullptr || *value == '\0')
      fail(element, std::string("missing attribute '") + attribute + "'");
    return value;
  }

  std::string optional(const XMLElement& element, const char* attribute) const {
    const char* value = element.Attribute(attribute);
    return value == nullptr ? std::string() : std::string(value);
  }

  SrdfGroup group(const XMLElement& element) const {
    SrdfGroup g;
    g.name = required(element, "name");
    g.line = element.GetLineNum();
    for (const XMLElement* c = element.FirstChildElement(); c; c = c->NextSiblingElement()) {
      const std::string tag = c->Name();
      if (tag == "chain") {
        g.chains.emplace_back(required(*c, "base_link"), required(*c, "tip_link"));
      } else if (tag == "joint") {
        g.joints.push_back(required(*c, "name"));
      } else if (tag == "link") {
        g.links.push_back(required(*c, "name"));
      } else if (tag == "group") {
        g.subgroups.push_back(required(*c, "name"));
      } else {
        fail(*c,
             "unknown element in group '" + g.name + "' (expected chain, joint, link or group)");
      }
    }
    return g;
  }

  SrdfGroupState groupState(const XMLElement& element) const {
    SrdfGroupState s;
    s.name = required(element, "name");
    s.group = required(element, "group");
    s.line = element.GetLineNum();
    for (const XMLElement* c = element.FirstChildElement("joint"); c;
         c = c->NextSiblingElement("joint")) {
      std::istringstream in(required(*c, "value"));
      std::vector<double> values;
      std::string token;
      while (in >> token) {
        try {
          std::size_t used = 0;
          values.push_back(std::stod(token, &used));
          if (used != token.size() || !std::isfinite(values.back()))
            throw std::invalid_argument(token);
        } catch (const std::exception&) {
          fail(*c, "group_state '" + s.name + "': value '" + token + "' is not a finite number");
        }
      }
      if (values.empty()) fail(*c, "group_state '" + s.name + "': empty value");
      s.joint_values.emplace_back(required(*c, "name"), std::move(values));
    }
    return s;
  }

 private:
  std::string source_;
};

}  // namespace

SrdfDocument parseSrdf(const std::string& xml, const std::string& source) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.data(), xml.size()) != tinyxml2::XML_SUCCESS)
    throw ModelError(formatLocation(source, doc.ErrorLineNum()) +
                     ": malformed SRDF XML: " + doc.ErrorStr());
  const XMLElement* root = doc.RootElement();
  if (root == nullptr || std::string(root->Name()) != "robot")
    throw ModelError(source + ": SRDF must have a <robot> root element");
  SrdfReader reader(source);
  SrdfDocument out;
  out.source = source;
  out.robot_name = reader.optional(*root, "name");
  out.robot_line = root->GetLineNum();
  for (const XMLElement* e = root->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const std::string tag = e->Name();
    if (tag == "group") {
      out.groups.push_back(reader.group(*e));
    } else if (tag == "group_state") {
      out.group_states.push_back(reader.groupState(*e));
    } else if (tag == "end_effector") {
      EndEffector ee;
      ee.name = reader.required(*e, "name");
      ee.parent_link = reader.required(*e, "parent_link");
      ee.group = reader.required(*e, "group");
      ee.parent_group = reader.optional(*e, "parent_group");
      out.end_effectors.push_back(ee);
      out.end_effector_lines.resize(out.end_effectors.size() - 1);
      out.end_effector_lines.push_back(e->GetLineNum());
    } else if (tag == "virtual_joint") {
      SrdfVirtualJoint vj;
      vj.name = reader.required(*e, "name");
      vj.type = reader.required(*e, "type");
      vj.parent_frame = reader.required(*e, "parent_frame");
      vj.child_link = reader.required(*e, "child_link");
      vj.line = e->GetLineNum();
      if (vj.type != "fixed" && vj.type != "planar" && vj.type != "floating")
        reader.fail(*e, "virtual_joint '" + vj.name + "': type '" + vj.type +
                            "' (expected fixed, planar or floating)");
      out.virtual_joints.push_back(vj);
    } else if (tag == "passive_joint") {
      out.passive_joints.push_back(reader.required(*e, "name"));
    } else if (tag == "disable_collisions") {
      out.disabled_pairs.push_back({reader.required(*e, "link1"), reader.required(*e, "link2"),
                                    reader.optional(*e, "reason"), e->GetLineNum()});
    }
    // Other elements (link_sphere_approximation, enable_collisions, ...) are not used.
  }
  return out;
}

SrdfDocument readSrdf(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ModelError(file.string() + ": cannot open SRDF file");
  std::ostringstream text;
  text << in.rdbuf();
  return parseSrdf(text.str(), file.string());
}

std::string toSrdfXml(const SrdfDocument& d) {
  tinyxml2::XMLDocument doc;
  doc.InsertEndChild(doc.NewDeclaration());
  XMLElement* root = doc.NewElement("robot");
  root->SetAttribute("name", d.robot_name.c_str());
  doc.InsertEndChild(root);
  auto add = [&](const char* tag) {
    XMLElement* e = doc.NewElement(tag);
    root->InsertEndChild(e);
    return e;
  };
  for (const auto& g : d.groups) {
    XMLElement* e = add("group");
    e->SetAttribute("name", g.name.c_str());
    auto child = [&](const char* tag) {
      XMLElement* c = doc.NewElement(tag);
      e->InsertEndChild(c);
      return c;
    };
    for (const auto& l : g.links) child("link")->SetAttribute("name", l.c_str());
    for (const auto& j : g.joints) child("joint")->SetAttribute("name", j.c_str());
    for (const auto& [base, tip] : g.chains) {
      XMLElement* c = child("chain");
      c->SetAttribute("base_link", base.c_str());
      c->SetAttribute("tip_link", tip.c_str());
    }
    for (const auto& s : g.subgroups) child("group")->SetAttribute("name", s.c_str());
  }
  for (const auto& s : d.group_states) {
    XMLElement* e = add("group_state");
    e->SetAttribute("name", s.name.c_str());
    e->SetAttribute("group", s.group.c_str());
    for (const auto& [joint, values] : s.joint_values) {
      XMLElement* c = doc.NewElement("joint");
      c->SetAttribute("name", joint.c_str());
      std::ostringstream v;
      v.precision(17);
      for (std::size_t i = 0; i < values.size(); ++i) v << (i ? " " : "") << values[i];
      c->SetAttribute("value", v.str().c_str());
      e->InsertEndChild(c);
    }
  }
  for (const auto& ee : d.end_effectors) {
    XMLElement* e = add("end_effector");
    e->SetAttribute("name", ee.name.c_str());
    e->SetAttribute("parent_link", ee.parent_link.c_str());
    e->SetAttribute("group", ee.group.c_str());
    if (!ee.parent_group.empty()) e->SetAttribute("parent_group", ee.parent_group.c_str());
  }
  for (const auto& vj : d.virtual_joints) {
    XMLElement* e = add("virtual_joint");
    e->SetAttribute("name", vj.name.c_str());
    e->SetAttribute("type", vj.type.c_str());
    e->SetAttribute("parent_frame", vj.parent_frame.c_str());
    e->SetAttribute("child_link", vj.child_link.c_str());
  }
  for (const auto& p : d.passive_joints) add("passive_joint")->SetAttribute("name", p.c_str());
  for (const auto& p : d.disabled_pairs) {
    XMLElement* e = add("disable_collisions");
    e->SetAttribute("link1", p.link1.c_str());
    e->SetAttribute("link2", p.link2.c_str());
    if (!p.reason.empty()) e->SetAttribute("reason", p.reason.c_str());
  }
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  return printer.CStr();
}

void writeSrdf(const SrdfDocument& document, const std::filesystem::path& file) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  if (!out) throw Error(file.string() + ": cannot write SRDF file");
  out << toSrdfXml(document);
  if (!out) throw Error(file.string() + ": error while writing SRDF file");
}

}  // namespace refinery
