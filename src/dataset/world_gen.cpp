#include "dataset/world_gen.hpp"

#include <tinyxml.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <random>
#include <sstream>

#include "core/error.hpp"
#include "core/files.hpp"
#include "core/rng.hpp"
#include "dataset/model_dir.hpp"
#include "sim/world.hpp"

namespace pcavr::dataset {

namespace {

namespace fs = std::filesystem;

constexpr double kTableTop_m = -0.10;
// The work table's top in the base frame (scenes/workcell.xml: centre -0.1, -0.2; half 0.55).
constexpr double kTableCx = -0.1, kTableCy = -0.2, kTableHalf = 0.55;
constexpr double kTargetRadius_m = 0.03;
// A press world's start S at least this far above the plate's top: the probe's tip (10 mm around
// the tool centre) starts 10 mm or more above it.
constexpr double kPlateStartClearance_m = 0.02;

struct ObstacleClass {
  const char* body;
  const char* material;
  double hue_deg;
};
constexpr ObstacleClass kClasses[] = {{"obstacle_red", "red", 0.0}, {"obstacle_green", "green", 120.0}, {"obstacle_blue", "blue", 240.0}};

TiXmlDocument parse_file(const fs::path& path) {
  TiXmlDocument doc;
  if (!doc.LoadFile(path.string().c_str()))
    throw InputError(path.string() + ": cannot parse the scene XML: " + std::string(doc.ErrorDesc()));
  return doc;
}

// Depth-first search for the element with tag `tag` and name `name`.
TiXmlElement* find(TiXmlElement* e, const std::string& tag, const std::string& name) {
  if (!e) return nullptr;
  const char* n = e->Attribute("name");
  if (e->ValueStr() == tag && n && name == n) return e;
  for (TiXmlElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement())
    if (TiXmlElement* f = find(c, tag, name)) return f;
  return nullptr;
}

TiXmlElement* need(TiXmlElement* root, const std::string& tag, const std::string& name, const std::string& file) {
  TiXmlElement* e = find(root, tag, name);
  if (!e) throw InputError(file + ": the scene has no " + tag + " named '" + name + "' (needed for the randomisation)");
  return e;
}

std::vector<double> numbers(const char* s) {
  std::vector<double> v;
  if (!s) return v;
  std::istringstream in(s);
  for (double x; in >> x;) v.push_back(x);
  return v;
}

Vec3 vec3_attr(TiXmlElement* e, const char* attr, const Vec3& fallback = Vec3::Zero()) {
  const auto v = numbers(e->Attribute(attr));
  Vec3 out = fallback;
  for (std::size_t i = 0; i < 3 && i < v.size(); ++i) out[static_cast<int>(i)] = v[i];
  return out;
}

std::string fmt(double x) {
  char b[40];
  std::snprintf(b, sizeof b, "%.9g", x);
  return b;
}
std::string fmt3(const Vec3& v) { return fmt(v.x()) + " " + fmt(v.y()) + " " + fmt(v.z()); }

Vec3 rgb_to_hsv(const Vec3& c) {
  const double mx = c.maxCoeff(), mn = c.minCoeff(), d = mx - mn;
  double h = 0;
  if (d > 0) {
    if (mx == c.x()) h = 60 * std::fmod((c.y() - c.z()) / d + 6.0, 6.0);
    else if (mx == c.y()) h = 60 * ((c.z() - c.x()) / d + 2);
    else h = 60 * ((c.x() - c.y()) / d + 4);
  }
  return Vec3(h, mx > 0 ? d / mx : 0, mx);
}

// Replaces every <include file=...> by the included file's children (MuJoCo's semantics), with
// paths relative to the including file's folder.
void inline_includes(TiXmlElement* e, const fs::path& dir) {
  for (TiXmlElement* c = e->FirstChildElement(); c;) {
    TiXmlElement* next = c->NextSiblingElement();
    if (c->ValueStr() == "include") {
      const fs::path inc = dir / c->Attribute("file");
      TiXmlDocument sub = parse_file(inc);
      TiXmlElement* root = sub.RootElement();
      inline_includes(root, inc.parent_path());
      for (TiXmlNode* n = root->FirstChild(); n; n = n->NextSibling())
        if (n->Type() == TiXmlNode::TINYXML_ELEMENT) e->InsertBeforeChild(c, *n);
      e->RemoveChild(c);
    } else {
      inline_includes(c, dir);
    }
    c = next;
  }
}

double uniform(Rng& rng, const Interval& r) { return std::uniform_real_distribution<double>(r.min, r.max)(rng); }

// Horizontal distance from p to the obstacle's footprint (its yawed rectangle or its circle).
double footprint_distance(const ObstacleDraw& o, const Vec3& p) {
  const double dx = p.x() - o.pos_m.x(), dy = p.y() - o.pos_m.y();
  if (o.type != "box") return std::max(0.0, std::hypot(dx, dy) - o.size_scale * o.size_m.x());  // round
  const double c = std::cos(o.yaw_rad), s = std::sin(o.yaw_rad);
  const double lx = c * dx + s * dy, ly = -s * dx + c * dy;  // in the box's frame
  const double ex = std::max(0.0, std::abs(lx) - o.size_scale * o.size_m.x());
  const double ey = std::max(0.0, std::abs(ly) - o.size_scale * o.size_m.y());
  return std::hypot(ex, ey);
}

// Capsules (drawn only when enabled, after the spheres, so that the other draws are those of a
// spec without them): an obstacle that is no sphere becomes the capsule standing in its place, as
// tall as it was (so it still rests on the table with its top where it was), its radius the
// footprint's larger half side but at most 3/4 of the half height, so that it keeps a straight
// part. One draw per obstacle, spheres included.
void draw_capsules(const Randomization& r, Rng& rng, WorldDraw& w) {
  for (auto& o : w.obstacles) {
    const bool change = std::uniform_real_distribution<double>(0.0, 1.0)(rng) < r.capsule_probability;
    if (!change || o.type == "sphere") continue;
    const double half_h = o.type == "cylinder" ? o.size_m.y() : o.size_m.z();
    const double side = o.type == "box" ? std::max(o.size_m.x(), o.size_m.y()) : o.size_m.x();
    const double radius = std::min(side, 0.75 * half_h);
    o.size_m = Vec3(radius, half_h - radius, 0);
    o.type = "capsule";
    o.pos_m.z() = kTableTop_m + o.half_height_m();
  }
}

// The press plate moved on the table, and the start S with it, so that the approach from S down
// onto the plate is the scene's.
void move_plate(const Randomization& r, Rng& rng, WorldDraw& w) {
  w.plate_offset_m = Vec3(uniform(rng, r.plate_offset_m), uniform(rng, r.plate_offset_m), 0);
  w.plate_pos_m += w.plate_offset_m;
  w.start_m += w.plate_offset_m;
}

}  // namespace

double ObstacleDraw::footprint_m() const {
  if (type != "box") return size_scale * size_m.x();  // cylinder, sphere and standing capsule: their radius
  return size_scale * std::hypot(size_m.x(), size_m.y());
}

double ObstacleDraw::half_height_m() const {
  if (type == "cylinder") return size_scale * size_m.y();
  if (type == "sphere") return size_scale * size_m.x();
  if (type == "capsule") return size_scale * (size_m.x() + size_m.y());  // segment and end cap
  return size_scale * size_m.z();
}

Vec3 hsv_to_rgb(const Vec3& hsv) {
  const double h = std::fmod(std::fmod(hsv.x(), 360.0) + 360.0, 360.0) / 60.0, s = hsv.y(), v = hsv.z();
  const double c = v * s, x = c * (1 - std::abs(std::fmod(h, 2.0) - 1)), m = v - c;
  Vec3 rgb;
  switch (static_cast<int>(h) % 6) {
    case 0: rgb = {c, x, 0}; break;
    case 1: rgb = {x, c, 0}; break;
    case 2: rgb = {0, c, x}; break;
    case 3: rgb = {0, x, c}; break;
    case 4: rgb = {x, 0, c}; break;
    default: rgb = {c, 0, x}; break;
  }
  return rgb + Vec3::Constant(m);
}

WorldDraw nominal_world(const std::string& scene_path) {
  TiXmlDocument doc = parse_file(scene_path);
  TiXmlElement* root = doc.RootElement();
  WorldDraw w;
  const bool has_obstacles = find(root, "body", kClasses[0].body) || find(root, "body", kClasses[1].body) ||
                             find(root, "body", kClasses[2].body);
  for (const auto& c : kClasses) {
    if (!has_obstacles) break;
    ObstacleDraw o;
    o.body = c.body;
    o.class_hue_deg = c.hue_deg;
    TiXmlElement* body = need(root, "body", c.body, scene_path);
    o.pos_m = vec3_attr(body, "pos");
    TiXmlElement* geom = body->FirstChildElement("geom");
    if (!geom) throw InputError(scene_path + ": body '" + std::string(c.body) + "' has no geom");
    o.type = geom->Attribute("type") ? geom->Attribute("type") : "sphere";
    o.size_m = vec3_attr(geom, "size");
    o.hsv = rgb_to_hsv(vec3_attr(need(root, "material", c.material, scene_path), "rgba"));
    w.obstacles.push_back(o);
  }
  for (const char* t : {"target_T1", "target_T2", "target_T3"})
    if (TiXmlElement* b = find(root, "body", t)) w.targets_m.emplace_back(t, vec3_attr(b, "pos"));
  w.table_hsv = rgb_to_hsv(vec3_attr(need(root, "material", "table", scene_path), "rgba"));
  TiXmlElement* light = need(root, "light", "ceiling", scene_path);
  w.light_pos_m = vec3_attr(light, "pos");
  w.light_diffuse = vec3_attr(light, "diffuse").x();
  w.camera_pos_m = vec3_attr(need(root, "camera", "kinect", scene_path), "pos");
  w.start_m = vec3_attr(need(root, "site", "S", scene_path), "pos");
  if (TiXmlElement* plate = find(root, "body", "plate")) {
    TiXmlElement* joint = need(plate, "joint", "plate_joint", scene_path);
    TiXmlElement* inertial = plate->FirstChildElement("inertial");
    TiXmlElement* geom = need(plate, "geom", "plate", scene_path);
    if (!inertial || !inertial->Attribute("mass")) throw InputError(scene_path + ": body 'plate' needs an <inertial mass=...>");
    w.has_plate = true;
    w.plate_mass_kg = numbers(inertial->Attribute("mass")).at(0);
    w.plate_damping_Ns_per_m = numbers(joint->Attribute("damping")).empty() ? 0.0 : numbers(joint->Attribute("damping"))[0];
    w.plate_stiffness_N_per_m = numbers(joint->Attribute("stiffness")).empty() ? 0.0 : numbers(joint->Attribute("stiffness"))[0];
    w.plate_pos_m = vec3_attr(plate, "pos");
    w.plate_top_m = w.plate_pos_m.z() + vec3_attr(geom, "pos").z() + vec3_attr(geom, "size").z();
  }
  return w;
}

WorldDraw draw_world(const Randomization& r, const WorldDraw& nominal, std::uint64_t world_seed, int attempt) {
  Rng rng = make_rng(world_seed, static_cast<std::uint64_t>(attempt));
  WorldDraw w = nominal;
  w.redraws = attempt;
  // How many obstacles, and which: a seeded shuffle of the classes, the first `count` kept.
  const int lo = static_cast<int>(std::ceil(r.obstacle_count.min)), hi = static_cast<int>(std::floor(r.obstacle_count.max));
  const int count = std::uniform_int_distribution<int>(lo, std::max(lo, hi))(rng);
  std::vector<std::size_t> order(w.obstacles.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  for (std::size_t i = order.size(); i > 1; --i) std::swap(order[i - 1], order[std::uniform_int_distribution<std::size_t>(0, i - 1)(rng)]);
  for (std::size_t k = 0; k < order.size(); ++k) w.obstacles[order[k]].kept = static_cast<int>(k) < count;
  for (auto& o : w.obstacles) {
    o.pos_m.x() += uniform(rng, r.obstacle_offset_m);
    o.pos_m.y() += uniform(rng, r.obstacle_offset_m);
    o.yaw_rad = uniform(rng, r.obstacle_yaw_rad);
    o.size_scale = uniform(rng, r.obstacle_size_scale);
    const double half_h = o.type == "cylinder" ? o.size_m.y() : o.size_m.z();
    o.pos_m.z() = kTableTop_m + o.size_scale * half_h;  // stands on the table
    o.hsv = Vec3(std::fmod(o.class_hue_deg + uniform(rng, r.hue_jitter_deg) + 360.0, 360.0), uniform(rng, r.saturation),
                 uniform(rng, r.value));
  }
  for (auto& [name, p] : w.targets_m) {
    p.x() += uniform(rng, r.target_offset_m);
    p.y() += uniform(rng, r.target_offset_m);
  }
  w.table_hsv = Vec3(uniform(rng, r.table_hue_deg), uniform(rng, r.table_saturation), uniform(rng, r.table_value));
  w.light_pos_m.x() += uniform(rng, r.light_offset_m);
  w.light_pos_m.y() += uniform(rng, r.light_offset_m);
  w.light_diffuse = uniform(rng, r.light_diffuse);
  for (int a = 0; a < 3; ++a) w.camera_pos_m[a] += uniform(rng, r.camera_offset_m);
  for (int a = 0; a < 3; ++a) w.start_m[a] += uniform(rng, r.start_offset_m);
  w.kinect_noise_scale = uniform(rng, r.kinect_noise_scale);
  w.camera_tilt_rad = uniform(rng, r.camera_rot_rad);
  w.camera_pan_rad = uniform(rng, r.camera_rot_rad);
  // Shapes: a box becomes the cylinder around its footprint's larger half side, a cylinder the box
  // of its radius (same height).
  for (auto& o : w.obstacles) {
    if (std::uniform_real_distribution<double>(0.0, 1.0)(rng) >= r.shape_change_probability) continue;
    if (o.type == "box") {
      o.type = "cylinder";
      o.size_m = Vec3(std::max(o.size_m.x(), o.size_m.y()), o.size_m.z(), 0);
    } else if (o.type == "cylinder") {
      o.type = "box";
      o.size_m = Vec3(o.size_m.x(), o.size_m.x(), o.size_m.y());
    }
    const double half_h = o.type == "cylinder" ? o.size_m.y() : o.size_m.z();
    o.pos_m.z() = kTableTop_m + o.size_scale * half_h;
  }
  w.table_contrast = uniform(rng, r.table_texture_contrast);
  // Spheres (drawn only when enabled, so that the other draws are those of a spec without them):
  // the sphere of the footprint's larger half side, resting on the table, same colour class.
  if (r.sphere_probability > 0)
    for (auto& o : w.obstacles) {
      if (std::uniform_real_distribution<double>(0.0, 1.0)(rng) >= r.sphere_probability) continue;
      o.size_m = Vec3(o.type == "box" ? std::max(o.size_m.x(), o.size_m.y()) : o.size_m.x(), 0, 0);
      o.type = "sphere";
      o.pos_m.z() = kTableTop_m + o.half_height_m();
    }
  if (r.capsule_probability > 0) draw_capsules(r, rng, w);
  if (w.has_plate) {  // drawn last: the streams of the other values are those of a scene without a plate
    w.plate_mass_kg = uniform(rng, r.plate_mass_kg);
    w.plate_damping_Ns_per_m = uniform(rng, r.plate_damping_Ns_per_m);
    w.plate_stiffness_N_per_m = uniform(rng, r.plate_stiffness_N_per_m);
    if (r.plate_offset_m.min != 0 || r.plate_offset_m.max != 0) move_plate(r, rng, w);
  }
  return w;
}

std::string infeasibility(const Randomization& r, const WorldDraw& w) {
  const auto planar = [](const Vec3& a, const Vec3& b) { return std::hypot(a.x() - b.x(), a.y() - b.y()); };
  for (std::size_t i = 0; i < w.obstacles.size(); ++i) {
    const ObstacleDraw& a = w.obstacles[i];
    if (!a.kept) continue;
    const double fa = a.footprint_m();
    if (std::abs(a.pos_m.x() - kTableCx) + fa > kTableHalf || std::abs(a.pos_m.y() - kTableCy) + fa > kTableHalf)
      return a.body + " off the table";
    if (std::hypot(a.pos_m.x(), a.pos_m.y()) < fa + 0.15 + r.min_gap_m) return a.body + " on the arm's mount";
    for (std::size_t j = i + 1; j < w.obstacles.size(); ++j)
      if (w.obstacles[j].kept && planar(a.pos_m, w.obstacles[j].pos_m) < fa + w.obstacles[j].footprint_m() + r.min_gap_m)
        return a.body + " overlaps " + w.obstacles[j].body;
    for (const auto& [name, p] : w.targets_m)
      if (footprint_distance(a, p) < kTargetRadius_m + r.min_gap_m) return name + " under " + a.body;
    if (planar(a.pos_m, w.start_m) < fa + r.min_gap_m && w.start_m.z() < a.top_m() + 0.03) return "the start S inside " + a.body;
  }
  for (const auto& [name, p] : w.targets_m)
    if (std::hypot(p.x(), p.y()) > r.max_reach_m) return name + " out of reach";
  if (w.has_plate && w.start_m.z() < w.plate_top_m + kPlateStartClearance_m) return "the start S on the plate";
  if (w.has_plate && std::hypot(w.plate_pos_m.x(), w.plate_pos_m.y()) > r.max_reach_m) return "the plate out of reach";
  return "";
}

std::string world_mjcf(const std::string& scene_path, const WorldDraw& w) {
  TiXmlDocument doc = parse_file(scene_path);
  TiXmlElement* root = doc.RootElement();
  inline_includes(root, fs::path(scene_path).parent_path());
  if (TiXmlElement* compiler = root->FirstChildElement("compiler")) compiler->SetAttribute("texturedir", "textures/");
  for (std::size_t k = 0; k < w.obstacles.size(); ++k) {
    const ObstacleDraw& o = w.obstacles[k];
    TiXmlElement* body = need(root, "body", o.body, scene_path);
    if (!o.kept) {
      body->Parent()->RemoveChild(body);
      continue;
    }
    body->SetAttribute("pos", fmt3(o.pos_m));
    body->SetAttribute("euler", "0 0 " + fmt(o.yaw_rad));
    TiXmlElement* geom = body->FirstChildElement("geom");
    geom->SetAttribute("type", o.type);
    const bool two = o.type == "cylinder" || o.type == "capsule";  // radius, half length
    geom->SetAttribute("size", two ? fmt(o.size_scale * o.size_m.x()) + " " + fmt(o.size_scale * o.size_m.y())
                               : o.type == "sphere" ? fmt(o.size_scale * o.size_m.x())
                                                    : fmt3(o.size_scale * o.size_m));
    const Vec3 rgb = hsv_to_rgb(o.hsv);
    need(root, "material", kClasses[k].material, scene_path)->SetAttribute("rgba", fmt3(rgb) + " 1");
  }
  for (const auto& [name, p] : w.targets_m) need(root, "body", name, scene_path)->SetAttribute("pos", fmt3(p));
  TiXmlElement* table = need(root, "material", "table", scene_path);
  table->SetAttribute("rgba", fmt3(hsv_to_rgb(w.table_hsv)) + " 1");
  if (w.table_contrast > 0) {
    // A checker texture of two shades of the table colour (the material's rgba multiplies it: white).
    TiXmlElement tex("texture");
    tex.SetAttribute("name", "table_checker");
    tex.SetAttribute("type", "2d");
    tex.SetAttribute("builtin", "checker");
    tex.SetAttribute("width", "64");
    tex.SetAttribute("height", "64");
    const Vec3 hsv2(w.table_hsv.x(), w.table_hsv.y(), std::max(0.0, w.table_hsv.z() - w.table_contrast));
    tex.SetAttribute("rgb1", fmt3(hsv_to_rgb(w.table_hsv)));
    tex.SetAttribute("rgb2", fmt3(hsv_to_rgb(hsv2)));
    table->Parent()->InsertBeforeChild(table, tex);
    table->SetAttribute("texture", "table_checker");
    table->SetAttribute("texrepeat", "6 6");
    table->SetAttribute("rgba", "1 1 1 1");
  }
  TiXmlElement* light = need(root, "light", "ceiling", scene_path);
  light->SetAttribute("pos", fmt3(w.light_pos_m));
  light->SetAttribute("diffuse", fmt3(Vec3::Constant(w.light_diffuse)));
  TiXmlElement* camera = need(root, "camera", "kinect", scene_path);
  camera->SetAttribute("pos", fmt3(w.camera_pos_m));
  if (w.camera_tilt_rad != 0 || w.camera_pan_rad != 0) {
    // MuJoCo's camera frame: x right, y up, looking along -z; xyaxes gives x and y in the parent frame.
    const auto xy = numbers(camera->Attribute("xyaxes"));
    if (xy.size() != 6) throw InputError(scene_path + ": camera 'kinect' needs xyaxes for the camera jitter");
    Mat3 R;
    R.col(0) = Vec3(xy[0], xy[1], xy[2]).normalized();
    R.col(1) = (Vec3(xy[3], xy[4], xy[5]) - R.col(0).dot(Vec3(xy[3], xy[4], xy[5])) * R.col(0)).normalized();
    R.col(2) = R.col(0).cross(R.col(1));
    const Mat3 Rj = R * (Eigen::AngleAxisd(w.camera_tilt_rad, Vec3::UnitX()) * Eigen::AngleAxisd(w.camera_pan_rad, Vec3::UnitY())).toRotationMatrix();
    camera->SetAttribute("xyaxes", fmt3(Rj.col(0)) + " " + fmt3(Rj.col(1)));
  }
  need(root, "site", "S", scene_path)->SetAttribute("pos", fmt3(w.start_m));
  if (w.has_plate) {
    // The drawn plate as the model holds it (the run sets the same values: teleop's ContactCell,
    // which also puts the spring's reference at m g / k, so the loaded plate rests at q = 0).
    TiXmlElement* plate = need(root, "body", "plate", scene_path);
    plate->FirstChildElement("inertial")->SetAttribute("mass", fmt(w.plate_mass_kg));
    TiXmlElement* joint = need(plate, "joint", "plate_joint", scene_path);
    joint->SetAttribute("damping", fmt(w.plate_damping_Ns_per_m));
    joint->SetAttribute("stiffness", fmt(w.plate_stiffness_N_per_m));
    joint->SetAttribute("springref", fmt(w.plate_mass_kg * 9.81 / w.plate_stiffness_N_per_m));
    if (w.plate_offset_m != Vec3::Zero()) {  // else the scene's text, so unmoved worlds stay as they were
      plate->SetAttribute("pos", fmt3(w.plate_pos_m));
      if (TiXmlElement* support = find(root, "body", "plate_support"))
        support->SetAttribute("pos", fmt3(vec3_attr(support, "pos") + w.plate_offset_m));
    }
  }
  TiXmlPrinter printer;
  printer.SetIndent("  ");
  doc.Accept(&printer);
  return "<!-- pcavr dataset: randomised world generated from " + fs::path(scene_path).filename().string() +
         " (includes inlined; textures/ beside this file) -->\n" + printer.CStr();
}

GeneratedWorld generate_world(const DatasetSpec& spec, const std::string& scene_path, std::uint64_t world_seed,
                              const std::string& work_dir) {
  const WorldDraw nominal = nominal_world(scene_path);
  const Randomization& r = spec.randomize;
  std::string why;
  for (int attempt = 0; attempt <= (r.enabled ? r.max_redraws : 0); ++attempt) {
    GeneratedWorld g;
    g.draw = r.enabled ? draw_world(r, nominal, world_seed, attempt) : nominal;
    why = r.enabled ? infeasibility(r, g.draw) : "";
    if (!why.empty()) continue;
    g.mjcf = world_mjcf(scene_path, g.draw);
    // The arm at its home pose must touch nothing.
    const ModelDir dir(work_dir, g.mjcf, scene_textures_dir());
    sim::World world = sim::World::load(dir.xml().string());
    world.reset("home");
    mj_forward(world.model(), world.data());
    if (world.data()->ncon > 0 && r.enabled) {
      why = "an obstacle through the arm's start pose";
      continue;
    }
    return g;
  }
  throw RuntimeError("no feasible world after " + std::to_string(r.max_redraws) + " redraws (last: " + why + ")");
}

Json draw_json(const WorldDraw& w) {
  const auto arr = [](const Vec3& v) { return Json(Json::Array{v.x(), v.y(), v.z()}); };
  Json j = Json::object();
  Json obs = Json::array();
  for (const auto& o : w.obstacles) {
    Json e = Json::object();
    e["body"] = o.body;
    e["kept"] = o.kept;
    e["pos_m"] = arr(o.pos_m);
    e["yaw_rad"] = o.yaw_rad;
    e["size_scale"] = o.size_scale;
    e["type"] = o.type;
    e["hsv"] = arr(o.hsv);
    obs.push_back(e);
  }
  j["obstacles"] = obs;
  Json t = Json::object();
  for (const auto& [name, p] : w.targets_m) t[name] = arr(p);
  j["targets_m"] = t;
  j["table_hsv"] = arr(w.table_hsv);
  j["table_contrast"] = w.table_contrast;
  j["light_pos_m"] = arr(w.light_pos_m);
  j["light_diffuse"] = w.light_diffuse;
  j["camera_pos_m"] = arr(w.camera_pos_m);
  j["camera_tilt_rad"] = w.camera_tilt_rad;
  j["camera_pan_rad"] = w.camera_pan_rad;
  j["start_m"] = arr(w.start_m);
  j["kinect_noise_scale"] = w.kinect_noise_scale;
  if (w.has_plate) {
    Json p = Json::object();
    p["mass_kg"] = w.plate_mass_kg;
    p["damping_Ns_per_m"] = w.plate_damping_Ns_per_m;
    p["stiffness_N_per_m"] = w.plate_stiffness_N_per_m;
    if (w.plate_offset_m != Vec3::Zero()) p["offset_m"] = arr(w.plate_offset_m);  // absent: not moved (files as before)
    j["plate"] = p;
  }
  j["redraws"] = w.redraws;
  return j;
}

}  // namespace pcavr::dataset
