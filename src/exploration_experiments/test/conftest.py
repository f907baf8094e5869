"""Shared fixtures: a fake episode command in place of roslaunch, and synthetic result folders."""
import os
import sys

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
FAKE_EPISODE = os.path.join(HERE, "fake_episode.py")


@pytest.fixture
def fake_launch(monkeypatch):
    """Point the runner at fake_episode.py (the only way tests replace roslaunch)."""
    from exploration_experiments.episodes.episode_runner import COMMAND_OVERRIDE_VARIABLE
    monkeypatch.setenv(COMMAND_OVERRIDE_VARIABLE, "%s %s" % (sys.executable, FAKE_EPISODE))
    return FAKE_EPISODE
