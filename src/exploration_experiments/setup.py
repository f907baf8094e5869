# Installs the exploration_experiments Python package (episodes, reports, oracle) for catkin.
from catkin_pkg.python_setup import generate_distutils_setup
from setuptools import setup

setup(**generate_distutils_setup(
    packages=["exploration_experiments", "exploration_experiments.episodes", "exploration_experiments.reports",
              "exploration_experiments.oracle", "exploration_experiments.soak"],
    package_dir={"": "src"}))
