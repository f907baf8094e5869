"""Package boundaries of the workspace, checked on the source tree:

(a) no Python module under a package's src/ imports ROS, unless its file name starts with `ros_` (an
    adapter, like map_analyzer's ros_messages.py); scripts/ and nodes/ are adapters and are not checked;
(b) no C++ file outside a package's nodes/ includes ROS headers (<ros/...>, <tf2_ros/...>, <actionlib/...>,
    message / service headers <*_msgs/...>, <*_srvs/...>): the libraries stay ROS-free and gtested, the
    nodes only translate messages (partial_map README);
(c) exploration_experiments imports nothing from partial_map's Python side (exploration_experiments
    README, "How it works": the harness talks to the stack through roslaunch and the result files only).

Python imports are read with ast (imports in strings or comments do not count), C++ includes with a
regular expression over the #include lines."""
import ast
import os
import re

WS = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..", ".."))
SKIPPED_DIRS = {".git", ".venv", "build", "devel", "install", "__pycache__"}

ROS_PYTHON_MODULES = {"rospy", "roslib", "rosgraph", "roslaunch", "rosbag", "actionlib", "tf2_ros", "tf",
                      "dynamic_reconfigure", "rosnode", "rosparam", "rosservice", "rostopic", "rostest",
                      "message_filters"}
ROS_INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]\s*(ros|tf2_ros|actionlib|\w+_msgs|\w+_srvs)/', re.M)
CPP_SUFFIXES = (".cpp", ".cc", ".cxx", ".h", ".hh", ".hpp")
HARNESS, LIBRARY = "exploration_experiments", "partial_map"


def packages(root):
    """{package name: folder} of every catkin package (a folder with a package.xml) below root."""
    found = {}
    for folder, dirs, files in os.walk(root):
        dirs[:] = sorted(d for d in dirs if d not in SKIPPED_DIRS)
        if "package.xml" in files:
            text = open(os.path.join(folder, "package.xml")).read()
            name = re.search(r"<name>\s*([\w-]+)\s*</name>", text)
            found[name.group(1) if name else os.path.basename(folder)] = folder
    return found


def files_below(folder, suffixes):
    for sub, dirs, files in os.walk(folder):
        dirs[:] = sorted(d for d in dirs if d not in SKIPPED_DIRS)
        for name in sorted(files):
            if name.endswith(suffixes):
                yield os.path.join(sub, name)


def imported_modules(path):
    """The absolute module names a Python file imports (relative imports are inside its own package)."""
    tree = ast.parse(open(path, encoding="utf-8").read(), filename=path)
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for alias in node.names:
                yield alias.name
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            yield node.module


def is_ros_module(name):
    top = name.split(".")[0]
    return top in ROS_PYTHON_MODULES or top.endswith(("_msgs", "_srvs", "_srv"))


def ros_python_imports(root):
    """(file, module) for every ROS import of a non-adapter Python module under a package's src/."""
    out = []
    for folder in packages(root).values():
        for path in files_below(os.path.join(folder, "src"), (".py",)):
            if os.path.basename(path).startswith("ros_"):
                continue
            out += [(os.path.relpath(path, root), m) for m in imported_modules(path) if is_ros_module(m)]
    return out


def ros_cpp_includes(root):
    """(file, header) for every ROS include of a C++ file outside its package's nodes/."""
    out = []
    for folder in packages(root).values():
        nodes = os.path.join(folder, "nodes") + os.sep
        for path in files_below(folder, CPP_SUFFIXES):
            if path.startswith(nodes):
                continue
            for match in ROS_INCLUDE.finditer(open(path, encoding="utf-8", errors="replace").read()):
                out.append((os.path.relpath(path, root), match.group(0).strip()))
    return out


def harness_library_imports(root):
    """(file, module) for every import of partial_map's Python side from exploration_experiments."""
    found = packages(root)
    if HARNESS not in found:
        return []
    forbidden = {LIBRARY}   # and every Python package partial_map's src/ holds
    library_src = os.path.join(found.get(LIBRARY, ""), "src")
    if LIBRARY in found and os.path.isdir(library_src):
        forbidden |= {d for d in os.listdir(library_src)
                      if os.path.isfile(os.path.join(library_src, d, "__init__.py"))}
    out = []
    harness = found[HARNESS]
    for path in list(files_below(harness, (".py",))) + scripts_without_suffix(harness):
        out += [(os.path.relpath(path, root), m) for m in imported_modules(path) if m.split(".")[0] in forbidden]
    return out


def scripts_without_suffix(folder):
    """Python scripts named without .py (rosrun commands): files with a python shebang."""
    out = []
    for path in files_below(folder, ("",)):   # every file
        if "." in os.path.basename(path):
            continue
        with open(path, "rb") as handle:
            if re.match(rb"#!.*python", handle.readline()):
                out.append(path)
    return out


# The workspace as it is.

def test_no_ros_imports_outside_python_adapters():
    assert ros_python_imports(WS) == []


def test_no_ros_includes_outside_nodes():
    assert ros_cpp_includes(WS) == []


def test_the_harness_imports_nothing_from_partial_map():
    assert HARNESS in packages(WS) and LIBRARY in packages(WS)
    assert harness_library_imports(WS) == []


# The checks themselves, on small trees with violations.

def tree(root, packages_, files):
    """Write catkin packages (names) and files ({path: text}) below root; returns root as a string."""
    files = dict(files)
    for name in packages_:
        files["src/%s/package.xml" % name] = "<package format=\"2\"><name>%s</name></package>\n" % name
    for relative, text in files.items():
        path = os.path.join(str(root), relative)
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path, "w") as handle:
            handle.write(text)
    return str(root)


def test_python_check_finds_ros_imports_in_library_modules(tmp_path):
    root = tree(tmp_path, ["lib"], {
        "src/lib/src/lib/grid.py": "import numpy\nimport rospy\n",
        "src/lib/src/lib/sub/convert.py": "from nav_msgs.msg import OccupancyGrid\n",
        "src/lib/src/lib/service.py": "from std_srvs.srv import Empty\nimport tf2_ros.buffer\n",
        "src/lib/src/lib/inside.py": "def f():\n    import roslaunch.parent\n",
        "src/lib/src/lib/words.py": '"""import rospy"""\n# from nav_msgs.msg import X\nimport os\n',
        "src/lib/src/lib/ros_adapter.py": "import rospy\nfrom nav_msgs.msg import OccupancyGrid\n",
        "src/lib/scripts/node.py": "import rospy\n",
        "src/lib/nodes/node.py": "import rospy\n",
        "src/lib/test/test_node.py": "import rospy\n"})
    assert sorted(ros_python_imports(root)) == [
        ("src/lib/src/lib/grid.py", "rospy"), ("src/lib/src/lib/inside.py", "roslaunch.parent"),
        ("src/lib/src/lib/service.py", "std_srvs.srv"), ("src/lib/src/lib/service.py", "tf2_ros.buffer"),
        ("src/lib/src/lib/sub/convert.py", "nav_msgs.msg")]


def test_cpp_check_finds_ros_includes_outside_nodes(tmp_path):
    root = tree(tmp_path, ["lib"], {
        "src/lib/src/grid.cpp": "#include <vector>\n#include <ros/ros.h>\n",
        "src/lib/include/lib/grid.h": '#  include "nav_msgs/OccupancyGrid.h"\n',
        "src/lib/test/test_grid.cpp": "#include <tf2_ros/buffer.h>\n#include <std_srvs/Empty.h>\n",
        "src/lib/src/action.hpp": "#include <actionlib/client/simple_action_client.h>\n",
        "src/lib/src/fine.cpp": "// #include <ros/ros.h> in a comment\n#include <lib/grid.h>\n"
                                "#include <rosbag_like/x.h>\n",
        "src/lib/nodes/node.cpp": "#include <ros/ros.h>\n#include <nav_msgs/OccupancyGrid.h>\n"})
    assert sorted(f for f, _ in ros_cpp_includes(root)) == [
        "src/lib/include/lib/grid.h", "src/lib/src/action.hpp", "src/lib/src/grid.cpp",
        "src/lib/test/test_grid.cpp", "src/lib/test/test_grid.cpp"]


def test_harness_check_finds_imports_of_partial_map(tmp_path):
    harness = "src/exploration_experiments/"
    root = tree(tmp_path, [LIBRARY, HARNESS], {
        "src/partial_map/src/partial_map_tools/__init__.py": "",
        harness + "src/exploration_experiments/a.py": "from partial_map import x\n",
        harness + "src/exploration_experiments/b.py": "import partial_map_tools.y\n",
        harness + "src/exploration_experiments/c.py": "import partial_mapping\n",
        harness + "test/test_a.py": "import partial_map.z\n",
        harness + "scripts/run": "#!/usr/bin/env python3\nimport partial_map\n",
        harness + "scripts/notes": "import partial_map\n"})
    assert sorted(harness_library_imports(root)) == [
        (harness + "scripts/run", "partial_map"), (harness + "src/exploration_experiments/a.py", "partial_map"),
        (harness + "src/exploration_experiments/b.py", "partial_map_tools.y"),
        (harness + "test/test_a.py", "partial_map.z")]
