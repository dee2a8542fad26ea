#!/usr/bin/python3
"""Plot a `pcavr estimate` run like paper 001 Fig. 12: (a) estimated contact forces, (b) their
errors, plus (c) the estimated stiffness k, (d) affRLS's forgetting factor and (e) a zoom on the
force error around the first parameter change.

usage: /usr/bin/python3 scripts/plot_estimates.py RUN_DIR   (reads estimates.csv, writes estimates.png)
Needs Debian's python3-numpy and python3-matplotlib (not the pyenv python3 on PATH).
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

COLOURS = {"bsls": "tab:green", "ewrls": "tab:red", "affrls": "tab:blue"}  # as in paper 001 Fig. 12
LABELS = {"bsls": "BSLS", "ewrls": "EWRLS", "affrls": "affRLS"}


def main(argv):
    if len(argv) != 2:
        sys.stderr.write(__doc__)
        return 2
    run = argv[1]
    path = os.path.join(run, "estimates.csv")
    try:
        data = np.genfromtxt(path, delimiter=",", names=True)
    except OSError as e:
        sys.stderr.write(f"plot_estimates.py: cannot read {path}: {e}\n")
        return 2
    c = data["in_contact"] > 0
    if not np.any(c):
        sys.stderr.write(f"plot_estimates.py: {path}: no contact rows\n")
        return 2
    t = data["t_s"]
    fig = plt.figure(figsize=(10, 14))
    gs = fig.add_gridspec(5, 1, height_ratios=[1, 1, 1, 0.6, 1])
    ax = [fig.add_subplot(gs[0])]
    for i in range(1, 4):
        ax.append(fig.add_subplot(gs[i], sharex=ax[0]))
    zoom = fig.add_subplot(gs[4])
    ax[0].plot(t[c], data["f_true_N"][c], color="k", lw=1.2, label="true contact force (MuJoCo)")
    ax[0].plot(t[c], data["f_meas_N"][c], color="0.7", lw=0.5, label="F/T sensor (raw)")
    for m in ("bsls", "ewrls", "affrls"):
        ax[0].plot(t[c], data[m + "_f_pred_N"][c], color=COLOURS[m], lw=0.9, label=LABELS[m])
        ax[1].plot(t[c], np.abs(data[m + "_f_pred_N"][c] - data["f_true_filt_N"][c]), color=COLOURS[m], lw=0.8,
                   label=LABELS[m])
        ax[2].plot(t[c], data[m + "_k_N_per_m"][c], color=COLOURS[m], lw=0.9, label=LABELS[m])
    ax[2].plot(t[c], data["k_true_N_per_m"][c], color="k", lw=1.2, ls="--", label="true k")
    ax[3].plot(t[c], data["affrls_lambda"][c], color=COLOURS["affrls"], lw=0.9, label="affRLS lambda")
    ax[0].set_ylabel("force (N)")
    ax[0].set_title("(a) estimated contact force")
    ax[1].set_ylabel("|error| (N)")
    ax[1].set_title("(b) force prediction error (vs true force through the same low-pass)")
    ax[1].set_yscale("log")
    ax[1].set_ylim(1e-3, None)
    ax[2].set_ylabel("k (N/m)")
    k_true = data["k_true_N_per_m"][c]
    ax[2].set_ylim(0, 1.6 * np.max(k_true))
    ax[2].set_title("(c) estimated stiffness")
    ax[3].set_ylabel("lambda")
    ax[3].set_ylim(0.88, 1.0)
    # (e) zoom on the first parameter change: force error from 0.2 s before to 0.8 s after it.
    k_all = data["k_true_N_per_m"]
    m_all, b_all = data["m_true_kg"], data["b_true_Ns_per_m"]
    change = np.nonzero(c[1:] & ((np.diff(k_all) != 0) | (np.diff(m_all) != 0) | (np.diff(b_all) != 0)))[0]
    if change.size:
        t_c = t[change[0] + 1]
        z = c & (t >= t_c - 0.2) & (t <= t_c + 0.8)
        for m in ("bsls", "ewrls", "affrls"):
            zoom.plot(t[z], data[m + "_f_pred_N"][z] - data["f_true_filt_N"][z], color=COLOURS[m], lw=1.0, label=LABELS[m])
        zoom.axvline(t_c, color="k", ls=":", lw=1)
        zoom.set_title(f"(e) force prediction error around the change at {t_c:.3f} s")
    else:
        zoom.set_title("(e) no parameter change in this run")
    zoom.set_xlabel("time (s)")
    zoom.set_ylabel("error (N)")
    for a in ax + [zoom]:
        a.grid(True, alpha=0.3)
        a.legend(loc="upper left", fontsize=8)
    fig.tight_layout()
    out = os.path.join(run, "estimates.png")
    tmp = out + ".tmp.png"
    fig.savefig(tmp, dpi=110)
    os.replace(tmp, out)  # written whole or not at all
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
