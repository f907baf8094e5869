"""Run the pending episodes in parallel, up to --jobs at once, with a tqdm bar over episodes
and a live line naming the running ones (elapsed wall time, explored % so far)."""
import json
import os
import threading
import time
from concurrent.futures import FIRST_COMPLETED, ThreadPoolExecutor, wait

from tqdm import tqdm

from exploration_experiments.episodes import episode_results as results
from exploration_experiments.episodes.episode_runner import PROGRESS_FILE, EpisodeRun, is_finished


def split_finished(episodes, out_dir):
    """(already finished, still to run): the resume rule."""
    done, pending = [], []
    for episode in episodes:
        (done if is_finished(episode, out_dir) else pending).append(episode)
    return done, pending


def last_explored_pct(episode_dir):
    """The latest explored %: the status map_snapshots keeps, else the last timeseries row (file end, cheap)."""
    try:
        with open(os.path.join(episode_dir, PROGRESS_FILE)) as handle:
            return float(json.load(handle)["explored_pct"])
    except (OSError, ValueError, KeyError, TypeError):
        pass
    try:
        with open(results.timeseries_path(episode_dir), "rb") as handle:
            handle.seek(0, os.SEEK_END)
            handle.seek(max(0, handle.tell() - 512))
            lines = handle.read().decode("utf-8", "replace").splitlines()
    except OSError:
        return None
    for line in reversed(lines[1:] if len(lines) > 1 else []):
        fields = line.split(",")
        if len(fields) >= 3:
            try:
                return float(fields[2])
            except ValueError:
                continue
    return None


def running_line(runs):
    return format_running_line([(run.episode.key, run.elapsed(), last_explored_pct(run.directory)) for run in runs])


def format_running_line(items):
    """items: (episode key, elapsed wall seconds, explored % or None) of the running episodes."""
    parts = ["%s %ds%s" % (key, elapsed, "" if pct is None else " %.0f%%" % pct) for key, elapsed, pct in items]
    return ("running: " + " | ".join(parts)) if parts else "running: -"


class SweepProgress:
    """The tqdm bar over episodes (counts per termination) and the live line; shared by the local pool
    and the Dask backend so both look the same."""

    def __init__(self, total, show_progress=True, stream=None):
        self.counts = {}
        self.bar = tqdm(total=total, unit="episode", position=0, disable=not show_progress,
                        file=stream, dynamic_ncols=True)
        self.live = tqdm(total=0, position=1, bar_format="{desc}", disable=not show_progress, file=stream,
                         dynamic_ncols=True)

    def record(self, episode, summary):
        termination = summary["termination"]
        self.counts[termination] = self.counts.get(termination, 0) + 1
        self.bar.update(1)
        self.bar.set_postfix(self.counts, refresh=False)
        if termination == "crashed":
            self.bar.write("crashed: %s (%s); logs in %s"
                           % (episode.key, summary.get("crash_reason"), summary.get("log_dir")))

    def write(self, text):
        self.bar.write(text)

    def set_line(self, line):
        self.live.set_description_str(line[:400])

    def close(self):
        self.live.close()
        self.bar.close()


def run_all(episodes, config, jobs, on_result=None, show_progress=True, stream=None):
    """Run every episode; returns {episode.key: summary}. Ctrl-C stops the running ones unrecorded."""
    if jobs < 1:
        raise ValueError("--jobs must be at least 1 (got %d)" % jobs)
    stop_event = threading.Event()
    summaries = {}
    running = {}
    lock = threading.Lock()
    progress = SweepProgress(len(episodes), show_progress, stream)

    def work(episode):
        run = EpisodeRun(episode, config)
        with lock:
            running[episode.key] = run
        try:
            return run.run(stop_event)
        finally:
            with lock:
                running.pop(episode.key, None)

    with ThreadPoolExecutor(max_workers=jobs) as pool:
        futures = {pool.submit(work, episode): episode for episode in episodes}
        try:
            pending = set(futures)
            while pending:
                finished, pending = wait(pending, timeout=0.5, return_when=FIRST_COMPLETED)
                for future in finished:
                    episode = futures[future]
                    summary = future.result()
                    summaries[episode.key] = summary
                    progress.record(episode, summary)
                    if on_result:
                        on_result(episode, summary)
                with lock:
                    line = running_line(list(running.values()))
                progress.set_line(line)
        except BaseException:
            # Ctrl-C (or a bug): stop the running episodes, leave them unrecorded for a resume.
            stop_event.set()
            for future in futures:
                future.cancel()
            _drain(futures)
            raise
        finally:
            progress.close()
    return summaries


def _drain(futures):
    """Wait for the running episodes to stop after an interrupt (their processes are ended by them)."""
    deadline = time.monotonic() + 60.0
    for future in futures:
        if future.cancelled():
            continue
        try:
            future.result(timeout=max(0.1, deadline - time.monotonic()))
        except BaseException:   # EpisodeInterrupted by design; anything else is already on screen
            pass
