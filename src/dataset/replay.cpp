#include "dataset/replay.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <sstream>

#include "contact/contact_cell.hpp"
#include "core/error.hpp"
#include "dataset/contact_force.hpp"
#include "dataset/episode_file.hpp"
#include "dataset/h5.hpp"
#include "dataset/model_dir.hpp"
#include "sim/ft_sensor.hpp"
#include "sim/world.hpp"

namespace pcavr::dataset {

namespace fs = std::filesystem;

ReplayReport replay_demo(const std::string& file, int index) {
  const H5File f = H5File::open_read(file);
  const std::string g = "data/" + demo_name(index);
  if (!f.is_group(g)) throw InputError(file + ": no episode " + g + " (pcavr dataset info lists them)");
  const ModelDir dir(fs::temp_directory_path() / ("pcavr_replay_" + std::to_string(::getpid())), f.attr_string(g, "model_file"),
                     scene_textures_dir());
  sim::World world = sim::World::load(dir.xml().string());
  std::unique_ptr<contact::ContactCell> plate;
  if (f.has_attr(g, "plate_stiffness_N_per_m")) {  // a press world: the plate's model fields as the run set them
    plate = std::make_unique<contact::ContactCell>(world);
    plate->set_plate({f.attr_double(g, "plate_mass_kg"), f.attr_double(g, "plate_damping_Ns_per_m"),
                      f.attr_double(g, "plate_stiffness_N_per_m")});
  }
  const mjModel* m = world.model();
  mjData* d = world.data();
  const auto sd = f.dims(g + "/states");
  if (sd.size() != 2 || sd[1] != static_cast<std::size_t>(1 + m->nq + m->nv))
    throw InputError(file + ": " + g + "/states: expected (T, 1 + nq + nv) columns for the stored world");
  const std::vector<double> states = f.read_f64(g + "/states");
  const std::vector<double> torque = f.read_f64(g + "/obs/joint_torque_Nm");
  const std::vector<double> pos = f.read_f64(g + "/obs/tool_pos_m");
  const std::vector<double> quat = f.read_f64(g + "/obs/tool_quat_wxyz");
  const std::vector<double> fc = f.read_f64(g + "/obs/contact_force_N");
  const std::vector<double> fw = f.read_f64(g + "/obs/wrist_force_N");
  ReplayReport rep;
  rep.demo = g;
  rep.rows = sd[0];
  const std::size_t w = sd[1];
  for (std::size_t r = 0; r < rep.rows; ++r) {
    const double* s = states.data() + r * w;
    d->time = s[0];
    std::copy(s + 1, s + 1 + m->nq, d->qpos);
    std::copy(s + 1 + m->nq, s + 1 + m->nq + m->nv, d->qvel);
    for (int j = 0; j < sim::kArmDof; ++j) d->ctrl[world.arm().actuator[j]] = torque[r * sim::kArmDof + static_cast<std::size_t>(j)];
    mj_forward(m, d);
    const ToolPose p = tool_pose(world);
    const Vec3 rec_p(pos[3 * r], pos[3 * r + 1], pos[3 * r + 2]);
    const Quat rec_q(quat[4 * r], quat[4 * r + 1], quat[4 * r + 2], quat[4 * r + 3]);
    rep.max_tool_pos_diff_m = std::max(rep.max_tool_pos_diff_m, (p.pos_m - rec_p).norm());
    rep.max_tool_rot_diff_rad = std::max(rep.max_tool_rot_diff_rad, p.quat_wxyz.angularDistance(rec_q));
    const Vec3 c = total_arm_contact_force_N(world);
    rep.max_contact_force_diff_N = std::max(rep.max_contact_force_diff_N, (c - Vec3(fc[3 * r], fc[3 * r + 1], fc[3 * r + 2])).norm());
    const Vec3 ws = sim::wrist_wrench_sensor(world).force_N;
    rep.max_wrist_force_diff_N = std::max(rep.max_wrist_force_diff_N, (ws - Vec3(fw[3 * r], fw[3 * r + 1], fw[3 * r + 2])).norm());
  }
  return rep;
}

std::string dataset_info(const std::string& file) {
  const H5File f = H5File::open_read(file);
  if (!f.is_group("data")) throw InputError(file + ": no group data (not a robomimic-style dataset)");
  std::ostringstream o;
  const std::vector<std::string> demos = f.children("data");
  long long total = 0;
  int success = 0;
  std::vector<std::pair<int, std::string>> order;
  for (const auto& dname : demos)
    if (dname.rfind("demo_", 0) == 0) order.emplace_back(std::atoi(dname.c_str() + 5), dname);
  std::sort(order.begin(), order.end());
  o << file << ": " << order.size() << " episode(s)";
  if (f.has_attr("data", "pcavr_format")) o << ", format " << f.attr_string("data", "pcavr_format");
  o << "\n";
  if (f.has_attr("data", "env_args")) o << "env_args: " << f.attr_string("data", "env_args") << "\n";
  o << "\n  demo        samples  seconds  task   target     env   operator     success  redraws\n";
  for (const auto& [i, dname] : order) {
    const std::string g = "data/" + dname;
    const long long n = static_cast<long long>(f.attr_double(g, "num_samples"));
    const bool ok = f.attr_double(g, "success") > 0.5;
    total += n;
    success += ok ? 1 : 0;
    const double secs = n / f.attr_double(g, "control_rate_hz");
    char line[256];
    std::snprintf(line, sizeof line, "  %-10s %8lld %8.2f  %-6s %-10s %-5s %-12s %-8s %7.0f\n", dname.c_str(), n, secs,
                  f.attr_string(g, "task").c_str(), f.attr_string(g, "target").c_str(), f.attr_string(g, "environment").c_str(),
                  f.attr_string(g, "operator_profile").c_str(), ok ? "yes" : "no", f.attr_double(g, "world_redraws"));
    o << line;
  }
  o << "\n  total samples " << total << ", success rate " << success << "/" << order.size() << "\n";
  if (!order.empty()) {
    const std::string g = "data/" + order.front().second;
    o << "\nfields of " << order.front().second << " (control rate " << f.attr_double(g, "control_rate_hz") << " Hz):\n";
    std::vector<std::string> names{"states", "actions", "rewards", "dones", "collision_events"};
    for (const auto& c : f.children(g + "/obs")) names.push_back("obs/" + c);
    for (const auto& n : names) {
      const std::string p = g + "/" + n;
      std::string shape = "(";
      const auto dd = f.dims(p);
      for (std::size_t k = 0; k < dd.size(); ++k) shape += (k ? ", " : "") + std::to_string(dd[k]);
      shape += dd.size() == 1 ? ",)" : ")";
      const std::string unit = f.has_attr(p, "unit") ? f.attr_string(p, "unit") : "";
      const std::string frame = f.has_attr(p, "frame") ? f.attr_string(p, "frame") : "";
      char line[256];
      std::snprintf(line, sizeof line, "  %-26s %-14s %-8s %-14s %s\n", n.c_str(), shape.c_str(), f.dtype(p).c_str(), unit.c_str(),
                    frame.c_str());
      o << line;
    }
  }
  return o.str();
}

}  // namespace pcavr::dataset
