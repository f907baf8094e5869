"""Ending an episode's processes: its process group, then every process carrying its marker.

roslaunch starts each node in a session of its own (os.setsid), so killing roslaunch's
process group alone would leave nodes running. Every process of an episode inherits the
environment variable EPISODE_MARKER_VARIABLE=<unique token>; the sweep finds those
through /proc and ends exactly them (never anything matched by name).
"""
import os
import signal
import time

EPISODE_MARKER_VARIABLE = "PARTIAL_MAP_EPISODE_TOKEN"
# The episode's results folder, also inherited by every process of the episode: a runner killed with
# SIGKILL cannot stop its episodes (they run in sessions of their own), so the next attempt at the
# same episode finds what is left of the earlier one by its folder (end_leftovers).
EPISODE_DIR_VARIABLE = "PARTIAL_MAP_EPISODE_DIR"


def _environments():
    """(pid, environment entries as bytes) of every process of ours that /proc lets us read."""
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open("/proc/%s/environ" % entry, "rb") as handle:
                yield int(entry), handle.read().split(b"\0")
        except OSError:   # gone, or not ours
            continue


def processes_with_environment(name, value):
    """PIDs of our processes whose environment holds name=value (found through /proc)."""
    needle = ("%s=%s" % (name, value)).encode()
    return [pid for pid, entries in _environments() if needle in entries]


def processes_with_marker(token):
    """PIDs of our processes whose environment holds EPISODE_MARKER_VARIABLE=token."""
    return processes_with_environment(EPISODE_MARKER_VARIABLE, token)


def _signal_group(pgid, sig):
    try:
        os.killpg(pgid, sig)
        return True
    except (ProcessLookupError, PermissionError):
        return False


def _signal_pids(pids, sig):
    for pid in pids:
        try:
            os.kill(pid, sig)
        except (ProcessLookupError, PermissionError):
            pass


def is_alive(pid):
    """True while pid exists and is not a zombie (a zombie has exited; only its parent's wait is due)."""
    try:
        with open("/proc/%d/stat" % pid) as handle:
            return handle.read().rsplit(")", 1)[1].split()[0] != "Z"
    except (OSError, IndexError):
        return False


def _alive(pids):
    return [pid for pid in pids if is_alive(pid)]


def stop_episode(popen, token, interrupt_grace_s=10.0, terminate_grace_s=5.0):
    """SIGINT (roslaunch's clean shutdown), then SIGTERM, then SIGKILL, to the group and the marked processes.

    `popen` is the episode's subprocess.Popen, started with start_new_session=True
    (its pid is its process group id). Returns the list of PIDs that needed SIGKILL.
    """
    pgid = popen.pid
    for sig, grace in ((signal.SIGINT, interrupt_grace_s), (signal.SIGTERM, terminate_grace_s)):
        _signal_group(pgid, sig)
        _signal_pids(processes_with_marker(token), sig)
        deadline = time.monotonic() + grace
        while time.monotonic() < deadline:
            popen.poll()
            if popen.returncode is not None and not _alive(processes_with_marker(token)):
                return []
            time.sleep(0.1)
    survivors = _alive(processes_with_marker(token))
    _signal_group(pgid, signal.SIGKILL)
    _signal_pids(survivors, signal.SIGKILL)
    _wait_gone(survivors, 5.0)
    try:
        popen.wait(timeout=5)
    except Exception:  # subprocess.TimeoutExpired: a zombie we cannot reap is reported below
        pass
    return survivors


def sweep(token):
    """Kill whatever of the episode survived its launch (nodes orphaned by a dead roslaunch)."""
    leftovers = _alive(processes_with_marker(token))
    if leftovers:
        _signal_pids(leftovers, signal.SIGTERM)
        deadline = time.monotonic() + 3.0
        while time.monotonic() < deadline and _alive(leftovers):
            time.sleep(0.1)
        _signal_pids(_alive(leftovers), signal.SIGKILL)
        _wait_gone(leftovers, 5.0)
    return leftovers


def end_leftovers(episode_dir):
    """End the processes of an earlier attempt at this episode (its runner died before stopping them);
    they would otherwise write into the folder the new attempt starts afresh. Returns their PIDs."""
    leftovers = _alive(processes_with_environment(EPISODE_DIR_VARIABLE, os.path.abspath(episode_dir)))
    for sig, grace in ((signal.SIGTERM, 5.0), (signal.SIGKILL, 5.0)):
        _signal_pids(_alive(leftovers), sig)
        _wait_gone(leftovers, grace)
    return leftovers


def episode_processes_under(out_dir):
    """{pid: episode folder} of our processes that belong to an episode folder under out_dir, in one
    pass over /proc."""
    prefix = ("%s=%s%s" % (EPISODE_DIR_VARIABLE, os.path.abspath(out_dir), os.sep)).encode()
    variable = ("%s=" % EPISODE_DIR_VARIABLE).encode()
    out = {}
    for pid, entries in _environments():
        for entry in entries:
            if entry.startswith(prefix):
                out[pid] = entry[len(variable):].decode(errors="replace")
                break
    return out


def end_leftovers_under(out_dir):
    """end_leftovers for every episode folder under out_dir in one pass over /proc: a sweep that holds
    the folder's lock (results_lock.py) ends what a killed earlier sweep left running before it starts."""
    leftovers = _alive(list(episode_processes_under(out_dir)))
    for sig, grace in ((signal.SIGTERM, 5.0), (signal.SIGKILL, 5.0)):
        _signal_pids(_alive(leftovers), sig)
        _wait_gone(leftovers, grace)
    return leftovers


def _wait_gone(pids, timeout_s):
    """SIGKILL is asynchronous: wait until the processes are really gone (or zombies), under load too."""
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline and _alive(pids):
        time.sleep(0.05)
