#!/usr/bin/env python3
"""Plots of flexb's outputs (called by the flexb command; matplotlib, Agg backend).

Usage: plot.py [OPTION ...] KIND CSV PNG [KIND CSV PNG ...]
  (several plots, one start-up of matplotlib; the options apply to every plot)
Options:
  --title TEXT    drawn above each plot (flexb passes the scene's title)
  --marks FILE    loci: a CSV (label, U, type) of critical values, each marked on the U axis
                  with its label (type divergence, coalescence or hopf)
  --x-label TEXT  loci: the label of the U axis, with its unit
  --y-unit TEXT   loci: the unit of the eigenvalues' real and imaginary parts
Kinds:
  history         history.csv (t, L, tip_y, ...): tip deflection and L against time
  energy          history.csv (t, energy, ...): total energy against time
  loci            loci CSV (U, then pairs re_1, im_1, re_2, im_2, ...): eigenvalue loci,
                  real and imaginary parts against U
  work-precision  work-precision.csv (method, elements, tolerance, steps, cpu_seconds, error):
                  error against CPU time, log-log, one curve per method, one panel per
                  element count
  checks          checks.csv of flexb verify --report: |computed - published| / tolerance
  balances        history.csv of flexb run --invariants: both sides of the transverse (4.7),
                  tangential (4.6) momentum balances and of the H_tt evolution (2.42)
  run             history.csv of flexb run: tip deflection, L and energy in one figure, the
                  balances when the history has their columns, and the snapshots of the
                  deflected beam when a field.csv is beside the history
  sweep-curves    map data of flexb sweep over one key (key, then quantities): one panel per
                  quantity against the key (a logarithmic axis when the values are)
  sweep-map       map data of flexb sweep over two keys (key1, key2, then quantities): a heat
                  map of each quantity over the grid (blank where a point failed)
  snapshots       field.csv of flexb run (t, node, X, y, ...): the deflected beam y(X) at six
                  instants spread evenly over the run (fewer when it has fewer rows), in one
                  panel with a legend of the times; between the nodes the elements' cubic
                  Hermite interpolant of the nodal y and slopes
  animation       field.csv: the deflected beam as an animated GIF (the output's name must end
                  in .gif; at most 80 frames spread evenly over the run, 10 per second, fixed axes); needs Pillow
                  (Debian: python3-pil)
The PNG is written to a temporary name and renamed, so a failed plot leaves no file. Its
text chunks record the title ("Title"), every axis label ("flexb-axes", "; "-separated) and the
marks drawn ("flexb-marks": "label U=value type" each, "; "-separated).
Exit status: 0 drawn, 1 bad data, 2 bad usage.
"""
import csv
import math
import os
import sys

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.animation  # noqa: E402
    import matplotlib.colors  # noqa: E402
    import matplotlib.pyplot as plt  # noqa: E402
except ImportError as missing:
    print(f"plot.py: cannot import matplotlib ({missing}); install python3-matplotlib and "
          "python3-pil (tools/setup)", file=sys.stderr)
    sys.exit(1)


def read(path):
    with open(path, newline="", encoding="utf-8") as f:
        rows = list(csv.reader(f))
    if not rows:
        raise ValueError(f"{path}: empty file")
    return rows[0], rows[1:]


def number(cell):
    """A CSV number; an empty cell (a value not defined for the row, e.g. the energy with a
    pinned tip, or an infinite ratio) is NaN, which matplotlib leaves undrawn."""
    return float(cell) if cell.strip() else math.nan


def column(header, rows, name):
    if name not in header:
        raise ValueError(f"column {name!r} missing (have: {', '.join(header)})")
    i = header.index(name)
    return [number(r[i]) for r in rows]


def history(header, rows, fig):
    t = column(header, rows, "t")
    ax1 = fig.add_subplot(2, 1, 1)
    ax1.plot(t, column(header, rows, "tip_y"), color="tab:blue")
    ax1.set_ylabel("tip deflection y(L) [m]")
    ax1.grid(True, alpha=0.3)
    ax1.set_title("Tip deflection and protruding length")
    ax2 = fig.add_subplot(2, 1, 2, sharex=ax1)
    ax2.plot(t, column(header, rows, "L"), color="tab:orange")
    ax2.set_ylabel("protruding length L [m]")
    ax2.set_xlabel("time t [s]")
    ax2.grid(True, alpha=0.3)


def energy(header, rows, fig):
    t = column(header, rows, "t")
    ax = fig.add_subplot(1, 1, 1)
    ax.plot(t, column(header, rows, "energy"), color="tab:green")
    ax.set_xlabel("time t [s]")
    ax.set_ylabel("total energy [J]")
    ax.set_title("Total energy (Eq. 4.5)")
    ax.grid(True, alpha=0.3)


MARK_COLOURS = {"divergence": "tab:red", "coalescence": "tab:blue", "hopf": "tab:purple"}


def read_marks(path):
    """The critical values of a --marks CSV (label, U, type): [(label, U, type)]."""
    if not path:
        return []
    header, rows = read(path)
    il, iu, it = header.index("label"), header.index("U"), header.index("type")
    return [(r[il], float(r[iu]), r[it]) for r in rows]


def mark_axes(axes, marks, drawn):
    """A dotted vertical line at each critical U on every axis, its label above the first (a
    label close to the previous one is shifted right, so that none hides another); each mark
    drawn is recorded in drawn."""
    lo, hi = axes[0].get_xlim()
    close = 0.015 * (hi - lo)
    last, shift = None, 0
    for label, U, kind in sorted(marks, key=lambda m: m[1]):
        colour = MARK_COLOURS.get(kind, "grey")
        for ax in axes:
            ax.axvline(U, color=colour, linestyle=":", linewidth=1.0)
        shift = shift + 1 if last is not None and U - last < close * (shift + 1) else 0
        last = U if shift == 0 else last
        axes[0].annotate(label, xy=(U, 1.0), xycoords=("data", "axes fraction"),
                         xytext=(9 * shift, 2), textcoords="offset points", rotation=90,
                         ha="center", va="bottom", fontsize="small", color=colour)
        drawn.append(f"{label} U={U:.6g} {kind}")


def loci(header, rows, fig, opts):
    U = column(header, rows, header[0])
    ax_re = fig.add_subplot(2, 1, 1)
    ax_im = fig.add_subplot(2, 1, 2, sharex=ax_re)
    labelled = len(header) - 1 <= 24  # a legend for up to 12 eigenvalues (Figs. 5.1-5.3: 6)
    for j in range(1, len(header) - 1, 2):
        re = [number(r[j]) for r in rows]
        im = [number(r[j + 1]) for r in rows]
        name = header[j].replace("re_", "lambda ") if labelled else None
        ax_re.plot(U, re, ".", markersize=2, label=name)
        ax_im.plot(U, im, ".", markersize=2)
    if labelled:
        ax_re.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize="small",
                     markerscale=4)
    ax_re.axhline(0.0, color="black", linewidth=0.8)
    mark_axes([ax_re, ax_im], read_marks(opts.get("marks")), opts.setdefault("drawn", []))
    unit = opts.get("y_unit") or "1/s"
    ax_re.set_ylabel(f"Re(eigenvalue) [{unit}]")
    fig.suptitle("Eigenvalue loci" + ("; critical values dotted: red divergence, blue "
                                      "coalescence, purple Hopf" if opts.get("drawn") else ""),
                 fontsize="medium")
    ax_im.set_ylabel(f"Im(eigenvalue) [{unit}]")
    ax_im.set_xlabel(opts.get("x_label") or "non-dimensional velocity U (–)")
    for ax in (ax_re, ax_im):
        ax.grid(True, alpha=0.3)


# The peer solvers' curves of a work-precision plot: colour and (open) marker.
PEERS = {"cvode-bdf": ("black", "o"), "ida": ("dimgrey", "s")}


def work_precision(header, rows, fig):
    """One panel per element count (2 x 2 for four), one curve per method (the peer solvers
    dashed); the tolerance sequence runs along each curve. Rows without a positive finite error or CPU time (a run
    that did not complete) are left out."""
    im, ie = header.index("method"), header.index("elements")
    ic, ir = header.index("cpu_seconds"), header.index("error")
    panels = {}
    for r in rows:
        try:
            x, y = float(r[ic]), float(r[ir])
        except ValueError:
            continue
        if x > 0 and y > 0 and math.isfinite(x) and math.isfinite(y):
            panels.setdefault(int(float(r[ie])), {}).setdefault(r[im], []).append((x, y))
    if not panels:
        raise ValueError("no row with a positive error and CPU time")
    floors = {}  # the mesh error of each element count: the floor of the total error
    if "mesh_error" in header:
        iz = header.index("mesh_error")
        for r in rows:
            try:
                floors[int(float(r[ie]))] = float(r[iz])
            except ValueError:
                pass
    counts = sorted(panels)
    methods = sorted({m for p in panels.values() for m in p}, key=lambda m: (m in PEERS, m))
    colours = {m: f"C{i}" for i, m in enumerate(methods)}
    markers = {m: "osD^v<>ph"[i % 9] for i, m in enumerate(methods)}
    cols = 1 if len(counts) == 1 else 2
    nrows = (len(counts) + cols - 1) // cols
    first = None
    for k, n in enumerate(counts):
        ax = fig.add_subplot(nrows, cols, k + 1, sharex=first, sharey=first)
        first = first or ax
        for m in methods:
            pts = panels[n].get(m)
            if pts:
                # The peer solvers (flexb accuracy --peers: SUNDIALS CVODE, IDA) dashed, in
                # black and grey with open markers, drawn over flexb's curves.
                peer = PEERS.get(m)
                ax.loglog([p[0] for p in pts], [p[1] for p in pts],
                          marker=peer[1] if peer else markers[m],
                          color=peer[0] if peer else colours[m],
                          markersize=5 if peer else 4, linestyle="--" if peer else "-",
                          linewidth=1.8 if peer else 1.2, zorder=3 if peer else 2,
                          markerfacecolor="none" if peer else None,
                          label=m + " (SUNDIALS)" if peer else m)
        if n in floors and floors[n] > 0 and math.isfinite(floors[n]):
            ax.axhline(floors[n], color="grey", linestyle="--", linewidth=1,
                       label="mesh error" if k == 0 else None)
        ax.set_title(f"{n} element{'s' if n != 1 else ''}", fontsize="medium")
        ax.grid(True, which="both", alpha=0.3)
        if k % cols == 0:
            ax.set_ylabel("max tip error [m]")
        if k >= len(counts) - cols:
            ax.set_xlabel("CPU time [s]")
    first.legend(fontsize="small")
    fig.suptitle("Work-precision: what accuracy costs (total error vs CPU time)")


def checks(header, rows, fig):
    ids = [r[header.index("id")] for r in rows]
    verdicts = [r[header.index("verdict")] for r in rows]
    ratio = [number(r[header.index("error_over_tolerance")]) for r in rows]
    # A log axis: exact agreement (ratio 0) is drawn at the axis floor, a non-finite ratio at the
    # ceiling, so every check has a visible bar.
    floor, ceiling = 1e-6, 1e4
    shown = [ceiling if not math.isfinite(x) else min(max(x, floor), ceiling) for x in ratio]
    colours = {"pass": "tab:green", "FAIL": "tab:red", "known disagreement": "tab:orange"}
    ax = fig.add_subplot(1, 1, 1)
    ax.barh(range(len(ids)), shown, left=floor, color=[colours.get(v, "grey") for v in verdicts])
    ax.set_xscale("log")
    ax.set_xlim(floor, ceiling)
    ax.axvline(1.0, color="black", linestyle="--", linewidth=1, label="tolerance (ratio 1)")
    ax.set_yticks(range(len(ids)))
    ax.set_yticklabels(ids, fontsize=7)
    ax.set_ylim(len(ids) - 0.5, -0.5)
    ax.grid(axis="x", which="major", linewidth=0.3)
    ax.set_xlabel("|computed - published| / tolerance (log scale; exact agreement drawn at 1e-6)")
    ax.set_title("Verification checks: green pass, orange known disagreement, red fail")
    ax.legend(fontsize="small", loc="lower right")


# The balances of flexb run --invariants: (title, left-hand side, right-hand sides).
BALANCES = [("Transverse momentum (4.7)", "dP_dt", ["shear_root", "root_reaction"]),
            ("Tangential momentum (4.6)", "dQ_dt", ["Q_rhs"]),
            ("H_tt evolution (2.42)", "dH_dt", ["H_rhs"])]
LABELS = {"dP_dt": "dP/dt", "shear_root": "EI Y_XXX(0)", "root_reaction": "root reaction",
          "dQ_dt": "dQ/dt", "Q_rhs": "right-hand side", "dH_dt": "dH_tt/dt",
          "H_rhs": "right-hand side"}


def balance_axes(header, rows, axes):
    t = column(header, rows, "t")
    for ax, (title, lhs, rhs) in zip(axes, BALANCES):
        ax.plot(t, column(header, rows, lhs), color="black", label=LABELS[lhs])
        for name, style in zip(rhs, ["--", ":"]):
            ax.plot(t, column(header, rows, name), style, label=LABELS[name])
        ax.set_title(title, fontsize="medium")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize="small")
    axes[-1].set_xlabel("time t [s]")


def balances(header, rows, fig):
    balance_axes(header, rows, [fig.add_subplot(3, 1, i) for i in (1, 2, 3)])


def run(header, rows, fig, opts=None):
    """The panels of a run; with opts["field"] (a field.csv) the deflected beam's snapshots
    last."""
    field = (opts or {}).get("field")
    with_balances = all(name in header for _, lhs, rhs in BALANCES for name in [lhs] + rhs)
    n = (6 if with_balances else 3) + (1 if field else 0)
    t = column(header, rows, "t")
    panels = [("tip_y", "tip deflection [m]", "tab:blue"),
              ("L", "protruding length L [m]", "tab:orange"),
              ("energy", "total energy [J]", "tab:green")]
    first = None
    for i, (name, label, colour) in enumerate(panels):
        ax = fig.add_subplot(n, 1, i + 1, sharex=first)
        first = first or ax
        ax.plot(t, column(header, rows, name), color=colour)
        ax.set_ylabel(label, fontsize="small")
        ax.grid(True, alpha=0.3)
    first.set_title("flexb run")
    if with_balances:
        balance_axes(header, rows, [fig.add_subplot(n, 1, i, sharex=first) for i in (4, 5, 6)])
    else:
        fig.axes[-1].set_xlabel("time t [s]")
    if field:
        field_header, field_rows = read(field)
        snapshot_axes(field_header, field_rows, fig.add_subplot(n, 1, n))


def floats(header, rows, i):
    out = []
    for r in rows:
        try:
            out.append(float(r[i]))
        except ValueError:
            out.append(math.nan)
    return out


def geometric(xs):
    """True when the values are equally spaced in their logarithm (a --log axis)."""
    if len(xs) < 3 or min(xs) <= 0.0:
        return False
    steps = [math.log(b / a) for a, b in zip(xs, xs[1:])]
    return max(steps) - min(steps) < 1e-9 * max(abs(s) for s in steps) and \
        abs((xs[2] - xs[1]) - (xs[1] - xs[0])) > 1e-9 * abs(xs[1] - xs[0])


def sweep_curves(header, rows, fig):
    x = floats(header, rows, 0)
    names = header[1:]
    for k, name in enumerate(names):
        ax = fig.add_subplot(len(names), 1, k + 1)
        ax.plot(x, floats(header, rows, k + 1), marker="o", markersize=3, label=name)
        ax.ticklabel_format(axis="y", useOffset=False)
        y = [v for v in floats(header, rows, k + 1) if math.isfinite(v)]
        if y and max(y) - min(y) <= 1e-9 * max(abs(v) for v in y):
            # Constant to round-off: show it flat, not its last digits' noise.
            mid = 0.5 * (max(y) + min(y))
            ax.set_ylim(mid - 0.05 * abs(mid) - 1e-300, mid + 0.05 * abs(mid) + 1e-300)
        ax.set_ylabel(name)
        ax.grid(True, alpha=0.3)
        ax.legend(loc="best", fontsize="small")
        if geometric(sorted(set(x))):
            ax.set_xscale("log")
        ax.set_xlabel(header[0])
    fig.axes[0].set_title(f"flexb sweep over {header[0]}")


def sweep_map(header, rows, fig):
    xs = sorted(set(floats(header, rows, 0)))
    ys = sorted(set(floats(header, rows, 1)))
    grid_x = {v: i for i, v in enumerate(xs)}
    grid_y = {v: i for i, v in enumerate(ys)}
    names = header[2:]
    for k, name in enumerate(names):
        z = [[math.nan] * len(xs) for _ in ys]
        for r, vx, vy, vz in zip(rows, floats(header, rows, 0), floats(header, rows, 1),
                                 floats(header, rows, k + 2)):
            z[grid_y[vy]][grid_x[vx]] = vz
        ax = fig.add_subplot(len(names), 1, k + 1)
        finite = [v for row in z for v in row if math.isfinite(v)]
        if "ratio" in name and finite and min(finite) < 1.0 < max(finite):
            # A ratio: diverging colours, white at 1 (blue below, red above).
            norm = matplotlib.colors.TwoSlopeNorm(vmin=min(finite), vcenter=1.0,
                                                  vmax=max(finite))
            mesh = ax.pcolormesh(xs, ys, z, shading="nearest", cmap="RdBu_r", norm=norm)
        else:
            mesh = ax.pcolormesh(xs, ys, z, shading="nearest", cmap="viridis")
        fig.colorbar(mesh, ax=ax, label=name)
        ax.set_xlabel(header[0])
        ax.set_ylabel(header[1])
        ax.set_title(f"{name} over {header[0]} and {header[1]}")
        if geometric(xs):
            ax.set_xscale("log")
        if geometric(ys):
            ax.set_yscale("log")


def field_frames(header, rows):
    """The frames of a field.csv: [(t, X list, y list, slope list)], one per instant (a frame
    starts at node 0)."""
    t, node = column(header, rows, "t"), column(header, rows, "node")
    X, y = column(header, rows, "X"), column(header, rows, "y")
    slope = column(header, rows, "slope")
    frames = []
    for i in range(len(rows)):
        if node[i] == 0 or not frames:
            frames.append((t[i], [], [], []))
        frames[-1][1].append(X[i])
        frames[-1][2].append(y[i])
        frames[-1][3].append(slope[i])
    return frames


def hermite_curve(X, y, slope, points=8):
    """The deflected shape between the nodes as the elements have it: on each element the
    cubic Hermite interpolant of the nodal y and slopes (Sec. 3.1), `points` samples each."""
    xs, ys = [X[0]], [y[0]]
    for i in range(len(X) - 1):
        l = X[i + 1] - X[i]
        for k in range(1, points + 1):
            s = k / points
            h00, h10 = 2 * s**3 - 3 * s**2 + 1, s**3 - 2 * s**2 + s
            h01, h11 = -2 * s**3 + 3 * s**2, s**3 - s**2
            xs.append(X[i] + s * l)
            ys.append(h00 * y[i] + h10 * l * slope[i] + h01 * y[i + 1] + h11 * l * slope[i + 1])
    return xs, ys


def spread(frames, count):
    """count frames spread evenly in time over frames (the nearest to each instant, each once),
    the first and the last included."""
    if len(frames) <= count:
        return frames
    t0, t1 = frames[0][0], frames[-1][0]
    picked = []
    for k in range(count):
        target = t0 + (t1 - t0) * k / (count - 1)
        best = min(range(len(frames)), key=lambda i: abs(frames[i][0] - target))
        if best not in picked:
            picked.append(best)
    return [frames[i] for i in sorted(picked)]


def beam_axes(ax, frames):
    """The axes of the deflected beam: labels with units, a line at the root X = 0 (the wall)."""
    ax.axvline(0.0, color="black", linewidth=2.0)
    ax.axhline(0.0, color="grey", linewidth=0.6)
    ax.set_xlabel("distance from the root X [m]")
    ax.set_ylabel("deflection y [m]")
    ax.grid(True, alpha=0.3)
    xs = [x for f in frames for x in f[1]]
    ys = [abs(v) for f in frames for v in f[2] if math.isfinite(v)]
    reach = max(ys) if ys and max(ys) > 0 else 1.0
    ax.set_xlim(min(xs + [0.0]) - 0.02 * (max(xs) - min(xs + [0.0])),
                max(xs) + 0.02 * (max(xs) - min(xs + [0.0])))
    ax.set_ylim(-1.1 * reach, 1.1 * reach)


def snapshot_axes(header, rows, ax):
    frames = spread(field_frames(header, rows), 6)
    colours = plt.get_cmap("viridis")
    for k, (t, X, y, slope) in enumerate(frames):
        colour = colours(k / max(1, len(frames) - 1))
        ax.plot(*hermite_curve(X, y, slope), color=colour, label=f"t = {t:.4g} s")
        ax.plot(X, y, "o", markersize=3, color=colour)
    beam_axes(ax, frames)
    ax.legend(fontsize="small", loc="best")
    ax.set_title(f"Deflected beam at {len(frames)} instants", fontsize="medium")


def snapshots(header, rows, fig):
    snapshot_axes(header, rows, fig.add_subplot(1, 1, 1))


def animation(header, rows, gif, opts):
    """The field as a GIF written to gif (a temporary name: the caller renames it)."""
    if not matplotlib.animation.PillowWriter.isAvailable():
        raise ValueError("the GIF writer needs Pillow: install python3-pil (tools/setup)")
    frames = spread(field_frames(header, rows), 80)
    fig = plt.figure(figsize=(8.0, 4.5))
    ax = fig.add_subplot(1, 1, 1)
    beam_axes(ax, frames)
    line, = ax.plot([], [], color="tab:blue")
    nodes, = ax.plot([], [], "o", markersize=3, color="tab:blue")
    label = ax.set_title("", fontsize="medium")
    if opts.get("title"):
        fig.suptitle(opts["title"])

    def show(k):
        t, X, y, slope = frames[k]
        line.set_data(*hermite_curve(X, y, slope))
        nodes.set_data(X, y)
        label.set_text(f"Deflected beam, t = {t:.4g} s (tip X = {X[-1]:.4g} m)")
        return line, nodes, label

    show(0)  # the title's text in place before the layout leaves room for it
    fig.tight_layout()
    movie = matplotlib.animation.FuncAnimation(fig, show, frames=len(frames), blit=False)
    movie.save(gif, writer=matplotlib.animation.PillowWriter(fps=10), dpi=80)
    plt.close(fig)
    return len(frames)


KINDS = {"history": history, "energy": energy, "loci": loci,
         "work-precision": work_precision, "checks": checks, "balances": balances, "run": run,
         "sweep-curves": sweep_curves, "sweep-map": sweep_map, "snapshots": snapshots,
         "animation": None}
HEIGHTS = {"balances": 9.0, "run": 12.0, "loci": 7.0, "snapshots": 5.0}


OPTIONS = {"--title": "title", "--marks": "marks", "--x-label": "x_label", "--y-unit": "y_unit"}


def main(argv):
    opts = {}
    args = argv[1:]
    while len(args) >= 2 and args[0] in OPTIONS:
        opts[OPTIONS[args[0]]] = args[1]
        args = args[2:]
    jobs = [args[i:i + 3] for i in range(0, len(args), 3)]
    if not jobs or any(len(j) != 3 or j[0] not in KINDS for j in jobs):
        print(__doc__, file=sys.stderr)
        return 2
    status = 0
    for kind, csv_path, png in jobs:
        status = max(status, draw(kind, csv_path, png, dict(opts)))
    return status


def metadata(fig, opts):
    """The PNG's text chunks: the title, the axis labels, the marks drawn."""
    axes = [t for ax in fig.axes for t in (ax.get_xlabel(), ax.get_ylabel()) if t]
    text = {"flexb-axes": "; ".join(axes)}
    if opts.get("title"):
        text["Title"] = opts["title"]
    if opts.get("drawn"):
        text["flexb-marks"] = "; ".join(opts["drawn"])
    return text


def temporary(path):
    """The temporary name beside path that a plot is written to before it is renamed."""
    return os.path.join(os.path.dirname(os.path.abspath(path)),
                        "." + os.path.basename(path) + f".tmp-{os.getpid()}" +
                        os.path.splitext(path)[1])


def draw(kind, csv_path, png, opts):
    try:
        header, rows = read(csv_path)
        if not rows:
            raise ValueError(f"{csv_path}: no data rows")
        if kind == "animation":
            if not png.endswith(".gif"):
                raise ValueError(f"{png}: an animation is a GIF (a name ending in .gif)")
            tmp = temporary(png)
            try:
                animation(header, rows, tmp, opts)
                os.replace(tmp, png)
            finally:
                if os.path.exists(tmp):
                    os.remove(tmp)
            return 0
        height = HEIGHTS.get(kind, 2.0 + (0.16 * len(rows) if kind == "checks" else
                                          4.0 if kind == "work-precision" else
                                          3.0 * (len(header) - 2) if kind == "sweep-curves" else
                                          4.0 * (len(header) - 3) if kind == "sweep-map" else
                                          2.0))
        if kind == "run" and os.path.exists(
                os.path.join(os.path.dirname(os.path.abspath(csv_path)), "field.csv")):
            height += 3.0
        fig = plt.figure(figsize=(8.0, min(height, 45.0)))
        if kind == "loci":
            loci(header, rows, fig, opts)
        elif kind == "run":
            beside = os.path.join(os.path.dirname(os.path.abspath(csv_path)), "field.csv")
            run(header, rows, fig, {"field": beside} if os.path.exists(beside) else {})
        else:
            KINDS[kind](header, rows, fig)
        if opts.get("title"):
            own = getattr(fig, "_suptitle", None)
            own = own.get_text() if own is not None else ""
            fig.suptitle(opts["title"] + (f"\n{own}" if own else ""))
        fig.tight_layout()
        tmp = temporary(png)
        fig.savefig(tmp, dpi=120, metadata=metadata(fig, opts))
        plt.close(fig)
        os.replace(tmp, png)
    except (OSError, ValueError, IndexError, RuntimeError) as e:
        print(f"plot.py {kind}: {e}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
