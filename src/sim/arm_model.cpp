#include "sim/arm_model.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <filesystem>

#include "core/error.hpp"
#include "core/files.hpp"

namespace pcavr::sim {

namespace {

Iso3 to_iso(const urdf::Pose& p) {
  Iso3 t = Iso3::Identity();
  t.translation() = Vec3(p.position.x, p.position.y, p.position.z);
  t.linear() = Quat(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).toRotationMatrix();
  return t;
}

// Collects urdfdom's console messages so that they go into our one error message.
class CaptureOutput : public console_bridge::OutputHandler {
 public:
  CaptureOutput() { console_bridge::useOutputHandler(this); }
  ~CaptureOutput() override { console_bridge::restorePreviousOutputHandler(); }
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) text_ += (text_.empty() ? "" : "; ") + text;
  }
  const std::string& text() const { return text_; }

 private:
  std::string text_;
};

}  // namespace

ArmSpec load_arm_urdf(const std::string& path, const std::string& base_link, const std::string& tool_link) {
  if (!std::filesystem::exists(path)) throw InputError(path + ": URDF file not found");
  const std::string xml = read_text_file(path);
  urdf::ModelInterfaceSharedPtr model;
  std::string parser_text;
  {
    CaptureOutput capture;
    model = urdf::parseURDF(xml);
    parser_text = capture.text();
  }
  if (!model) throw InputError(path + ": malformed URDF: " + (parser_text.empty() ? "urdfdom could not parse it" : parser_text));

  ArmSpec arm;
  arm.name = model->getName();
  arm.base_link = base_link;
  arm.tool_link = tool_link;

  // Walk up from the tool to the base, then reverse.
  urdf::LinkConstSharedPtr link = model->getLink(tool_link);
  if (!link) throw InputError(path + ": no link named '" + tool_link + "'");
  if (!model->getLink(base_link)) throw InputError(path + ": no link named '" + base_link + "'");
  std::vector<urdf::JointConstSharedPtr> chain;
  while (link && link->name != base_link) {
    if (!link->parent_joint) throw InputError(path + ": link '" + tool_link + "' is not below '" + base_link + "'");
    chain.push_back(link->parent_joint);
    link = model->getLink(link->parent_joint->parent_link_name);
  }
  std::reverse(chain.begin(), chain.end());

  Iso3 pending = Iso3::Identity();  // fixed joints accumulated since the last revolute joint
  for (const auto& j : chain) {
    if (j->type == urdf::Joint::FIXED) {
      pending = pending * to_iso(j->parent_to_joint_origin_transform);
      continue;
    }
    if (j->type != urdf::Joint::REVOLUTE)
      throw InputError(path + ": joint '" + j->name + "' is neither revolute nor fixed");
    if (!j->limits) throw InputError(path + ": revolute joint '" + j->name + "' has no <limit>");
    JointSpec js;
    js.name = j->name;
    js.lower_rad = j->limits->lower;
    js.upper_rad = j->limits->upper;
    js.velocity_rad_per_s = j->limits->velocity;
    js.effort_Nm = j->limits->effort;
    js.origin = pending * to_iso(j->parent_to_joint_origin_transform);
    js.axis = Vec3(j->axis.x, j->axis.y, j->axis.z).normalized();
    arm.joints.push_back(js);
    pending = Iso3::Identity();
  }
  arm.tool_offset = pending;

  // The probe is the sphere collision geometry on the tool's parent link.
  const urdf::LinkConstSharedPtr tool = model->getLink(tool_link);
  const urdf::LinkConstSharedPtr probe = tool->getParent();
  if (probe) {
    for (const auto& c : probe->collision_array)
      if (c && c->geometry && c->geometry->type == urdf::Geometry::SPHERE)
        arm.tool_radius_m = std::static_pointer_cast<urdf::Sphere>(c->geometry)->radius;
  }
  return arm;
}

Iso3 forward_kinematics(const ArmSpec& arm, const VecX& q_rad) {
  Iso3 t = Iso3::Identity();
  for (std::size_t i = 0; i < arm.joints.size(); ++i) {
    const auto& j = arm.joints[i];
    t = t * j.origin;
    t.rotate(Eigen::AngleAxisd(q_rad[static_cast<Eigen::Index>(i)], j.axis));
  }
  return t * arm.tool_offset;
}

}  // namespace pcavr::sim
