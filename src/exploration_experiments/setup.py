# Installs the partial_map Python module (experiment runner, aggregation, report) for catkin.
from catkin_pkg.python_setup import generate_distutils_setup
from setuptools import setup

setup(**generate_distutils_setup(packages=["partial_map"], package_dir={"": "src"}))
