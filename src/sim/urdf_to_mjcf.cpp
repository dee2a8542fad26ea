#include "sim/urdf_to_mjcf.hpp"

#include <mujoco/mujoco.h>
#include <tinyxml.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <map>
#include <unistd.h>

#include "core/error.hpp"
#include "core/files.hpp"

namespace pcavr::sim {

namespace {

// Reflected rotor inertia (kg m^2) per joint: a rough figure for the PRL+ modules' motors
// through their ~1:160 harmonic drives; it also keeps the light wrist links well conditioned
// at a 1 ms step.
const std::map<std::string, double> kArmature = {
    {"arm_1_joint", 0.30}, {"arm_2_joint", 0.30}, {"arm_3_joint", 0.10}, {"arm_4_joint", 0.10},
    {"arm_5_joint", 0.03}, {"arm_6_joint", 0.03}, {"arm_7_joint", 0.03},
};

// Sites added to links: name, link, local position. ft_site is the wrist sensor's measurement
// frame (its tool-side face, the probe's mounting frame); tcp is the probe sphere's centre.
struct SiteSpec {
  const char* name;
  const char* link;
};
constexpr std::array<SiteSpec, 3> kSites = {{
    {"ft_site", "tool_link"}, {"tcp", "tcp_link"}, {"flange", "arm_flange_link"}}};

const char* kArmRgba = "0.55 0.60 0.68 1";
const char* kToolRgba = "0.85 0.85 0.85 1";

void complete_body(TiXmlElement* body) {
  const std::string name = body->Attribute("name") ? body->Attribute("name") : "";
  int geom_index = 0;
  for (TiXmlElement* e = body->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const std::string tag = e->Value();
    if (tag == "geom") {
      e->SetAttribute("name", name + "_g" + std::to_string(geom_index++));
      const bool pedestal = name == "base_link";  // fixed to the world: it never collides
      e->SetAttribute("contype", pedestal ? 0 : kArmContype);
      e->SetAttribute("conaffinity", pedestal ? 0 : kArmConaffinity);
      e->SetAttribute("rgba", name == "tool_link" ? kToolRgba : kArmRgba);
    } else if (tag == "joint") {
      const std::string jname = e->Attribute("name") ? e->Attribute("name") : "";
      if (auto it = kArmature.find(jname); it != kArmature.end()) e->SetDoubleAttribute("armature", it->second);
    } else if (tag == "body") {
      complete_body(e);
    }
  }
  for (const auto& s : kSites) {
    if (name != s.link) continue;
    TiXmlElement site("site");
    site.SetAttribute("name", s.name);
    site.SetAttribute("pos", "0 0 0");
    site.SetAttribute("size", "0.005");
    site.SetAttribute("group", 4);  // hidden in renders
    // Sites go before child bodies (MJCF wants no order, but it keeps the file readable).
    TiXmlElement* first_body = body->FirstChildElement("body");
    if (first_body) body->InsertBeforeChild(first_body, site);
    else body->InsertEndChild(site);
  }
}

}  // namespace

std::string urdf_to_mjcf(const std::string& urdf_path) {
  if (!std::filesystem::exists(urdf_path)) throw InputError(urdf_path + ": URDF file not found");
  char err[1024] = "";
  mjModel* m = mj_loadXML(urdf_path.c_str(), nullptr, err, sizeof err);
  if (!m) throw InputError(urdf_path + ": MuJoCo cannot compile the URDF: " + err);
  const auto tmp = std::filesystem::temp_directory_path() /
                   ("pcavr_urdf_" + std::to_string(::getpid()) + ".xml");
  const int ok = mj_saveLastXML(tmp.string().c_str(), m, err, sizeof err);
  mj_deleteModel(m);
  if (!ok) throw RuntimeError(std::string("MuJoCo could not save the compiled URDF: ") + err);
  const std::string saved = read_text_file(tmp);
  std::filesystem::remove(tmp);

  TiXmlDocument doc;
  doc.Parse(saved.c_str());
  if (doc.Error()) throw RuntimeError(std::string("cannot parse MuJoCo's saved MJCF: ") + doc.ErrorDesc());
  TiXmlElement* root = doc.RootElement();
  // The scenes set compiler, size and defaults themselves.
  for (const char* tag : {"compiler", "size", "default"})
    while (TiXmlElement* e = root->FirstChildElement(tag)) root->RemoveChild(e);
  TiXmlElement* world = root->FirstChildElement("worldbody");
  if (!world) throw RuntimeError("MuJoCo's saved MJCF has no worldbody");
  for (TiXmlElement* b = world->FirstChildElement("body"); b; b = b->NextSiblingElement("body")) complete_body(b);

  TiXmlPrinter printer;
  printer.SetIndent("  ");
  doc.Accept(&printer);
  return "<!-- Generated from " + std::filesystem::path(urdf_path).filename().string() +
         " by `pcavr urdf2mjcf`; do not edit by hand. -->\n" +
         std::string(printer.CStr());
}

}  // namespace pcavr::sim
