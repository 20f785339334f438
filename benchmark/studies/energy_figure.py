"""Figure: triangulations of the same nodes side by side, each triangle coloured by its
thin-plate energy on one shared logarithmic colour scale (e.g. Delaunay vs a DDT).

Energies are non-negative; those below 1e-12 times the largest (planar pieces, exactly zero)
are drawn at that floor so the log scale stays finite.

`python3 energy_figure.py [OUT.png]` draws a demo: matplotlib's min_E and geom interpolants of
Franke's F1 on the Delaunay triangulation of 60 random nodes.
"""
import numpy as np

DYNAMIC_RANGE = 1e12  # smallest colour = largest energy / DYNAMIC_RANGE


def _shared_norm(energies):
    from matplotlib.colors import LogNorm
    largest = max(float(np.max(e)) for e in energies)
    positive = [float(np.min(e[e > 0])) for e in energies if np.any(e > 0)]
    if largest <= 0:  # all planar: any finite scale shows them alike
        return LogNorm(vmin=1e-12, vmax=1.0)
    floor = max(min(positive), largest / DYNAMIC_RANGE)
    return LogNorm(vmin=floor, vmax=max(largest, floor * 10))


def plot_triangulations_by_energy(points, panels, path):
    """Draw panels = [(title, triangles (m x 3 int), per-triangle energy (m))] side by side over
    the nodes points (n x 2), with a shared log colour map and colour bar; save a PNG to path."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    points = np.asarray(points, dtype=float)
    energies = [np.asarray(energy, dtype=float) for _, _, energy in panels]
    norm = _shared_norm(energies)
    figure, axes = plt.subplots(1, len(panels), figsize=(4.5 * len(panels) + 1, 4.5),
                                squeeze=False, constrained_layout=True)
    for axis, (title, triangles, _), energy in zip(axes[0], panels, energies):
        mappable = axis.tripcolor(points[:, 0], points[:, 1], np.asarray(triangles),
                                  facecolors=np.maximum(energy, norm.vmin), norm=norm,
                                  cmap="viridis", edgecolors="k", linewidth=0.2)
        axis.plot(points[:, 0], points[:, 1], "k.", markersize=2)
        axis.set_title(f"{title}\ntotal energy {energy.sum():.4g}", fontsize=9)
        axis.set_aspect("equal")
    figure.colorbar(mappable, ax=list(axes[0]), label="thin-plate energy of the triangle")
    figure.savefig(path, dpi=150)
    plt.close(figure)


def _demo(path):
    import matplotlib.tri as mtri
    import accuracy_peers as ap
    import renka_brown as rb
    x, y = np.random.default_rng(3).random((2, 60))
    triangulation = mtri.Triangulation(x, y)
    panels = []
    for kind in ("min_E", "geom"):
        ip = mtri.CubicTriInterpolator(triangulation, rb.f1(x, y), kind=kind)
        energy = ap.cubic_energy_per_triangle(np.c_[x, y], triangulation.triangles,
                                              lambda qx, qy: tuple(np.ma.filled(g, np.nan)
                                                                   for g in ip.gradient(qx, qy)))
        panels.append((f"Delaunay, matplotlib {kind}", triangulation.triangles, energy))
    plot_triangulations_by_energy(np.c_[x, y], panels, path)
    print(f"wrote {path}")


if __name__ == "__main__":
    import sys
    _demo(sys.argv[1] if len(sys.argv) > 1 else "/tmp/energy_figure_demo.png")
