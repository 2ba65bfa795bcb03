"""`umbra.plot`: a run in the style of the paper's Fig. 3 (matplotlib)."""
import numpy as np


def plot(run, ax=None, scenario=None):
    """Draws the run on `ax` (a new figure's axes when None) and returns ax:
    black trajectories from ○ (start) to ● (end) with the robots' ids; with a
    scenario (the run's own for simulated runs), the region in red, the final
    Voronoi partition in blue, ▽ at the interest means and △ at the avoid
    means. Raises ImportError when matplotlib is missing.
    """
    import matplotlib.pyplot as plt

    from .evaluation import evaluate

    if ax is None:
        _, ax = plt.subplots(figsize=(6, 6))
    scenario = scenario if scenario is not None else run.scenario
    if scenario is not None:
        region = np.vstack([scenario.region, scenario.region[:1]])
        ax.plot(region[:, 0], region[:, 1], color="red", linewidth=1.5)
        final = {int(i): p for i, p in zip(run.ids, run.final_positions) if np.all(np.isfinite(p))}
        try:
            cells = evaluate(scenario, final).cells
        except ValueError:  # a recorded pose the controller's checks reject: no partition
            cells = []
        for cell in cells:
            cell = np.vstack([cell, cell[:1]])
            ax.plot(cell[:, 0], cell[:, 1], color="tab:blue", linewidth=0.8)
        for component in scenario.interest:
            ax.plot(*component["mean"], marker="v", color="black", markerfacecolor="none", markersize=9)
        for component in scenario.avoid:
            ax.plot(*component["mean"], marker="^", color="black", markersize=9)
    for column, robot in enumerate(run.ids):
        path = run.trajectory[:, column]
        path = path[np.all(np.isfinite(path), axis=1)]
        if len(path) == 0:
            continue
        ax.plot(path[:, 0], path[:, 1], color="black", linewidth=0.8)
        ax.plot(*path[0], marker="o", color="black", markerfacecolor="none", markersize=4)
        ax.plot(*path[-1], marker="o", color="black", markersize=4)
        ax.annotate(str(robot), path[-1], textcoords="offset points", xytext=(4, 4), fontsize=8)
    ax.set_aspect("equal")
    title = (run.summary or {}).get("scenario") or (scenario.name if scenario is not None else "")
    if run.H is not None and len(run.H):
        title = f"{title}  H {run.H[-1]:.4g}"
    ax.set_title(title)
    return ax
