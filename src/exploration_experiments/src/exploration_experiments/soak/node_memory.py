"""Resident memory of an episode's processes, read from /proc: each process found by the marker its
environment inherits (process_cleanup.processes_with_marker), named by its ROS node name."""
import os

from exploration_experiments.episodes.process_cleanup import processes_with_marker


def process_label(cmdline):
    """The ROS node name of a process (its __name:= argument), else rosmaster / roslaunch, else None."""
    for argument in cmdline:
        if argument.startswith("__name:="):
            return argument[len("__name:="):]
    joined = " ".join(os.path.basename(a) for a in cmdline[:3])
    for program in ("rosmaster", "roslaunch"):
        if program in joined:
            return program
    return None


def resident_kib(status_text):
    """VmRSS in KiB from the text of /proc/PID/status, or None (a zombie has none)."""
    for line in status_text.splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1])
    return None


def episode_memory(token):
    """{label: RSS KiB} of the episode's labelled processes that are alive now (a respawned node counts
    under its name; two processes of one label add up)."""
    out = {}
    for pid in processes_with_marker(token):
        try:
            with open("/proc/%d/cmdline" % pid, "rb") as handle:
                cmdline = [a.decode(errors="replace") for a in handle.read().split(b"\0") if a]
            with open("/proc/%d/status" % pid) as handle:
                rss = resident_kib(handle.read())
        except OSError:
            continue
        label = process_label(cmdline)
        if label is not None and rss is not None:
            out[label] = out.get(label, 0) + rss
    return out
