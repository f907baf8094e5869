"""Layout snapshots for the report (thesis Figs 6.38/6.39): the maps an episode saved at 20..95 %
explored (map_snapshots), each reconstructed and predicted by the offline layout CLI of doc/interfaces.md
(`rosrun map_analyzer layout MAP --out DIR`, which writes DIR/layout.png)."""
import glob
import os
import re
import subprocess

ANALYZER_TIMEOUT_S = 180


def snapshot_maps(episode_dir):
    """[(pct, yaml path)] sorted by pct."""
    found = []
    for path in glob.glob(os.path.join(episode_dir, "snapshots", "map_*.yaml")):
        match = re.search(r"map_(\d+)\.yaml$", path)
        if match:
            found.append((int(match.group(1)), path))
    return sorted(found)


def render_layout(map_yaml):
    """(layout.png path, None) or (None, one-line reason); cached next to the map."""
    out_dir = os.path.splitext(map_yaml)[0] + "_layout"
    image = os.path.join(out_dir, "layout.png")
    if os.path.isfile(image):
        return image, None
    try:
        done = subprocess.run(["rosrun", "map_analyzer", "layout", map_yaml, "--out", out_dir],
                              capture_output=True, text=True, timeout=ANALYZER_TIMEOUT_S)
    except (OSError, subprocess.TimeoutExpired) as error:
        return None, "layout CLI failed: %s" % error
    if done.returncode != 0 or not os.path.isfile(image):
        reason = (done.stderr.strip().splitlines() or done.stdout.strip().splitlines() or ["no output"])[-1]
        return None, "layout CLI exit %d: %s" % (done.returncode, reason[:200])
    return image, None


def pick_episode(rows, world, out_dir):
    """The episode whose snapshots the report shows: *with L + ES*, else *with L*, else any; lowest seed."""
    preference = {"layout_es": 0, "layout": 1}
    candidates = [r for r in rows if r["world"] == world and r["termination"] != "crashed"
                  and snapshot_maps(os.path.join(out_dir, r["episode_dir"]))]
    if not candidates:
        return None
    return min(candidates, key=lambda r: (preference.get(r["strategy"], 2), float(r["alpha"]), int(r["seed"])))
