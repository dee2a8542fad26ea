#!/usr/bin/python3
"""Reads a pcavr dataset (robomimic-style HDF5) with Debian's python3-h5py and numpy.

usage: scripts/dataset_reader.py FILE.hdf5 [--demo N] [--plot OUT.png] [--check]

FILE is DIR/dataset.hdf5 (external links to every episode) or one DIR/episodes/demo_<i>.hdf5.
Prints the episode's fields with shapes, dtypes and units; with a camera group, back-projects
one depth frame with the stored intrinsics and the marker-estimated extrinsics and compares it
with the stored cloud at the same pixels; --plot draws the device, regional and contact forces
over time (python3-matplotlib); --check also holds the file to the documented layout and exits
1 when something differs (the layout test of ctest runs it).
"""
import argparse
import json
import sys

import h5py
import numpy as np

# name -> (dtype, columns or None for 1-D, unit)
OBS = {
    "joint_pos_rad": ("float64", 7, "rad"),
    "joint_vel_rad_per_s": ("float64", 7, "rad/s"),
    "joint_torque_Nm": ("float64", 7, "N m"),
    "tool_pos_m": ("float64", 3, "m"),
    "tool_quat_wxyz": ("float64", 4, "1"),
    "hip_pos_m": ("float64", 3, "m"),
    "proxy_pos_m": ("float64", 3, "m"),
    "force_regional_N": ("float64", 3, "N"),
    "force_attractive_N": ("float64", 3, "N"),
    "force_repulsive_N": ("float64", 3, "N"),
    "force_device_N": ("float64", 3, "N"),
    "wrist_force_N": ("float64", 3, "N"),
    "wrist_torque_Nm": ("float64", 3, "N m"),
    "contact_force_N": ("float64", 3, "N"),
    "proxy_in_contact": ("int8", None, "1"),
    "arm_in_contact": ("int8", None, "1"),
    "collision": ("int8", None, "1"),
}
# Press tasks (paper 001) add the affRLS estimates and the contact forces, 1-D at the control rate.
PRESS_OBS = {
    "press_mass_hat_kg": ("float64", None, "kg"),
    "press_damping_hat_Ns_per_m": ("float64", None, "N s/m"),
    "press_stiffness_hat_N_per_m": ("float64", None, "N/m"),
    "press_forgetting_factor": ("float64", None, "1"),
    "press_force_true_N": ("float64", None, "N"),
    "press_force_measured_N": ("float64", None, "N"),
    "press_force_rendered_N": ("float64", None, "N"),
    "press_touching": ("int8", None, "1"),
    "press_estimating": ("int8", None, "1"),
    "press_rendering": ("int8", None, "1"),
}
PRESS_ATTRS = ["plate_mass_kg", "plate_damping_Ns_per_m", "plate_stiffness_N_per_m"]
DEMO_ATTRS = ["num_samples", "model_file", "task", "target", "environment", "operator_profile", "seed", "world_seed",
              "world_redraws", "world_draw", "success", "metrics", "physics_dt_s", "decimation", "control_rate_hz"]


def text(v):
    return v.decode() if isinstance(v, bytes) else str(v)


def check_layout(f, name):
    problems = []
    data = f["data"]
    env = json.loads(text(data.attrs["env_args"]))
    if "env_name" not in env or "env_kwargs" not in env:
        problems.append("data@env_args lacks env_name/env_kwargs")
    g = data[name]
    for a in DEMO_ATTRS:
        if a not in g.attrs:
            problems.append(f"{name}@{a} missing")
    T = int(g.attrs["num_samples"])
    if "<mujoco" not in text(g.attrs["model_file"]):
        problems.append(f"{name}@model_file is not an MJCF")
    json.loads(text(g.attrs["metrics"]))
    json.loads(text(g.attrs["world_draw"]))
    st = g["states"]
    if st.dtype != np.float64 or st.ndim != 2 or st.shape[0] != T or st.shape[1] < 15:
        problems.append(f"states {st.shape} {st.dtype}")
    for key, shape, dt in (("actions", (T, 6), "float64"), ("rewards", (T,), "float64"), ("dones", (T,), "uint8")):
        if g[key].shape != shape or g[key].dtype != np.dtype(dt):
            problems.append(f"{key} {g[key].shape} {g[key].dtype}, expected {shape} {dt}")
    if T and g["dones"][-1] != 1:
        problems.append("dones[-1] != 1")
    press = text(g.attrs["task"]) == "press"
    for a in PRESS_ATTRS if press else []:
        if a not in g.attrs:
            problems.append(f"{name}@{a} missing (press task)")
    for key, (dt, cols, unit) in (OBS | PRESS_OBS if press else OBS).items():
        if key not in g["obs"]:
            problems.append(f"obs/{key} missing")
            continue
        d = g["obs"][key]
        shape = (T,) if cols is None else (T, cols)
        if d.shape != shape or d.dtype != np.dtype(dt):
            problems.append(f"obs/{key} {d.shape} {d.dtype}, expected {shape} {dt}")
        if text(d.attrs["unit"]) != unit:
            problems.append(f"obs/{key}@unit {text(d.attrs['unit'])}, expected {unit}")
        if "frame" not in d.attrs:
            problems.append(f"obs/{key}@frame missing")
    # The states' qpos columns are the joint positions at the same rows.
    if T and not np.array_equal(st[:, 1:8], g["obs"]["joint_pos_rad"][:]):
        problems.append("states qpos != obs/joint_pos_rad")
    return problems


def back_projection_error(cam, frame, depth_key="cloud_depth_mm"):
    """Largest distance (m) between the stored cloud of `frame` and its pixels' depth (`depth_key`)
    back-projected with the stored intrinsics and the marker-estimated extrinsics."""
    K = cam["intrinsics_K"][:]
    W = int(cam.attrs["width_px"])
    off = cam["cloud_offsets"][:]
    lo, hi = int(off[frame]), int(off[frame + 1])
    if hi <= lo:
        return None, 0
    pix = cam["cloud_pixel"][lo:hi].astype(np.int64)
    pts = cam["cloud_points_m"][lo:hi].astype(np.float64)
    depth = cam[depth_key][frame].astype(np.float64) / 1000.0
    u, v = pix % W, pix // W
    z = depth[v, u]
    ok = z > 0
    x = (u - K[0, 2]) / K[0, 0] * z
    y = (v - K[1, 2]) / K[1, 1] * z
    cam_pts = np.stack([x, y, z, np.ones_like(z)], axis=1)
    T = cam["T_base_cam_est"][frame]
    base = (T @ cam_pts.T).T[:, :3]
    err = np.linalg.norm(base[ok] - pts[ok], axis=1)
    return (float(err.max()) if err.size else None), int(ok.sum()), (float(np.median(err)) if err.size else None)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("file")
    ap.add_argument("--demo", type=int, default=None, help="episode index (default: the first)")
    ap.add_argument("--plot", default=None, help="write a force plot PNG")
    ap.add_argument("--check", action="store_true", help="hold the file to the documented layout")
    a = ap.parse_args()
    try:
        f = h5py.File(a.file, "r")
    except OSError as e:
        print(f"{a.file}: cannot open as HDF5: {e}", file=sys.stderr)
        return 2
    demos = sorted((k for k in f["data"].keys() if k.startswith("demo_")), key=lambda k: int(k[5:]))
    if not demos:
        print(f"{a.file}: no episodes under data/", file=sys.stderr)
        return 2
    name = f"demo_{a.demo}" if a.demo is not None else demos[0]
    if name not in f["data"]:
        print(f"{a.file}: no episode data/{name}", file=sys.stderr)
        return 2
    g = f["data"][name]
    T = int(g.attrs["num_samples"])
    print(f"{a.file}: {len(demos)} episode(s), total {int(f['data'].attrs['total'])} samples; {name}: {T} samples at "
          f"{float(g.attrs['control_rate_hz']):g} Hz, task {text(g.attrs['task'])} {text(g.attrs['target'])}, "
          f"environment {text(g.attrs['environment'])}, operator {text(g.attrs['operator_profile'])}, "
          f"success {int(g.attrs['success'])}")
    for key in ["states", "actions", "rewards", "dones"] + [f"obs/{k}" for k in g["obs"].keys()]:
        d = g[key]
        print(f"  {key:26s} {str(d.shape):14s} {str(d.dtype):8s} {text(d.attrs.get('unit', ''))}")
    status = 0
    if a.check:
        problems = check_layout(f, name)
        for p in problems:
            print(f"layout: {p}", file=sys.stderr)
        status = 1 if problems else 0
        print("layout: " + ("as documented" if not problems else f"{len(problems)} difference(s)"))
    if "camera" in g:
        cam = g["camera"]
        F = int(cam.attrs["num_frames"])
        print(f"  camera: {F} frames {int(cam.attrs['width_px'])}x{int(cam.attrs['height_px'])}, fx {float(cam.attrs['fx_px']):.1f} px")
        if "cloud_points_m" in cam and F:
            err, n, _ = back_projection_error(cam, F // 2)
            raw, _, raw_med = back_projection_error(cam, F // 2, "depth_mm")
            if err is not None:
                print(f"  frame {F // 2}: cloud_depth_mm back-projected onto the stored cloud: {n} points, largest distance "
                      f"{err * 1000:.3f} mm (the sensor's depth_mm before the 5x5x5 median: median {raw_med * 1000:.2f} mm, "
                      f"largest {raw * 1000:.1f} mm)")
                if a.check and err > 1e-3:
                    print("back-projection: beyond 1 mm", file=sys.stderr)
                    status = 1
    if a.plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        t = g["states"][:, 0]
        fig, ax = plt.subplots(3, 1, figsize=(8, 7), sharex=True)
        for i, (key, title) in enumerate([("force_device_N", "device force (N)"), ("force_regional_N", "regional force (N)"),
                                          ("contact_force_N", "contact force on the arm (N)")]):
            v = g["obs"][key][:]
            for c, lab in enumerate("xyz"):
                ax[i].plot(t, v[:, c], label=lab)
            ax[i].set_ylabel(title)
            ax[i].legend(loc="upper right")
        ax[-1].set_xlabel("time (s)")
        fig.suptitle(f"{name}: {text(g.attrs['task'])} {text(g.attrs['target'])}, environment {text(g.attrs['environment'])}")
        fig.tight_layout()
        fig.savefig(a.plot, dpi=100)
        print(f"wrote {a.plot}")
    return status


if __name__ == "__main__":
    sys.exit(main())
