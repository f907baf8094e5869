"""Replay: record a short real run (launch/explore.launch + rosbag record), play it with
launch/replay.launch into rviz under Xvfb with software GL, take a screenshot and check that the map,
the robot and the predicted rooms are drawn. The screenshot is kept in build/test_artifacts/."""
import os
import shutil
import signal
import subprocess
import time
import uuid

import cv2
import numpy as np
import rosbag
import yaml

from exploration_experiments.episodes.episode_runner import episode_environment
from exploration_experiments.episodes.loopback_port import free_loopback_port
from exploration_experiments.episodes.process_cleanup import stop_episode, sweep
from exploration_experiments.episodes.world_resolution import repository_root

ROOT = repository_root()
BACKGROUND = (48, 48, 48)   # launch/rviz/explore.rviz "Background Color": marks rviz's 3D view
RUN_SIM_S = 200
# Displays whose colours would pass for the robot (scan and TF x axes are red) or for rooms (frontier
# markers are blue and orange) are switched off in the test's copy of the bundled configuration.
HIDDEN_DISPLAYS = ("Scan", "Frontiers and goal", "TF")


def _test_rviz_config(folder):
    with open(os.path.join(ROOT, "launch", "rviz", "explore.rviz")) as handle:
        config = yaml.safe_load(handle)
    displays = config["Visualization Manager"]["Displays"]
    names = {display.get("Name") for display in displays}
    assert {"Map", "Predicted rooms", "Robot"} <= names, names
    for display in displays:
        if display.get("Name") in HIDDEN_DISPLAYS:
            display["Enabled"] = False
    path = os.path.join(folder, "replay_test.rviz")
    with open(path, "w") as handle:
        yaml.safe_dump(config, handle)
    return path


def _launch(args, folder, name):
    token = uuid.uuid4().hex
    env = episode_environment(free_loopback_port(), folder, token)
    os.makedirs(env["ROS_LOG_DIR"], exist_ok=True)
    log = open(os.path.join(folder, name + ".log"), "wb")
    popen = subprocess.Popen(["roslaunch", "-p", env["ROS_MASTER_URI"].rsplit(":", 1)[1]] + args, env=env,
                             stdout=log, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL, cwd=folder,
                             start_new_session=True)
    return popen, token, env, log


TOPICS = ["/map", "/tf", "/tf_static", "/scan", "/odom", "/base_pose_ground_truth", "/move_base/plan",
          "/exploration/markers", "/map_analyzer/markers", "/exploration/status"]   # not /clock: play --clock


def _record_short_run(folder):
    """A short layout_es run on the small world, recorded by rosbag record in the same graph."""
    popen, token, env, log = _launch([os.path.join(ROOT, "launch", "explore.launch"), "world:=small",
                                      "strategy:=layout_es", "time_limit:=%d" % RUN_SIM_S,
                                      "results_dir:=" + folder], folder, "record")
    bag = os.path.join(folder, "run.bag")
    # rosbag reads /use_sim_time once at start: wait for the launch to set it, so the bag is in sim time.
    deadline = time.monotonic() + 90
    while subprocess.run(["rosparam", "get", "/use_sim_time"], env=env, capture_output=True,
                         text=True).stdout.strip() != "true":
        assert time.monotonic() < deadline and popen.poll() is None, "the launch did not come up"
        time.sleep(0.5)
    recorder = subprocess.Popen(["rosbag", "record", "-O", bag] + TOPICS, env=env, cwd=folder,
                                stdout=log, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
                                start_new_session=True)
    try:
        popen.wait(timeout=240)   # the navigator is required: the launch ends at the time limit
    finally:
        recorder.send_signal(signal.SIGINT)   # rosbag closes the bag on SIGINT
        try:
            recorder.wait(timeout=20)
        except subprocess.TimeoutExpired:
            recorder.kill()
        stop_episode(popen, token)
        sweep(token)
        log.close()
    assert os.path.isfile(bag), open(os.path.join(folder, "record.log")).read()[-2000:]
    return bag


def _free_display():
    for number in range(150, 250):
        if not os.path.exists("/tmp/.X11-unix/X%d" % number) and not os.path.exists("/tmp/.X%d-lock" % number):
            return number
    raise RuntimeError("no free X display number")


def _screenshot_of_replay(bag, folder):
    display = _free_display()
    xvfb = subprocess.Popen(["Xvfb", ":%d" % display, "-screen", "0", "1400x900x24", "-nolisten", "tcp"],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
    popen = token = log = None
    shot = os.path.join(folder, "replay_rviz.png")
    try:
        time.sleep(1.0)
        os.environ["DISPLAY"] = ":%d" % display   # inherited by the launch through episode_environment
        os.environ["LIBGL_ALWAYS_SOFTWARE"] = "1"
        popen, token, _, log = _launch([os.path.join(ROOT, "launch", "replay.launch"), "bag:=" + bag,
                                        "rate:=4", "keep_alive:=true",
                                        "rviz_config:=" + _test_rviz_config(folder)], folder, "replay")
        # Long enough for rviz to start under load and the bag (about 60 sim s at 4x) to play through.
        deadline = time.monotonic() + 90
        best = None
        while time.monotonic() < deadline:
            time.sleep(8)
            subprocess.run(["import", "-display", ":%d" % display, "-window", "root", shot], timeout=30,
                           stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            image = cv2.imread(shot)
            if image is not None:
                best = image
                found = _drawn(image)
                if all(found.values()):
                    break
        return best, shot
    finally:
        os.environ.pop("DISPLAY", None)
        os.environ.pop("LIBGL_ALWAYS_SOFTWARE", None)
        if popen is not None:
            stop_episode(popen, token)
            sweep(token)
            log.close()
        xvfb.terminate()
        xvfb.wait(timeout=10)


def _drawn(bgr):
    """Which of map, robot and predicted rooms have pixels in rviz's 3D view."""
    rgb = bgr[:, :, ::-1].astype(int)
    background = (rgb == BACKGROUND).all(axis=2)
    # The 3D view: the rows and columns mostly of background colour (widgets may hold stray such pixels).
    rows = np.flatnonzero(background.mean(axis=1) > 0.3)
    cols = np.flatnonzero(background.mean(axis=0) > 0.3)
    if len(rows) < 50 or len(cols) < 50:
        return {"map": False, "robot": False, "rooms": False}
    view = rgb[rows.min():rows.max() + 1, cols.min():cols.max() + 1]
    r, g, b = view[:, :, 0], view[:, :, 1], view[:, :, 2]
    spread = view.max(axis=2) - view.min(axis=2)
    grey = spread < 12
    not_background = ~(view == BACKGROUND).all(axis=2)
    map_pixels = grey & not_background & ((view.mean(axis=2) > 200) | (view.mean(axis=2) < 30))
    red = (r > 180) & (g < 90) & (b < 70)                      # the robot arrow (255, 25, 0)
    coloured = (spread > 40) & ~red & ~((g > 150) & (r < 60) & (b < 60))   # rooms; not the green plan
    if map_pixels.sum() > 0:
        mr, mc = np.nonzero(map_pixels)
        box = np.zeros_like(map_pixels)
        box[mr.min():mr.max() + 1, mc.min():mc.max() + 1] = True
        rooms_on_map = (coloured & box).sum()
    else:
        rooms_on_map = 0
    return {"map": int(map_pixels.sum()) > 3000, "robot": int(red.sum()) > 20, "rooms": int(rooms_on_map) > 1500}


def test_recorded_run_replays_into_rviz(tmp_path):
    folder = str(tmp_path)
    bag = _record_short_run(folder)
    with rosbag.Bag(bag) as recorded:
        topics = recorded.get_type_and_topic_info().topics
        start = recorded.get_start_time()
    assert start < 1e6, "the bag is stamped in wall time, not sim time (%.0f)" % start
    assert "/map_analyzer/markers" in topics, "the layout service never answered in the recorded run"
    image, shot = _screenshot_of_replay(bag, folder)
    artifacts = os.path.join(ROOT, "build", "test_artifacts")
    os.makedirs(artifacts, exist_ok=True)
    if os.path.isfile(shot):
        shutil.copy(shot, os.path.join(artifacts, "replay_rviz.png"))
    assert image is not None, "no screenshot (rviz or Xvfb did not start); see %s" % folder
    assert _drawn(image) == {"map": True, "robot": True, "rooms": True}
